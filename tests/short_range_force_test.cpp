// The Short Range Force contact kernel (contact/short_range_force/short_range_force_kernels.hpp)
// against hand computation, its momentum balance, the restitution of a two-point collision
// against the linear spring-dashpot's closed form (Schwager & Poschel 2008), and the Stick Slip
// friction against the velocity law under a tangential load held below and above mu N.
#include "contact/short_range_force/short_range_force_kernels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace {

// Two points, each the other's only contact partner, never bonded (reach = +infinity).
struct Pair {
  std::vector<double> y{0, 0, 0, 0, 0, 0}, v{0, 0, 0, 0, 0, 0};
  std::vector<double> volume{1e-6, 2e-6}, horizon{3e-3, 4e-3}, density{7800, 2600};
  std::vector<int> offsets{0, 1, 2}, partners{1, 0};
  std::vector<double> reach{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  std::vector<double> slip{0, 0, 0, 0, 0, 0};  // Stick Slip's pair state (3 per listed pair)
  // dt > 0 with stick_slip: Stick Slip, advancing `slip` by one step; otherwise the velocity law
  std::vector<double> force(double radius, double k, double mu, double zeta, double dt = 0.0,
                            bool stick_slip = false) {
    std::vector<double> f(6, 0.0);
    kerf::short_range_force::add_force(2, offsets.data(), partners.data(), reach.data(), y.data(), v.data(),
                                       volume.data(), horizon.data(), density.data(), radius, k, mu, zeta, dt,
                                       stick_slip ? slip.data() : nullptr, f.data());
    return f;
  }
  // the pair's spring: the force on either point is k_pair (R - d)
  double k_pair(double k) const {
    const double c = 9.0 * k / M_PI;
    return (c / std::pow(horizon[0], 5) + c / std::pow(horizon[1], 5)) * volume[0] * volume[1];
  }
  double reduced_mass() const {
    const double m0 = density[0] * volume[0], m1 = density[1] * volume[1];
    return m0 * m1 / (m0 + m1);
  }
};

constexpr double kRadius = 1e-3, kSpring = 1e11;

TEST(ShortRangeForce, UndampedForceIsPeridigmsByHand) {
  Pair p;
  p.y = {0, 0, 0, 0.8e-3, 0, 0};
  p.v = {3, 1, 0, -2, -1, 0};  // closing at 5 m/s, sliding at 2 m/s along y
  const auto f = p.force(kRadius, kSpring, 0.0, 0.0);
  const double spring = p.k_pair(kSpring) * 0.2e-3;  // N on each point
  EXPECT_NEAR(f[0] * p.volume[0], -spring, 1e-12 * spring);
  EXPECT_NEAR(f[3] * p.volume[1], spring, 1e-12 * spring);
  EXPECT_EQ(f[1], 0.0);
  // friction mu * normal against the relative tangential velocity (+2 m/s of 0 relative to 1 along y)
  const auto g = p.force(kRadius, kSpring, 0.3, 0.0);
  EXPECT_NEAR(g[1] * p.volume[0], -0.3 * spring, 1e-12 * spring);
  EXPECT_NEAR(g[4] * p.volume[1], 0.3 * spring, 1e-12 * spring);
}

TEST(ShortRangeForce, DashpotAddsTwoZetaRootKmTimesTheClosingRateAndBalances) {
  Pair p;
  p.y = {0, 0, 0, 0.6e-3, 0.3e-3, 0};
  p.v = {4, 0, 1, -1, 2, 0};
  const double zeta = 0.4, mu = 0.5;
  const double d = std::hypot(0.6e-3, 0.3e-3);
  const double n[3] = {0.6e-3 / d, 0.3e-3 / d, 0};
  const double closing = (p.v[0] - p.v[3]) * n[0] + (p.v[1] - p.v[4]) * n[1] + (p.v[2] - p.v[5]) * n[2];
  ASSERT_GT(closing, 0);
  const double k = p.k_pair(kSpring);
  const double normal = k * (kRadius - d) + 2 * zeta * std::sqrt(k * p.reduced_mass()) * closing;  // N
  const auto f = p.force(kRadius, kSpring, 0.0, zeta);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(f[c] * p.volume[0], -normal * n[c], 1e-12 * normal);
    EXPECT_NEAR(f[3 + c] * p.volume[1], normal * n[c], 1e-12 * normal);
  }
  // with friction the pair's forces still cancel: momentum is conserved
  const auto g = p.force(kRadius, kSpring, mu, zeta);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(g[c] * p.volume[0] + g[3 + c] * p.volume[1], 0.0, 1e-12 * normal);
  double tangential = 0;
  for (int c = 0; c < 3; ++c) {
    const double t = g[c] * p.volume[0] + normal * n[c];  // what the friction adds on point 0
    tangential += t * t;
  }
  EXPECT_NEAR(std::sqrt(tangential), mu * normal, 1e-9 * normal);
}

TEST(ShortRangeForce, DampedContactNeverPulls) {
  Pair p;
  p.y = {0, 0, 0, 0.9999e-3, 0, 0};  // barely overlapping
  p.v = {-50, 0, 0, 50, 0, 0};     // separating fast: spring + dashpot < 0
  const auto f = p.force(kRadius, kSpring, 0.5, 0.5);
  for (double c : f) EXPECT_EQ(c, 0.0);
  // undamped, the same pair still repels
  EXPECT_LT(p.force(kRadius, kSpring, 0.0, 0.0)[0], 0.0);
}

// The restitution coefficient of a pair that collides head on, integrated by the leapfrog of the
// Verlet solver (the force sees the half-step velocity) at a step of 1/4000 of the contact period.
double restitution(double zeta) {
  Pair p;
  const double v0 = 2.0;  // closing speed
  const double m0 = p.density[0] * p.volume[0], m1 = p.density[1] * p.volume[1];
  p.y = {0, 0, 0, kRadius * 1.001, 0, 0};
  p.v = {v0 * m1 / (m0 + m1), 0, 0, -v0 * m0 / (m0 + m1), 0, 0};  // centre of mass at rest
  const double w0 = std::sqrt(p.k_pair(kSpring) / p.reduced_mass());
  const double dt = 2 * M_PI / w0 / 4000;
  for (int step = 0; step < 40000; ++step) {
    const auto f = p.force(kRadius, kSpring, 0.0, zeta);
    for (int c = 0; c < 3; ++c) {
      p.v[c] += dt * f[c] / p.density[0];
      p.v[3 + c] += dt * f[3 + c] / p.density[1];
      p.y[c] += dt * p.v[c];
      p.y[3 + c] += dt * p.v[3 + c];
    }
    if (p.y[3] - p.y[0] > kRadius * 1.001) break;  // apart again
  }
  return (p.v[3] - p.v[0]) / v0;
}

TEST(ShortRangeForce, RestitutionMatchesTheLinearSpringDashpot) {
  EXPECT_NEAR(restitution(0.0), 1.0, 1e-3);
  for (double zeta : {0.1, 0.3, 0.5}) {
    // Schwager & Poschel (2008), eq. 10: the contact ends when the force (not the overlap) is zero
    const double b = zeta, w = std::sqrt(1 - zeta * zeta);  // in units of w0
    const double expected = std::exp(-(b / w) * (M_PI - std::atan(2 * b * w / (w * w - b * b))));
    EXPECT_NEAR(restitution(zeta), expected, 2e-3) << "zeta " << zeta;
  }
  // without the "never pulls" rule the pair would rebound at exp(-pi zeta / sqrt(1 - zeta^2)):
  // 0.19 at zeta 0.5, against 0.29 with it
  EXPECT_GT(restitution(0.5), std::exp(-M_PI * 0.5 / std::sqrt(0.75)) + 0.05);
}

// Point 0 pressed on point 1 (held fixed) and pulled along y by a constant force T, its tangential
// motion integrated by the solver's leapfrog. The pair's geometry is held (positions fixed, as on
// a flat partner): only the velocities the friction sees move. Returns point 0's displacement
// along y after each step, in elastic slips T / k_t, and the friction on it at the last step, in
// mu N.
struct Pulled {
  std::vector<double> y;
  double friction = 0;
};
Pulled pull(double load_over_mu_n, bool stick_slip, int steps) {
  Pair p;
  const double mu = 0.4;
  p.y = {0, 0, 0, 0.8e-3, 0, 0};
  const double kt = p.k_pair(kSpring) / p.volume[0];  // force density on 0 per unit slip (= the normal spring's)
  const double normal = kt * 0.2e-3;                   // force density
  const double load = load_over_mu_n * mu * normal;
  const double dt = 0.1 * std::sqrt(p.density[0] / kt);  // a tenth of 1/w: well inside the stable step
  Pulled out;
  double u = 0;
  for (int step = 0; step < steps; ++step) {
    const auto f = p.force(kRadius, kSpring, mu, 0.0, dt, stick_slip);
    EXPECT_NEAR(f[0], -normal, 1e-9 * normal);
    EXPECT_NEAR(f[3] * p.volume[1], -f[0] * p.volume[0], 1e-9 * normal * p.volume[0]);  // the pair balances
    EXPECT_NEAR(f[4] * p.volume[1], -f[1] * p.volume[0], 1e-9 * normal * p.volume[0]);
    out.friction = f[1] / (mu * normal);
    p.v[1] += dt * (load + f[1]) / p.density[0];
    u += dt * p.v[1];
    out.y.push_back(u / (load / kt));
  }
  return out;
}

TEST(ShortRangeForce, StickSlipHoldsALoadBelowMuNThatTheVelocityLawLetsCreep) {
  // T = 0.4 mu N for 4000 steps (64 periods of the tangential spring)
  const Pulled stick = pull(0.4, true, 4000), creep = pull(0.4, false, 4000);
  // Stuck: the point oscillates on the tangential spring about the elastic slip T / k_t, between
  // 0 and 2 (undamped; the spring's force peaks at 0.8 mu N), never beyond: the leapfrog's orbit
  // reaches 2 / sqrt(1 - (w dt / 2)^2), w dt = 0.1 here.
  double top = 0, mean = 0;
  for (double y : stick.y) top = std::max(top, y), mean += y / stick.y.size();
  EXPECT_LT(top, 2.0 / std::sqrt(1.0 - 0.05 * 0.05) + 1e-9);
  EXPECT_GT(top, 1.99);
  EXPECT_NEAR(mean, 1.0, 0.02);
  // The velocity law flips the friction's sign about every step: the point drifts on without end
  // (docs/behaviour.md, Contact): at about T dt / m, tens of elastic slips by the end, and still
  // moving.
  EXPECT_GT(creep.y.back(), 10.0);
  EXPECT_GT(creep.y.back() - creep.y[creep.y.size() / 2], 0.4 * creep.y.back());
}

TEST(ShortRangeForce, StickSlipSlidesWithMuNAboveIt) {
  // T = 2 mu N: after the elastic slip mu N / k_t the spring is at its bound and the friction is
  // mu N against the slip, as the velocity law's
  const Pulled slide = pull(2.0, true, 400);
  EXPECT_NEAR(slide.friction, -1.0, 1e-12);
  EXPECT_GT(slide.y.back(), 50.0);
}

TEST(ShortRangeForce, StickSlipForgetsTheSlipOutOfContactAndKeepsItInAStaticEvaluation) {
  Pair p;
  p.y = {0, 0, 0, 0.8e-3, 0, 0};
  p.v = {0, 1, 0, 0, -1, 0};
  p.force(kRadius, kSpring, 0.5, 0.0, 1e-9, true);
  EXPECT_DOUBLE_EQ(p.slip[1], 2e-9);  // i's slip relative to j: (v_0 - v_1) dt
  EXPECT_EQ(p.slip[4], -p.slip[1]);   // j's is its opposite, bit for bit
  const std::vector<double> kept = p.slip;
  const auto f = p.force(kRadius, kSpring, 0.5, 0.0, 0.0, true);  // static: the velocity law, slip untouched
  EXPECT_EQ(p.slip, kept);
  Pair q = p;
  EXPECT_EQ(f, q.force(kRadius, kSpring, 0.5, 0.0));
  p.y[3] = 1.2e-3;  // apart
  p.force(kRadius, kSpring, 0.5, 0.0, 1e-9, true);
  for (double g : p.slip) EXPECT_EQ(g, 0.0);
}

}  // namespace
