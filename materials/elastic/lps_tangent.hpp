#pragma once
// Analytic tangent of the LPS force (lps_kernels.hpp, Silling et al. 2007): d f / d y, emitted per
// point row to a sink. No Trilinos, no allocation (the caller gives scratch).
//
// For owned i with bonds b = (i, j_b): z = |xi|, Y = y_j - y_i, L = |Y|, M = Y/L, e = L - z,
// w = omega(z), d = 1 - damage, V = volumes, m = weighted volume.
//   theta = sum_b 3 w d z e V_j / m                                  (dilatation)
//   t_b   = d (w theta kappa z + d w alpha e),  alpha = 15 mu / m, kappa = 3K/m - alpha/3
//   F_b   = t_b M_b;  f_i += F_b V_j,  f_j -= F_b V_i                   (as lps::dilatation_and_force)
// Derivatives (column point q; de_b/dy_j = M_b, de_b/dy_i = -M_b; dM_b/dy_j = (I - M M^T)/L):
//   g_b  = d theta / d y_{j_b} = (3 w d z V_j / m) M_b,   d theta / d y_i = -sum_b g_b
//   dF_b/dy_q = c1_b M_b (d theta/dy_q)^T + [q = j_b] K_b - [q = i] K_b,
//   c1_b = d w z kappa,  K_b = d^2 w alpha M_b M_b^T + (t_b / L) (I - M_b M_b^T).
// So point i couples every pair among {i, j_1..j_n}: the rows of i and of each j_b get blocks for
// every column in {i, j_1..j_n} (the neighbors-of-neighbors sparsity of state-based models).
#include <cmath>

namespace kerf::lps {

// Scratch doubles the tangent of a point with `n` bonds needs.
inline size_t tangent_scratch_size(int n) { return 9 * static_cast<size_t>(n + 1) * (n + 1) + 12 * static_cast<size_t>(n); }

// `Sink` has add(int row, int ncols, const int* cols, const double* vals): vals 3 x 3 ncols
// row-major; `cols` (n + 1 local ids: i, then i's neighbors) is given in `cols_scratch`.
template <class Omega, class Sink>
void tangent(int begin, int end, const int* offsets, const int* neighbors, const double* x, const double* y,
             const double* volume, const float* bond_damage, const double* m, const double* horizon, double bulk,
             double shear, const Omega& omega, double* scratch, int* cols_scratch, Sink& sink) {
  for (int i = begin; i < end; ++i) {
    if (!(m[i] > 0.0)) continue;
    const int first = offsets[i], n = offsets[i + 1] - first;
    const int* nbr = neighbors + first;
    const int w3 = 3 * (n + 1);          // values per component row of one point row
    double* dense = scratch;             // (n + 1) point rows x 3 x w3
    double* bond = scratch + 9 * static_cast<size_t>(n + 1) * (n + 1);  // 12 per bond
    const double mi = m[i], hi = horizon[i], vi = volume[i];
    const double alpha = 15.0 * shear / mi, kappa = 3.0 * bulk / mi - alpha / 3.0;
    // Bond geometry and the dilatation.
    double theta = 0.0;
    for (int b = 0; b < n; ++b) {
      const int j = nbr[b];
      double* s = bond + 12 * b;
      const double dx = x[3 * j] - x[3 * i], dy = x[3 * j + 1] - x[3 * i + 1], dz = x[3 * j + 2] - x[3 * i + 2];
      const double z = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double Y0 = y[3 * j] - y[3 * i], Y1 = y[3 * j + 1] - y[3 * i + 1], Y2 = y[3 * j + 2] - y[3 * i + 2];
      const double L = std::sqrt(Y0 * Y0 + Y1 * Y1 + Y2 * Y2);
      const double d = bond_damage ? 1.0 - bond_damage[first + b] : 1.0;
      const double w = omega(z, hi);
      s[0] = z, s[1] = L, s[2] = L - z, s[3] = w, s[4] = d;
      s[5] = L > 0.0 ? Y0 / L : 0.0, s[6] = L > 0.0 ? Y1 / L : 0.0, s[7] = L > 0.0 ? Y2 / L : 0.0;
      const double gcoef = 3.0 * w * d * z * volume[j] / mi;
      s[8] = gcoef * s[5], s[9] = gcoef * s[6], s[10] = gcoef * s[7];
      theta += 3.0 * w * d * z * s[2] * volume[j] / mi;
    }
    // g of every column point: column 0 is i itself.
    auto g = [&](int c, int k) { return c == 0 ? 0.0 : bond[12 * (c - 1) + 8 + k]; };
    double g0[3] = {0.0, 0.0, 0.0};
    for (int b = 0; b < n; ++b)
      for (int k = 0; k < 3; ++k) g0[k] -= bond[12 * b + 8 + k];
    auto gcol = [&](int c, int k) { return c == 0 ? g0[k] : g(c, k); };
    // Dilatation part: row i gets a (x) g_c with a = sum_b V_j c1_b M_b; row j_b gets -V_i c1_b M_b (x) g_c.
    double a[3] = {0.0, 0.0, 0.0};
    for (int b = 0; b < n; ++b) {
      const double* s = bond + 12 * b;
      const double c1 = s[4] * s[3] * s[0] * kappa;
      const double* Mb = s + 5;
      const double vj = volume[nbr[b]];
      for (int k = 0; k < 3; ++k) a[k] += vj * c1 * Mb[k];
      double* row = dense + static_cast<size_t>(b + 1) * 3 * w3;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c <= n; ++c)
          for (int k = 0; k < 3; ++k) row[r * w3 + 3 * c + k] = -vi * c1 * Mb[r] * gcol(c, k);
    }
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c <= n; ++c)
        for (int k = 0; k < 3; ++k) dense[r * w3 + 3 * c + k] = a[r] * gcol(c, k);
    // Bond-local part K_b at columns j_b (+) and i (-), rows i (times V_j) and j_b (times -V_i).
    for (int b = 0; b < n; ++b) {
      const double* s = bond + 12 * b;
      const double z = s[0], L = s[1], e = s[2], w = s[3], d = s[4];
      if (!(L > 0.0)) continue;
      const double* Mb = s + 5;
      const double t = d * (w * theta * kappa * z + d * w * alpha * e);
      const double c2 = d * d * w * alpha, tl = t / L;
      const double vj = volume[nbr[b]];
      double* row_b = dense + static_cast<size_t>(b + 1) * 3 * w3;
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) {
          const double K = c2 * Mb[r] * Mb[k] + tl * ((r == k ? 1.0 : 0.0) - Mb[r] * Mb[k]);
          dense[r * w3 + 3 * (b + 1) + k] += vj * K;
          dense[r * w3 + k] -= vj * K;
          row_b[r * w3 + 3 * (b + 1) + k] -= vi * K;
          row_b[r * w3 + k] += vi * K;
        }
    }
    cols_scratch[0] = i;
    for (int b = 0; b < n; ++b) cols_scratch[b + 1] = nbr[b];
    for (int r = 0; r <= n; ++r) sink.add(cols_scratch[r], n + 1, cols_scratch, dense + static_cast<size_t>(r) * 3 * w3);
  }
}

}  // namespace kerf::lps
