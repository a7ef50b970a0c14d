#pragma once
// Bond breaking by stretch alone: a bond breaks for good once its stretch
// s = (|y_j - y_i| - |x_j - x_i|) / |x_j - x_i| exceeds s_t (Silling & Askari 2005's critical
// stretch) or falls below -s_c (crushing; Kerf's `Tension Compression Stretch`). Tested without
// square roots: |y|^2 > (1 + s_t)^2 |xi|^2 or |y|^2 < (1 - s_c)^2 |xi|^2 (the same test for
// s_t > -1, up to the last bit).
//
// Two ways to apply it, with the same bonds broken to the last bit:
//  - a damage model's own pass over the block's bonds before the forces (break_bonds below);
//  - inside a material's bond loop, which computes |y|^2 and |xi|^2 anyway (a damage model
//    declares its limits with DamageModel::stretch_limits, a material that can apply them says
//    so with Material::breaks_bonds_by_stretch, and the framework passes BlockContext::breaking).
//    That saves the second pass over every bond: 18 % of a disc-cutter run with PALS.
//    A bond's damage is read only by its own point's force, so breaking it there, just before
//    the point uses it, gives what the separate pass gives.
#include "core/simd.hpp"

#include <cmath>

namespace kerf {

struct StretchLimits {
  double upper2 = INFINITY;  // (1 + s_t)^2
  double lower2 = 0.0;       // (1 - s_c)^2; 0: no compressive limit

  static StretchLimits tension(double s_t) { return {(1.0 + s_t) * (1.0 + s_t), 0.0}; }
  static StretchLimits tension_compression(double s_t, double s_c) {
    return {(1.0 + s_t) * (1.0 + s_t), (1.0 - s_c) * (1.0 - s_c)};
  }
  bool broken(double len2, double zeta2) const { return len2 > upper2 * zeta2 || len2 < lower2 * zeta2; }
};

// The limits and the block's bond damage, for a material's bond loop; counts the bonds it breaks.
struct StretchBreaking {
  StretchLimits limits;
  float* bond_damage = nullptr;
  long long broken = 0;

  // Bond b (an index into the bond arrays) with squared deformed and reference lengths.
  // Returns true when it broke now.
  bool apply(int b, double len2, double zeta2) {
    if (!limits.broken(len2, zeta2) || bond_damage[b] == 1.0f) return false;
    bond_damage[b] = 1.0f;
    ++broken;
    return true;
  }
};

// Every bond of point i (two at a time: packed arithmetic, core/simd.hpp, the same results as
// scalar).
inline void break_point_bonds(int i, const int* offsets, const int* neighbors, const double* x, const double* y,
                              StretchBreaking& s) {
  const double xi0 = x[3 * i], xi1 = x[3 * i + 1], xi2 = x[3 * i + 2];
  const double yi0 = y[3 * i], yi1 = y[3 * i + 1], yi2 = y[3 * i + 2];
  int b = offsets[i];
  const int last = offsets[i + 1];
  for (; b + 2 <= last; b += 2) {
    const BondPair g = gather_bond_pair(x, y, i, neighbors[b], neighbors[b + 1]);
    const v2d len2 = g.ex * g.ex + g.ey * g.ey + g.ez * g.ez, zeta2 = g.dx * g.dx + g.dy * g.dy + g.dz * g.dz;
    s.apply(b, len2[0], zeta2[0]);
    s.apply(b + 1, len2[1], zeta2[1]);
  }
  for (; b < last; ++b) {
    const int j = neighbors[b];
    const double dx = x[3 * j] - xi0, dy = x[3 * j + 1] - xi1, dz = x[3 * j + 2] - xi2;
    const double ex = y[3 * j] - yi0, ey = y[3 * j + 1] - yi1, ez = y[3 * j + 2] - yi2;
    s.apply(b, ex * ex + ey * ey + ez * ez, dx * dx + dy * dy + dz * dz);
  }
}

// The separate pass: every bond of the points [begin, end). Returns the number broken now.
inline long long break_bonds(int begin, int end, const int* offsets, const int* neighbors, const double* x,
                             const double* y, const StretchLimits& limits, float* bond_damage) {
  StretchBreaking s{limits, bond_damage};
  for (int i = begin; i < end; ++i) break_point_bonds(i, offsets, neighbors, x, y, s);
  return s.broken;
}

}  // namespace kerf
