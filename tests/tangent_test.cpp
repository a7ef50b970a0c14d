// The analytic tangents of the LPS and PMB kernels (lps_tangent.hpp, pmb_tangent.hpp) against
// central finite differences of the force kernels themselves, on a deformed, partly damaged
// cloud; and the properties the implicit solvers rely on: V_i df_i/dy_j is symmetric (the force
// derives from an energy) and a rigid translation gives no force change.
#include "materials/elastic/lps_kernels.hpp"
#include "materials/elastic/lps_tangent.hpp"
#include "materials/elastic_bond_based/pmb_kernels.hpp"
#include "materials/elastic_bond_based/pmb_tangent.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace {

namespace lps = kerf::lps;
namespace pmb = kerf::pmb;

// A 3 x 3 x 3 lattice (spacing 1, uneven volumes), brute-force neighbors within the horizon, a
// random deformation of a few percent and some partly damaged bonds.
struct Cloud {
  int n = 0;
  std::vector<double> x, y, volume, horizon, m;
  std::vector<int> offsets{0}, neighbors;
  std::vector<float> damage;

  Cloud() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jitter(-0.04, 0.04), vol(0.8, 1.2);
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
          for (double c : {double(i), double(j), double(k)}) x.push_back(c);
          volume.push_back(vol(rng));
          horizon.push_back(1.8);
        }
    n = static_cast<int>(volume.size());
    y = x;
    for (auto& c : y) c += jitter(rng);
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        if (a == b) continue;
        double d2 = 0;
        for (int c = 0; c < 3; ++c) d2 += (x[3 * a + c] - x[3 * b + c]) * (x[3 * a + c] - x[3 * b + c]);
        if (d2 <= horizon[a] * horizon[a]) neighbors.push_back(b);
      }
      offsets.push_back(static_cast<int>(neighbors.size()));
    }
    for (size_t b = 0; b < neighbors.size(); ++b) damage.push_back(b % 7 == 0 ? 0.5f : 0.0f);
    m.resize(n);
    lps::weighted_volume(0, n, offsets.data(), neighbors.data(), x.data(), volume.data(), horizon.data(), omega, m.data());
  }
  static double omega(double z, double h) { return 1.0 - 0.5 * z / h; }
};

const double kBulk = 2.0e3, kShear = 1.1e3;

std::vector<double> lps_force(const Cloud& c, const std::vector<double>& y) {
  std::vector<double> f(3 * c.n, 0.0), theta(c.n), scratch(6 * 64);
  lps::dilatation_and_force(0, c.n, c.offsets.data(), c.neighbors.data(), c.x.data(), y.data(), c.volume.data(),
                            c.damage.data(), c.m.data(), c.horizon.data(), kBulk, kShear, Cloud::omega, theta.data(),
                            f.data(), nullptr, scratch.data());
  return f;
}

std::vector<double> pmb_force(const Cloud& c, const std::vector<double>& y) {
  std::vector<double> f(3 * c.n, 0.0);
  pmb::force(0, c.n, c.offsets.data(), c.neighbors.data(), c.x.data(), y.data(), c.volume.data(), c.damage.data(),
             c.horizon.data(), kBulk, f.data(), nullptr);
  return f;
}

// Dense d f / d y from a kernel's sink calls.
struct DenseSink {
  int n;
  std::vector<double> a;  // (3n) x (3n)
  explicit DenseSink(int points) : n(points), a(9 * static_cast<size_t>(points) * points, 0.0) {}
  void add(int row, int ncols, const int* cols, const double* vals) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < ncols; ++c)
        for (int k = 0; k < 3; ++k) at(3 * row + r, 3 * cols[c] + k) += vals[r * 3 * ncols + 3 * c + k];
  }
  double& at(int i, int j) { return a[static_cast<size_t>(i) * 3 * n + j]; }
};

DenseSink lps_tangent(const Cloud& c) {
  DenseSink sink(c.n);
  std::vector<double> scratch(lps::tangent_scratch_size(c.n));
  std::vector<int> cols(c.n + 1);
  lps::tangent(0, c.n, c.offsets.data(), c.neighbors.data(), c.x.data(), c.y.data(), c.volume.data(), c.damage.data(),
               c.m.data(), c.horizon.data(), kBulk, kShear, Cloud::omega, scratch.data(), cols.data(), sink);
  return sink;
}

DenseSink pmb_tangent(const Cloud& c) {
  DenseSink sink(c.n);
  pmb::tangent(0, c.n, c.offsets.data(), c.neighbors.data(), c.x.data(), c.y.data(), c.volume.data(), c.damage.data(),
               c.horizon.data(), kBulk, sink);
  return sink;
}

template <class Force>
void expect_matches_finite_differences(const Cloud& c, DenseSink& analytic, Force force) {
  const double h = 1e-6;
  double worst = 0, scale = 0;
  for (int q = 0; q < 3 * c.n; ++q) {
    std::vector<double> yp = c.y, ym = c.y;
    yp[q] += h, ym[q] -= h;
    const auto fp = force(c, yp), fm = force(c, ym);
    for (int p = 0; p < 3 * c.n; ++p) {
      const double fd = (fp[p] - fm[p]) / (2 * h);
      worst = std::max(worst, std::abs(fd - analytic.at(p, q)));
      scale = std::max(scale, std::abs(fd));
    }
  }
  ASSERT_GT(scale, 0.0);
  EXPECT_LT(worst / scale, 1e-6) << "worst difference " << worst << " of entries up to " << scale;
}

// K = -V_row df/dy must be symmetric, and each row must sum to zero over the columns of one
// component (a rigid translation changes no force).
void expect_symmetric_and_translation_free(const Cloud& c, DenseSink& t) {
  double worst_sym = 0, worst_row = 0, scale = 0;
  for (int p = 0; p < 3 * c.n; ++p)
    for (int q = 0; q < 3 * c.n; ++q) {
      const double kpq = c.volume[p / 3] * t.at(p, q), kqp = c.volume[q / 3] * t.at(q, p);
      worst_sym = std::max(worst_sym, std::abs(kpq - kqp));
      scale = std::max(scale, std::abs(kpq));
    }
  for (int p = 0; p < 3 * c.n; ++p)
    for (int d = 0; d < 3; ++d) {
      double sum = 0;
      for (int j = 0; j < c.n; ++j) sum += t.at(p, 3 * j + d);
      worst_row = std::max(worst_row, std::abs(sum));
    }
  EXPECT_LT(worst_sym / scale, 1e-12);
  EXPECT_LT(worst_row / scale, 1e-12);
}

TEST(Tangent, LpsMatchesFiniteDifferences) {
  Cloud c;
  auto t = lps_tangent(c);
  expect_matches_finite_differences(c, t, lps_force);
}

TEST(Tangent, LpsIsSymmetricAndTranslationFree) {
  Cloud c;
  auto t = lps_tangent(c);
  expect_symmetric_and_translation_free(c, t);
}

TEST(Tangent, PmbMatchesFiniteDifferences) {
  Cloud c;
  auto t = pmb_tangent(c);
  expect_matches_finite_differences(c, t, pmb_force);
}

TEST(Tangent, PmbIsSymmetricAndTranslationFree) {
  Cloud c;
  auto t = pmb_tangent(c);
  expect_symmetric_and_translation_free(c, t);
}

// In the reference configuration a translated body carries no force, and the tangent applied to
// a translation is zero: the patch test of the linearized operator.
TEST(Tangent, RigidTranslationOfTheReferenceGivesNoForce) {
  Cloud c;
  c.y = c.x;
  for (int i = 0; i < c.n; ++i) c.y[3 * i] += 0.3, c.y[3 * i + 2] -= 0.1;
  for (double f : lps_force(c, c.y)) EXPECT_NEAR(f, 0.0, 1e-9);
  for (double f : pmb_force(c, c.y)) EXPECT_NEAR(f, 0.0, 1e-9);
  auto t = lps_tangent(c);
  for (int p = 0; p < 3 * c.n; ++p) {
    double kt = 0;
    for (int j = 0; j < c.n; ++j) kt += t.at(p, 3 * j + 1);
    EXPECT_NEAR(kt, 0.0, 1e-9);
  }
}

// The matrix-free forms (tangent_linearize + tangent_apply_linearized or tangent_apply, tangent_diagonal) give the same numbers as the dense
// tangent: (d f/d y) w for a random w, and its 3 x 3 diagonal blocks.
template <class Apply, class Diagonal>
void expect_matrix_free_matches(const Cloud& c, DenseSink& t, Apply apply, Diagonal diagonal) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> w(3 * c.n), out(3 * c.n, 0.0), diag(9 * c.n, 0.0);
  for (auto& v : w) v = u(rng);
  apply(w, out);
  diagonal(diag);
  double worst = 0, scale = 0;
  for (int p = 0; p < 3 * c.n; ++p) {
    double dense = 0;
    for (int q = 0; q < 3 * c.n; ++q) dense += t.at(p, q) * w[q];
    worst = std::max(worst, std::abs(dense - out[p]));
    scale = std::max(scale, std::abs(dense));
  }
  EXPECT_LT(worst / scale, 1e-12);
  worst = 0, scale = 0;
  for (int i = 0; i < c.n; ++i)
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) {
        worst = std::max(worst, std::abs(t.at(3 * i + r, 3 * i + k) - diag[9 * i + 3 * r + k]));
        scale = std::max(scale, std::abs(t.at(3 * i + r, 3 * i + k)));
      }
  EXPECT_LT(worst / scale, 1e-12);
}

TEST(Tangent, LpsMatrixFreeMatchesTheDenseTangent) {
  Cloud c;
  auto t = lps_tangent(c);
  std::vector<double> scratch(12 * c.n), lin(lps::kLinearized * c.neighbors.size());
  lps::tangent_linearize(0, c.n, c.offsets.data(), c.neighbors.data(), c.x.data(), c.y.data(), c.volume.data(),
                         c.damage.data(), c.m.data(), c.horizon.data(), kBulk, kShear, Cloud::omega, lin.data(),
                         scratch.data());
  expect_matrix_free_matches(
      c, t,
      [&](const std::vector<double>& w, std::vector<double>& out) {
        lps::tangent_apply_linearized(0, c.n, c.offsets.data(), c.neighbors.data(), c.volume.data(), lin.data(), w.data(),
                                      out.data(), scratch.data());
      },
      [&](std::vector<double>& diag) {
        lps::tangent_diagonal(0, c.n, c.offsets.data(), c.neighbors.data(), c.x.data(), c.y.data(), c.volume.data(),
                              c.damage.data(), c.m.data(), c.horizon.data(), kBulk, kShear, Cloud::omega, diag.data(),
                              scratch.data());
      });
}

TEST(Tangent, PmbMatrixFreeMatchesTheDenseTangent) {
  Cloud c;
  auto t = pmb_tangent(c);
  expect_matrix_free_matches(
      c, t,
      [&](const std::vector<double>& w, std::vector<double>& out) {
        pmb::tangent_apply(0, c.n, c.offsets.data(), c.neighbors.data(), c.x.data(), c.y.data(), c.volume.data(),
                           c.damage.data(), c.horizon.data(), kBulk, w.data(), out.data());
      },
      [&](std::vector<double>& diag) {
        pmb::tangent_diagonal(0, c.n, c.offsets.data(), c.neighbors.data(), c.x.data(), c.y.data(), c.volume.data(),
                              c.damage.data(), c.horizon.data(), kBulk, diag.data());
      });
}

}  // namespace
