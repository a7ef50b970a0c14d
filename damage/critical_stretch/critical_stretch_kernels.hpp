#pragma once
// Critical-stretch bond breaking (Silling & Askari 2005): a bond breaks for good once its stretch
// s = (|y_j - y_i| - |x_j - x_i|) / |x_j - x_i| exceeds s_c.
#include <cmath>

namespace kerf::critical_stretch {

inline void break_bonds(int begin, int end, const int* offsets, const int* neighbors, const double* x,
                        const double* y, double critical_stretch, float* bond_damage) {
  for (int i = begin; i < end; ++i) {
    const double* xi = x + 3 * i;
    const double* yi = y + 3 * i;
    for (int b = offsets[i]; b < offsets[i + 1]; ++b) {
      if (bond_damage[b] >= 1.0f) continue;
      const int j = neighbors[b];
      const double dx = x[3 * j] - xi[0], dy = x[3 * j + 1] - xi[1], dz = x[3 * j + 2] - xi[2];
      const double zeta = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double ex = y[3 * j] - yi[0], ey = y[3 * j + 1] - yi[1], ez = y[3 * j + 2] - yi[2];
      const double stretch = (std::sqrt(ex * ex + ey * ey + ez * ez) - zeta) / zeta;
      if (stretch > critical_stretch) bond_damage[b] = 1.0f;
    }
  }
}

}  // namespace kerf::critical_stretch
