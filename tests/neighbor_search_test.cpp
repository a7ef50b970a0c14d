// Neighbor search (decompose on one rank) against brute force; lattice box and spherical
// neighborhoods; bond filters; Omit Bonds Between Blocks.
#include "core/errors.hpp"
#include "core/registry.hpp"
#include "discretization/bond_filters.hpp"
#include "discretization/decomposition.hpp"
#include "discretization/discretization.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

using kerf::Decomposition;
using kerf::NeighborRules;
using kerf::PointCloud;

namespace {

using Bonds = std::vector<std::set<long long>>;  // by cloud index: neighbor cloud indices

PointCloud cloud_of(const std::vector<std::array<double, 3>>& pts, std::vector<int> blocks = {}) {
  PointCloud c;
  if (blocks.empty()) blocks.assign(pts.size(), 0);
  int nb = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    c.x.insert(c.x.end(), pts[i].begin(), pts[i].end());
    c.volume.push_back(1.0);
    c.block.push_back(blocks[i]);
    c.id.push_back(static_cast<long long>(i + 1));
    nb = std::max(nb, blocks[i] + 1);
  }
  for (int b = 0; b < nb; ++b) c.block_names.push_back("block_" + std::to_string(b + 1));
  return c;
}

// PdQuickGrid through the registry: nx x ny x nz cells of the given lengths, origin 0.
PointCloud quick_grid(int nx, int ny, int nz, double lx, double ly, double lz) {
  const Teuchos::ParameterList p = kerf_test::grid_params(0.0, 0.0, 0.0, lx, ly, lz, nx, ny, nz);
  const auto* e = kerf::Registry<kerf::Discretization>::instance().find("PdQuickGrid");
  EXPECT_NE(e, nullptr);
  return e->make(p, "Discretization")->load(kerf::Deck{});
}

// Runs decompose on one rank and checks the structure every decomposition must have.
Bonds search(const PointCloud& c, const std::vector<double>& horizon, NeighborRules rules = {}) {
  rules.horizon = &horizon;
  const std::vector<int> owner(c.size(), 0);
  const Decomposition d = kerf::decompose(c, owner, 0, rules);
  const int n = static_cast<int>(c.size());
  EXPECT_EQ(d.num_owned, n);
  EXPECT_EQ(d.num_local, n);  // one rank: no ghosts
  EXPECT_EQ(d.cloud_index.size(), c.size());
  std::vector<long long> sorted = d.cloud_index;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < n; ++i) EXPECT_EQ(sorted[i], i) << "cloud_index is not a permutation";
  EXPECT_EQ(d.block_begin.size(), c.block_names.size() + 1);
  EXPECT_EQ(d.block_begin.front(), 0);
  EXPECT_EQ(d.block_begin.back(), n);
  for (size_t b = 0; b + 1 < d.block_begin.size(); ++b)
    for (int i = d.block_begin[b]; i < d.block_begin[b + 1]; ++i) EXPECT_EQ(c.block[d.cloud_index[i]], int(b));
  EXPECT_EQ(d.bonds.offsets.size(), c.size() + 1);
  EXPECT_EQ(static_cast<size_t>(d.bonds.offsets.back()), d.bonds.num_bonds());
  Bonds out(c.size());
  for (int i = 0; i < n; ++i) {
    for (int b = d.bonds.offsets[i]; b < d.bonds.offsets[i + 1]; ++b) {
      if (b > d.bonds.offsets[i]) {
        EXPECT_LT(d.bonds.neighbors[b - 1], d.bonds.neighbors[b]) << "not sorted";
      }
      const int j = d.bonds.neighbors[b];
      EXPECT_NE(j, i);
      out[d.cloud_index[i]].insert(d.cloud_index[j]);
    }
    EXPECT_EQ(out[d.cloud_index[i]].size(), size_t(d.bonds.offsets[i + 1] - d.bonds.offsets[i])) << "duplicate bond";
  }
  return out;
}

double dist2(const PointCloud& c, long long i, long long j) {
  double s = 0;
  for (int d = 0; d < 3; ++d) s += (c.x[3 * j + d] - c.x[3 * i + d]) * (c.x[3 * j + d] - c.x[3 * i + d]);
  return s;
}

long long lattice_index(const PointCloud& c, long long i, long long j, long long k) {
  return i + c.lattice.n[0] * (j + c.lattice.n[1] * k);
}

}  // namespace

TEST(NeighborSearch, RandomCloudMatchesBruteForce) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0), hu(0.05, 0.15);
  const int n = 2000;
  std::vector<std::array<double, 3>> pts(n);
  for (auto& p : pts) p = {u(rng), u(rng), 0.5 * u(rng)};
  const PointCloud c = cloud_of(pts);
  std::vector<double> h(n);
  for (auto& v : h) v = hu(rng);
  const Bonds got = search(c, h);
  size_t total = 0;
  for (long long i = 0; i < n; ++i) {
    std::set<long long> want;
    for (long long j = 0; j < n; ++j)
      if (j != i && dist2(c, i, j) <= h[i] * h[i]) want.insert(j);
    EXPECT_EQ(got[i], want) << "point " << i;
    total += want.size();
  }
  EXPECT_GT(total, size_t(10 * n));  // the test exercises real neighborhoods (~15 per point)
}

TEST(NeighborSearch, PointExactlyAtHorizonIsIncluded) {
  const double h = 0.25;  // exact in binary: |xi|^2 == h^2 exactly
  const PointCloud c = cloud_of({{0, 0, 0}, {h, 0, 0}, {0, h * (1 + 1e-13), 0}, {0, 0, -h}, {0.2, 0.2, 0}});
  const Bonds b = search(c, std::vector<double>(c.size(), h));
  EXPECT_EQ(b[0], (std::set<long long>{1, 3}));
  EXPECT_EQ(b[1].count(0), 1u);
}

TEST(NeighborSearch, LatticeBoxNeighborhoods) {
  const PointCloud c = quick_grid(5, 5, 5, 5.0, 5.0, 5.0);  // spacing 1
  ASSERT_TRUE(c.on_lattice);
  const long long center = lattice_index(c, 2, 2, 2), corner = lattice_index(c, 0, 0, 0);
  // horizon = 1.0 spacing: 3x3x3 box, corners included.
  {
    const Bonds b = search(c, std::vector<double>(c.size(), 1.0));
    EXPECT_EQ(b[center].size(), 26u);
    EXPECT_EQ(b[corner].size(), 7u);
    EXPECT_EQ(b[center].count(lattice_index(c, 3, 3, 3)), 1u);  // |xi| = sqrt(3) > horizon
  }
  // horizon = 1.5 spacing: round-half-up to 2 cells, 5x5x5 box.
  {
    const Bonds b = search(c, std::vector<double>(c.size(), 1.5));
    EXPECT_EQ(b[center].size(), 124u);
    EXPECT_EQ(b[corner].size(), 26u);
    // Every point: exactly the box of +-2 cells, clipped to the grid.
    for (long long k = 0; k < 5; ++k)
      for (long long j = 0; j < 5; ++j)
        for (long long i = 0; i < 5; ++i) {
          std::set<long long> want;
          for (long long kk = std::max(0LL, k - 2); kk <= std::min(4LL, k + 2); ++kk)
            for (long long jj = std::max(0LL, j - 2); jj <= std::min(4LL, j + 2); ++jj)
              for (long long ii = std::max(0LL, i - 2); ii <= std::min(4LL, i + 2); ++ii)
                if (ii != i || jj != j || kk != k) want.insert(lattice_index(c, ii, jj, kk));
          EXPECT_EQ(b[lattice_index(c, i, j, k)], want);
        }
  }
  // horizon = 1.49 spacing rounds down to 1 cell.
  EXPECT_EQ(search(c, std::vector<double>(c.size(), 1.49))[center].size(), 26u);
}

TEST(NeighborSearch, LatticeBoxPerAxisCellCounts) {
  // Spacings 1, 2, 0.5: horizon 1 gives 1, round(0.5) = 1 and 2 cells on the three axes.
  const PointCloud c = quick_grid(5, 5, 5, 5.0, 10.0, 2.5);
  const Bonds b = search(c, std::vector<double>(c.size(), 1.0));
  EXPECT_EQ(b[lattice_index(c, 2, 2, 2)].size(), size_t(3 * 3 * 5 - 1));
}

TEST(NeighborSearch, SphericalOnLatticeIsStrict) {
  const PointCloud c = quick_grid(5, 5, 5, 5.0, 5.0, 5.0);
  const long long center = lattice_index(c, 2, 2, 2);
  NeighborRules sph;
  sph.spherical_on_lattice = true;
  // |xi|^2 in {1, 2} < 2.25.
  EXPECT_EQ(search(c, std::vector<double>(c.size(), 1.5), sph)[center].size(), 18u);
  // horizon 2: |xi| = 2 exactly is excluded on a lattice (|xi|^2 in {1, 2, 3}) ...
  const Bonds strict = search(c, std::vector<double>(c.size(), 2.0), sph);
  EXPECT_EQ(strict[center].size(), 26u);
  EXPECT_EQ(strict[center].count(lattice_index(c, 4, 2, 2)), 0u);
  // ... and included for the same points as a general cloud (|xi|^2 <= h^2).
  PointCloud general = c;
  general.on_lattice = false;
  EXPECT_EQ(search(general, std::vector<double>(c.size(), 2.0))[center].size(), 32u);
  // Brute force for every point.
  for (long long i = 0; i < static_cast<long long>(c.size()); ++i) {
    std::set<long long> want;
    for (long long j = 0; j < static_cast<long long>(c.size()); ++j)
      if (j != i && dist2(c, i, j) < 4.0) want.insert(j);
    EXPECT_EQ(strict[i], want);
  }
}

TEST(BondFilter, RectangularPlane) {
  // Plane z = 0; the rectangle runs from the corner along bottom (x, length 2) and along
  // bottom x normal = (1,0,0) x (0,0,1) = (0,-1,0) (length 1): x in [0,2], y in [-1,0].
  const kerf::RectangularPlaneFilter f({0, 0, 1}, {0, 0, 0}, {1, 0, 0}, 2.0, 1.0);
  auto cuts = [&](std::array<double, 3> a, std::array<double, 3> b) { return f.cuts(a.data(), b.data()); };
  EXPECT_TRUE(cuts({1, -0.5, -1}, {1, -0.5, 1}));
  EXPECT_TRUE(cuts({1, -0.5, 1}, {1.5, -0.2, -1}));     // either direction, slanted
  EXPECT_FALSE(cuts({1, 0.5, -1}, {1, 0.5, 1}));        // crosses the plane on the other side of the corner
  EXPECT_FALSE(cuts({2.5, -0.5, -1}, {2.5, -0.5, 1}));  // beyond the bottom length
  EXPECT_FALSE(cuts({1, -1.5, -1}, {1, -1.5, 1}));      // beyond the side length
  EXPECT_FALSE(cuts({1, -0.5, -1}, {1, -0.5, -0.1}));   // stops short of the plane
  EXPECT_FALSE(cuts({0.5, -0.5, 0}, {1.5, -0.5, 0}));   // lies in the plane (parallel)
  EXPECT_FALSE(cuts({0.5, -0.5, 0.3}, {1.5, -0.5, 0.3}));  // parallel, off the plane
  EXPECT_TRUE(cuts({1, -0.5, -1}, {1, -0.5, 0}));       // ends on the rectangle
}

TEST(BondFilter, Disk) {
  const kerf::DiskFilter f({1, 1, 1}, {0, 0, 2}, 1.0);  // the normal need not be a unit vector
  auto cuts = [&](std::array<double, 3> a, std::array<double, 3> b) { return f.cuts(a.data(), b.data()); };
  EXPECT_TRUE(cuts({1.5, 1, 0}, {1.5, 1, 2}));
  EXPECT_TRUE(cuts({1, 1.9, 2}, {1, 1.9, 0.5}));
  EXPECT_FALSE(cuts({2.5, 1, 0}, {2.5, 1, 2}));     // passes outside the radius
  EXPECT_FALSE(cuts({2, 1, 0}, {2, 1, 2}));         // exactly at the radius: not inside
  EXPECT_FALSE(cuts({1.2, 1.2, 1}, {1.5, 1.5, 1}));  // in the disk's plane (parallel)
  EXPECT_FALSE(cuts({1.5, 1, 1.1}, {1.5, 1, 2}));   // does not reach the plane
}

TEST(BondFilter, FromParameterList) {
  Teuchos::ParameterList l;
  Teuchos::ParameterList& d = l.sublist("My Disk");
  d.set("Type", std::string("Disk"));
  d.set("Center_X", 0.0);
  d.set("Center_Y", 0.0);
  d.set("Center_Z", 0.0);
  d.set("Normal_X", 1.0);
  d.set("Normal_Y", 0.0);
  d.set("Normal_Z", 0.0);
  d.set("Radius", 0.5);
  Teuchos::ParameterList& r = l.sublist("My Plane");
  r.set("Type", std::string("Rectangular_Plane"));
  for (const char* c : {"_X", "_Y", "_Z"}) {
    r.set(std::string("Normal") + c, c[1] == 'Y' ? 1.0 : 0.0);
    r.set(std::string("Lower_Left_Corner") + c, 0.0);
    r.set(std::string("Bottom_Unit_Vector") + c, c[1] == 'X' ? 1.0 : 0.0);
  }
  r.set("Bottom_Length", 1.0);
  r.set("Side_Length", 1.0);
  const auto filters = kerf::make_bond_filters(l, "Discretization/Bond Filters");
  ASSERT_EQ(filters.size(), 2u);
  const double a[3] = {-1, 0.2, 0}, b[3] = {1, 0.2, 0}, c[3] = {-1, 0.7, 0}, e[3] = {1, 0.7, 0};
  EXPECT_TRUE(filters[0]->cuts(a, b));
  EXPECT_FALSE(filters[0]->cuts(c, e));
  // Plane y = 0, rectangle x in [0,1], z in [0,1] (bottom x normal = (1,0,0) x (0,1,0) = +z).
  const double p[3] = {0.5, -1, 0.5}, q[3] = {0.5, 1, 0.5}, s[3] = {0.5, -1, -0.5}, t[3] = {0.5, 1, -0.5};
  EXPECT_TRUE(filters[1]->cuts(p, q));
  EXPECT_FALSE(filters[1]->cuts(s, t));

  d.set("Type", std::string("Disc"));
  try {
    kerf::make_bond_filters(l, "Discretization/Bond Filters");
    ADD_FAILURE() << "no error";
  } catch (const kerf::DeckError& err) {
    EXPECT_EQ(err.path(), "Discretization/Bond Filters/My Disk/Type");
    EXPECT_NE(std::string(err.what()).find("did you mean 'Disk'?"), std::string::npos) << err.what();
  }
  d.set("Type", std::string("Disk"));
  d.remove("Radius");
  try {
    kerf::make_bond_filters(l, "Discretization/Bond Filters");
    ADD_FAILURE() << "no error";
  } catch (const kerf::DeckError& err) {
    EXPECT_EQ(err.path(), "Discretization/Bond Filters/My Disk/Radius");
  }
}

TEST(NeighborSearch, BondFiltersCutExactlyTheCrossingBonds) {
  // 6x6x6 lattice, spacing 1 (coordinates 0.5 .. 5.5), spherical horizon 2.01. A disk in the
  // plane x = 3 of radius 1.6 around (3, 3, 3) cuts the bonds whose segment crosses it.
  const PointCloud c = quick_grid(6, 6, 6, 6.0, 6.0, 6.0);
  std::vector<std::unique_ptr<kerf::BondFilter>> filters;
  filters.push_back(std::make_unique<kerf::DiskFilter>(std::array<double, 3>{3, 3, 3}, std::array<double, 3>{1, 0, 0}, 1.6));
  NeighborRules rules;
  rules.spherical_on_lattice = true;
  rules.filters = &filters;
  const std::vector<double> h(c.size(), 2.01);
  const Bonds b = search(c, h, rules);
  size_t cut = 0;
  for (long long i = 0; i < static_cast<long long>(c.size()); ++i) {
    std::set<long long> want;
    for (long long j = 0; j < static_cast<long long>(c.size()); ++j) {
      if (j == i || !(dist2(c, i, j) < h[i] * h[i])) continue;
      const double* xi = &c.x[3 * i];
      const double* xj = &c.x[3 * j];
      bool crosses = false;
      if ((xi[0] - 3) * (xj[0] - 3) < 0) {  // no point lies on x = 3
        const double s = (3 - xi[0]) / (xj[0] - xi[0]);
        const double y = xi[1] + s * (xj[1] - xi[1]) - 3, z = xi[2] + s * (xj[2] - xi[2]) - 3;
        crosses = y * y + z * z < 1.6 * 1.6;
      }
      if (crosses) ++cut;
      else want.insert(j);
    }
    EXPECT_EQ(b[i], want) << "point " << i;
  }
  EXPECT_GT(cut, 100u);
}

TEST(NeighborSearch, OmitBondsBetweenBlocks) {
  // Two blocks side by side; points 0,1 in block 0 and 2,3 in block 1, all within the horizon.
  const PointCloud c = cloud_of({{0, 0, 0}, {0.5, 0, 0}, {1.0, 0, 0}, {1.5, 0, 0}}, {0, 0, 1, 1});
  const std::vector<double> h(4, 2.0);
  const Bonds all = search(c, h);
  EXPECT_EQ(all[0], (std::set<long long>{1, 2, 3}));
  NeighborRules omit;
  omit.omit_bonds_between_blocks = true;
  const Bonds within = search(c, h, omit);
  EXPECT_EQ(within[0], (std::set<long long>{1}));
  EXPECT_EQ(within[1], (std::set<long long>{0}));
  EXPECT_EQ(within[2], (std::set<long long>{3}));
  EXPECT_EQ(within[3], (std::set<long long>{2}));
}

TEST(NeighborSearch, BlocksAreContiguousInLocalNumbering) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::array<double, 3>> pts(300);
  std::vector<int> blocks(300);
  for (size_t i = 0; i < pts.size(); ++i) {
    pts[i] = {u(rng), u(rng), u(rng)};
    blocks[i] = static_cast<int>(rng() % 3);
  }
  const PointCloud c = cloud_of(pts, blocks);
  search(c, std::vector<double>(c.size(), 0.2));  // the structural checks are in search()
}
