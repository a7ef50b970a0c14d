// PALS kernels (materials/pals/pals_kernels.hpp): a neighborhood solved by hand, the moment
// conditions on random neighborhoods, the symmetric interior of a lattice, bond damage
// (multipliers recomputed from the surviving bonds keep the local response), and the surface
// effect on a cube under uniaxial strain, PALS against LPS.
#include "materials/elastic/lps_kernels.hpp"
#include "core/stretch_breaking.hpp"
#include "materials/pals/pals_kernels.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>

namespace {

namespace pals = kerf::pals;
const auto kOne = [](double, double) { return 1.0; };

struct Body {
  std::vector<double> x, y, vol, h;
  std::vector<int> offsets{0}, neighbors;
  int n() const { return static_cast<int>(vol.size()); }
};

Body make_body(const std::vector<std::array<double, 3>>& pts, const std::vector<double>& vol, double horizon) {
  Body b;
  for (const auto& p : pts) b.x.insert(b.x.end(), p.begin(), p.end());
  b.y = b.x;
  b.vol = vol;
  b.h.assign(pts.size(), horizon);
  const int n = static_cast<int>(pts.size());
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      double d2 = 0;
      for (int d = 0; d < 3; ++d) d2 += (pts[j][d] - pts[i][d]) * (pts[j][d] - pts[i][d]);
      if (j != i && d2 <= horizon * horizon) b.neighbors.push_back(j);
    }
    b.offsets.push_back(static_cast<int>(b.neighbors.size()));
  }
  return b;
}

// n^3 lattice, spacing dx, volumes dx^3, spherical horizon (in units of dx).
Body lattice(int n, double horizon, double dx = 1.0) {
  std::vector<std::array<double, 3>> pts;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) pts.push_back({dx * i, dx * j, dx * k});
  return make_body(pts, std::vector<double>(pts.size(), dx * dx * dx), horizon * dx);
}

struct PalsState {
  std::vector<double> lambda, tau, on, sn, m, dsum;
  std::vector<double> cache_bonds, cache_key;  // the force loop's pals::BondCache
  pals::ReferenceState view() {
    pals::ReferenceState s;
    s.lambda = lambda.data(), s.tau = tau.data(), s.omega_norm = on.data(), s.sigma_norm = sn.data();
    s.m = m.data(), s.damage_sum = dsum.data();
    return s;
  }
  pals::BondCache cache() { return {cache_bonds.data(), cache_key.data()}; }
};

template <class W0, class S0>
PalsState reference(const Body& b, const float* damage, const W0& w0, const S0& s0) {
  PalsState st;
  const int n = b.n();
  st.lambda.assign(6 * n, -9), st.tau.assign(6 * n, -9), st.on.assign(n, -9), st.sn.assign(n, -9), st.m.assign(n, -9),
      st.dsum.assign(n, -9);
  st.cache_bonds.assign(pals::kCachedPerBond * b.neighbors.size(), -9);
  st.cache_key.assign(pals::kCacheKey * n, std::nan(""));
  pals::reference_state(0, n, b.offsets.data(), b.neighbors.data(), b.x.data(), b.vol.data(), damage, b.h.data(), w0, s0,
                        st.view());
  return st;
}

struct PalsOut {
  std::vector<double> theta, p, f, w, energy;
  int recomputed = 0;
};

template <class W0, class S0>
PalsOut run_pals(const Body& b, PalsState& st, const float* damage, double K, double G, const W0& w0, const S0& s0) {
  PalsOut o;
  const int n = b.n();
  o.theta.assign(n, -1), o.p.assign(n, -1), o.f.assign(3 * n, 0.0), o.w.assign(n, -1), o.energy.assign(n, -1);
  int widest = 0;
  for (int i = 0; i < n; ++i) widest = std::max(widest, b.offsets[i + 1] - b.offsets[i]);
  std::vector<double> scratch(8 * static_cast<size_t>(widest) + 8);
  pals::dilatation_and_force(0, n, b.offsets.data(), b.neighbors.data(), b.x.data(), b.y.data(), b.vol.data(), damage,
                             b.h.data(), K, G, w0, s0, st.view(), st.cache(), o.theta.data(), o.p.data(), o.f.data(), o.w.data(),
                             o.energy.data(), scratch.data(), &o.recomputed);
  return o;
}

// The six strain modes the moment conditions match: uniaxial xx, yy, zz and simple shears.
// Returns the local energy density for strain amplitude eps.
double apply_mode(Body& b, int mode, double eps, double K, double G) {
  for (int i = 0; i < b.n(); ++i) {
    const double* x = &b.x[3 * i];
    double* y = &b.y[3 * i];
    for (int d = 0; d < 3; ++d) y[d] = x[d];
    switch (mode) {
      case 0: y[0] += eps * x[0]; break;
      case 1: y[1] += eps * x[1]; break;
      case 2: y[2] += eps * x[2]; break;
      case 3: y[0] += eps * x[1]; break;  // gamma_xy = eps
      case 4: y[0] += eps * x[2]; break;
      case 5: y[1] += eps * x[2]; break;
    }
  }
  // Uniaxial strain: (K + 4G/3) eps^2 / 2; simple shear gamma: G gamma^2 / 2.
  return mode < 3 ? 0.5 * (K + 4.0 * G / 3.0) * eps * eps : 0.5 * G * eps * eps;
}

// Moments of the influence functions of point i over its surviving bonds.
void moments(const Body& b, const PalsState& st, const float* damage, int i, double* dil, double* dev) {
  for (int k = 0; k < 6; ++k) dil[k] = dev[k] = 0;
  const double* lam = &st.lambda[6 * i];
  const double* tau = &st.tau[6 * i];
  for (int bd = b.offsets[i]; bd < b.offsets[i + 1]; ++bd) {
    const int j = b.neighbors[bd];
    const double mu = damage ? 1.0 - damage[bd] : 1.0;
    const double a = b.x[3 * j] - b.x[3 * i], bb = b.x[3 * j + 1] - b.x[3 * i + 1], c = b.x[3 * j + 2] - b.x[3 * i + 2];
    const double r = std::sqrt(a * a + bb * bb + c * c);
    const double omega = 1.0 + pals::dilatation_quadratic(lam, a, bb, c);
    const double sigma = 1.0 + pals::deviatoric_quadratic(tau, a, bb, c, r);
    const double q[6] = {a * a, bb * bb, c * c, 2 * a * bb, 2 * a * c, 2 * bb * c};
    const double d[6] = {a * a / r - r / 3, bb * bb / r - r / 3, c * c / r - r / 3, 2 * a * bb / r, 2 * a * c / r, 2 * bb * c / r};
    for (int k = 0; k < 6; ++k) {
      dil[k] += mu * omega * q[k] * b.vol[j];
      dev[k] += mu * sigma * d[k] * d[k] * b.vol[j];
    }
  }
}

const double kDil[6] = {1, 1, 1, 0, 0, 0};
const double kDev[6] = {2.0 / 3, 2.0 / 3, 2.0 / 3, 2, 2, 2};

}  // namespace

TEST(PalsKernels, SixAxisNeighborsByHand) {
  // A point with one neighbor at unit distance along each of +-x, +-y, +-z (unit volumes): the
  // shear modes have no bond (A_kk = 0) and drop out; lambda_xx = (1 - 2)/2 = -1/2, so omega = 1/2
  // on every bond and sum omega a^2 V = 1; B(tau, tau, tau) = 8 tau / 9 = 2/3 - 4/3 gives
  // tau = -3/4, sigma = 1 - (3/4)(4/9 + 1/9 + 1/9) = 1/2, and m = sum sigma |xi|^2 V = 3.
  Body b = make_body({{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
                     std::vector<double>(7, 1.0), 1.0);
  PalsState st = reference(b, nullptr, kOne, kOne);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(st.lambda[k], -0.5, 1e-15);
    EXPECT_NEAR(st.tau[k], -0.75, 1e-15);
  }
  for (int k = 3; k < 6; ++k) {
    EXPECT_EQ(st.lambda[k], 0.0);
    EXPECT_EQ(st.tau[k], 0.0);
  }
  EXPECT_NEAR(st.m[0], 3.0, 1e-14);
  EXPECT_EQ(st.on[0], 1.0);
  EXPECT_EQ(st.sn[0], 1.0);
  // Uniaxial strain along x: theta = 2 (1/2) eps = eps, W = (K + 4G/3) eps^2 / 2 exactly; the
  // x bonds have eps = 2 eps/3, the others -eps/3: G (1/2)(2 (4/9) + 4 (1/9)) eps^2 = 2 G eps^2/3.
  const double K = 7.0, G = 3.0, eps = 1e-3;
  b.y = b.x;
  for (int i = 0; i < b.n(); ++i) b.y[3 * i] *= 1 + eps;
  PalsOut o = run_pals(b, st, nullptr, K, G, kOne, kOne);
  const double e = (1 + eps) - 1;  // the bond extension in floating point
  EXPECT_NEAR(o.theta[0], e, 1e-15);
  EXPECT_NEAR(o.w[0], 0.5 * K * e * e + 2.0 / 3.0 * G * e * e, 1e-15);
  EXPECT_NEAR(o.energy[0], o.w[0] * b.vol[0], 0.0);
  // PALS pressure: (K + 2G m/9) theta - (2G/3) sum sigma |xi| e V = (K + 2G/3) e - (2G/3)(1/2)(2e).
  EXPECT_NEAR(o.p[0], K * e, 1e-13);
}

TEST(PalsKernels, MomentConditionsHoldOnRandomNeighborhoods) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), v(0.5, 1.5);
  for (int trial = 0; trial < 20; ++trial) {
    // A centre point and 40-120 neighbors in a ball (a half-ball every other trial: a surface).
    std::vector<std::array<double, 3>> pts{{0, 0, 0}};
    std::vector<double> vol{1.0};
    const int count = 40 + 5 * trial;
    while (static_cast<int>(pts.size()) < count + 1) {
      std::array<double, 3> p{u(rng), u(rng), u(rng)};
      if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] > 1 || (trial % 2 && p[2] < 0)) continue;
      pts.push_back(p);
      vol.push_back(0.01 * v(rng));
    }
    Body b = make_body(pts, vol, 1.0);
    for (int which = 0; which < 2; ++which) {
      PalsState st = which ? reference(b, nullptr, [](double z, double h) { return std::exp(-z * z / (h * h)); },
                                       [](double z, double h) { return z < 0.5 * h ? 1.0 : 4 * (z / h) * (1 - z / h); })
                           : reference(b, nullptr, kOne, kOne);
      // The moments with the trial functions as used above.
      double dil[6] = {0}, dev[6] = {0};
      const double* lam = &st.lambda[0];
      const double* tau = &st.tau[0];
      for (int bd = b.offsets[0]; bd < b.offsets[1]; ++bd) {
        const int j = b.neighbors[bd];
        const double a = b.x[3 * j], bb = b.x[3 * j + 1], c = b.x[3 * j + 2];
        const double r = std::sqrt(a * a + bb * bb + c * c);
        const double w0 = which ? std::exp(-r * r) : 1.0;
        const double s0 = which ? (r < 0.5 ? 1.0 : 4 * r * (1 - r)) : 1.0;
        const double omega = w0 + pals::dilatation_quadratic(lam, a, bb, c);
        const double sigma = s0 + pals::deviatoric_quadratic(tau, a, bb, c, r);
        const double q[6] = {a * a, bb * bb, c * c, 2 * a * bb, 2 * a * c, 2 * bb * c};
        const double d[6] = {a * a / r - r / 3, bb * bb / r - r / 3, c * c / r - r / 3, 2 * a * bb / r, 2 * a * c / r, 2 * bb * c / r};
        for (int k = 0; k < 6; ++k) {
          dil[k] += omega * q[k] * b.vol[j];
          dev[k] += sigma * d[k] * d[k] * b.vol[j];
        }
      }
      for (int k = 0; k < 6; ++k) {
        EXPECT_NEAR(dil[k], kDil[k], 1e-10) << "trial " << trial << " mode " << k;
        EXPECT_NEAR(dev[k], kDev[k], 1e-10) << "trial " << trial << " mode " << k;
      }
    }
  }
}

TEST(PalsKernels, SymmetricInteriorNeighborhood) {
  // The centre of a 9^3 lattice (delta = 3.015): cubic symmetry makes the three normal
  // multipliers equal and the shear ones of omega zero; with the trial function omega0 = 3/m
  // (LPS's normalization, already satisfying sum omega xi (x) xi V = I there) they vanish.
  Body b = lattice(9, 3.015);
  const int c = 4 + 9 * (4 + 9 * 4);
  PalsState st = reference(b, nullptr, kOne, kOne);
  const double* lam = &st.lambda[6 * c];
  const double* tau = &st.tau[6 * c];
  EXPECT_NEAR(lam[1], lam[0], 1e-12 * std::fabs(lam[0]));
  EXPECT_NEAR(lam[2], lam[0], 1e-12 * std::fabs(lam[0]));
  for (int k = 3; k < 6; ++k) EXPECT_NEAR(lam[k], 0.0, 1e-12 * std::fabs(lam[0]));
  EXPECT_NEAR(tau[1], tau[0], 1e-12 * std::fabs(tau[0]));
  EXPECT_NEAR(tau[2], tau[0], 1e-12 * std::fabs(tau[0]));
  EXPECT_NEAR(tau[4], tau[3], 1e-12 * std::fabs(tau[3]));
  EXPECT_NEAR(tau[5], tau[3], 1e-12 * std::fabs(tau[3]));
  std::vector<double> m(b.n());
  kerf::lps::weighted_volume(0, b.n(), b.offsets.data(), b.neighbors.data(), b.x.data(), b.vol.data(), b.h.data(), kOne,
                             m.data());
  const double w0 = 3.0 / m[c];
  PalsState scaled = reference(b, nullptr, [w0](double, double) { return w0; }, kOne);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(scaled.lambda[6 * c + k], 0.0, 1e-14 * w0) << k;
  // Uniform expansion: PALS and LPS give the same interior energy density 9 K eps^2 / 2.
  const double K = 5.0, G = 2.0, eps = 1e-4;
  for (int i = 0; i < 3 * b.n(); ++i) b.y[i] = b.x[i] * (1 + eps);
  PalsOut o = run_pals(b, st, nullptr, K, G, kOne, kOne);
  EXPECT_NEAR(o.theta[c], 3 * eps, 1e-9 * eps);
  EXPECT_NEAR(o.w[c], 4.5 * K * eps * eps, 1e-6 * 4.5 * K * eps * eps);
}

TEST(PalsKernels, ForceIsEnergyGradientAndConservesMomentum) {
  // Random small body, random deformation: f_i V_i = -dE/dy_i with E = sum_i W_i V_i (central
  // differences), and sum_i f_i V_i = 0.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::array<double, 3>> pts;
  std::vector<double> vol;
  for (int i = 0; i < 40; ++i) pts.push_back({u(rng), u(rng), u(rng)}), vol.push_back(0.02 + 0.01 * u(rng));
  Body b = make_body(pts, vol, 0.55);
  for (auto& y : b.y) y += 0.01 * (u(rng) - 0.5);
  std::vector<float> damage(b.neighbors.size(), 0.0f);
  for (size_t k = 0; k < damage.size(); k += 5) damage[k] = 1.0f;  // some broken bonds too
  const double K = 3.0, G = 1.5;
  PalsState st = reference(b, damage.data(), kOne, kOne);
  PalsOut o = run_pals(b, st, damage.data(), K, G, kOne, kOne);
  EXPECT_EQ(o.recomputed, 0);  // the reference state already had this damage
  double sum[3] = {0, 0, 0};
  for (int i = 0; i < b.n(); ++i)
    for (int d = 0; d < 3; ++d) sum[d] += o.f[3 * i + d] * b.vol[i];
  auto total = [&](const Body& bb) {
    PalsOut r = run_pals(bb, st, damage.data(), K, G, kOne, kOne);
    double e = 0;
    for (double v : r.energy) e += v;
    return e;
  };
  double fmax = 0;
  for (double f : o.f) fmax = std::max(fmax, std::fabs(f));
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(sum[d], 0.0, 1e-12 * fmax);
  for (int i : {0, 7, 23}) {
    for (int d = 0; d < 3; ++d) {
      Body p = b, m = b;
      const double h = 1e-6;
      p.y[3 * i + d] += h, m.y[3 * i + d] -= h;
      const double grad = (total(p) - total(m)) / (2 * h);
      EXPECT_NEAR(o.f[3 * i + d] * b.vol[i], -grad, 1e-6 * fmax * b.vol[i]) << "point " << i << " dir " << d;
    }
  }
}

TEST(PalsKernels, BrokenBondsRecomputeMultipliersAndKeepTheLocalResponse) {
  // The centre point of a 9^3 lattice loses every bond to x > 0 (a crack face through it) and
  // a further random quarter of the rest. After the next force evaluation its multipliers come
  // from the surviving bonds: the moment conditions hold over them, and each of the six strain
  // modes gives the local energy density again (to first order in eps). Stale multipliers (from
  // the intact neighborhood) would not. Points whose bonds did not change keep their values bit
  // for bit.
  Body b = lattice(9, 3.015);
  const int c = 4 + 9 * (4 + 9 * 4);
  const double K = 5.0, G = 2.0, eps = 1e-7;
  std::vector<float> damage(b.neighbors.size(), 0.0f);
  PalsState st = reference(b, damage.data(), kOne, kOne);
  const PalsState intact = st;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int bd = b.offsets[c]; bd < b.offsets[c + 1]; ++bd) {
    const int j = b.neighbors[bd];
    if (b.x[3 * j] > b.x[3 * c] || u(rng) < 0.25) damage[bd] = 1.0f;
  }
  int broken = 0;
  for (int bd = b.offsets[c]; bd < b.offsets[c + 1]; ++bd) broken += damage[bd] == 1.0f;
  ASSERT_GT(broken, (b.offsets[c + 1] - b.offsets[c]) / 2);
  for (int mode = 0; mode < 6; ++mode) {
    PalsState s = st;
    const double w_local = apply_mode(b, mode, eps, K, G);
    PalsOut o = run_pals(b, s, damage.data(), K, G, kOne, kOne);
    EXPECT_EQ(o.recomputed, 1) << "only the damaged point is recomputed";
    EXPECT_NEAR(o.w[c], w_local, 1e-6 * w_local) << "mode " << mode;
    if (mode == 0) {
      double dil[6], dev[6];
      moments(b, s, damage.data(), c, dil, dev);
      for (int k = 0; k < 6; ++k) {
        EXPECT_NEAR(dil[k], kDil[k], 1e-10);
        EXPECT_NEAR(dev[k], kDev[k], 1e-10);
      }
      for (int i = 0; i < b.n(); ++i) {
        if (i == c) continue;
        for (int k = 0; k < 6; ++k) ASSERT_EQ(s.lambda[6 * i + k], intact.lambda[6 * i + k]);
      }
      EXPECT_EQ(s.dsum[c], double(broken));
    }
    // The same damage with the intact point's multipliers (what a model that never recomputes
    // does): the response is off.
    PalsState stale = intact;
    stale.dsum[c] = broken;  // pretend it is up to date
    PalsOut w = run_pals(b, stale, damage.data(), K, G, kOne, kOne);
    EXPECT_GT(std::fabs(w.w[c] / w_local - 1), 0.05) << "mode " << mode;
  }
}

TEST(PalsKernels, BondCacheFollowsTheMultipliers) {
  // The force loop's per-bond reference quantities (pals::BondCache) are formed once and reused;
  // when a point's multipliers change outside the loop (a checkpoint's restore, a quasi-static
  // retry) they are formed again, so a warm cache gives the forces of a cold one bit for bit.
  // Checked on a 7^3 lattice under a random deformation: warm and cold agree; after the
  // multipliers of every point are replaced by those of a damaged neighborhood (computed outside
  // the kernel) warm and cold agree again and differ from the first forces.
  Body b = lattice(7, 3.015);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  for (auto& yk : b.y) yk += u(rng);
  const double K = 5.0, G = 2.0;
  PalsState st = reference(b, nullptr, kOne, kOne);
  st.dsum.clear();  // Keep: the kernel never recomputes, the cache is all that can go stale
  auto forces = [&](PalsState& s) {
    pals::ReferenceState v = s.view();
    v.damage_sum = nullptr;
    PalsOut o;
    const int n = b.n();
    o.theta.assign(n, -1), o.p.assign(n, -1), o.f.assign(3 * n, 0.0), o.w.assign(n, -1), o.energy.assign(n, -1);
    std::vector<double> scratch(8 * b.neighbors.size());
    pals::dilatation_and_force(0, n, b.offsets.data(), b.neighbors.data(), b.x.data(), b.y.data(), b.vol.data(), nullptr,
                               b.h.data(), K, G, kOne, kOne, v, s.cache(), o.theta.data(), o.p.data(), o.f.data(),
                               o.w.data(), o.energy.data(), scratch.data(), nullptr);
    return o.f;
  };
  auto cold = [&](PalsState s) {
    std::fill(s.cache_key.begin(), s.cache_key.end(), std::nan(""));
    return forces(s);
  };
  const std::vector<double> first = forces(st);
  EXPECT_EQ(forces(st), first) << "a warm cache gives the first forces";
  EXPECT_EQ(cold(st), first);
  // New multipliers from outside the kernel: those of every point with a third of its bonds broken.
  std::vector<float> damage(b.neighbors.size(), 0.0f);
  for (size_t k = 0; k < damage.size(); k += 3) damage[k] = 1.0f;
  const PalsState damaged = reference(b, damage.data(), kOne, kOne);
  st.lambda = damaged.lambda, st.tau = damaged.tau;
  const std::vector<double> again = forces(st);
  EXPECT_EQ(again, cold(st)) << "the warm cache was not formed again from the new multipliers";
  EXPECT_NE(again, first);
}

TEST(PalsKernels, CubeSurfaceModuliAgainstLps) {
  // A 12^3 lattice (delta = 3.015 dx) in uniaxial strain u = eps x and in simple shear u = gamma y
  // e_x: the effective modulus 2 W / eps^2 of every point against the local value (K + 4G/3, G).
  // Bulk: at least a horizon from every face; face, edge, corner: on one, two or three faces.
  // PALS must be within 1% everywhere (measured ~1e-6: first order in eps); LPS is printed and
  // must show its surface error (regression/README.md has the table).
  const int n = 12;
  Body b = lattice(n, 3.015);
  const double K = 130e9, G = 78e9;
  PalsState st = reference(b, nullptr, kOne, kOne);
  std::vector<double> m(b.n());
  kerf::lps::weighted_volume(0, b.n(), b.offsets.data(), b.neighbors.data(), b.x.data(), b.vol.data(), b.h.data(), kOne,
                             m.data());
  int widest = 0;
  for (int i = 0; i < b.n(); ++i) widest = std::max(widest, b.offsets[i + 1] - b.offsets[i]);
  std::vector<double> scratch(6 * static_cast<size_t>(widest));
  auto category = [&](int i) {
    int on = 0;
    bool deep = true;
    for (int d = 0; d < 3; ++d) {
      const double v = b.x[3 * i + d];
      on += v == 0 || v == n - 1;
      deep = deep && v >= 3.015 && v <= n - 1 - 3.015;
    }
    return deep ? 0 : on > 0 ? on : -1;  // 0 bulk, 1 face, 2 edge, 3 corner; -1 other near-surface points
  };
  const char* names[4] = {"bulk", "face", "edge", "corner"};
  for (int mode : {0, 3}) {
    const double eps = 1e-6;
    const double w_local = apply_mode(b, mode, eps, K, G);
    PalsOut o = run_pals(b, st, nullptr, K, G, kOne, kOne);
    std::vector<double> theta(b.n()), f(3 * b.n()), energy(b.n());
    kerf::lps::dilatation_and_force(0, b.n(), b.offsets.data(), b.neighbors.data(), b.x.data(), b.y.data(), b.vol.data(),
                                    nullptr, m.data(), b.h.data(), K, G, kOne, theta.data(), f.data(), energy.data(),
                                    scratch.data());
    double worst_pals[4] = {0, 0, 0, 0}, worst_lps[4] = {0, 0, 0, 0}, worst_pals_all = 0;
    for (int i = 0; i < b.n(); ++i) {
      const double ep = o.w[i] / w_local - 1, el = energy[i] / b.vol[i] / w_local - 1;
      worst_pals_all = std::max(worst_pals_all, std::fabs(ep));
      const int k = category(i);
      if (k < 0) continue;
      if (std::fabs(ep) > std::fabs(worst_pals[k])) worst_pals[k] = ep;
      if (std::fabs(el) > std::fabs(worst_lps[k])) worst_lps[k] = el;
    }
    std::printf("%s, effective modulus error (worst signed, relative):\n", mode == 0 ? "uniaxial strain xx" : "simple shear xy");
    for (int k = 0; k < 4; ++k)
      std::printf("  %-6s  PALS %+.2e   LPS %+.2e\n", names[k], worst_pals[k], worst_lps[k]);
    EXPECT_LT(worst_pals_all, 0.01);
    for (int k = 0; k < 4; ++k) EXPECT_LT(std::fabs(worst_pals[k]), 1e-4);
    // LPS: its lattice error in the bulk (the discrete neighborhood is not isotropic, 7-11% at
    // delta = 3 dx), far larger at faces and edges (22-30%).
    EXPECT_GT(std::fabs(worst_lps[1]), 1.5 * std::fabs(worst_lps[0]));
    EXPECT_GT(std::fabs(worst_lps[2]), 1.5 * std::fabs(worst_lps[0]));
  }
}

TEST(PalsKernels, TooFewSurvivingBondsFallBackToLeastSquares) {
  // A point left with three bonds (x, y and a diagonal; every mode still has a bond, so none is
  // dropped) cannot satisfy six moment conditions: A has rank 3 and the solve falls back to the
  // minimum-norm least-squares multipliers, which are finite. With no bond left the multipliers
  // are zero.
  Body b = make_body({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.6, 0.6, 0.5}, {-1, 0, 0}, {0, 0, -1}}, std::vector<double>(6, 1.0),
                     1.5);
  std::vector<float> damage(b.neighbors.size(), 0.0f);
  for (int bd = b.offsets[0]; bd < b.offsets[1]; ++bd)
    if (b.neighbors[bd] >= 4) damage[bd] = 1.0f;
  double lambda[6], tau[6];
  const pals::Solve how = pals::point_multipliers(0, b.offsets.data(), b.neighbors.data(), b.x.data(), b.vol.data(),
                                                  damage.data(), 1.5, kOne, kOne, lambda, tau);
  EXPECT_EQ(how, pals::Solve::LeastSquares);
  for (int k = 0; k < 6; ++k) EXPECT_TRUE(std::isfinite(lambda[k]) && std::isfinite(tau[k]));
  for (int bd = b.offsets[0]; bd < b.offsets[1]; ++bd) damage[bd] = 1.0f;
  EXPECT_EQ(pals::point_multipliers(0, b.offsets.data(), b.neighbors.data(), b.x.data(), b.vol.data(), damage.data(), 1.5,
                                    kOne, kOne, lambda, tau),
            pals::Solve::NoBonds);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(lambda[k], 0.0);
    EXPECT_EQ(tau[k], 0.0);
  }
}

TEST(PalsKernels, DamagedNeighborhoodsRecomputeUnlessTheirInfluenceBlowsUp) {
  // The centre point of a 9^3 lattice at dx = 1 cm in SI units (delta = 3.015 dx; the trial
  // functions 1 are then small against the multipliers' part, as in a real deck), left with the
  // bonds of a half space, a quarter space or an octant (a crack face, an edge, a corner through
  // its neighborhood): the surviving bonds' multipliers are admissible, the point is recomputed
  // and its moment conditions hold. Left with the bonds in a 40- or 60-degree cone (a fragment's
  // tip) or in a belt (every bond within 45 degrees of x broken), the surviving bonds' multipliers
  // would make sigma negative on some bond (measured: -19, -35 and -1.95 times the intact largest;
  // an indefinite deviatoric energy) or raise it 23-35 times: the point keeps its intact
  // multipliers, its sigma stays positive on the surviving bonds and its weighted volume is their
  // share.
  const double dx = 0.01, horizon = 3.015 * dx;
  Body b = lattice(9, 3.015, dx);
  const int c = 4 + 9 * (4 + 9 * 4);
  const PalsState intact = reference(b, nullptr, kOne, kOne);
  const pals::InfluenceRange whole = pals::influence_range(c, b.offsets.data(), b.neighbors.data(), b.x.data(), nullptr,
                                                           horizon, kOne, kOne, &intact.lambda[6 * c], &intact.tau[6 * c]);
  // Which bonds a case keeps, from the bond (a, b, c) and its length r.
  struct Case {
    const char* name;
    std::function<bool(double a, double b, double c, double r)> kept;
    pals::Solve expected;
  };
  const auto cone = [](double degrees) {
    const double cos_half = std::cos(degrees * M_PI / 180.0);
    return [cos_half](double a, double, double, double r) { return a > cos_half * r; };
  };
  const double cos45 = std::cos(M_PI / 4);
  const Case cases[] = {
      {"half space", [](double a, double, double, double) { return a <= 0; }, pals::Solve::Exact},
      {"quarter space", [](double a, double b, double, double) { return a <= 0 && b <= 0; }, pals::Solve::Exact},
      {"octant", [](double a, double b, double c, double) { return a <= 0 && b <= 0 && c <= 0; }, pals::Solve::Exact},
      {"belt", [cos45](double a, double, double, double r) { return std::fabs(a) < cos45 * r; }, pals::Solve::Intact},
      {"60-degree cone", cone(60), pals::Solve::Intact},
      {"40-degree cone", cone(40), pals::Solve::Intact}};
  for (const Case& k : cases) {
    std::vector<float> damage(b.neighbors.size(), 0.0f);
    double broken = 0;
    for (int bd = b.offsets[c]; bd < b.offsets[c + 1]; ++bd) {
      const int j = b.neighbors[bd];
      const double a = b.x[3 * j] - b.x[3 * c], bb = b.x[3 * j + 1] - b.x[3 * c + 1], cc = b.x[3 * j + 2] - b.x[3 * c + 2];
      const bool kept = k.kept(a, bb, cc, std::sqrt(a * a + bb * bb + cc * cc));
      damage[bd] = kept ? 0.0f : 1.0f;
      broken += !kept;
    }
    double lambda[6], tau[6];
    pals::point_multipliers(c, b.offsets.data(), b.neighbors.data(), b.x.data(), b.vol.data(), damage.data(), horizon,
                            kOne, kOne, lambda, tau);
    const pals::InfluenceRange free = pals::influence_range(c, b.offsets.data(), b.neighbors.data(), b.x.data(),
                                                            damage.data(), horizon, kOne, kOne, lambda, tau);
    std::printf("%-14s |omega| x%.1f, |sigma| x%.1f, smallest sigma %+.2f of the intact largest\n", k.name,
                free.omega_max / whole.omega_max, free.sigma_max / whole.sigma_max, free.sigma_min / whole.sigma_max);
    EXPECT_EQ(pals::admissible(free, whole), k.expected == pals::Solve::Exact) << k.name;
    PalsState st = intact;
    EXPECT_EQ(pals::reference_state_point(c, b.offsets.data(), b.neighbors.data(), b.x.data(), b.vol.data(),
                                          damage.data(), b.h.data(), kOne, kOne, st.view()),
              k.expected)
        << k.name;
    EXPECT_EQ(st.dsum[c], broken);
    if (k.expected == pals::Solve::Exact) {
      double dil[6], dev[6];
      moments(b, st, damage.data(), c, dil, dev);
      for (int q = 0; q < 6; ++q) {
        EXPECT_NEAR(dil[q], kDil[q], 1e-9) << k.name;
        EXPECT_NEAR(dev[q], kDev[q], 1e-9) << k.name;
      }
    } else {
      for (int q = 0; q < 6; ++q) {
        EXPECT_EQ(st.lambda[6 * c + q], intact.lambda[6 * c + q]) << k.name;
        EXPECT_EQ(st.tau[6 * c + q], intact.tau[6 * c + q]) << k.name;
      }
      EXPECT_GT(pals::influence_range(c, b.offsets.data(), b.neighbors.data(), b.x.data(), damage.data(), horizon, kOne,
                                      kOne, &st.lambda[6 * c], &st.tau[6 * c])
                    .sigma_min,
                0.0)
          << k.name;
      EXPECT_GT(st.m[c], 0.0);
      EXPECT_LT(st.m[c], intact.m[c]) << k.name;
    }
  }
}

// Breaking inside the force loop (BlockContext::breaking) gives what the damage model's own
// pass before it gives, to the last bit: the same bonds broken, the damaged points' reference
// states recomputed before their forces, the same forces.
TEST(PalsKernels, BreakingInTheForceLoopEqualsTheSeparatePass) {
  const kerf::StretchLimits limits = kerf::StretchLimits::tension_compression(0.02, 0.025);
  const double K = 2.0, G = 1.1;
  Body b = lattice(6, 2.1);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.015, 0.015);
  for (double& v : b.y) v += u(rng);
  const int n = b.n();
  std::vector<float> before(b.neighbors.size(), 0.0f);
  for (size_t k = 0; k < before.size(); k += 9) before[k] = 1.0f;
  const PalsState initial = reference(b, before.data(), kOne, kOne);

  std::vector<float> separate = before;
  const long long broken = kerf::break_bonds(0, n, b.offsets.data(), b.neighbors.data(), b.x.data(), b.y.data(), limits,
                                             separate.data());
  ASSERT_GT(broken, 0);
  PalsState st_separate = initial;
  const PalsOut want = run_pals(b, st_separate, separate.data(), K, G, kOne, kOne);
  EXPECT_GT(want.recomputed, 0);

  std::vector<float> fused = before;
  kerf::StretchBreaking breaking{limits, fused.data()};
  PalsState st_fused = initial;
  PalsOut got;
  got.theta.assign(n, -1), got.p.assign(n, -1), got.f.assign(3 * n, 0.0), got.w.assign(n, -1), got.energy.assign(n, -1);
  std::vector<double> scratch(8 * b.neighbors.size());
  pals::dilatation_and_force(0, n, b.offsets.data(), b.neighbors.data(), b.x.data(), b.y.data(), b.vol.data(),
                             fused.data(), b.h.data(), K, G, kOne, kOne, st_fused.view(), st_fused.cache(), got.theta.data(),
                             got.p.data(), got.f.data(), got.w.data(), got.energy.data(), scratch.data(),
                             &got.recomputed, &breaking);
  EXPECT_EQ(breaking.broken, broken);
  EXPECT_EQ(fused, separate);
  EXPECT_EQ(st_fused.lambda, st_separate.lambda);
  EXPECT_EQ(st_fused.tau, st_separate.tau);
  EXPECT_EQ(st_fused.m, st_separate.m);
  EXPECT_EQ(st_fused.dsum, st_separate.dsum);
  for (int k = 0; k < 3 * n; ++k) ASSERT_EQ(got.f[k], want.f[k]) << "entry " << k;
  for (int i = 0; i < n; ++i) {
    ASSERT_EQ(got.theta[i], want.theta[i]) << "point " << i;
    ASSERT_EQ(got.w[i], want.w[i]) << "point " << i;
  }
}
