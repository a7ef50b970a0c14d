#pragma once
// Johnson-Cook ductile failure (Johnson & Cook 1985): the failure strain
//   eps_f = [D1 + D2 exp(D3 sigma*)] [1 + D4 ln(rate*)] [1 + D5 T*],
// sigma* = mean stress / von Mises stress (triaxiality), rate* = eqps rate / reference rate (its
// logarithm counted above 1 only), T* the homologous temperature; damage D = sum d_eqps / eps_f.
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

// Triaxiality of a Cauchy stress (9 values, row-major): (tr sigma / 3) / von Mises; 0 when the
// deviator vanishes.
inline double triaxiality(const double* sigma) {
  const double p = (sigma[0] + sigma[4] + sigma[8]) / 3.0;
  double s2 = 0.0;
  for (int k = 0; k < 9; ++k) {
    const double s = sigma[k] - (k % 4 == 0 ? p : 0.0);
    s2 += s * s;
  }
  const double q = std::sqrt(1.5 * s2);
  return q > 0.0 ? p / q : 0.0;
}

}  // namespace kerf::johnson_cook_damage
