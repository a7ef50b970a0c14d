// `Exodus` discretization: sphere elements become points at their node; hex, tet and wedge
// elements become points at their centroid with the element's volume (as Peridigm does).
// Element block with id b is "block_b"; node set with id s is "nodelist_s" (and its stored name).
#include "core/errors.hpp"
#include "discretization/discretization.hpp"

#include <exodusII.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

namespace kerf {

namespace {

using Vec = std::array<double, 3>;

double tet_volume(const Vec& a, const Vec& b, const Vec& c, const Vec& d) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0])) /
         6.0;
}

// Centroid and volume of a hex as Peridigm computes them: 24 tetrahedra, each made of an edge of
// a face, the face's centre and the hex centre; centroid = volume-weighted tet centroids.
void hex_centroid_volume(const std::array<Vec, 8>& n, Vec& centroid, double& volume) {
  static const int faces[6][4] = {{0, 1, 4, 5}, {1, 2, 5, 6}, {2, 3, 6, 7}, {0, 3, 4, 7}, {0, 1, 2, 3}, {4, 5, 6, 7}};
  static const int edges[6][4][2] = {{{1, 0}, {5, 1}, {4, 5}, {0, 4}}, {{2, 1}, {6, 2}, {5, 6}, {1, 5}},
                                     {{3, 2}, {7, 3}, {6, 7}, {2, 6}}, {{0, 3}, {3, 7}, {7, 4}, {4, 0}},
                                     {{0, 1}, {1, 2}, {2, 3}, {3, 0}}, {{5, 4}, {4, 7}, {7, 6}, {6, 5}}};
  Vec f[6];
  for (int k = 0; k < 6; ++k)
    for (int d = 0; d < 3; ++d)
      f[k][d] = 0.25 * (n[faces[k][0]][d] + n[faces[k][1]][d] + n[faces[k][2]][d] + n[faces[k][3]][d]);
  Vec c;
  for (int d = 0; d < 3; ++d) c[d] = 0.5 * (f[4][d] + f[5][d]);
  volume = 0;
  centroid = {0, 0, 0};
  for (int k = 0; k < 6; ++k)
    for (const auto& e : edges[k]) {
      const Vec& a = n[e[0]];
      const Vec& b = n[e[1]];
      const double v = tet_volume(a, b, f[k], c);
      volume += v;
      for (int d = 0; d < 3; ++d) centroid[d] += (a[d] + b[d] + f[k][d] + c[d]) * 0.25 * v;
    }
  for (int d = 0; d < 3; ++d) centroid[d] /= volume;
}

double wedge_volume(const std::array<Vec, 8>& n) {
  // Three tetrahedra: (0,1,2,3), (1,2,3,4), (2,3,4,5).
  return std::fabs(tet_volume(n[0], n[1], n[2], n[3])) + std::fabs(tet_volume(n[1], n[2], n[3], n[4])) +
         std::fabs(tet_volume(n[2], n[3], n[4], n[5]));
}

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}

std::string cut_at_nul(const char* s) { return std::string(s, strnlen(s, MAX_STR_LENGTH)); }

// Names of blocks or sets, cut at the first NUL (some files carry bytes after it).
std::vector<std::string> read_names(int exo, ex_entity_type type, int count) {
  std::vector<std::vector<char>> buffers(count, std::vector<char>(MAX_STR_LENGTH + 1, 0));
  std::vector<char*> ptrs(count);
  for (int k = 0; k < count; ++k) ptrs[k] = buffers[k].data();
  if (count > 0) ex_get_names(exo, type, ptrs.data());
  std::vector<std::string> names;
  for (auto& b : buffers) names.push_back(cut_at_nul(b.data()));
  return names;
}

class ExodusFile {
 public:
  ExodusFile(const std::string& file, const std::string& path) {
    int cpu_ws = 8, io_ws = 0;
    float version = 0;
    ex_opts(EX_VERBOSE * 0);
    id_ = ex_open(file.c_str(), EX_READ, &cpu_ws, &io_ws, &version);
    if (id_ < 0) throw DeckError(path, "cannot open Exodus mesh '" + file + "'");
  }
  ~ExodusFile() {
    if (id_ >= 0) ex_close(id_);
  }
  int id() const { return id_; }

 private:
  int id_ = -1;
};

class ExodusMesh : public Discretization {
 public:
  static ComponentSpec spec() {
    ComponentSpec s("Exodus", "points from an Exodus II mesh: sphere elements, or hex/tet/wedge centroids");
    add_common_discretization_params(s)
        .required_string("Input Mesh File", "the Exodus II mesh (relative to the deck)")
        .optional_bool("Store Exodus Mesh", false, "accepted for Peridigm decks; Kerf always writes points");
    return s;
  }
  ExodusMesh(const Teuchos::ParameterList& params, const std::string& path)
      : file_(get_string(params, "Input Mesh File", path)), path_(join_path(path, "Input Mesh File")) {}

  PointCloud load(const Deck& deck) const override {
    const std::string file = deck.resolve(file_);
    ExodusFile exo(file, path_);
    const int e = exo.id();
    char title[MAX_LINE_LENGTH + 1] = {0};
    int dim = 0, num_nodes = 0, num_elem = 0, num_blocks = 0, num_node_sets = 0, num_side_sets = 0;
    if (ex_get_init(e, title, &dim, &num_nodes, &num_elem, &num_blocks, &num_node_sets, &num_side_sets) < 0)
      throw DeckError(path_, "cannot read Exodus header of '" + file + "'");
    std::vector<double> nx(num_nodes), ny(num_nodes), nz(num_nodes, 0.0);
    if (ex_get_coord(e, nx.data(), ny.data(), dim > 2 ? nz.data() : nullptr) < 0)
      throw DeckError(path_, "cannot read coordinates of '" + file + "'");
    std::vector<int> elem_map(num_elem);
    if (num_elem > 0 && ex_get_id_map(e, EX_ELEM_MAP, elem_map.data()) < 0)
      for (int i = 0; i < num_elem; ++i) elem_map[i] = i + 1;

    PointCloud c;
    std::vector<int> block_ids(num_blocks);
    if (num_blocks > 0) ex_get_ids(e, EX_ELEM_BLOCK, block_ids.data());
    std::vector<std::string> block_names = read_names(e, EX_ELEM_BLOCK, num_blocks);
    // For node sets: which points each mesh node belongs to.
    std::vector<std::vector<long long>> points_of_node(num_nodes);
    long long elem_index = 0;
    for (int b = 0; b < num_blocks; ++b) {
      char type[MAX_STR_LENGTH + 1] = {0};
      int n_el = 0, n_per = 0, n_edge = 0, n_face = 0, n_attr = 0;
      ex_get_block(e, EX_ELEM_BLOCK, block_ids[b], type, &n_el, &n_per, &n_edge, &n_face, &n_attr);
      const std::string t = upper(cut_at_nul(type));
      std::vector<int> conn(static_cast<size_t>(n_el) * n_per);
      if (n_el > 0) ex_get_conn(e, EX_ELEM_BLOCK, block_ids[b], conn.data(), nullptr, nullptr);
      std::vector<double> attr(static_cast<size_t>(n_el) * std::max(n_attr, 1));
      if (n_attr > 0 && n_el > 0) ex_get_attr(e, EX_ELEM_BLOCK, block_ids[b], attr.data());
      const int block_index = static_cast<int>(c.block_names.size());
      c.block_names.push_back(block_names[b].empty() ? "block_" + std::to_string(block_ids[b]) : block_names[b]);

      const bool sphere = t.rfind("SPHERE", 0) == 0;
      const bool hex = t.rfind("HEX", 0) == 0;
      const bool tet = t.rfind("TET", 0) == 0;
      const bool wedge = t.rfind("WEDGE", 0) == 0;
      if (!(sphere || hex || tet || wedge))
        throw NotSupported(path_, file + " element type " + t, "Kerf reads SPHERE, HEX8, TETRA4 and WEDGE6 elements");
      const int corners = sphere ? 1 : hex ? 8 : tet ? 4 : 6;
      if (n_per < corners)
        throw DeckError(path_, file + ": block " + std::to_string(block_ids[b]) + " has " + t + " with " +
                                   std::to_string(n_per) + " nodes");
      for (int k = 0; k < n_el; ++k, ++elem_index) {
        std::array<Vec, 8> nodes{};
        for (int m = 0; m < corners; ++m) {
          int node = conn[static_cast<size_t>(k) * n_per + m] - 1;
          nodes[m] = {nx[node], ny[node], nz[node]};
        }
        Vec centroid{0, 0, 0};
        for (int m = 0; m < corners; ++m)
          for (int d = 0; d < 3; ++d) centroid[d] += nodes[m][d];
        for (int d = 0; d < 3; ++d) centroid[d] /= corners;
        double volume = 0;
        if (sphere) {
          // Sphere meshes keep the point volume as the second element attribute (the first is the radius).
          if (n_attr < 2)
            throw DeckError(path_, file + ": sphere block " + std::to_string(block_ids[b]) +
                                       " has no volume attribute (expected 2 attributes: radius, volume)");
          volume = attr[static_cast<size_t>(k) * n_attr + 1];
        } else if (hex) {
          hex_centroid_volume(nodes, centroid, volume);
        } else if (tet) {
          volume = std::fabs(tet_volume(nodes[0], nodes[1], nodes[2], nodes[3]));
        } else {
          volume = wedge_volume(nodes);
        }
        if (!(volume > 0))
          throw DeckError(path_, file + ": element " + std::to_string(elem_map[elem_index]) + " has volume " +
                                     std::to_string(volume) + " (inverted or degenerate)");
        const long long point = static_cast<long long>(c.size());
        c.x.insert(c.x.end(), centroid.begin(), centroid.end());
        c.volume.push_back(volume);
        c.block.push_back(block_index);
        c.id.push_back(elem_map[elem_index]);
        for (int m = 0; m < n_per; ++m) points_of_node[conn[static_cast<size_t>(k) * n_per + m] - 1].push_back(point);
      }
    }

    // Node sets: a point belongs to a node set when one of its element's nodes does.
    std::vector<int> set_ids(num_node_sets);
    if (num_node_sets > 0) ex_get_ids(e, EX_NODE_SET, set_ids.data());
    std::vector<std::string> names = read_names(e, EX_NODE_SET, num_node_sets);
    for (int s = 0; s < num_node_sets; ++s) {
      int count = 0, dist = 0;
      ex_get_set_param(e, EX_NODE_SET, set_ids[s], &count, &dist);
      std::vector<int> nodes(count);
      if (count > 0) ex_get_set(e, EX_NODE_SET, set_ids[s], nodes.data(), nullptr);
      std::set<long long> points;
      for (int n : nodes)
        for (long long p : points_of_node[n - 1]) points.insert(p);
      std::vector<long long> list(points.begin(), points.end());
      c.node_sets["nodelist_" + std::to_string(set_ids[s])] = list;
      if (!names[s].empty()) c.node_sets[names[s]] = list;
    }
    return c;
  }

 private:
  std::string file_, path_;
};

}  // namespace

KERF_REGISTER(Discretization, "Exodus", ExodusMesh)

}  // namespace kerf
