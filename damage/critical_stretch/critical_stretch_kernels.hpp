#pragma once
// Critical-stretch bond breaking (Silling & Askari 2005): a bond breaks for good once its stretch
// s = (|y_j - y_i| - |x_j - x_i|) / |x_j - x_i| exceeds s_c. Tested without square roots as
// |y_j - y_i|^2 > (1 + s_c)^2 |x_j - x_i|^2 (the same test for s_c > -1, up to the last bit).
#include "core/simd.hpp"

#include <cmath>

namespace kerf::critical_stretch {

// Returns the number of bonds broken by this call.
inline long long break_bonds(int begin, int end, const int* offsets, const int* neighbors, const double* x,
                        const double* y, double critical_stretch, float* bond_damage) {
  // Two bonds at a time (core/simd.hpp: packed arithmetic, the same results as scalar).
  const double limit = (1.0 + critical_stretch) * (1.0 + critical_stretch);
  long long broken = 0;
  for (int i = begin; i < end; ++i) {
    const double xi0 = x[3 * i], xi1 = x[3 * i + 1], xi2 = x[3 * i + 2];
    const double yi0 = y[3 * i], yi1 = y[3 * i + 1], yi2 = y[3 * i + 2];
    int b = offsets[i];
    const int last = offsets[i + 1];
    for (; b + 2 <= last; b += 2) {
      const int j0 = neighbors[b], j1 = neighbors[b + 1];
      const BondPair g = gather_bond_pair(x, y, i, j0, j1);
      const v2d len2 = g.ex * g.ex + g.ey * g.ey + g.ez * g.ez, zeta2 = g.dx * g.dx + g.dy * g.dy + g.dz * g.dz;
      const v2d over = limit * zeta2;
      if (len2[0] > over[0]) broken += bond_damage[b] != 1.0f, bond_damage[b] = 1.0f;
      if (len2[1] > over[1]) broken += bond_damage[b + 1] != 1.0f, bond_damage[b + 1] = 1.0f;
    }
    for (; b < last; ++b) {
      const int j = neighbors[b];
      const double dx = x[3 * j] - xi0, dy = x[3 * j + 1] - xi1, dz = x[3 * j + 2] - xi2;
      const double ex = y[3 * j] - yi0, ey = y[3 * j + 1] - yi1, ez = y[3 * j + 2] - yi2;
      const double len2 = ex * ex + ey * ey + ez * ez, zeta2 = dx * dx + dy * dy + dz * dz;
      if (len2 > limit * zeta2) broken += bond_damage[b] != 1.0f, bond_damage[b] = 1.0f;
    }
  }
  return broken;
}

}  // namespace kerf::critical_stretch
