/* Memory bandwidth and a flop-rate ceiling for the Kerf benchmarks (compiled by bench/run.sh's
 * driver with the system compiler into its temporary folder).
 *
 *   stream_triad [elements] [repeats]
 *
 * triad: a[i] = b[i] + s * c[i] over three double arrays far larger than the caches; STREAM's
 * count of 24 bytes moved per element (read b, read c, write a; the write-allocate read of a is
 * not counted). Best of `repeats`, one thread (one core), printed as "triad_GBps <value>".
 * fma: 64 independent chains of x = x * a + b on doubles held in registers, as a measured ceiling
 * of the double-precision flop rate of one core at the flags it is compiled with (2 flops per
 * multiply-add), printed as "fma_GFlops <value>". */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main(int argc, char** argv) {
  long n = argc > 1 ? atol(argv[1]) : 40000000L;
  int reps = argc > 2 ? atoi(argv[2]) : 10;
  double* a = malloc(n * sizeof(double));
  double* b = malloc(n * sizeof(double));
  double* c = malloc(n * sizeof(double));
  if (!a || !b || !c) {
    fprintf(stderr, "stream_triad: cannot allocate 3 x %ld doubles\n", n);
    return 1;
  }
  for (long i = 0; i < n; ++i) {
    a[i] = 0.0;
    b[i] = 1.0 + (double)(i % 7);
    c[i] = 2.0 - (double)(i % 5);
  }
  const double s = 3.0;
  double best = 1e30;
  for (int r = 0; r < reps; ++r) {
    double t0 = now();
    for (long i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
    double t = now() - t0;
    if (t < best) best = t;
    b[r % n] = a[(r * 7919L) % n];  /* keep the loop from being hoisted */
  }
  double check = 0.0;
  for (long i = 0; i < n; i += 4096) check += a[i];
  printf("triad_elements %ld\n", n);
  printf("triad_best_s %.6f\n", best);
  printf("triad_GBps %.3f\n", 24.0 * (double)n / best / 1e9);

  enum { CHAINS = 64 };
  double x[CHAINS];
  for (int k = 0; k < CHAINS; ++k) x[k] = 1.0 + 1e-3 * k;
  const double m = 0.999999, p = 1e-7;
  long iters = 12500000L;
  double fbest = 1e30;
  for (int r = 0; r < 3; ++r) {
    double t0 = now();
    for (long i = 0; i < iters; ++i)
      for (int k = 0; k < CHAINS; ++k) x[k] = x[k] * m + p;
    double t = now() - t0;
    if (t < fbest) fbest = t;
  }
  for (int k = 0; k < CHAINS; ++k) check += x[k];
  printf("fma_GFlops %.3f\n", 2.0 * CHAINS * (double)iters / fbest / 1e9);
  printf("checksum %g\n", check);
  free(a);
  free(b);
  free(c);
  return 0;
}
