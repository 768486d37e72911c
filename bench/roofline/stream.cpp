// STREAM-like memory bandwidth for `make bench` (bench/run.sh builds it with g++ -O3 -fopenmp
// -march=native and runs it on the threads the LBM benchmark uses). McCalpin's copy and triad on
// arrays far larger than the last-level cache, best of `reps` passes, counted as STREAM does
// (copy 16 B, triad 24 B per element, whatever the hardware adds), and two kernels whose traffic
// is exactly what they name, as the LBM sweep's is: a copy with streaming stores (16 B: the
// destination line is not read first) and a scale in place (16 B: each line read once and
// written back once). Prints one JSON object.
//   stream [MiB per array (default 512)] [reps (default 10)]
#include <immintrin.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <new>

namespace {
using clk = std::chrono::steady_clock;

double* alloc(std::size_t n) { return static_cast<double*>(::operator new(n * sizeof(double), std::align_val_t(64))); }

// The loops stay loops: GCC would turn the copy into a call to memcpy, which for large sizes
// switches to streaming stores itself.
#define QS_LOOP __attribute__((noinline, optimize("no-tree-loop-distribute-patterns")))

QS_LOOP void copy(double* c, const double* a, std::size_t n) {
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) c[i] = a[i];
}
QS_LOOP void triad(double* a, const double* b, const double* c, double s, std::size_t n) {
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
}
QS_LOOP void scale_in_place(double* b, double s, std::size_t n) {
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) b[i] = s * b[i];
}

template <class F>
double best_seconds(int reps, F&& f) {
  double best = 1e300;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = clk::now();
    f();
    best = std::min(best, std::chrono::duration<double>(clk::now() - t0).count());
  }
  return best;
}

// dst[i] = src[i] with streaming stores (8 doubles = one line per step).
inline void stream8(double* d, const double* s) {
#if defined(__AVX512F__)
  _mm512_stream_pd(d, _mm512_load_pd(s));
#elif defined(__AVX__)
  _mm256_stream_pd(d, _mm256_load_pd(s));
  _mm256_stream_pd(d + 4, _mm256_load_pd(s + 4));
#else
  for (int h = 0; h < 4; ++h) _mm_stream_pd(d + 2 * h, _mm_load_pd(s + 2 * h));
#endif
}
}  // namespace

int main(int argc, char** argv) {
  const std::size_t mib = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 512;
  const int reps = argc > 2 ? std::atoi(argv[2]) : 10;
  const std::size_t n = (mib << 20) / sizeof(double) / 64 * 64;
  double *a = alloc(n), *b = alloc(n), *c = alloc(n);
  const double s = 3.0;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = 1.0;
    b[i] = 2.0;
    c[i] = 0.0;
  }
  const double t_copy = best_seconds(reps, [&] { copy(c, a, n); });
  const double t_triad = best_seconds(reps, [&] { triad(a, b, c, s, n); });
  const double t_copy_nt = best_seconds(reps, [&] {
#pragma omp parallel
    {
#pragma omp for schedule(static) nowait
      for (std::size_t i = 0; i < n; i += 8) stream8(c + i, a + i);
      _mm_sfence();
    }
  });
  const double t_scale_inplace = best_seconds(reps, [&] { scale_in_place(b, 1.0 / s, n); });
  double check = 0;
  for (std::size_t i = 0; i < n; i += 4096) check += a[i] + b[i] + c[i];
  const double G = 1e9, bytes = double(n) * sizeof(double);
  std::printf(
      "{\"threads\": %d, \"array_mib\": %zu, \"copy_gbs\": %.2f, \"triad_gbs\": %.2f, "
      "\"copy_streaming_stores_gbs\": %.2f, \"scale_in_place_gbs\": %.2f, \"check\": %g}\n",
      omp_get_max_threads(), mib, 2 * bytes / t_copy / G, 3 * bytes / t_triad / G, 2 * bytes / t_copy_nt / G,
      2 * bytes / t_scale_inplace / G, check);
  return 0;
}
