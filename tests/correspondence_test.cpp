// Correspondence kinematics and force state (materials/correspondence/correspondence_kernels.hpp)
// on a lattice block: patch tests (affine deformations are reproduced exactly) and the hourglass
// force (zero on affine fields, resisting a zero-energy mode).
#include "materials/correspondence/correspondence_kernels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

// A 7x7x7 lattice (spacing 1) with all-pairs neighborhoods within horizon 2.1; the centre point is
// index 171 (3,3,3), whose neighborhood is full.
struct Lattice {
  std::vector<double> x, volume, horizon;
  std::vector<int> offsets{0}, neighbors;
  int n = 0;
  Lattice() {
    for (int k = 0; k < 7; ++k)
      for (int j = 0; j < 7; ++j)
        for (int i = 0; i < 7; ++i) x.insert(x.end(), {double(i), double(j), double(k)});
    n = static_cast<int>(x.size() / 3);
    volume.assign(n, 1.0);
    horizon.assign(n, 2.1);
    for (int p = 0; p < n; ++p) {
      for (int q = 0; q < n; ++q) {
        const double d0 = x[3 * q] - x[3 * p], d1 = x[3 * q + 1] - x[3 * p + 1], d2 = x[3 * q + 2] - x[3 * p + 2];
        if (q != p && d0 * d0 + d1 * d1 + d2 * d2 <= 2.1 * 2.1) neighbors.push_back(q);
      }
      offsets.push_back(static_cast<int>(neighbors.size()));
    }
  }
  std::vector<double> deformed(const double* G, const double* c) const {  // y = G x + c
    std::vector<double> y(x.size());
    for (int p = 0; p < n; ++p)
      for (int r = 0; r < 3; ++r)
        y[3 * p + r] = G[3 * r] * x[3 * p] + G[3 * r + 1] * x[3 * p + 1] + G[3 * r + 2] * x[3 * p + 2] + c[r];
    return y;
  }
};

const auto kOne = [](double, double) { return 1.0; };
constexpr int kCentre = 171;

}  // namespace

TEST(Correspondence, DeformationGradientOfAnAffineFieldIsExactEverywhere) {
  Lattice L;
  const double G[9] = {1.01, 0.02, -0.005, 0.003, 0.99, 0.01, -0.02, 0.004, 1.002}, c[3] = {0.1, -0.2, 0.3};
  const auto y = L.deformed(G, c);
  std::vector<double> kinv(9 * L.n), F(9 * L.n);
  EXPECT_EQ(kerf::correspondence::kinematics(0, L.n, L.offsets.data(), L.neighbors.data(), L.x.data(), y.data(),
                                             L.volume.data(), L.horizon.data(), nullptr, kOne, kinv.data(), F.data()),
            0);
  for (int p = 0; p < L.n; ++p)  // surface points too: F = (sum Y (x) xi) K^-1 is exact for affine y
    for (int k = 0; k < 9; ++k) ASSERT_NEAR(F[9 * p + k], G[k], 1e-13) << "point " << p;
}

TEST(Correspondence, UniformStressGivesNoInteriorForce) {
  // A uniform P: the force states of the centre's family cancel (the divergence of a uniform
  // stress is zero), while a surface point carries the traction.
  Lattice L;
  const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, zero[3] = {0, 0, 0};
  const auto y = L.deformed(I, zero);
  std::vector<double> kinv(9 * L.n), F(9 * L.n), P(9 * L.n), f(3 * L.n, 0.0);
  kerf::correspondence::kinematics(0, L.n, L.offsets.data(), L.neighbors.data(), L.x.data(), y.data(), L.volume.data(),
                                   L.horizon.data(), nullptr, kOne, kinv.data(), F.data());
  const double S[9] = {2e6, 3e5, 0, 3e5, -1e6, 4e5, 0, 4e5, 5e5};
  for (int p = 0; p < L.n; ++p)
    for (int k = 0; k < 9; ++k) P[9 * p + k] = S[k];
  kerf::correspondence::add_force(0, L.n, L.offsets.data(), L.neighbors.data(), L.x.data(), L.volume.data(),
                                  L.horizon.data(), nullptr, kOne, P.data(), kinv.data(), f.data());
  for (int r = 0; r < 3; ++r) EXPECT_NEAR(f[3 * kCentre + r], 0.0, 1e-8 * 2e6);
  double total[3] = {0, 0, 0}, largest = 0;
  for (int p = 0; p < L.n; ++p)
    for (int r = 0; r < 3; ++r) total[r] += f[3 * p + r], largest = std::max(largest, std::fabs(f[3 * p + r]));
  EXPECT_GT(largest, 1e4);  // the surface carries force
  for (int r = 0; r < 3; ++r) EXPECT_NEAR(total[r], 0.0, 1e-9 * largest);  // pairwise: momentum is conserved
}

TEST(Correspondence, HourglassForceVanishesOnAffineFieldsAndResistsAZeroEnergyMode) {
  Lattice L;
  const double G[9] = {1.001, 0.002, 0, 0, 0.999, 0.001, 0, 0, 1.0005}, c[3] = {0, 0, 0};
  auto y = L.deformed(G, c);
  std::vector<double> kinv(9 * L.n), F(9 * L.n), f(3 * L.n, 0.0);
  auto hourglass = [&](const std::vector<double>& pos) {
    kerf::correspondence::kinematics(0, L.n, L.offsets.data(), L.neighbors.data(), L.x.data(), pos.data(),
                                     L.volume.data(), L.horizon.data(), nullptr, kOne, kinv.data(), F.data());
    std::fill(f.begin(), f.end(), 0.0);
    kerf::correspondence::add_hourglass_force(0, L.n, L.offsets.data(), L.neighbors.data(), L.x.data(), pos.data(),
                                              L.volume.data(), L.horizon.data(), nullptr, F.data(), 1e9, 0.02, f.data());
  };
  hourglass(y);
  for (double v : f) ASSERT_NEAR(v, 0.0, 1e-3);  // affine: nothing (stiffness ~4e8 per unit stretch)
  // The centre moved alone, by 1e-3 along x: its own F barely sees it (its neighbors did not move),
  // so only the hourglass force can push it back, and must (against the displacement).
  y[3 * kCentre] += 1e-3;
  hourglass(y);
  EXPECT_LT(f[3 * kCentre], 0.0);
  EXPECT_LT(std::fabs(f[3 * kCentre + 1]), 1e-2 * std::fabs(f[3 * kCentre]));  // mostly along the displacement
}
