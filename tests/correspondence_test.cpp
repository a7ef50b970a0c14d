// Correspondence kinematics, force state and stabilizations (materials/correspondence/
// correspondence_kernels.hpp) and its stress updates (stress_kernels.hpp) on a lattice block:
// patch tests (affine deformations are reproduced exactly and give no stabilization force, for
// every option), the Flanagan-Taylor rotation update on rigid rotations, the Wu Ren force as the
// derivative of its energy, a zero-energy mode resisted, and radial return against the analytic
// uniaxial stress-strain curve.
#include "materials/correspondence/correspondence_kernels.hpp"
#include "materials/correspondence/stress_kernels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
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


namespace cr = kerf::correspondence;
using Kind = cr::Stabilization::Kind;

namespace {

struct State {
  std::vector<double> kinv, F, Fdot, A, f, fs;
};

State kinematics(const Lattice& L, const std::vector<double>& y, const std::vector<double>* v = nullptr) {
  State s;
  s.kinv.assign(9 * L.n, 0.0), s.F.assign(9 * L.n, 0.0), s.Fdot.assign(9 * L.n, 0.0);
  s.A.assign(9 * L.n, 0.0), s.f.assign(3 * L.n, 0.0), s.fs.assign(3 * L.n, 0.0);
  EXPECT_EQ(cr::kinematics(0, L.n, L.offsets.data(), L.neighbors.data(), L.x.data(), y.data(), v ? v->data() : nullptr,
                           L.volume.data(), L.horizon.data(), nullptr, kOne, s.kinv.data(), s.F.data(), s.Fdot.data()),
            0);
  return s;
}

// Force of A = P K^-1 (with P given per point) plus a stabilization.
void force(const Lattice& L, const std::vector<double>& y, State& s, const cr::Stabilization& stab) {
  std::fill(s.f.begin(), s.f.end(), 0.0);
  std::fill(s.fs.begin(), s.fs.end(), 0.0);
  cr::add_force(0, L.n, L.offsets.data(), L.neighbors.data(), L.x.data(), y.data(), L.volume.data(), L.horizon.data(),
                nullptr, kOne, s.A.data(), s.kinv.data(), s.F.data(), stab, s.f.data(), s.fs.data());
}

}  // namespace

TEST(Correspondence, DeformationGradientOfAnAffineFieldIsExactEverywhere) {
  Lattice L;
  const double G[9] = {1.01, 0.02, -0.005, 0.003, 0.99, 0.01, -0.02, 0.004, 1.002}, c[3] = {0.1, -0.2, 0.3};
  const auto y = L.deformed(G, c);
  // An affine velocity field v = Gdot x: Fdot = Gdot everywhere too.
  const double Gdot[9] = {3, -1, 0.5, 0.2, -2, 1, 0, 0.7, 4}, zero[3] = {0, 0, 0};
  const auto v = L.deformed(Gdot, zero);
  State s = kinematics(L, y, &v);
  for (int p = 0; p < L.n; ++p)  // surface points too: F = (sum Y (x) xi) K^-1 is exact for affine y
    for (int k = 0; k < 9; ++k) {
      ASSERT_NEAR(s.F[9 * p + k], G[k], 1e-13) << "point " << p;
      ASSERT_NEAR(s.Fdot[9 * p + k], Gdot[k], 1e-12) << "point " << p;
    }
}

TEST(Correspondence, UniformStressGivesNoInteriorForce) {
  // A uniform P: the force states of the centre's family cancel (the divergence of a uniform
  // stress is zero), while a surface point carries the traction.
  Lattice L;
  const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, zero[3] = {0, 0, 0};
  const auto y = L.deformed(I, zero);
  State s = kinematics(L, y);
  const double S[9] = {2e6, 3e5, 0, 3e5, -1e6, 4e5, 0, 4e5, 5e5};
  for (int p = 0; p < L.n; ++p) kerf::mat3::mul(S, s.kinv.data() + 9 * p, s.A.data() + 9 * p);
  force(L, y, s, {});
  for (int r = 0; r < 3; ++r) EXPECT_NEAR(s.f[3 * kCentre + r], 0.0, 1e-8 * 2e6);
  double total[3] = {0, 0, 0}, largest = 0;
  for (int p = 0; p < L.n; ++p)
    for (int r = 0; r < 3; ++r) total[r] += s.f[3 * p + r], largest = std::max(largest, std::fabs(s.f[3 * p + r]));
  EXPECT_GT(largest, 1e4);  // the surface carries force
  for (int r = 0; r < 3; ++r) EXPECT_NEAR(total[r], 0.0, 1e-9 * largest);  // pairwise: momentum is conserved
}

// The stabilizations to compare: Littlewood's (C = 0.02, K = 1e9) and the non-uniform force state
// with G_i = (K + 4/3 mu) tr(K_i^-1)/3 (K = 1e9, mu = 5e8: the Wu Ren stiffness of an elastic step).
std::vector<cr::Stabilization> stabilizations(const Lattice& L, const State& s, std::vector<double>& stiffness) {
  stiffness.assign(L.n, 0.0);
  for (int p = 0; p < L.n; ++p) stiffness[p] = (1e9 + 4.0 / 3.0 * 5e8) * kerf::mat3::trace(s.kinv.data() + 9 * p) / 3.0;
  cr::Stabilization hourglass, nonuniform;
  hourglass.kind = Kind::Hourglass;
  hourglass.hourglass_constant = 0.02 * 18.0 * 1e9 / M_PI;
  nonuniform.kind = Kind::NonUniform;
  nonuniform.stiffness = stiffness.data();
  return {hourglass, nonuniform};
}

TEST(Correspondence, StabilizationVanishesOnEveryAffineDeformation) {
  // The patch test of every option: a finite affine deformation (stretch, shear and a rotation of
  // 30 degrees) gives exactly no stabilization force at any point, surface points included.
  Lattice L;
  const double c = std::cos(M_PI / 6), sn = std::sin(M_PI / 6);
  const double Rz[9] = {c, -sn, 0, sn, c, 0, 0, 0, 1}, U[9] = {1.05, 0.03, 0, 0.03, 0.97, 0.01, 0, 0.01, 1.02};
  double G[9];
  kerf::mat3::mul(Rz, U, G);
  const double shift[3] = {0.5, -0.1, 0.2};
  const auto y = L.deformed(G, shift);
  State s = kinematics(L, y);
  std::vector<double> stiffness;
  for (const auto& stab : stabilizations(L, s, stiffness)) {
    force(L, y, s, stab);  // A = 0: only the stabilization acts
    for (double v : s.fs) ASSERT_NEAR(v, 0.0, 1e-3) << "stabilization kind " << static_cast<int>(stab.kind);
  }
}

TEST(Correspondence, StabilizationsResistTheZeroEnergyMode) {
  // The centre moved alone, by 1e-3 along x: its own F does not see it (its neighbors did not
  // move), so only the stabilization can push it back, and must (against the displacement).
  Lattice L;
  const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, zero[3] = {0, 0, 0};
  auto y = L.deformed(I, zero);
  y[3 * kCentre] += 1e-3;
  State s = kinematics(L, y);
  std::vector<double> stiffness;
  for (const auto& stab : stabilizations(L, s, stiffness)) {
    force(L, y, s, stab);
    EXPECT_LT(s.f[3 * kCentre], 0.0);
    EXPECT_LT(std::fabs(s.f[3 * kCentre + 1]), 1e-2 * std::fabs(s.f[3 * kCentre]));  // mostly along the displacement
  }
}

TEST(Correspondence, NonUniformForceIsTheDerivativeOfItsEnergy) {
  // W = sum_i V_i (G_i / 2) sum_j omega |Y - F_i xi|^2 V_j, with F_i from the same positions: the
  // force density on each point must be -dW/dy / V (central differences), to 1e-6.
  Lattice L;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-0.02, 0.02);
  const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, zero[3] = {0, 0, 0};
  auto y = L.deformed(I, zero);
  for (double& v : y) v += noise(rng);
  State s0 = kinematics(L, y);
  std::vector<double> stiffness(L.n);
  for (int p = 0; p < L.n; ++p) stiffness[p] = 2.0 + 0.01 * p;  // any fixed G_i
  cr::Stabilization stab;
  stab.kind = Kind::NonUniform;
  stab.stiffness = stiffness.data();
  auto energy = [&](const std::vector<double>& pos) {
    State s = kinematics(L, pos);
    double W = 0;
    for (int i = 0; i < L.n; ++i)
      for (int b = L.offsets[i]; b < L.offsets[i + 1]; ++b) {
        const int j = L.neighbors[b];
        double xi[3], Fxi[3], z2 = 0;
        for (int r = 0; r < 3; ++r) xi[r] = L.x[3 * j + r] - L.x[3 * i + r];
        kerf::mat3::apply(s.F.data() + 9 * i, xi, Fxi);
        for (int r = 0; r < 3; ++r) z2 += std::pow(pos[3 * j + r] - pos[3 * i + r] - Fxi[r], 2);
        W += L.volume[i] * 0.5 * stiffness[i] * z2 * L.volume[j];
      }
    return W;
  };
  force(L, y, s0, stab);
  for (int p : {0, 57, kCentre, 300}) {
    for (int r = 0; r < 3; ++r) {
      auto yp = y, ym = y;
      const double h = 1e-6;
      yp[3 * p + r] += h, ym[3 * p + r] -= h;
      const double dW = (energy(yp) - energy(ym)) / (2 * h);
      EXPECT_NEAR(s0.f[3 * p + r] * L.volume[p], -dW, 1e-6 * std::fabs(dW) + 1e-9) << "point " << p << " dof " << r;
    }
  }
}

TEST(Correspondence, RigidRotationGivesNoStrainRate) {
  // Spinning at a constant rate w about z: L = W, D = 0. Over 100 steps the rotation update
  // must follow R(t) = Rz(w t) and leave V = I, with a zero unrotated rate of deformation.
  const double w = 2.0, dt = 1e-3;
  double V[9], R[9], Vn[9], Rn[9], d[9];
  kerf::mat3::identity(V);
  kerf::mat3::identity(R);
  for (int step = 1; step <= 100; ++step) {
    const double t = step * dt, c = std::cos(w * t), sn = std::sin(w * t);
    const double F[9] = {c, -sn, 0, sn, c, 0, 0, 0, 1};
    const double Fdot[9] = {-w * sn, -w * c, 0, w * c, -w * sn, 0, 0, 0, 0};
    std::copy(V, V + 9, Vn), std::copy(R, R + 9, Rn);
    ASSERT_TRUE(cr::rotation_update(F, Fdot, Vn, Rn, dt, V, R, d));
    for (int k = 0; k < 9; ++k) {
      ASSERT_NEAR(d[k], 0.0, 1e-12);
      ASSERT_NEAR(V[k], k % 4 == 0 ? 1.0 : 0.0, 1e-12);
      ASSERT_NEAR(R[k], F[k], 1e-12) << "step " << step;
    }
  }
}

// `Rotation Increment` = Peridigm reproduces Peridigm's update, whose Rodrigues term of second
// order has the opposite sign: under a steady spin each Q is a rotation scaled by 1 + (w dt)^2 in
// the spin plane, so after n steps R^T R - I = 2 n (w dt)^2 there, where Rodrigues' R stays
// orthogonal to round-off (RigidRotationGivesNoStrainRate).
TEST(Correspondence, PeridigmsRotationIncrementDriftsFromARotation) {
  const double w = 2.0, dt = 1e-3;
  const int steps = 100;
  double V[9], R[9], Vn[9], Rn[9], d[9];
  kerf::mat3::identity(V);
  kerf::mat3::identity(R);
  for (int step = 1; step <= steps; ++step) {
    const double t = step * dt, c = std::cos(w * t), sn = std::sin(w * t);
    const double F[9] = {c, -sn, 0, sn, c, 0, 0, 0, 1};
    const double Fdot[9] = {-w * sn, -w * c, 0, w * c, -w * sn, 0, 0, 0, 0};
    std::copy(V, V + 9, Vn), std::copy(R, R + 9, Rn);
    ASSERT_TRUE(cr::rotation_update(F, Fdot, Vn, Rn, dt, V, R, d, cr::RotationIncrement::Peridigm));
  }
  double RtR[9];
  kerf::mat3::mul_at(R, R, RtR);
  const double drift = 2.0 * steps * (w * dt) * (w * dt);  // 8e-4
  EXPECT_NEAR(RtR[0] - 1.0, drift, 0.02 * drift);
  EXPECT_NEAR(RtR[4] - 1.0, drift, 0.02 * drift);
  EXPECT_NEAR(RtR[8], 1.0, 1e-14);  // the spin axis is untouched
}

TEST(Correspondence, StretchUnderRotationIsMeasuredUnrotated) {
  // F = Rz(a(t)) diag(1 + e(t), 1, 1): the unrotated rate of deformation is the stretch rate
  // edot / (1 + e) along x alone, whatever the rotation (objectivity of the update).
  const double dt = 1e-4, a_rate = 3.0, e_rate = 0.5;
  double V[9], R[9], Vn[9], Rn[9], d[9];
  kerf::mat3::identity(V);
  kerf::mat3::identity(R);
  for (int step = 1; step <= 200; ++step) {
    const double t = step * dt, a = a_rate * t, e = e_rate * t, c = std::cos(a), sn = std::sin(a);
    const double F[9] = {c * (1 + e), -sn, 0, sn * (1 + e), c, 0, 0, 0, 1};
    const double Fdot[9] = {-a_rate * sn * (1 + e) + c * e_rate, -a_rate * c, 0, a_rate * c * (1 + e) + sn * e_rate,
                            -a_rate * sn, 0, 0, 0, 0};
    std::copy(V, V + 9, Vn), std::copy(R, R + 9, Rn);
    ASSERT_TRUE(cr::rotation_update(F, Fdot, Vn, Rn, dt, V, R, d));
    // The incremental update takes the spin from V at the start of the step: a shear leak of
    // order dt^2 per step (5e-10 of the stretch rate after 75 steps here), nothing more.
    EXPECT_NEAR(d[0], e_rate / (1 + e), 1e-8 * e_rate);
    for (int k = 1; k < 9; ++k) EXPECT_NEAR(d[k], 0.0, 1e-8 * e_rate) << "step " << step << " component " << k;
  }
}

TEST(Correspondence, RadialReturnFollowsTheAnalyticStressStrainCurve) {
  // Uniaxial strain eps along x (proportional loading, so radial return is exact): the deviatoric
  // strain has equivalent value 2/3 eps. Elastic: q = 2 mu eps until q = Y. Then, with linear
  // hardening, q = Y + H eqps and q = 3 mu (2/3 eps - eqps), so eqps = (2 mu eps - Y) / (3 mu + H);
  // the mean stress stays K eps (plastic flow is isochoric).
  const double K = 160e9, mu = 80e9, Y = 400e6, H = 2e9, rate = 1.0, dt = 1e-5;
  double sigma[9] = {0}, next[9];
  double eqps = 0, eqps_next = 0;
  const double d[9] = {rate, 0, 0, 0, 0, 0, 0, 0, 0};
  int plastic_steps = 0;
  for (int step = 1; step <= 2000; ++step) {
    const double q = cr::j2_update(d, dt, K, mu, Y, H, sigma, next, eqps, &eqps_next);
    std::copy(next, next + 9, sigma);
    eqps = eqps_next;
    const double eps = rate * dt * step;
    EXPECT_NEAR(sigma[0] + sigma[4] + sigma[8], 3 * K * eps, 1e-9 * K * eps);
    if (2 * mu * eps < 0.999 * Y) {
      EXPECT_NEAR(q, 2 * mu * eps, 1e-6 * Y);
      EXPECT_EQ(eqps, 0.0);
    } else if (2 * mu * eps > 1.01 * Y) {  // past the step that crosses the yield point
      ++plastic_steps;
      // Peridigm's algorithm places the surface with an estimate of the plastic multiplier and
      // then measures eqps by a projection: both within 0.3% of the exact answer here.
      EXPECT_NEAR(eqps, (2 * mu * eps - Y) / (3 * mu + H), 3e-3 * eqps + 1e-7) << "step " << step;
      EXPECT_NEAR(q, Y + H * eqps, 1e-3 * Y) << "step " << step;
    }
  }
  EXPECT_GT(plastic_steps, 1000);
  EXPECT_GT(eqps, 0.005);
}

TEST(Correspondence, JohnsonCookReturnMatchesTheAnalyticCurve) {
  // Isothermal, rate-independent (C = 0), uniaxial strain eps: on the surface q = A + B eqps^n and
  // q = 3 mu (2/3 eps - eqps). The exact eqps is found here by bisection; the update must agree.
  cr::JohnsonCook jc;
  jc.A = 792e6, jc.B = 510e6, jc.n = 0.26, jc.C = 0.0, jc.m = 1.03, jc.T0 = 293, jc.Tm = 1793;
  const double K = 160e9, mu = 80e9, rate = 10.0, dt = 1e-5;
  double sigma[9] = {0}, next[9];
  double eqps = 0, eqps_next = 0, dg = 0;
  const double d[9] = {rate, 0, 0, 0, 0, 0, 0, 0, 0};
  for (int step = 1; step <= 1000; ++step) {
    const double q = cr::johnson_cook_update(d, dt, K, mu, jc, jc.T0, sigma, next, eqps, &eqps_next, &dg);
    std::copy(next, next + 9, sigma);
    eqps = eqps_next;
    const double eps = rate * dt * step;
    double lo = 0, hi = 2.0 / 3.0 * eps;  // exact eqps: 3 mu (2/3 eps - e) = A + B e^n
    for (int it = 0; it < 200; ++it) {
      const double e = 0.5 * (lo + hi);
      (3 * mu * (2.0 / 3.0 * eps - e) > jc.hardening(e) ? lo : hi) = e;
    }
    const double exact = 2 * mu * eps <= jc.A ? 0.0 : 0.5 * (lo + hi);
    ASSERT_NEAR(eqps, exact, 1e-9 * eps + 1e-12) << "step " << step;
    ASSERT_NEAR(q, exact > 0 ? jc.hardening(exact) : 2 * mu * eps, 1e-6 * jc.A) << "step " << step;
  }
  EXPECT_GT(eqps, 0.05);
}

TEST(Correspondence, JohnsonCookRateAndTemperatureTerms) {
  cr::JohnsonCook jc;
  jc.A = 806e6, jc.B = 614e6, jc.n = 0.168, jc.C = 0.0089, jc.m = 1.1, jc.T0 = 20, jc.Tm = 1540;
  const double K = 172e9, mu = 79.6e9, dt = 1e-8;
  // A large shear strain increment from a stress-free state: the returned von Mises stress is the
  // flow stress at the plastic increment and rate it found (the consistency condition), to 1e-9.
  const double d[9] = {0, 2e6, 0, 2e6, 0, 0, 0, 0, 0};  // 2e-2 shear strain in one step
  const double zero[9] = {0};
  double next[9], eqps = 0, dg = 0;
  for (double T : {20.0, 500.0, 1200.0}) {
    const double q = cr::johnson_cook_update(d, dt, K, mu, jc, T, zero, next, 0.01, &eqps, &dg);
    ASSERT_GT(dg, 0.0);
    EXPECT_NEAR(q, jc.flow_stress(0.01 + dg, dg / dt, T), 1e-9 * q) << "T = " << T;
    EXPECT_GT(jc.rate_factor(dg / dt), 1.05);  // ~1e6/s: the rate term matters
    EXPECT_NEAR(eqps, 0.01 + dg, 1e-15);
  }
  // At the melting temperature the point has no deviatoric strength left.
  const double q = cr::johnson_cook_update(d, dt, K, mu, jc, jc.Tm, zero, next, 0.01, &eqps, &dg);
  EXPECT_NEAR(q, 0.0, 1e-6 * jc.A);
  EXPECT_NEAR(next[1], 0.0, 1e-6 * jc.A);
}
