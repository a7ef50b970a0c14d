#pragma once
// Prototype microelastic brittle (PMB) bond-based kernels (Silling 2000; Silling & Askari 2005).
// Micromodulus c = 18 K / (pi delta^4). Each directed bond carries half the pair force, so the
// two directions together give f = c s (unit deformed bond) V_i V_j.
#include <cmath>

namespace kerf::pmb {

inline double micromodulus(double bulk, double horizon) {
  const double d2 = horizon * horizon;
  return 18.0 * bulk / (M_PI * d2 * d2);
}

// Stored energy of the point (optional, J): V_i sum_j (1-d) c s^2 |xi| V_j / 4.
inline void force(int begin, int end, const int* offsets, const int* neighbors, const double* x, const double* y,
                  const double* volume, const float* bond_damage, const double* horizon, double bulk,
                  double* force_density, double* energy) {
  for (int i = begin; i < end; ++i) {
    const double* xi = x + 3 * i;
    const double* yi = y + 3 * i;
    const double c = micromodulus(bulk, horizon[i]);
    const double vi = volume[i];
    double w = 0;
    // f_i in registers from its current value, bond after bond (same sums, same order).
    double fi0 = force_density[3 * i], fi1 = force_density[3 * i + 1], fi2 = force_density[3 * i + 2];
    for (int b = offsets[i]; b < offsets[i + 1]; ++b) {
      const int j = neighbors[b];
      const double dx = x[3 * j] - xi[0], dy = x[3 * j + 1] - xi[1], dz = x[3 * j + 2] - xi[2];
      const double zeta = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double ex = y[3 * j] - yi[0], ey = y[3 * j + 1] - yi[1], ez = y[3 * j + 2] - yi[2];
      const double len = std::sqrt(ex * ex + ey * ey + ez * ez);
      const double stretch = (len - zeta) / zeta;
      const double intact = bond_damage ? 1.0 - bond_damage[b] : 1.0;
      const double t = 0.5 * intact * c * stretch;
      const double s = len > 0.0 ? t / len : 0.0;
      const double bx = s * ex, by = s * ey, bz = s * ez;
      const double vj = volume[j];
      fi0 += bx * vj;
      fi1 += by * vj;
      fi2 += bz * vj;
      force_density[3 * j] -= bx * vi;
      force_density[3 * j + 1] -= by * vi;
      force_density[3 * j + 2] -= bz * vi;
      if (energy) w += intact * 0.25 * c * stretch * stretch * zeta * vj;
    }
    force_density[3 * i] = fi0, force_density[3 * i + 1] = fi1, force_density[3 * i + 2] = fi2;
    if (energy) energy[i] = w * vi;
  }
}

}  // namespace kerf::pmb
