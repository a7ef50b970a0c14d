#pragma once
// Two doubles operated on element by element (GCC/Clang vector extension), for bond loops that
// handle two bonds at a time: packed SSE2 arithmetic on every x86-64, with results identical to
// the scalar ones (IEEE add, multiply, divide and square root; no fused multiply-add).
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace kerf {

typedef double v2d __attribute__((vector_size(16)));

inline v2d sqrt2(v2d a) {
#if defined(__SSE2__)
  return reinterpret_cast<v2d>(_mm_sqrt_pd(reinterpret_cast<__m128d>(a)));
#else
  return v2d{std::sqrt(a[0]), std::sqrt(a[1])};
#endif
}

// Reference (x_j - x_i) and deformed (y_j - y_i) vectors of bonds i->j0 and i->j1, by component;
// positions interleaved x, y, z per point.
struct BondPair {
  v2d dx, dy, dz;  // reference bond
  v2d ex, ey, ez;  // deformed bond
};

inline BondPair gather_bond_pair(const double* x, const double* y, int i, int j0, int j1) {
  const double* xi = x + 3 * i;
  const double* yi = y + 3 * i;
  BondPair p;
  p.dx = v2d{x[3 * j0] - xi[0], x[3 * j1] - xi[0]};
  p.dy = v2d{x[3 * j0 + 1] - xi[1], x[3 * j1 + 1] - xi[1]};
  p.dz = v2d{x[3 * j0 + 2] - xi[2], x[3 * j1 + 2] - xi[2]};
  p.ex = v2d{y[3 * j0] - yi[0], y[3 * j1] - yi[0]};
  p.ey = v2d{y[3 * j0 + 1] - yi[1], y[3 * j1 + 1] - yi[1]};
  p.ez = v2d{y[3 * j0 + 2] - yi[2], y[3 * j1 + 2] - yi[2]};
  return p;
}

}  // namespace kerf
