#pragma once
// Peridigm's short-range force contact (Peridigm_ShortRangeForceContactModel): two points closer
// than the contact radius R repel along the line between them like a bond of the PMB micromodulus
// under compression, c = 18 k / (pi delta^4) (Silling & Askari 2005), with Coulomb friction against
// their relative tangential velocity. Peridigm evaluates each pair from both points with half
// the constant (9 k / (pi delta^4)) and that point's horizon; the sum, applied here from the side
// of each point, is
//   f_i = -(c_i + c_j) (R - d) V_j n  -  mu (c_i + c_j) (R - d) V_j w_i / |w_i|,
//   c_p = 9 k / (pi delta_p^5),  n = (y_j - y_i) / d,  d = |y_j - y_i|,
//   w_i = (v_i - (v_i.n) n - v_j + (v_j.n) n) / 2   (tangential velocity relative to the pair's mean).
// A pair whose bond broke touches only once closer than its reference distance |xi| (the radius
// is min(R, |xi|)): at the break the points are farther apart than that, so breaking a bond never
// kicks its points apart (Peridigm keeps such pairs out of contact altogether).
// (Current Peridigm sources write 3.1415 for pi; its gold files were made with pi itself: the
// bounce in Contact_2x1x1 matches pi and is off by the 3e-5 of 3.1415.)
// Damping Ratio zeta (Kerf's, not Peridigm's; 0 gives Peridigm's force): a dashpot along n beside
// each pair's spring, the linear spring-dashpot of discrete-element codes (Cundall & Strack 1979).
// The pair's spring is k = (c_i + c_j) V_i V_j (the force on i is k (R - d)), its reduced mass
// m = m_i m_j / (m_i + m_j) with m_p = rho_p V_p, and the dashpot 2 zeta sqrt(k m) acts on the
// closing rate (v_i - v_j).n. The normal force never pulls (spring + dashpot >= 0), so an
// isolated two-point collision rebounds with the restitution coefficient of Schwager & Poschel
// (2008, Granular Matter 10, eq. 10): e = exp(-(b/w) (pi - atan(2 b w / (w^2 - b^2)))), with
// b = zeta w0, w = w0 sqrt(1 - zeta^2), w0 = sqrt(k/m) (zeta < 1/sqrt 2). The friction is
// mu times that normal force. Why: without it every pair bounces elastically, so points freed by
// broken bonds rattle among their neighbours for ever, as real fragments do not (docs/behaviour.md,
// Contact, with the rattle measured in the LCM scene).
// Friction Model "Stick Slip" (Kerf's; Peridigm's is the velocity law above): Cundall & Strack's
// (1979) tangential spring with a Coulomb bound. Each listed pair keeps i's elastic slip g
// relative to j (3 doubles of pair state), kept on the current tangent plane and advanced by
// g += w dt with w = (v_i - v_j) - ((v_i - v_j).n) n; the friction on i is -k_t g while
// k_t |g| <= mu N (stick), and mu N along -g once it would exceed that, g shrunk to the bound
// (slip). k_t = (c_i + c_j) V_j, the normal spring's, as the tools' penalty friction takes its
// normal stiffness. A pair that leaves contact forgets its slip. Why: under the velocity law a
// pair loaded tangentially below mu N never sticks; in an explicit step it creeps at about the
// load's acceleration times the step (docs/behaviour.md, Contact), a rate-dependent drag; the
// spring holds such a load at rest. Both sides of a pair compute -w and -g exactly, so the pair's
// forces stay equal and opposite on any partition. Without a step (dt = 0, a static evaluation)
// the law is the velocity law and the slips are left as they are.
#include <cmath>

namespace kerf::short_range_force {

inline void add_force(int num_owned, const int* offsets, const int* partners, const double* reach, const double* y,
                      const double* v, const double* volume, const double* horizon, const double* density,
                      double contact_radius, double spring_constant, double friction, double damping_ratio,
                      double dt, double* pair_slip, double* f) {
  const double half_c = 9.0 * spring_constant / M_PI;
  double* const slip = dt > 0.0 ? pair_slip : nullptr;  // Stick Slip's elastic slips (3 per pair), or none
  for (int i = 0; i < num_owned; ++i) {
    const double yi0 = y[3 * i], yi1 = y[3 * i + 1], yi2 = y[3 * i + 2];
    const double hi = horizon[i];
    const double ci = half_c / (hi * hi * hi * hi * hi);
    const double* vi = v + 3 * i;
    const double mi = density[i] * volume[i];
    double f0 = 0, f1 = 0, f2 = 0;
    for (int k = offsets[i]; k < offsets[i + 1]; ++k) {
      const int j = partners[k];
      const double e0 = y[3 * j] - yi0, e1 = y[3 * j + 1] - yi1, e2 = y[3 * j + 2] - yi2;
      const double d = std::sqrt(e0 * e0 + e1 * e1 + e2 * e2);
      const double radius = reach[k] < contact_radius ? reach[k] : contact_radius;
      if (!(d < radius)) {
        if (slip) slip[3 * k] = slip[3 * k + 1] = slip[3 * k + 2] = 0.0;  // out of contact: the slip is forgotten
        continue;
      }
      const double hj = horizon[j];
      const double cj = half_c / (hj * hj * hj * hj * hj);
      double normal = (ci + cj) * (radius - d) * volume[j];  // force density magnitude
      const double n0 = e0 / d, n1 = e1 / d, n2 = e2 / d;
      const double* vj = v + 3 * j;
      if (damping_ratio > 0.0) {
        const double closing = (vi[0] - vj[0]) * n0 + (vi[1] - vj[1]) * n1 + (vi[2] - vj[2]) * n2;
        const double mj = density[j] * volume[j];
        // dashpot force density on i: 2 zeta sqrt(k m) closing / V_i, with k / V_i = (c_i + c_j) V_j
        const double k_per_vi = (ci + cj) * volume[j];
        normal += 2.0 * damping_ratio * std::sqrt(k_per_vi * mi * mj / ((mi + mj) * volume[i])) * closing;
        if (!(normal > 0.0)) {
          if (slip) slip[3 * k] = slip[3 * k + 1] = slip[3 * k + 2] = 0.0;
          continue;
        }
      }
      f0 -= normal * n0;
      f1 -= normal * n1;
      f2 -= normal * n2;
      if (friction == 0.0) continue;
      if (slip) {  // Stick Slip (header)
        const double r0 = vi[0] - vj[0], r1 = vi[1] - vj[1], r2 = vi[2] - vj[2];
        const double rn = r0 * n0 + r1 * n1 + r2 * n2;
        double* g = slip + 3 * k;
        const double gn = g[0] * n0 + g[1] * n1 + g[2] * n2;
        double g0 = g[0] - gn * n0 + (r0 - rn * n0) * dt;
        double g1 = g[1] - gn * n1 + (r1 - rn * n1) * dt;
        double g2 = g[2] - gn * n2 + (r2 - rn * n2) * dt;
        const double kt = (ci + cj) * volume[j];  // force density per unit slip
        const double bound = friction * normal, trial = kt * std::sqrt(g0 * g0 + g1 * g1 + g2 * g2);
        if (trial > bound) {
          const double shrink = bound / trial;
          g0 *= shrink, g1 *= shrink, g2 *= shrink;
        }
        g[0] = g0, g[1] = g1, g[2] = g2;
        f0 -= kt * g0;
        f1 -= kt * g1;
        f2 -= kt * g2;
        continue;
      }
      const double vin = vi[0] * n0 + vi[1] * n1 + vi[2] * n2, vjn = vj[0] * n0 + vj[1] * n1 + vj[2] * n2;
      const double w0 = 0.5 * ((vi[0] - vin * n0) - (vj[0] - vjn * n0));
      const double w1 = 0.5 * ((vi[1] - vin * n1) - (vj[1] - vjn * n1));
      const double w2 = 0.5 * ((vi[2] - vin * n2) - (vj[2] - vjn * n2));
      const double w = std::sqrt(w0 * w0 + w1 * w1 + w2 * w2);
      if (w == 0.0) continue;
      const double s = friction * normal / w;
      f0 -= s * w0;
      f1 -= s * w1;
      f2 -= s * w2;
    }
    f[3 * i] += f0;
    f[3 * i + 1] += f1;
    f[3 * i + 2] += f2;
  }
}

}  // namespace kerf::short_range_force
