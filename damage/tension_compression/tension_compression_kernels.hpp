#pragma once
// Bond breaking in tension and in compression: a bond breaks for good once its stretch
// s = (|y_j - y_i| - |xi|) / |xi| exceeds s_t (tension, as `Critical Stretch`) or falls below
// -s_c (crushing). Rock under a disc cutter fails mostly by crushing beneath the tip and by
// tensile chipping beside it; one critical stretch cannot describe both (granite's compressive
// strength is about twelve times its tensile strength). Tested without square roots:
// |y|^2 > (1 + s_t)^2 |xi|^2 or |y|^2 < (1 - s_c)^2 |xi|^2.
namespace kerf::tension_compression {

// Returns the number of bonds broken by this call.
inline long long break_bonds(int begin, int end, const int* offsets, const int* neighbors, const double* x,
                             const double* y, double tensile_stretch, double compressive_stretch, float* bond_damage) {
  const double upper = (1.0 + tensile_stretch) * (1.0 + tensile_stretch);
  const double lower = (1.0 - compressive_stretch) * (1.0 - compressive_stretch);
  long long broken = 0;
  for (int i = begin; i < end; ++i) {
    const double xi0 = x[3 * i], xi1 = x[3 * i + 1], xi2 = x[3 * i + 2];
    const double yi0 = y[3 * i], yi1 = y[3 * i + 1], yi2 = y[3 * i + 2];
    for (int b = offsets[i]; b < offsets[i + 1]; ++b) {
      if (bond_damage[b] == 1.0f) continue;
      const int j = neighbors[b];
      const double dx = x[3 * j] - xi0, dy = x[3 * j + 1] - xi1, dz = x[3 * j + 2] - xi2;
      const double ex = y[3 * j] - yi0, ey = y[3 * j + 1] - yi1, ez = y[3 * j + 2] - yi2;
      const double len2 = ex * ex + ey * ey + ez * ez, zeta2 = dx * dx + dy * dy + dz * dz;
      if (len2 > upper * zeta2 || len2 < lower * zeta2) {
        bond_damage[b] = 1.0f;
        ++broken;
      }
    }
  }
  return broken;
}

}  // namespace kerf::tension_compression
