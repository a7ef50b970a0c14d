// LPS and PMB kernels and critical-stretch bond breaking against hand computation, brute-force
// reference implementations written from the textbook formulas, and conservation laws.
#include "core/influence_function.hpp"
#include "core/stretch_breaking.hpp"
#include "discretization/decomposition.hpp"
#include "materials/elastic/lps_kernels.hpp"
#include "materials/elastic_bond_based/pmb_kernels.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <random>

namespace {

using Omega = std::function<double(double, double)>;
const Omega kOne = [](double, double) { return 1.0; };

// A small body in CSR form; positions are local ids, everything owned.
struct Body {
  std::vector<double> x, y, vol, h;
  std::vector<int> offsets{0}, neighbors;
  int n() const { return static_cast<int>(vol.size()); }
  size_t bonds() const { return neighbors.size(); }
  int bond_index(int i, int j) const {
    for (int b = offsets[i]; b < offsets[i + 1]; ++b)
      if (neighbors[b] == j) return b;
    return -1;
  }
};

// Every pair within each point's horizon (|xi| <= h_i), brute force.
Body make_body(const std::vector<std::array<double, 3>>& pts, const std::vector<double>& vol,
               const std::vector<double>& h) {
  Body b;
  for (const auto& p : pts) b.x.insert(b.x.end(), p.begin(), p.end());
  b.y = b.x;
  b.vol = vol;
  b.h = h;
  const int n = static_cast<int>(pts.size());
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      double d2 = 0;
      for (int d = 0; d < 3; ++d) d2 += (pts[j][d] - pts[i][d]) * (pts[j][d] - pts[i][d]);
      if (j != i && d2 <= h[i] * h[i]) b.neighbors.push_back(j);
    }
    b.offsets.push_back(static_cast<int>(b.neighbors.size()));
  }
  return b;
}

// A cubic lattice of n^3 points, spacing 1, with spherical neighborhoods |xi| < horizon.
Body lattice_body(int n, double horizon) {
  std::vector<std::array<double, 3>> pts;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) pts.push_back({double(i), double(j), double(k)});
  Body b = make_body(pts, std::vector<double>(pts.size(), 1.0), std::vector<double>(pts.size(), horizon * (1 - 1e-12)));
  return b;
}

// Reference LPS, straight from the formulas: per ordered bond (i, j) the scalar force state
// t_ij = (1-d)[w theta_i (3K/m_i - alpha_i/3)|xi| + (1-d) w alpha_i e], alpha_i = 15 G / m_i,
// T_ij = t_ij * (y_j - y_i)/|y_j - y_i|, and f_i = sum_j (T_ij - T_ji) V_j over the pairs.
struct LpsRef {
  std::vector<double> m, theta, f;
};
LpsRef lps_reference(const Body& b, double K, double G, const Omega& w, const std::vector<float>* damage = nullptr) {
  const int n = b.n();
  LpsRef r;
  r.m.assign(n, 0.0);
  r.theta.assign(n, 0.0);
  r.f.assign(3 * n, 0.0);
  auto xi = [&](int i, int j) {
    return std::sqrt(std::pow(b.x[3 * j] - b.x[3 * i], 2) + std::pow(b.x[3 * j + 1] - b.x[3 * i + 1], 2) +
                     std::pow(b.x[3 * j + 2] - b.x[3 * i + 2], 2));
  };
  auto ylen = [&](int i, int j) {
    return std::sqrt(std::pow(b.y[3 * j] - b.y[3 * i], 2) + std::pow(b.y[3 * j + 1] - b.y[3 * i + 1], 2) +
                     std::pow(b.y[3 * j + 2] - b.y[3 * i + 2], 2));
  };
  auto dmg = [&](int bond) { return damage ? double((*damage)[bond]) : 0.0; };
  for (int i = 0; i < n; ++i)
    for (int bd = b.offsets[i]; bd < b.offsets[i + 1]; ++bd) {
      const int j = b.neighbors[bd];
      r.m[i] += w(xi(i, j), b.h[i]) * xi(i, j) * xi(i, j) * b.vol[j];
    }
  for (int i = 0; i < n; ++i)
    for (int bd = b.offsets[i]; bd < b.offsets[i + 1]; ++bd) {
      const int j = b.neighbors[bd];
      const double e = ylen(i, j) - xi(i, j);
      r.theta[i] += 3.0 / r.m[i] * (1 - dmg(bd)) * w(xi(i, j), b.h[i]) * xi(i, j) * e * b.vol[j];
    }
  // T_ij for every ordered bond.
  std::vector<std::array<double, 3>> T(b.bonds());
  for (int i = 0; i < n; ++i) {
    const double alpha = 15.0 * G / r.m[i];
    for (int bd = b.offsets[i]; bd < b.offsets[i + 1]; ++bd) {
      const int j = b.neighbors[bd];
      const double z = xi(i, j), e = ylen(i, j) - z, om = w(z, b.h[i]), d = dmg(bd);
      const double t = (1 - d) * (om * r.theta[i] * (3 * K / r.m[i] - alpha / 3) * z + (1 - d) * om * alpha * e);
      for (int c = 0; c < 3; ++c) T[bd][c] = t * (b.y[3 * j + c] - b.y[3 * i + c]) / ylen(i, j);
    }
  }
  for (int i = 0; i < n; ++i)
    for (int bd = b.offsets[i]; bd < b.offsets[i + 1]; ++bd) {
      const int j = b.neighbors[bd];
      for (int c = 0; c < 3; ++c) r.f[3 * i + c] += T[bd][c] * b.vol[j];
      // The reaction of i's bond on j: -T_ij V_i (the kernel's form of sum_j -T_ji V_j).
      for (int c = 0; c < 3; ++c) r.f[3 * j + c] -= T[bd][c] * b.vol[i];
    }
  return r;
}

struct LpsOut {
  std::vector<double> m, theta, f, energy;
};
// theta_i = (3 / m_i) sum_j (1 - d_ij) omega |xi| e V_j,  e = |eta + xi| - |xi|
// The dilatation on its own, bond by bond in Peridigm's order: the fused kernel must give the
// same bits.
template <class Omega>
void reference_dilatation(int begin, int end, const int* offsets, const int* neighbors, const double* x, const double* y,
                const double* volume, const float* bond_damage, const double* m, const double* horizon,
                const Omega& omega, double* theta) {
  for (int i = begin; i < end; ++i) {
    const double* xi = x + 3 * i;
    const double* yi = y + 3 * i;
    double sum = 0.0;
    for (int b = offsets[i]; b < offsets[i + 1]; ++b) {
      const int j = neighbors[b];
      const double dx = x[3 * j] - xi[0], dy = x[3 * j + 1] - xi[1], dz = x[3 * j + 2] - xi[2];
      const double zeta = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double ex = y[3 * j] - yi[0], ey = y[3 * j + 1] - yi[1], ez = y[3 * j + 2] - yi[2];
      const double e = std::sqrt(ex * ex + ey * ey + ez * ez) - zeta;
      const double intact = bond_damage ? 1.0 - bond_damage[b] : 1.0;
      sum += 3.0 * omega(zeta, horizon[i]) * intact * zeta * e * volume[j] / m[i];
    }
    theta[i] = m[i] > 0.0 ? sum : 0.0;
  }
}

LpsOut run_lps(const Body& b, double K, double G, const Omega& w, const std::vector<float>* damage = nullptr) {
  LpsOut o;
  const int n = b.n();
  o.m.assign(n, -1.0);
  o.theta.assign(n, -1.0);
  o.f.assign(3 * n, 0.0);
  o.energy.assign(n, -1.0);
  const float* d = damage ? damage->data() : nullptr;
  kerf::lps::weighted_volume(0, n, b.offsets.data(), b.neighbors.data(), b.x.data(), b.vol.data(), b.h.data(), w,
                             o.m.data());
  int widest = 0;
  for (int i = 0; i < n; ++i) widest = std::max(widest, b.offsets[i + 1] - b.offsets[i]);
  std::vector<double> scratch(6 * static_cast<size_t>(widest) + 1);
  kerf::lps::dilatation_and_force(0, n, b.offsets.data(), b.neighbors.data(), b.x.data(), b.y.data(), b.vol.data(), d,
                                  o.m.data(), b.h.data(), K, G, w, o.theta.data(), o.f.data(), o.energy.data(),
                                  scratch.data());
  // The stand-alone dilatation kernel gives the same theta.
  std::vector<double> theta(n, -1.0);
  reference_dilatation(0, n, b.offsets.data(), b.neighbors.data(), b.x.data(), b.y.data(), b.vol.data(), d,
                        o.m.data(), b.h.data(), w, theta.data());
  for (int i = 0; i < n; ++i) EXPECT_EQ(theta[i], o.theta[i]) << "point " << i;
  return o;
}

std::vector<double> run_pmb(const Body& b, double K, const std::vector<float>* damage = nullptr,
                            std::vector<double>* energy = nullptr) {
  std::vector<double> f(3 * b.n(), 0.0);
  if (energy) energy->assign(b.n(), -1.0);
  kerf::pmb::force(0, b.n(), b.offsets.data(), b.neighbors.data(), b.x.data(), b.y.data(), b.vol.data(),
                   damage ? damage->data() : nullptr, b.h.data(), K, f.data(), energy ? energy->data() : nullptr);
  return f;
}

// A random cloud with random volumes, horizons and displacements.
Body random_body(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::array<double, 3>> pts(n);
  std::vector<double> vol(n), h(n);
  for (int i = 0; i < n; ++i) {
    pts[i] = {u(rng), u(rng), u(rng)};
    vol[i] = 0.5e-3 + 1e-3 * u(rng);
    h[i] = 0.2 + 0.15 * u(rng);
  }
  Body b = make_body(pts, vol, h);
  for (auto& v : b.y) v += 0.02 * (u(rng) - 0.5);
  return b;
}

void expect_rel(double got, double want, double rel, const char* what) {
  EXPECT_NEAR(got, want, rel * std::fabs(want)) << what;
}

}  // namespace

TEST(LpsKernels, TwoPointsByHand) {
  // x0 = 0, x1 = (2,0,0), volumes 0.5 and 0.25, horizon 3, bond stretched to 2.25 (e = 1/4).
  Body b = make_body({{0, 0, 0}, {2, 0, 0}}, {0.5, 0.25}, {3.0, 3.0});
  b.y[3] = 2.25;
  const double K = 10.0, G = 4.0;
  const LpsOut o = run_lps(b, K, G, kOne);
  // m0 = |xi|^2 V1 = 4 * 0.25 = 1, m1 = 4 * 0.5 = 2.
  EXPECT_EQ(o.m[0], 1.0);
  EXPECT_EQ(o.m[1], 2.0);
  // theta_i = 3/m_i |xi| e V_j: theta0 = 3 * 2 * 0.25 * 0.25 / 1 = 0.375, theta1 = 3 * 2 * 0.25 * 0.5 / 2.
  EXPECT_DOUBLE_EQ(o.theta[0], 0.375);
  EXPECT_DOUBLE_EQ(o.theta[1], 0.375);
  // t_i = theta_i (3K/m_i - alpha_i/3) |xi| + alpha_i e, alpha_i = 15 G / m_i:
  // t0 = 0.375 (30 - 20) 2 + 60 * 0.25 = 22.5, t1 = 0.375 (15 - 10) 2 + 30 * 0.25 = 11.25.
  // Point 0 is pulled towards +x by both bond directions: f0 = (t0 + t1) V1, f1 = -(t0 + t1) V0.
  EXPECT_DOUBLE_EQ(o.f[0], (22.5 + 11.25) * 0.25);
  EXPECT_DOUBLE_EQ(o.f[3], -(22.5 + 11.25) * 0.5);
  for (int c : {1, 2, 4, 5}) EXPECT_EQ(o.f[c], 0.0);
  // Energy: V_i [K theta^2/2 + alpha/2 w (e - theta |xi|/3)^2 V_j]; here e = theta |xi| / 3.
  EXPECT_DOUBLE_EQ(o.energy[0], 0.5 * K * 0.375 * 0.375 * 0.5);
  EXPECT_DOUBLE_EQ(o.energy[1], 0.5 * K * 0.375 * 0.375 * 0.25);
  // Shear the pair (same length, rotated): e = 0, no force at all in LPS.
  b.y = {0, 0, 0, 0, 2, 0};
  const LpsOut r = run_lps(b, K, G, kOne);
  for (double f : r.f) EXPECT_NEAR(f, 0.0, 1e-15);
}

TEST(LpsKernels, TwoPointsWithGaussianInfluence) {
  Body b = make_body({{0, 0, 0}, {0, 1.5, 0}}, {1.0, 2.0}, {2.0, 2.0});
  b.y[4] = 1.375;  // compressed: e = -1/8
  const kerf::InfluenceFunction g("Gaussian", "");
  const Omega w = [&](double z, double h) { return g(z, h); };
  const double om = std::exp(-2.25 / 4.0), K = 3.0, G = 1.0;
  const LpsOut o = run_lps(b, K, G, w);
  EXPECT_DOUBLE_EQ(o.m[0], om * 2.25 * 2.0);
  EXPECT_DOUBLE_EQ(o.m[1], om * 2.25 * 1.0);
  const double th0 = 3.0 / o.m[0] * om * 1.5 * (-0.125) * 2.0;
  EXPECT_NEAR(o.theta[0], th0, 1e-15 * std::fabs(th0));
  EXPECT_NEAR(o.theta[1], 3.0 / o.m[1] * om * 1.5 * (-0.125) * 1.0, 1e-15 * std::fabs(th0));
  const double a0 = 15 * G / o.m[0], a1 = 15 * G / o.m[1];
  const double t0 = om * th0 * (3 * K / o.m[0] - a0 / 3) * 1.5 + om * a0 * (-0.125);
  const double t1 = om * o.theta[1] * (3 * K / o.m[1] - a1 / 3) * 1.5 + om * a1 * (-0.125);
  // Compression pushes point 0 away from point 1, i.e. towards -y.
  EXPECT_NEAR(o.f[1], (t0 + t1) * 2.0, 1e-14 * std::fabs(o.f[1]));
  EXPECT_NEAR(o.f[4], -(t0 + t1) * 1.0, 1e-14 * std::fabs(o.f[4]));
  EXPECT_LT(o.f[1], 0.0);
}

TEST(LpsKernels, ThreePointsAgainstReference) {
  Body b = make_body({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {1.0, 0.7, 1.3}, {1.5, 1.5, 1.5});
  ASSERT_EQ(b.bonds(), 6u);  // |x1 - x2| = sqrt(2) < 1.5: every pair bonded
  const double u[9] = {0.01, -0.02, 0.005, 0.03, 0.01, -0.01, -0.015, 0.02, 0.012};
  for (int k = 0; k < 9; ++k) b.y[k] += u[k];
  const double K = 2.0, G = 1.3;
  for (const char* name : {"One", "Parabolic Decay", "1.0/zeta"}) {
    const kerf::InfluenceFunction inf(name, "");
    const Omega w = [&](double z, double h) { return inf(z, h); };
    const LpsOut o = run_lps(b, K, G, w);
    const LpsRef r = lps_reference(b, K, G, w);
    double scale = 0;
    for (double v : r.f) scale = std::max(scale, std::fabs(v));
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(o.m[i], r.m[i], 1e-15 * r.m[i]) << name;
      EXPECT_NEAR(o.theta[i], r.theta[i], 1e-13 * std::fabs(r.theta[i])) << name;
    }
    for (int k = 0; k < 9; ++k) EXPECT_NEAR(o.f[k], r.f[k], 1e-12 * scale) << name << " component " << k;
    EXPECT_GT(scale, 1e-3);
  }
  // The weighted volume by hand for omega = 1: m0 = 1*0.7 + 1*1.3 = 2, m1 = 1*1 + 2*1.3 = 3.6.
  const LpsOut o = run_lps(b, K, G, kOne);
  EXPECT_DOUBLE_EQ(o.m[0], 2.0);
  EXPECT_DOUBLE_EQ(o.m[1], 1.0 + 2.0 * 1.3);
  EXPECT_DOUBLE_EQ(o.m[2], 1.0 + 2.0 * 0.7);
}

TEST(LpsKernels, UniformStretchGivesDilatationThreeEpsilon) {
  // u = eps x: every bond stretches by eps |xi|, so theta = 3 eps at every point (interior or
  // not), the deviatoric part vanishes, and the energy density is 9 K eps^2 / 2.
  Body b = lattice_body(11, 2.01);
  const double eps = 1e-3, K = 5.0, G = 2.0;  // 3K != 5G: both force terms matter
  for (size_t k = 0; k < b.y.size(); ++k) b.y[k] = (1 + eps) * b.x[k];
  const LpsOut o = run_lps(b, K, G, kOne);
  const int center = 5 + 11 * (5 + 11 * 5);
  EXPECT_EQ(b.offsets[center + 1] - b.offsets[center], 6 + 12 + 8 + 6);
  // Own sum for the centre point.
  double sum = 0;
  for (int bd = b.offsets[center]; bd < b.offsets[center + 1]; ++bd) {
    const int j = b.neighbors[bd];
    double z2 = 0, y2 = 0;
    for (int d = 0; d < 3; ++d) {
      z2 += std::pow(b.x[3 * j + d] - b.x[3 * center + d], 2);
      y2 += std::pow(b.y[3 * j + d] - b.y[3 * center + d], 2);
    }
    sum += 3.0 / o.m[center] * std::sqrt(z2) * (std::sqrt(y2) - std::sqrt(z2)) * b.vol[j];
  }
  expect_rel(o.theta[center], sum, 1e-12, "theta vs own sum");
  for (int i = 0; i < b.n(); ++i) expect_rel(o.theta[i], 3 * eps, 1e-9, "theta = 3 eps");
  expect_rel(o.energy[center], 4.5 * K * eps * eps * b.vol[center], 1e-8, "energy density 9K eps^2/2");
  // Interior point (2 horizons from the surface): symmetric neighborhood, no net force.
  const double bond_force = 15 * G / o.m[center] * eps * 2.0 * 1.0;  // size of one bond's contribution
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(o.f[3 * center + c], 0.0, 1e-10 * bond_force);
  // A surface point is pulled inwards (tension), e.g. the x = 0 face centre: f_x > 0.
  const int face = 0 + 11 * (5 + 11 * 5);
  EXPECT_GT(o.f[3 * face], 0.5 * bond_force);
}

TEST(LpsKernels, SimpleShearEnergyMatchesContinuum) {
  // u = gamma y e_x on a lattice with |xi| < 1.5 (6 faces + 12 edges): for this neighborhood
  // sum w (xi_x xi_y / |xi|)^2 V = m / 15 exactly, so W = alpha/2 gamma^2 m/15 = G gamma^2 / 2.
  Body b = lattice_body(7, 1.5);
  const double gamma = 1e-6, K = 5.0, G = 3.0;
  for (int i = 0; i < b.n(); ++i) b.y[3 * i] += gamma * b.x[3 * i + 1];
  const LpsOut o = run_lps(b, K, G, kOne);
  const int center = 3 + 7 * (3 + 7 * 3);
  EXPECT_EQ(b.offsets[center + 1] - b.offsets[center], 18);
  EXPECT_NEAR(o.theta[center], 0.0, 1e-3 * gamma);  // second order in gamma
  expect_rel(o.energy[center], 0.5 * G * gamma * gamma, 1e-4, "energy density G gamma^2/2");
}

TEST(LpsKernels, MomentumConservationWithRandomDisplacementsAndDamage) {
  Body b = random_body(2024, 400);
  std::mt19937 rng(5);
  std::vector<float> damage(b.bonds());
  for (auto& d : damage) d = (rng() % 4 == 0) ? 1.0f : float(rng() % 100) / 100.0f;
  const kerf::InfluenceFunction pd("Parabolic Decay", "");
  const Omega w = [&](double z, double h) { return pd(z, h); };
  for (const std::vector<float>* dmg : std::vector<const std::vector<float>*>{nullptr, &damage}) {
    const LpsOut o = run_lps(b, 1e9, 7e8, w, dmg);
    double sum[3] = {0, 0, 0}, ang[3] = {0, 0, 0}, scale = 0;
    for (int i = 0; i < b.n(); ++i) {
      const double* f = &o.f[3 * i];
      const double* y = &b.y[3 * i];
      const double v = b.vol[i];
      for (int c = 0; c < 3; ++c) sum[c] += f[c] * v, scale += std::fabs(f[c] * v);
      // Forces along the deformed bonds: angular momentum sum y x F is conserved too.
      ang[0] += (y[1] * f[2] - y[2] * f[1]) * v;
      ang[1] += (y[2] * f[0] - y[0] * f[2]) * v;
      ang[2] += (y[0] * f[1] - y[1] * f[0]) * v;
    }
    ASSERT_GT(scale, 0.0);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(sum[c], 0.0, 1e-13 * scale);
      EXPECT_NEAR(ang[c], 0.0, 1e-12 * scale);
    }
    // And the whole field equals the reference implementation.
    const LpsRef r = lps_reference(b, 1e9, 7e8, w, dmg);
    double fmax = 0;
    for (double v : r.f) fmax = std::max(fmax, std::fabs(v));
    for (size_t k = 0; k < r.f.size(); ++k) ASSERT_NEAR(o.f[k], r.f[k], 1e-11 * fmax) << k;
  }
}

TEST(LpsKernels, BrokenBondCarriesNoForce) {
  Body b = make_body({{0, 0, 0}, {1, 0, 0}}, {1.0, 1.0}, {1.5, 1.5});
  b.y[3] = 1.25;  // e = 1/4
  std::vector<float> damage(2, 1.0f);
  const LpsOut o = run_lps(b, 2.0, 1.0, kOne, &damage);
  EXPECT_EQ(o.m[0], 1.0);  // the weighted volume is of the reference configuration
  EXPECT_EQ(o.theta[0], 0.0);
  for (double f : o.f) EXPECT_EQ(f, 0.0);
  // Half damage halves the dilatation: theta = 0.5 * 3 * 0.25 = 0.375; with m = 1, K = 2, G = 1:
  // t = 0.5 [0.375 (6 - 5) 1 + 0.5 * 15 * 0.25] = 1.125 for each direction, f0 = 2 t V1.
  std::vector<float> half(2, 0.5f);
  const LpsOut h = run_lps(b, 2.0, 1.0, kOne, &half);
  EXPECT_DOUBLE_EQ(h.theta[0], 0.375);
  EXPECT_DOUBLE_EQ(h.f[0], 2.25);
  EXPECT_DOUBLE_EQ(h.f[3], -2.25);
}

TEST(LpsKernels, PointWithoutNeighborsGetsNothing) {
  Body b = make_body({{0, 0, 0}, {5, 0, 0}}, {1.0, 1.0}, {1.0, 1.0});
  ASSERT_EQ(b.bonds(), 0u);
  const LpsOut o = run_lps(b, 2.0, 1.0, kOne);
  EXPECT_EQ(o.m[0], 0.0);
  EXPECT_EQ(o.theta[0], 0.0);
  EXPECT_EQ(o.energy[0], 0.0);
  for (double f : o.f) EXPECT_EQ(f, 0.0);
}

TEST(PmbKernels, TwoPointForce) {
  // c = 18 K / (pi delta^4); the pair force c s V_i V_j along the bond (both halves together).
  const double K = 1.0e9, delta = 0.3, Vi = 2e-3, Vj = 5e-3;
  EXPECT_DOUBLE_EQ(kerf::pmb::micromodulus(K, delta), 18 * K / (M_PI * std::pow(delta, 4)));
  Body b = make_body({{0, 0, 0}, {0.2, 0, 0}}, {Vi, Vj}, {delta, delta});
  b.y[3] = 0.2 * 1.01;  // s = 0.01
  std::vector<double> energy;
  const std::vector<double> f = run_pmb(b, K, nullptr, &energy);
  const double c = 18 * K / (M_PI * std::pow(delta, 4)), s = 0.01;
  EXPECT_NEAR(f[0] * Vi, c * s * Vi * Vj, 1e-12 * c * s * Vi * Vj);   // towards the other point
  EXPECT_NEAR(f[3] * Vj, -c * s * Vi * Vj, 1e-12 * c * s * Vi * Vj);
  for (int k : {1, 2, 4, 5}) EXPECT_EQ(f[k], 0.0);
  // Energy of each point: V_i c s^2 |xi| V_j / 4.
  EXPECT_NEAR(energy[0], Vi * c * s * s * 0.2 * Vj / 4, 1e-12 * energy[0]);
  // Compression reverses the force.
  b.y[3] = 0.2 * 0.99;
  EXPECT_NEAR(run_pmb(b, K)[0] * Vi, -c * s * Vi * Vj, 1e-9 * c * s * Vi * Vj);
}

TEST(PmbKernels, DamageRemovesBondForce) {
  const double K = 1.0, delta = 2.0;
  Body b = make_body({{0, 0, 0}, {0, 0, 1}}, {1.0, 1.0}, {delta, delta});
  b.y[5] = 1.1;
  const double full = run_pmb(b, K)[2];
  EXPECT_NEAR(full, kerf::pmb::micromodulus(K, delta) * 0.1, 1e-14);
  std::vector<float> d = {1.0f, 0.0f};  // only the bond 0 -> 1 is broken: half the pair force
  EXPECT_NEAR(run_pmb(b, K, &d)[2], 0.5 * full, 1e-15);
  d = {1.0f, 1.0f};
  for (double f : run_pmb(b, K, &d)) EXPECT_EQ(f, 0.0);
}

TEST(PmbKernels, MomentumConservationWithRandomDisplacements) {
  Body b = random_body(99, 400);
  std::vector<float> damage(b.bonds());
  std::mt19937 rng(3);
  for (auto& v : damage) v = (rng() % 3 == 0) ? 1.0f : 0.0f;
  for (const std::vector<float>* dmg : std::vector<const std::vector<float>*>{nullptr, &damage}) {
    const std::vector<double> f = run_pmb(b, 1e9, dmg);
    double sum[3] = {0, 0, 0}, scale = 0;
    for (int i = 0; i < b.n(); ++i)
      for (int c = 0; c < 3; ++c) sum[c] += f[3 * i + c] * b.vol[i], scale += std::fabs(f[3 * i + c] * b.vol[i]);
    ASSERT_GT(scale, 0.0);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum[c], 0.0, 1e-13 * scale);
  }
}

TEST(CriticalStretch, BreaksJustAboveAndNotJustBelow) {
  const double sc = 0.01;
  Body b = make_body({{0, 0, 0}, {0.5, 0.5, 0}}, {1.0, 1.0}, {1.0, 1.0});
  auto stretch_to = [&](double s) {
    for (int d = 0; d < 2; ++d) b.y[3 + d] = b.x[3 + d] * (1 + s);
  };
  std::vector<float> dmg(2, 0.0f);
  auto update = [&] {
    kerf::break_bonds(0, 2, b.offsets.data(), b.neighbors.data(), b.x.data(), b.y.data(),
                      kerf::StretchLimits::tension(sc), dmg.data());
  };
  stretch_to(sc * (1 - 1e-6));
  update();
  EXPECT_EQ(dmg[0], 0.0f);
  EXPECT_EQ(dmg[1], 0.0f);
  stretch_to(-0.5);  // compression never breaks a bond
  update();
  EXPECT_EQ(dmg[0], 0.0f);
  stretch_to(sc * (1 + 1e-6));
  update();
  EXPECT_EQ(dmg[0], 1.0f);
  EXPECT_EQ(dmg[1], 1.0f);
  stretch_to(0.0);  // broken for good
  update();
  EXPECT_EQ(dmg[0], 1.0f);
  // Only the stretched bond breaks.
  Body c = make_body({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {1, 1, 1}, {1.1, 1.1, 1.1});
  c.y[3] = 1.0 + 1.5 * sc;  // bond 0-1 stretched past s_c; bond 0-2 intact; 1-2 not bonded
  std::vector<float> d3(c.bonds(), 0.0f);
  kerf::break_bonds(0, 3, c.offsets.data(), c.neighbors.data(), c.x.data(), c.y.data(), kerf::StretchLimits::tension(sc),
                    d3.data());
  EXPECT_EQ(d3[c.bond_index(0, 1)], 1.0f);
  EXPECT_EQ(d3[c.bond_index(1, 0)], 1.0f);
  EXPECT_EQ(d3[c.bond_index(0, 2)], 0.0f);
  EXPECT_EQ(d3[c.bond_index(2, 0)], 0.0f);
}

// Two points: stretched 1% breaks at s_t = 0.005; shortened 1% breaks at s_c = 0.005, not at 0.02.
TEST(TensionCompression, BreaksInTensionAndCompression) {
  const int offsets[2] = {0, 1}, neighbors[1] = {1};
  const double x[6] = {0, 0, 0, 1, 0, 0};
  const double stretched[6] = {0, 0, 0, 1.01, 0, 0}, shortened[6] = {0, 0, 0, 0.99, 0, 0};
  float d = 0;
  EXPECT_EQ(kerf::break_bonds(0, 1, offsets, neighbors, x, stretched, kerf::StretchLimits::tension_compression(0.005, 0.02), &d), 1);
  EXPECT_EQ(d, 1.0f);
  d = 0;
  EXPECT_EQ(kerf::break_bonds(0, 1, offsets, neighbors, x, shortened, kerf::StretchLimits::tension_compression(0.005, 0.02), &d), 0);
  EXPECT_EQ(d, 0.0f);
  EXPECT_EQ(kerf::break_bonds(0, 1, offsets, neighbors, x, shortened, kerf::StretchLimits::tension_compression(0.005, 0.005), &d), 1);
  EXPECT_EQ(d, 1.0f);
  // A broken bond is not counted again.
  EXPECT_EQ(kerf::break_bonds(0, 1, offsets, neighbors, x, shortened, kerf::StretchLimits::tension_compression(0.005, 0.005), &d), 0);
}

namespace {

// A 6^3 lattice (horizon 2.1) with random displacements of up to 1.5 % of the spacing: a few
// bonds stretched or shortened past the limits below, most not.
Body noisy_lattice(unsigned seed) {
  Body b = lattice_body(6, 2.1);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.015, 0.015);
  for (double& v : b.y) v += u(rng);
  return b;
}

}  // namespace

// Breaking inside the force loop (BlockContext::breaking) breaks the same bonds as the damage
// model's own pass before it, and gives the same forces to the last bit.
TEST(StretchBreaking, InTheForceLoopEqualsTheSeparatePass) {
  const kerf::StretchLimits limits = kerf::StretchLimits::tension_compression(0.02, 0.025);
  const double K = 2.0, G = 1.1;
  for (unsigned seed : {1u, 2u, 3u}) {
    const Body b = noisy_lattice(seed);
    const int n = b.n();
    // Some damage already there: every 7th bond broken, every 11th half broken.
    std::vector<float> before(b.bonds(), 0.0f);
    for (size_t k = 0; k < before.size(); ++k) before[k] = k % 7 == 0 ? 1.0f : k % 11 == 0 ? 0.5f : 0.0f;

    std::vector<float> separate = before;
    const long long broken = kerf::break_bonds(0, n, b.offsets.data(), b.neighbors.data(), b.x.data(), b.y.data(),
                                               limits, separate.data());
    EXPECT_GT(broken, 0) << "seed " << seed;
    EXPECT_LT(broken, static_cast<long long>(b.bonds()) / 10) << "seed " << seed;

    // LPS.
    const LpsOut want = run_lps(b, K, G, kOne, &separate);
    std::vector<float> fused = before;
    kerf::StretchBreaking breaking{limits, fused.data()};
    LpsOut got;
    got.m = want.m;
    got.theta.assign(n, -1.0);
    got.f.assign(3 * n, 0.0);
    got.energy.assign(n, -1.0);
    std::vector<double> scratch(6 * b.bonds());
    kerf::lps::dilatation_and_force(0, n, b.offsets.data(), b.neighbors.data(), b.x.data(), b.y.data(), b.vol.data(),
                                    fused.data(), got.m.data(), b.h.data(), K, G, kOne, got.theta.data(),
                                    got.f.data(), got.energy.data(), scratch.data(), &breaking);
    EXPECT_EQ(breaking.broken, broken);
    EXPECT_EQ(fused, separate);
    for (int k = 0; k < 3 * n; ++k) ASSERT_EQ(got.f[k], want.f[k]) << "LPS, seed " << seed << ", entry " << k;
    for (int i = 0; i < n; ++i) ASSERT_EQ(got.theta[i], want.theta[i]) << "LPS, seed " << seed << ", point " << i;

    // PMB.
    const std::vector<double> want_pmb = run_pmb(b, K, &separate);
    fused = before;
    breaking = kerf::StretchBreaking{limits, fused.data()};
    std::vector<double> f_pmb(3 * n, 0.0);
    kerf::pmb::force(0, n, b.offsets.data(), b.neighbors.data(), b.x.data(), b.y.data(), b.vol.data(), fused.data(),
                     b.h.data(), K, f_pmb.data(), nullptr, &breaking);
    EXPECT_EQ(breaking.broken, broken);
    EXPECT_EQ(fused, separate);
    for (int k = 0; k < 3 * n; ++k) ASSERT_EQ(f_pmb[k], want_pmb[k]) << "PMB, seed " << seed << ", entry " << k;
  }
}
