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

}  // namespace kerf
