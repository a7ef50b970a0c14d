// Discretization plugins: Text File, PdQuickGrid, Exodus (through the registry).
#include "core/errors.hpp"
#include "core/registry.hpp"
#include "discretization/discretization.hpp"
#include "test_support.hpp"

#include <exodusII.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <set>

using kerf::Discretization;
using kerf::PointCloud;

namespace {

using kerf_test::grid_params;

std::unique_ptr<Discretization> make(const std::string& type, const Teuchos::ParameterList& p) {
  const auto* e = kerf::Registry<Discretization>::instance().find(type);
  if (!e) throw std::logic_error("no discretization " + type);
  Teuchos::ParameterList checked = p;
  e->spec().check(checked, "Discretization");
  return e->make(checked, "Discretization");
}

kerf::Deck deck_in(const std::string& folder) {
  kerf::Deck d;
  d.folder = folder;
  d.file = folder + "/deck.yaml";
  return d;
}

PointCloud load_text(const kerf_test::TempDir& dir, const std::string& text) {
  kerf_test::write_file(dir.file("mesh.txt"), text);
  Teuchos::ParameterList p;
  p.set("Type", std::string("Text File"));
  p.set("Input Mesh File", std::string("mesh.txt"));  // relative to the deck's folder
  return make("Text File", p)->load(deck_in(dir.path()));
}


}  // namespace

TEST(TextFile, ReadsPointsBlocksAndVolumes) {
  kerf_test::TempDir dir;
  const PointCloud c = load_text(dir,
                                 "# x y z block volume\n"
                                 "0.0 0.0 0.0 3 0.5\n"
                                 "\n"
                                 "1.0, 2.0, -3.0, 1, 0.25\n"  // commas are accepted
                                 "   # indented comment\n"
                                 "2.5\t0.0\t1e-3\t3\t0.125\r\n");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c.block_names, (std::vector<std::string>{"block_1", "block_3"}));  // by increasing number
  EXPECT_EQ(c.block, (std::vector<int>{1, 0, 1}));
  EXPECT_EQ(c.volume, (std::vector<double>{0.5, 0.25, 0.125}));
  EXPECT_EQ(c.id, (std::vector<long long>{1, 2, 3}));
  EXPECT_EQ(c.x, (std::vector<double>{0, 0, 0, 1, 2, -3, 2.5, 0, 1e-3}));
  EXPECT_FALSE(c.on_lattice);
  EXPECT_EQ(c.block_index("block_3"), 1);
  EXPECT_EQ(c.block_index("block_2"), -1);
}

TEST(TextFile, MalformedLineNamesFileAndLine) {
  kerf_test::TempDir dir;
  try {
    load_text(dir, "0 0 0 1 0.5\n# comment\n1 2 3 x 0.5\n");
    ADD_FAILURE() << "no error";
  } catch (const kerf::DeckError& e) {
    EXPECT_EQ(e.path(), "Discretization/Input Mesh File");
    EXPECT_NE(std::string(e.what()).find("mesh.txt:3"), std::string::npos) << e.what();
  }
  try {
    load_text(dir, "0 0 0 1 0.5\n1 0 0 1 0\n");
    ADD_FAILURE() << "no error";
  } catch (const kerf::DeckError& e) {
    EXPECT_NE(std::string(e.what()).find("mesh.txt:2: volume must be > 0"), std::string::npos) << e.what();
  }
  try {
    load_text(dir, "0 0 0 1\n");  // a column short
    ADD_FAILURE() << "no error";
  } catch (const kerf::DeckError& e) {
    EXPECT_NE(std::string(e.what()).find("mesh.txt:1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_text(dir, "# nothing\n\n"), kerf::DeckError);
}

TEST(TextFile, MissingFileIsDeckError) {
  kerf_test::TempDir dir;
  Teuchos::ParameterList p;
  p.set("Type", std::string("Text File"));
  p.set("Input Mesh File", std::string("nope.txt"));
  try {
    make("Text File", p)->load(deck_in(dir.path()));
    ADD_FAILURE() << "no error";
  } catch (const kerf::DeckError& e) {
    EXPECT_EQ(e.path(), "Discretization/Input Mesh File");
    EXPECT_NE(std::string(e.what()).find(dir.path() + "/nope.txt"), std::string::npos) << e.what();
  }
}

TEST(TextFile, RejectsTrailingTextAndNonIntegerBlock) {
  kerf_test::TempDir dir;
  EXPECT_THROW(load_text(dir, "0 0 0 1.5 0.5\n"), kerf::DeckError);
  EXPECT_THROW(load_text(dir, "0 0 0 0.001 1\n"), kerf::DeckError);
}

TEST(PdQuickGrid, PositionsVolumesIdsXFastest) {
  // 4 x 3 x 2 cells over [-1, 0] x [0, 0.3] x [2, 2.2]: spacing 0.25, 0.1, 0.1.
  const auto disc = make("PdQuickGrid", grid_params(-1.0, 0.0, 2.0, 1.0, 0.3, 0.2, 4, 3, 2));
  const PointCloud c = disc->load(kerf::Deck{});
  ASSERT_EQ(c.size(), 24u);
  EXPECT_EQ(c.block_names, (std::vector<std::string>{"block_1"}));
  for (int k = 0, g = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i, ++g) {
        EXPECT_NEAR(c.x[3 * g], -1.0 + 0.125 + 0.25 * i, 1e-14) << g;
        EXPECT_NEAR(c.x[3 * g + 1], 0.05 + 0.1 * j, 1e-14) << g;
        EXPECT_NEAR(c.x[3 * g + 2], 2.05 + 0.1 * k, 1e-14) << g;
        EXPECT_NEAR(c.volume[g], 0.25 * 0.1 * 0.1, 1e-18);
        EXPECT_EQ(c.id[g], g + 1);
        EXPECT_EQ(c.block[g], 0);
      }
  EXPECT_NEAR(std::accumulate(c.volume.begin(), c.volume.end(), 0.0), 1.0 * 0.3 * 0.2, 1e-15);
  ASSERT_TRUE(c.on_lattice);
  EXPECT_EQ(c.lattice.n[0], 4);
  EXPECT_EQ(c.lattice.n[1], 3);
  EXPECT_EQ(c.lattice.n[2], 2);
  EXPECT_DOUBLE_EQ(c.lattice.spacing[0], 0.25);
  EXPECT_DOUBLE_EQ(c.lattice.spacing[1], 0.1);
  EXPECT_DOUBLE_EQ(c.lattice.spacing[2], 0.1);
}

TEST(PdQuickGrid, DeckErrors) {
  Teuchos::ParameterList p = grid_params(0, 0, 0, 1, 1, 1, 0, 1, 1);
  try {
    make("PdQuickGrid", p);
    ADD_FAILURE() << "no error";
  } catch (const kerf::DeckError& e) {
    EXPECT_EQ(e.path(), "Discretization/TensorProduct3DMeshGenerator/Number Points X");
  }
  p = grid_params(0, 0, 0, 1, -1, 1, 1, 1, 1);
  try {
    make("PdQuickGrid", p);
    ADD_FAILURE() << "no error";
  } catch (const kerf::DeckError& e) {
    EXPECT_EQ(e.path(), "Discretization/TensorProduct3DMeshGenerator/Y Length");
  }
  Teuchos::ParameterList none;
  none.set("Type", std::string("PdQuickGrid"));
  EXPECT_THROW(make("PdQuickGrid", none), kerf::DeckError);  // no generator list
}

TEST(Exodus, WaveInBarMesh) {
  const std::string mesh = std::string(KERF_SOURCE_DIR) + "/regression/peridigm/WaveInBar/WaveInBar.g";
  Teuchos::ParameterList p;
  p.set("Type", std::string("Exodus"));
  p.set("Input Mesh File", mesh);  // absolute: the deck folder is not used
  const PointCloud c = make("Exodus", p)->load(deck_in("/nonexistent"));

  // The file itself, through the Exodus API.
  int cpu = 8, io = 0;
  float version = 0;
  const int exo = ex_open(mesh.c_str(), EX_READ, &cpu, &io, &version);
  ASSERT_GE(exo, 0);
  char title[MAX_LINE_LENGTH + 1] = {0};
  int dim = 0, nodes = 0, elems = 0, blocks = 0, nsets = 0, ssets = 0;
  ASSERT_GE(ex_get_init(exo, title, &dim, &nodes, &elems, &blocks, &nsets, &ssets), 0);
  std::vector<double> nx(nodes), ny(nodes), nz(nodes);
  ex_get_coord(exo, nx.data(), ny.data(), nz.data());
  int id = 0;
  ex_get_ids(exo, EX_NODE_SET, &id);
  int count = 0, dist = 0;
  ex_get_set_param(exo, EX_NODE_SET, id, &count, &dist);
  std::vector<int> set_nodes(count);
  ex_get_set(exo, EX_NODE_SET, id, set_nodes.data(), nullptr);
  int block_id = 0;
  ex_get_ids(exo, EX_ELEM_BLOCK, &block_id);
  char type[MAX_STR_LENGTH + 1] = {0};
  int n_el = 0, n_per = 0, n_edge = 0, n_face = 0, n_attr = 0;
  ex_get_block(exo, EX_ELEM_BLOCK, block_id, type, &n_el, &n_per, &n_edge, &n_face, &n_attr);
  std::vector<int> conn(static_cast<size_t>(n_el) * n_per);
  ex_get_conn(exo, EX_ELEM_BLOCK, block_id, conn.data(), nullptr, nullptr);
  ex_close(exo);
  ASSERT_EQ(blocks, 1);
  ASSERT_EQ(nsets, 1);

  // One point per (hex) element, each with a positive volume; the elements fill the bar's box.
  ASSERT_EQ(c.size(), static_cast<size_t>(elems));
  EXPECT_EQ(elems, 525);
  EXPECT_EQ(c.block_names, (std::vector<std::string>{"block_" + std::to_string(block_id)}));
  const double lx = *std::max_element(nx.begin(), nx.end()) - *std::min_element(nx.begin(), nx.end());
  const double ly = *std::max_element(ny.begin(), ny.end()) - *std::min_element(ny.begin(), ny.end());
  const double lz = *std::max_element(nz.begin(), nz.end()) - *std::min_element(nz.begin(), nz.end());
  double total = 0;
  for (size_t i = 0; i < c.size(); ++i) {
    EXPECT_GT(c.volume[i], 0.0) << i;
    EXPECT_NEAR(c.volume[i], lx * ly * lz / elems, 1e-9 * lx * ly * lz / elems) << i;  // a uniform mesh
    total += c.volume[i];
  }
  EXPECT_GT(total, 0.0);
  EXPECT_NEAR(total, lx * ly * lz, 1e-9 * lx * ly * lz);
  // Points at element centroids: the mean of the element's 8 nodes for these boxes.
  for (int e = 0; e < n_el; ++e) {
    double cx = 0;
    for (int m = 0; m < 8; ++m) cx += nx[conn[8 * e + m] - 1] / 8;
    EXPECT_NEAR(c.x[3 * e], cx, 1e-12) << e;
  }
  // The node set, as points: the elements touching one of its nodes.
  ASSERT_EQ(c.node_sets.count("nodelist_" + std::to_string(id)), 1u);
  ASSERT_EQ(c.node_sets.count("nodelist_1"), 1u);
  const std::set<int> in_set(set_nodes.begin(), set_nodes.end());
  std::vector<long long> want;
  for (int e = 0; e < n_el; ++e)
    for (int m = 0; m < n_per; ++m)
      if (in_set.count(conn[static_cast<size_t>(e) * n_per + m])) {
        want.push_back(e);
        break;
      }
  EXPECT_EQ(c.node_sets.at("nodelist_1"), want);
  EXPECT_FALSE(want.empty());
}

TEST(Exodus, MissingFileIsDeckError) {
  Teuchos::ParameterList p;
  p.set("Type", std::string("Exodus"));
  p.set("Input Mesh File", std::string("missing.g"));
  try {
    make("Exodus", p)->load(deck_in("/tmp"));
    ADD_FAILURE() << "no error";
  } catch (const kerf::DeckError& e) {
    EXPECT_EQ(e.path(), "Discretization/Input Mesh File");
    EXPECT_NE(std::string(e.what()).find("/tmp/missing.g"), std::string::npos) << e.what();
  }
}
