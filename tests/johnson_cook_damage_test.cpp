// Johnson-Cook ductile damage (damage/johnson_cook/johnson_cook_damage_kernels.hpp): the failure
// strain's terms, and the fracture-energy evolution, whose point is that the energy a failing
// band dissipates per unit area is G_f whatever the characteristic length (spacing) and however
// the plastic strain is cut into increments.
#include "damage/johnson_cook/johnson_cook_damage_kernels.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

namespace jcd = kerf::johnson_cook_damage;

TEST(JohnsonCookDamage, FailureStrainTerms) {
  jcd::Parameters p;
  p.D1 = -0.09, p.D2 = 0.25, p.D3 = -0.5, p.D4 = 0.014, p.D5 = 3.87;  // Ti6Al4V (REFERENCE.md)
  p.reference_rate = 1.0, p.T0 = 300.0, p.Tm = 1836.0;
  EXPECT_NEAR(jcd::failure_strain(p, 0.0, 1.0, 300.0), 0.16, 1e-15);  // D1 + D2 at zero triaxiality
  EXPECT_NEAR(jcd::failure_strain(p, 1.0 / 3.0, 1.0, 300.0), -0.09 + 0.25 * std::exp(-0.5 / 3.0), 1e-15);
  EXPECT_NEAR(jcd::failure_strain(p, 0.0, 1e4, 300.0), 0.16 * (1.0 + 0.014 * std::log(1e4)), 1e-15);
  EXPECT_NEAR(jcd::failure_strain(p, 0.0, 0.5, 300.0), 0.16, 1e-15);  // no rate term below the reference rate
  EXPECT_NEAR(jcd::failure_strain(p, 0.0, 1.0, 1068.0), 0.16 * (1.0 + 3.87 * 0.5), 1e-15);
  EXPECT_GT(jcd::failure_strain(p, 10.0, 1.0, 300.0), 0.0);  // kept positive far outside the fit
}

TEST(JohnsonCookDamage, TriaxialityAndVonMises) {
  const double uniaxial[9] = {100, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_NEAR(jcd::von_mises(uniaxial), 100.0, 1e-12);
  EXPECT_NEAR(jcd::triaxiality(uniaxial), 1.0 / 3.0, 1e-15);
  const double shear[9] = {0, 50, 0, 50, 0, 0, 0, 0, 0};
  EXPECT_NEAR(jcd::von_mises(shear), 50.0 * std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(jcd::triaxiality(shear), 0.0, 1e-15);
  const double pressure[9] = {-7, 0, 0, 0, -7, 0, 0, 0, -7};
  EXPECT_EQ(jcd::triaxiality(pressure), 0.0);  // no deviator: 0, not a division by zero
}

// Drives a point at a constant flow stress through equal plastic increments until D = 1 and
// returns the energy dissipated after initiation per unit area of a band of width L: the sum of
// (1 - D) sigma du over the plastic displacement du = L d_eqps past the failure strain (counted
// here from eqps, independently of the model's bookkeeping), D at the middle of each increment.
double dissipated_after_initiation(double eps_f, double sigma, double L, double G_f, double d_eqps) {
  double initiation = 0.0, sigma_0 = 0.0, D = 0.0, eqps = 0.0, energy = 0.0;
  while (D < 1.0) {
    const double before = D;
    D = std::min(jcd::evolve_damage(d_eqps, eps_f, sigma, L, G_f, initiation, sigma_0, D), 1.0);
    const double du = L * (std::max(eqps + d_eqps - eps_f, 0.0) - std::max(eqps - eps_f, 0.0));
    eqps += d_eqps;
    energy += (1.0 - 0.5 * (before + D)) * sigma * du;
  }
  return energy;
}

TEST(JohnsonCookDamage, FractureEnergyIsDissipatedWhateverTheLength) {
  const double eps_f = 0.2, sigma = 1.0e9, G_f = 3.28e4;
  for (double L : {12.5e-6, 25e-6, 50e-6}) {
    const double u_f = 2.0 * G_f / sigma;  // plastic displacement to failure
    const double d_eqps = u_f / L / 1000.0;
    EXPECT_NEAR(dissipated_after_initiation(eps_f, sigma, L, G_f, d_eqps) / G_f, 1.0, 2e-3) << "L = " << L;
  }
}

TEST(JohnsonCookDamage, EvolutionDoesNotDependOnTheIncrements) {
  // One increment that crosses initiation and runs on gives the D of many small ones.
  const double eps_f = 0.2, sigma = 9.0e8, L = 25e-6, G_f = 3.28e4;
  double init_a = 0.0, s_a = 0.0;
  const double D_one = jcd::evolve_damage(0.5, eps_f, sigma, L, G_f, init_a, s_a, 0.0);
  double init_b = 0.0, s_b = 0.0, D_many = 0.0;
  for (int k = 0; k < 500; ++k) D_many = jcd::evolve_damage(0.001, eps_f, sigma, L, G_f, init_b, s_b, D_many);
  EXPECT_NEAR(D_one, L * 0.3 * sigma / (2.0 * G_f), 1e-12);
  EXPECT_NEAR(D_many, D_one, 1e-12);
  EXPECT_NEAR(init_a, 2.5, 1e-12);
  EXPECT_NEAR(init_b, 2.5, 1e-9);
  EXPECT_EQ(s_a, sigma);
  // Below initiation nothing happens to D.
  double init_c = 0.0, s_c = 0.0;
  EXPECT_EQ(jcd::evolve_damage(0.1, eps_f, sigma, L, G_f, init_c, s_c, 0.0), 0.0);
  EXPECT_NEAR(init_c, 0.5, 1e-15);
  EXPECT_EQ(s_c, 0.0);
}

}  // namespace
