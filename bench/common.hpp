#pragma once
// Shared helpers of the step benchmarks: the per-particle counters and heap measurement.
#include <benchmark/benchmark.h>

#include <cstddef>

#if defined(__GLIBC__)
#include <malloc.h>
#endif
#if defined(_OPENMP)
#include <omp.h>
#endif

namespace turgor_bench {

/// Sets `particles` and `ns_per_particle_step` (wall-clock: register with UseRealTime()).
/// `particles` counts every particle in the step's neighbour search (fluid, wall and, in a
/// cell, the virtual wall-midpoint particles), as the README's first measurements did;
/// `fluid_particles` counts the SPH particles alone.
inline void set_step_counters(benchmark::State& state, double particles, double fluid_particles) {
  state.counters["particles"] = particles;
  state.counters["fluid_particles"] = fluid_particles;
  state.counters["ns_per_particle_step"] = benchmark::Counter(
      particles * static_cast<double>(state.iterations()) * 1e-9,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["ns_per_fluid_particle_step"] = benchmark::Counter(
      fluid_particles * static_cast<double>(state.iterations()) * 1e-9,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

/// Bytes in use on the heap (glibc mallinfo2: every arena's allocated chunks plus mmapped
/// blocks), or 0 where that is not available. A difference of two readings around building a
/// scene is the memory the scene holds, every private buffer included.
[[nodiscard]] inline double heap_bytes() {
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks + m.hblkhd);
#else
  return 0.0;
#endif
}

/// Sets the OpenMP thread count for the scope of the object and restores it after.
class ScopedThreads {
 public:
  explicit ScopedThreads(int threads) {
#if defined(_OPENMP)
    before_ = omp_get_max_threads();
    if (threads > 0) omp_set_num_threads(threads);
#else
    (void)threads;
#endif
  }
  ~ScopedThreads() {
#if defined(_OPENMP)
    omp_set_num_threads(before_);
#endif
  }
  ScopedThreads(const ScopedThreads&) = delete;
  ScopedThreads& operator=(const ScopedThreads&) = delete;

  /// Threads an OpenMP region would use now (1 without OpenMP).
  [[nodiscard]] static int current() {
#if defined(_OPENMP)
    return omp_get_max_threads();
#else
    return 1;
#endif
  }

 private:
  int before_ = 1;
};

}  // namespace turgor_bench
