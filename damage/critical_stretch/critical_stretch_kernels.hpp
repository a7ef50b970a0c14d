#pragma once
// Critical-stretch bond breaking (Silling & Askari 2005): a bond breaks for good once its stretch
// s = (|y_j - y_i| - |x_j - x_i|) / |x_j - x_i| exceeds s_c. Tested without square roots as
// |y_j - y_i|^2 > (1 + s_c)^2 |x_j - x_i|^2 (the same test for s_c > -1, up to the last bit).
#include <cmath>

namespace kerf::critical_stretch {

inline void break_bonds(int begin, int end, const int* offsets, const int* neighbors, const double* x,
                        const double* y, double critical_stretch, float* bond_damage) {
  const double limit = (1.0 + critical_stretch) * (1.0 + critical_stretch);
  for (int i = begin; i < end; ++i) {
    const double* xi = x + 3 * i;
    const double* yi = y + 3 * i;
    for (int b = offsets[i]; b < offsets[i + 1]; ++b) {
      const int j = neighbors[b];
      const double dx = x[3 * j] - xi[0], dy = x[3 * j + 1] - xi[1], dz = x[3 * j + 2] - xi[2];
      const double ex = y[3 * j] - yi[0], ey = y[3 * j + 1] - yi[1], ez = y[3 * j + 2] - yi[2];
      const double len2 = ex * ex + ey * ey + ez * ez, zeta2 = dx * dx + dy * dy + dz * dz;
      if (len2 > limit * zeta2) bond_damage[b] = 1.0f;
    }
  }
}

}  // namespace kerf::critical_stretch
