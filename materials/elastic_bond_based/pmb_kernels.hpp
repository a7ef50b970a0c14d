#pragma once
// Prototype microelastic brittle (PMB) bond-based kernels (Silling 2000; Silling & Askari 2005).
// Micromodulus c = 18 K / (pi delta^4). Each directed bond carries half the pair force, so the
// two directions together give f = c s (unit deformed bond) V_i V_j.
#include "core/simd.hpp"
#include "core/stretch_breaking.hpp"

#include <cmath>

namespace kerf::pmb {

inline double micromodulus(double bulk, double horizon) {
  const double d2 = horizon * horizon;
  return 18.0 * bulk / (M_PI * d2 * d2);
}

// Stored energy of the point (optional, J): V_i sum_j (1-d) c s^2 |xi| V_j / 4.
// Bonds two at a time (core/simd.hpp): square roots and divisions packed, same results as scalar.
// `breaking` (may be null): a stretch criterion applied to each bond before its damage is read
// (core/stretch_breaking.hpp).
inline void force(int begin, int end, const int* offsets, const int* neighbors, const double* x, const double* y,
                  const double* volume, const float* bond_damage, const double* horizon, double bulk,
                  double* force_density, double* energy, StretchBreaking* breaking = nullptr) {
  for (int i = begin; i < end; ++i) {
    const double xi0 = x[3 * i], xi1 = x[3 * i + 1], xi2 = x[3 * i + 2];
    const double yi0 = y[3 * i], yi1 = y[3 * i + 1], yi2 = y[3 * i + 2];
    const double c = micromodulus(bulk, horizon[i]);
    const double vi = volume[i];
    double w = 0;
    // f_i in registers from its current value, bond after bond (same sums, same order).
    double fi0 = force_density[3 * i], fi1 = force_density[3 * i + 1], fi2 = force_density[3 * i + 2];
    // One bond's force on i and j; `s` = t / |y|, the rest as in the scalar formula.
    auto apply = [&](int j, double s, double ex, double ey, double ez, double stretch, double zeta,
                     double intact) {
      const double bx = s * ex, by = s * ey, bz = s * ez;
      const double vj = volume[j];
      fi0 += bx * vj;
      fi1 += by * vj;
      fi2 += bz * vj;
      force_density[3 * j] -= bx * vi;
      force_density[3 * j + 1] -= by * vi;
      force_density[3 * j + 2] -= bz * vi;
      if (energy) w += intact * 0.25 * c * stretch * stretch * zeta * vj;
    };
    int b = offsets[i];
    const int last = offsets[i + 1];
    for (; b + 2 <= last; b += 2) {
      const int j0 = neighbors[b], j1 = neighbors[b + 1];
      const BondPair g = gather_bond_pair(x, y, i, j0, j1);
      const v2d ex = g.ex, ey = g.ey, ez = g.ez;
      const v2d zeta2 = g.dx * g.dx + g.dy * g.dy + g.dz * g.dz, len2 = ex * ex + ey * ey + ez * ez;
      const v2d zeta = sqrt2(zeta2);
      const v2d len = sqrt2(len2);
      const v2d stretch = (len - zeta) / zeta;
      if (breaking) {
        breaking->apply(b, len2[0], zeta2[0]);
        breaking->apply(b + 1, len2[1], zeta2[1]);
      }
      const v2d intact = bond_damage ? v2d{1.0 - bond_damage[b], 1.0 - bond_damage[b + 1]} : v2d{1.0, 1.0};
      const v2d t = 0.5 * intact * c * stretch;
      const v2d safe_len = {len[0] > 0.0 ? len[0] : 1.0, len[1] > 0.0 ? len[1] : 1.0};
      const v2d ratio = t / safe_len;
      apply(j0, len[0] > 0.0 ? ratio[0] : 0.0, ex[0], ey[0], ez[0], stretch[0], zeta[0], intact[0]);
      apply(j1, len[1] > 0.0 ? ratio[1] : 0.0, ex[1], ey[1], ez[1], stretch[1], zeta[1], intact[1]);
    }
    for (; b < last; ++b) {
      const int j = neighbors[b];
      const double dx = x[3 * j] - xi0, dy = x[3 * j + 1] - xi1, dz = x[3 * j + 2] - xi2;
      const double zeta2 = dx * dx + dy * dy + dz * dz, zeta = std::sqrt(zeta2);
      const double ex = y[3 * j] - yi0, ey = y[3 * j + 1] - yi1, ez = y[3 * j + 2] - yi2;
      const double len2 = ex * ex + ey * ey + ez * ez, len = std::sqrt(len2);
      const double stretch = (len - zeta) / zeta;
      if (breaking) breaking->apply(b, len2, zeta2);
      const double intact = bond_damage ? 1.0 - bond_damage[b] : 1.0;
      const double t = 0.5 * intact * c * stretch;
      apply(j, len > 0.0 ? t / len : 0.0, ex, ey, ez, stretch, zeta, intact);
    }
    force_density[3 * i] = fi0, force_density[3 * i + 1] = fi1, force_density[3 * i + 2] = fi2;
    if (energy) energy[i] = w * vi;
  }
}

}  // namespace kerf::pmb
