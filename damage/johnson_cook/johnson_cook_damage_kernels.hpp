#pragma once
// Johnson-Cook ductile failure (Johnson & Cook 1985): the failure strain
//   eps_f = [D1 + D2 exp(D3 sigma*)] [1 + D4 ln(rate*)] [1 + D5 T*],
// sigma* = mean stress / von Mises stress (triaxiality), rate* = eqps rate / reference rate (its
// logarithm counted above 1 only), T* the homologous temperature; damage D = sum d_eqps / eps_f.
#include "core/mat3.hpp"

#include <algorithm>
#include <cmath>

namespace kerf::johnson_cook_damage {

struct Parameters {
  double D1 = 0, D2 = 0, D3 = 0, D4 = 0, D5 = 0;
  double reference_rate = 1.0, T0 = 0.0, Tm = 1.0;
};

inline double failure_strain(const Parameters& p, double triaxiality, double rate, double T) {
  const double r = rate / p.reference_rate;
  const double t = std::clamp((T - p.T0) / (p.Tm - p.T0), 0.0, 1.0);
  const double eps_f = (p.D1 + p.D2 * std::exp(p.D3 * triaxiality)) * (1.0 + (r > 1.0 ? p.D4 * std::log(r) : 0.0)) *
                       (1.0 + p.D5 * t);
  // A non-positive failure strain (possible for fitted constants far outside their range) means
  // the point fails at once; keep it positive so the damage increment stays finite.
  return std::max(eps_f, 1e-12);
}

// Von Mises stress of a Cauchy stress (9 values, row-major).
inline double von_mises(const double* sigma) {
  double s[9];
  mat3::deviator(sigma, s);
  return std::sqrt(1.5 * mat3::contract(s, s));
}

// Triaxiality of a Cauchy stress whose von Mises stress is q: (tr sigma / 3) / q; 0 when the
// deviator vanishes.
inline double triaxiality(const double* sigma, double q) { return q > 0.0 ? mat3::trace(sigma) / 3.0 / q : 0.0; }
inline double triaxiality(const double* sigma) { return triaxiality(sigma, von_mises(sigma)); }

// One point's damage after a plastic strain increment d_eqps, with a fracture-energy damage
// evolution (Hillerborg, Modeer & Petersson 1976; Abaqus's "ductile damage, displacement type,
// linear"): the Johnson-Cook criterion only *initiates* damage, at `initiation` = sum d_eqps /
// eps_f = 1. From there the equivalent plastic displacement u_p = L sum d_eqps (L the point's
// characteristic length) drives D = u_p / u_f, u_f = 2 G_f / sigma_0, sigma_0 the von Mises
// stress at initiation: a stress falling linearly as (1 - D) sigma_0 over u_f dissipates exactly
// G_f per unit area of the band, so the energy a crack takes does not shrink with the spacing (an
// instant or strain-only failure dissipates an energy proportional to the band width, which goes
// to zero as the spacing is refined). The part of an increment that crosses initiation counts
// towards u_p. Returns the new D (not capped).
inline double evolve_damage(double d_eqps, double eps_f, double stress, double length, double fracture_energy,
                            double& initiation, double& initiation_stress, double D) {
  const double before = initiation;
  initiation += d_eqps / eps_f;
  double beyond = d_eqps;  // the part of the increment after initiation
  if (before < 1.0) {
    const double needed = (1.0 - before) * eps_f;
    if (d_eqps <= needed) return D;
    beyond = d_eqps - needed;
    initiation_stress = stress;
  }
  // A point that initiates with no stress (it should not happen: it is yielding) fails at once.
  if (!(initiation_stress > 0.0)) return 1.0e300;
  return D + length * beyond * initiation_stress / (2.0 * fracture_energy);
}

}  // namespace kerf::johnson_cook_damage
