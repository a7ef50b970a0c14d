#include "discretization/decomposition.hpp"

#include <nanoflann.hpp>

#include <Teuchos_DefaultMpiComm.hpp>
#include <Zoltan2_BasicVectorAdapter.hpp>
#include <Zoltan2_PartitioningProblem.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace kerf {

namespace {

struct CloudAdaptor {
  const PointCloud& c;
  size_t kdtree_get_point_count() const { return c.size(); }
  double kdtree_get_pt(size_t i, size_t d) const { return c.x[3 * i + d]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, CloudAdaptor>, CloudAdaptor, 3,
                                                   size_t>;

// Collects indices within a squared radius (nanoflann's callback interface, stable across versions).
struct WithinRadius {
  double radius2;
  std::vector<size_t>& found;
  void init() {}
  void clear() { found.clear(); }
  size_t size() const { return found.size(); }
  bool full() const { return true; }
  bool addPoint(double dist2, size_t index) {
    if (dist2 <= radius2) found.push_back(index);
    return true;
  }
  double worstDist() const { return radius2; }
};

// Interleaves the low 21 bits of three integers (Z-curve key).
uint64_t spread_bits(uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

// Peridigm's PdQuickGrid neighborhood: every cell within +-n_a cells on each axis.
// `covering`: enough cells to hold the whole sphere of the horizon (candidates for spherical
// neighborhoods), instead of Peridigm's rounded count.
void lattice_box(const PointCloud::Lattice& g, long long point, double horizon, bool covering,
                 std::vector<size_t>& found) {
  const long long idx[3] = {point % g.n[0], (point / g.n[0]) % g.n[1], point / (g.n[0] * g.n[1])};
  long long lo[3], hi[3];
  for (int d = 0; d < 3; ++d) {
    const double ratio = horizon / g.spacing[d];
    long long n = static_cast<long long>(ratio);
    if (covering ? ratio > n : ratio - n >= 0.5) ++n;
    n = std::min(n, g.n[d]);
    lo[d] = std::max(0LL, idx[d] - n);
    hi[d] = std::min(g.n[d] - 1, idx[d] + n);
  }
  for (long long k = lo[2]; k <= hi[2]; ++k)
    for (long long j = lo[1]; j <= hi[1]; ++j)
      for (long long i = lo[0]; i <= hi[0]; ++i) found.push_back(static_cast<size_t>(i + g.n[0] * (j + g.n[1] * k)));
}

}  // namespace

std::vector<int> partition_points(const PointCloud& cloud, MPI_Comm comm) {
  int size = 1, rank = 0;
  MPI_Comm_size(comm, &size);
  MPI_Comm_rank(comm, &rank);
  const long long n = static_cast<long long>(cloud.size());
  std::vector<int> owner(n, 0);
  if (size == 1) return owner;
  // Zoltan's RCB fails (and can hang) when ranks have no points to start from; so few points
  // are split by sorted coordinates instead, in equal contiguous shares (some ranks may get none).
  if (n < 16LL * size) {
    std::vector<long long> order(n);
    std::iota(order.begin(), order.end(), 0LL);
    std::sort(order.begin(), order.end(), [&](long long a, long long b) {
      return std::lexicographical_compare(&cloud.x[3 * a], &cloud.x[3 * a] + 3, &cloud.x[3 * b], &cloud.x[3 * b] + 3) ||
             (std::equal(&cloud.x[3 * a], &cloud.x[3 * a] + 3, &cloud.x[3 * b]) && a < b);
    });
    for (long long k = 0; k < n; ++k) owner[order[k]] = static_cast<int>(k * size / n);
    return owner;
  }

  // Each rank hands Zoltan2 a contiguous slice; the answers are gathered so every rank knows all.
  const long long begin = n * rank / size, end = n * (rank + 1) / size;
  const int count = static_cast<int>(end - begin);
  std::vector<long long> gids(count);
  std::iota(gids.begin(), gids.end(), begin);
  std::vector<double> xs(count), ys(count), zs(count);
  for (int k = 0; k < count; ++k) {
    xs[k] = cloud.x[3 * (begin + k)];
    ys[k] = cloud.x[3 * (begin + k) + 1];
    zs[k] = cloud.x[3 * (begin + k) + 2];
  }
  using Types = Zoltan2::BasicUserTypes<double, int, long long>;
  using Adapter = Zoltan2::BasicVectorAdapter<Types>;
  Adapter adapter(count, gids.data(), xs.data(), ys.data(), zs.data(), 1, 1, 1);
  Teuchos::ParameterList params("Zoltan2");
  params.set("algorithm", "rcb");
  params.set("num_global_parts", size);
  params.set("imbalance_tolerance", 1.05);
  params.sublist("zoltan_parameters").set("DEBUG_LEVEL", "0");  // Zoltan prints its settings otherwise
  auto tcomm = Teuchos::rcp(new Teuchos::MpiComm<int>(comm));
  Zoltan2::PartitioningProblem<Adapter> problem(&adapter, &params, tcomm);
  problem.solve();
  const auto* parts = problem.getSolution().getPartListView();

  std::vector<int> mine(parts, parts + count);
  std::vector<int> counts(size), displs(size);
  for (int r = 0; r < size; ++r) {
    counts[r] = static_cast<int>(n * (r + 1) / size - n * r / size);
    displs[r] = static_cast<int>(n * r / size);
  }
  MPI_Allgatherv(mine.data(), count, MPI_INT, owner.data(), counts.data(), displs.data(), MPI_INT, comm);
  return owner;
}

Decomposition decompose(const PointCloud& cloud, const std::vector<int>& owner, int rank, const NeighborRules& rules) {
  const size_t n = cloud.size();
  const int num_blocks = static_cast<int>(cloud.block_names.size());

  // Owned points, by block, Morton order inside a block.
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], cloud.x[3 * i + d]), hi[d] = std::max(hi[d], cloud.x[3 * i + d]);
  double scale = 0;
  for (int d = 0; d < 3; ++d) scale = std::max(scale, hi[d] - lo[d]);
  scale = scale > 0 ? double(0x1fffff) / scale : 0.0;
  std::vector<std::pair<std::pair<int, uint64_t>, long long>> keyed;
  for (size_t i = 0; i < n; ++i) {
    if (owner[i] != rank) continue;
    uint64_t key = 0;
    for (int d = 0; d < 3; ++d) key |= spread_bits(uint64_t((cloud.x[3 * i + d] - lo[d]) * scale)) << d;
    keyed.push_back({{cloud.block[i], key}, static_cast<long long>(i)});
  }
  std::sort(keyed.begin(), keyed.end());

  Decomposition dec;
  dec.num_owned = static_cast<int>(keyed.size());
  dec.block_begin.assign(num_blocks + 1, 0);
  std::vector<int> local_of(n, -1);  // cloud index -> local id (every rank holds the whole cloud)
  for (const auto& k : keyed) {
    local_of[k.second] = static_cast<int>(dec.cloud_index.size());
    dec.cloud_index.push_back(k.second);
    dec.block_begin[k.first.first + 1]++;
  }
  for (int b = 0; b < num_blocks; ++b) dec.block_begin[b + 1] += dec.block_begin[b];

  // Neighbor search over the whole cloud: a k-d tree, or on a lattice the cells around the point
  // (Peridigm's box, or the cells covering the horizon's sphere, filtered below).
  CloudAdaptor adaptor{cloud};
  KdTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  if (!cloud.on_lattice) tree.buildIndex();
  std::vector<size_t> found;
  // Neighbors are first stored as cloud indices, then renumbered in place to local ids (no
  // second bond-sized array: at a million points that is hundreds of megabytes).
  if (n > static_cast<size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("more than 2^31 points: neighbor ids are 32-bit");
  std::vector<int>& bond_cloud = dec.bonds.neighbors;
  dec.bonds.offsets.assign(1, 0);
  const bool box = cloud.on_lattice && !rules.spherical_on_lattice;
  auto candidates = [&](long long ci, std::vector<size_t>& out) {
    const double h = (*rules.horizon)[ci];
    out.clear();
    if (cloud.on_lattice) lattice_box(cloud.lattice, ci, h, /*covering=*/!box, out);
    else {
      WithinRadius result{h * h * (1 + 1e-12), out};
      tree.findNeighbors(result, &cloud.x[3 * ci], nanoflann::SearchParams());
    }
  };
  // Reserve the bond list once, from a sample of neighborhoods spread over the owned points, so
  // that it is not regrown (and over-allocated) by doubling.
  if (dec.num_owned > 0) {
    const int samples = std::min(dec.num_owned, 64);
    size_t sampled = 0;
    for (int k = 0; k < samples; ++k) {
      candidates(dec.cloud_index[static_cast<size_t>(k) * dec.num_owned / samples], found);
      sampled += found.size();
    }
    bond_cloud.reserve(static_cast<size_t>(1.05 * sampled / samples * dec.num_owned));
  }
  for (int i = 0; i < dec.num_owned; ++i) {
    const long long ci = dec.cloud_index[i];
    const double* xi = &cloud.x[3 * ci];
    const double h = (*rules.horizon)[ci];
    candidates(ci, found);  // any order: the list is sorted by local id at the end
    for (size_t cj : found) {
      if (static_cast<long long>(cj) == ci) continue;
      const double* xj = &cloud.x[3 * cj];
      const double dx = xj[0] - xi[0], dy = xj[1] - xi[1], dz = xj[2] - xi[2];
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (!box && (cloud.on_lattice ? !(d2 - h * h < 0.0) : d2 > h * h)) continue;
      if (rules.omit_bonds_between_blocks && cloud.block[cj] != cloud.block[ci]) continue;
      bool cut = false;
      if (rules.filters)
        for (const auto& f : *rules.filters) cut = cut || f->cuts(xi, xj);
      if (cut) continue;
      bond_cloud.push_back(static_cast<int>(cj));
    }
    if (bond_cloud.size() > static_cast<size_t>(std::numeric_limits<int>::max()))
      throw std::runtime_error("more than 2^31 bonds on one rank: run with more ranks");
    dec.bonds.offsets.push_back(static_cast<int>(bond_cloud.size()));
  }
  bond_cloud.shrink_to_fit();

  // Ghosts: neighbors owned elsewhere, numbered after the owned points in cloud order.
  std::vector<long long> ghosts;
  for (int cj : bond_cloud)
    if (owner[cj] != rank) ghosts.push_back(cj);
  std::sort(ghosts.begin(), ghosts.end());
  ghosts.erase(std::unique(ghosts.begin(), ghosts.end()), ghosts.end());
  for (long long g : ghosts) {
    local_of[g] = static_cast<int>(dec.cloud_index.size());
    dec.cloud_index.push_back(g);
  }
  dec.num_local = static_cast<int>(dec.cloud_index.size());

  for (int& j : bond_cloud) j = local_of[j];
  // Neighbors in increasing local order: the inner loops then walk memory forward.
  for (int i = 0; i < dec.num_owned; ++i)
    std::sort(dec.bonds.neighbors.begin() + dec.bonds.offsets[i], dec.bonds.neighbors.begin() + dec.bonds.offsets[i + 1]);
  return dec;
}

}  // namespace kerf
