#pragma once
// Stress updates of the correspondence models, one point at a time, in the unrotated frame.
#include "core/mat3.hpp"

#include <algorithm>
#include <cmath>

namespace kerf::correspondence {

// Hypoelastic isotropic update: sigma_n+1 = sigma_n + 2 mu dev(d dt) + K tr(d dt) I.
inline void hypoelastic_update(const double* d, double dt, double bulk, double shear, const double* sigma_n,
                               double* sigma_np1) {
  double inc[9];
  for (int k = 0; k < 9; ++k) inc[k] = d[k] * dt;
  const double dilatation = mat3::trace(inc);
  for (int k = 0; k < 9; ++k) {
    const bool diagonal = k % 4 == 0;
    sigma_np1[k] = sigma_n[k] + 2.0 * shear * (inc[k] - (diagonal ? dilatation / 3.0 : 0.0)) + (diagonal ? bulk * dilatation : 0.0);
  }
}

inline double deviator_norm(const double* s) { return std::sqrt(mat3::contract(s, s)); }

// J2 plasticity with linear isotropic hardening (hardening modulus H, 0 for perfect plasticity),
// Peridigm's algorithm (Elastic Plastic / Isotropic Hardening Correspondence):
//   trial: sigma* = sigma_n + 2 mu dev(d_eps) + K tr(d_eps) I, von Mises q* = sqrt(3/2 s*:s*)
//   q* < yield: elastic. Otherwise a plastic multiplier estimate
//     dl = (6 mu (s*:dev d_eps)/|s*| + 3 |s_n| - sqrt(6) yield) / (2 (H + 3 mu))
//   places the hardened surface at yield + H (eqps_n + sqrt(2/3) dl); when q* exceeds it, the
//   trial deviator is scaled back onto it, and eqps grows by the plastic deviatoric strain
//   increment projected on the mean flow direction (s_n/|s_n| + s_n+1/|s_n+1|)/2 (never negative).
// Returns the von Mises stress of sigma_n+1.
inline double j2_update(const double* d, double dt, double bulk, double shear, double yield, double hardening,
                        const double* sigma_n, double* sigma_np1, double eqps_n, double* eqps_np1) {
  double inc[9], dev_inc[9];
  for (int k = 0; k < 9; ++k) inc[k] = d[k] * dt;
  mat3::deviator(inc, dev_inc);
  hypoelastic_update(d, dt, bulk, shear, sigma_n, sigma_np1);
  const double mean = mat3::trace(sigma_np1) / 3.0;
  double s[9];
  mat3::deviator(sigma_np1, s);
  const double s_norm2 = mat3::contract(s, s);
  const double trial_norm = std::max(1.0e-20, std::sqrt(s_norm2));
  const double q_trial = std::sqrt(1.5 * s_norm2);
  *eqps_np1 = eqps_n;
  if (q_trial < yield) return q_trial;
  double s_n[9];
  mat3::deviator(sigma_n, s_n);
  const double dl = (6.0 * shear * mat3::contract(s, dev_inc) / trial_norm + 3.0 * deviator_norm(s_n) - std::sqrt(6.0) * yield) /
                    (2.0 * (hardening + 3.0 * shear));
  const double surface = yield + hardening * (eqps_n + std::sqrt(2.0 / 3.0) * dl);
  if (!(q_trial > surface)) return q_trial;
  const double scale = std::sqrt(2.0 / 3.0) * surface / trial_norm;
  for (int k = 0; k < 9; ++k) s[k] *= scale;
  for (int k = 0; k < 9; ++k) sigma_np1[k] = s[k] + (k % 4 == 0 ? mean : 0.0);
  const double n_norm = std::max(1.0e-20, deviator_norm(s_n));
  double projected = 0.0;
  for (int k = 0; k < 9; ++k) {
    const double plastic = dev_inc[k] - (s[k] - s_n[k]) / (2.0 * shear);
    const double direction = 0.5 * (s[k] / trial_norm + s_n[k] / n_norm);
    projected += plastic * direction;
  }
  *eqps_np1 = eqps_n + std::max(0.0, std::sqrt(2.0 / 3.0) * projected);
  return std::sqrt(1.5 * mat3::contract(s, s));
}

// Johnson-Cook flow stress (Johnson & Cook 1983):
//   sigma_y = (A + B eqps^n) (1 + C ln(rate / rate0)) (1 - T*^m),  T* = (T - T0) / (Tm - T0),
// with the rate term counted only above the reference rate and T* clamped to [0, 1] (a molten
// point has no strength).
struct JohnsonCook {
  double A = 0, B = 0, n = 1, C = 0, reference_rate = 1, m = 1, T0 = 0, Tm = 1;
  double thermal(double T) const {
    const double t = std::clamp((T - T0) / (Tm - T0), 0.0, 1.0);
    return t <= 0.0 ? 1.0 : 1.0 - std::pow(t, m);
  }
  double hardening(double eqps) const { return A + (eqps > 0.0 ? B * std::pow(eqps, n) : 0.0); }
  double rate_factor(double rate) const { return rate > reference_rate ? 1.0 + C * std::log(rate / reference_rate) : 1.0; }
  double flow_stress(double eqps, double rate, double T) const { return hardening(eqps) * rate_factor(rate) * thermal(T); }
};

// J2 radial return with the Johnson-Cook flow stress, exact for the scalar consistency condition
//   q* - 3 mu dg = sigma_y(eqps_n + dg, dg / dt, T_n)
// (q* the trial von Mises stress): solved for the plastic strain increment dg by Newton's method
// safeguarded by bisection on [0, q*/(3 mu)], to a residual of 1e-13 q*. The temperature lags one
// step (the flow stress uses T_n); the returned plastic work heats the point afterwards. Returns
// the von Mises stress of sigma_n+1; *plastic_increment is dg.
inline double johnson_cook_update(const double* d, double dt, double bulk, double shear, const JohnsonCook& jc, double T_n,
                                  const double* sigma_n, double* sigma_np1, double eqps_n, double* eqps_np1,
                                  double* plastic_increment) {
  hypoelastic_update(d, dt, bulk, shear, sigma_n, sigma_np1);
  const double mean = mat3::trace(sigma_np1) / 3.0;
  double s[9];
  mat3::deviator(sigma_np1, s);
  const double q_trial = std::sqrt(1.5 * mat3::contract(s, s));
  *eqps_np1 = eqps_n;
  *plastic_increment = 0.0;
  const double thermal = jc.thermal(T_n);
  if (!(q_trial > jc.hardening(eqps_n) * thermal) || !(dt > 0.0)) return q_trial;
  auto residual = [&](double dg, double* slope) {
    const double e = eqps_n + dg, rate = dg / dt;
    const double h = jc.hardening(e), r = jc.rate_factor(rate);
    const double dh = (e > 0.0 && jc.B != 0.0) ? jc.B * jc.n * std::pow(e, jc.n - 1.0) : 0.0;
    const double dr = rate > jc.reference_rate ? jc.C / std::max(dg, 1e-300) : 0.0;
    *slope = -3.0 * shear - thermal * (dh * r + h * dr);
    return q_trial - 3.0 * shear * dg - h * r * thermal;
  };
  const double span = q_trial / (3.0 * shear);
  double lo = 0.0, hi = span, dg = 0.5 * span;
  for (int it = 0; it < 100; ++it) {
    double slope = 0.0;
    const double f = residual(dg, &slope);
    if (std::abs(f) <= 1e-13 * q_trial) break;
    if (f > 0.0) lo = dg;
    else hi = dg;
    double next = dg - f / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    const bool done = std::abs(next - dg) <= 1e-14 * span || hi - lo <= 1e-14 * span;
    dg = next;
    if (done) break;
  }
  const double q = q_trial - 3.0 * shear * dg;
  const double scale = q / q_trial;
  for (int k = 0; k < 9; ++k) sigma_np1[k] = s[k] * scale + (k % 4 == 0 ? mean : 0.0);
  *eqps_np1 = eqps_n + dg;
  *plastic_increment = dg;
  return q;
}

}  // namespace kerf::correspondence
