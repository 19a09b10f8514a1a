// The SPH box (bench/fluid_block.hpp): N = side^2 fluid particles, Tait EOS, quartic
// kernel (h = 1.3 dx, ~20 neighbours), at rest with a small perturbation, in a fixed ring of
// wall particles. The scene every SPH code can run, to set our cost beside theirs.
//
//   fluid_block/N:4096/threads:1   gather loop (parallel, thread-count independent)
//   fluid_block/N:4096/threads:2
//   fluid_block_pairs/N:4096       serial symmetric pair loop (each pair once)
//
// The thread count is set inside the benchmark (omp_set_num_threads); run
//   turgor_bench --benchmark_filter=fluid_block
// and compare threads:1 with threads:2 (scripts/bench_report.py prints the speedup).
#include <benchmark/benchmark.h>

#include <cmath>

#include "fluid_block.hpp"

#include "common.hpp"

namespace {

turgor::FluidBlockParameters block_parameters(long n, turgor::FluidBlockLoop loop) {
  turgor::FluidBlockParameters p;
  p.side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(n))));
  p.loop = loop;
  return p;
}

void run_block(benchmark::State& state, turgor::FluidBlockLoop loop, int threads) {
  const turgor_bench::ScopedThreads scoped(threads);
  const double heap0 = turgor_bench::heap_bytes();
  turgor::FluidBlock block(block_parameters(state.range(0), loop));
  const double dt = block.time_step();
  block.step(dt);  // every buffer at its working size
  const double heap = turgor_bench::heap_bytes() - heap0;
  for (auto _ : state) {
    block.step(dt);
    benchmark::DoNotOptimize(block.position().data());
  }
  const auto nf = static_cast<double>(block.size());
  const double all = nf + static_cast<double>(block.wall_size());
  turgor_bench::set_step_counters(state, all, nf);
  state.counters["threads"] = turgor_bench::ScopedThreads::current();
  state.counters["bytes_per_particle"] = heap / all;
  state.counters["max_density_error"] = block.max_density_error();
}

void fluid_block(benchmark::State& state) {
  run_block(state, turgor::FluidBlockLoop::gather, static_cast<int>(state.range(1)));
}
void fluid_block_pairs(benchmark::State& state) {
  run_block(state, turgor::FluidBlockLoop::pairs, 1);
}

}  // namespace

// N = 64^2 = 4096 and 128^2 = 16384 fluid particles.
BENCHMARK(fluid_block)
    ->ArgNames({"N", "threads"})
    ->Args({4096, 1})
    ->Args({4096, 2})
    ->Args({16384, 1})
    ->Args({16384, 2})
    ->UseRealTime();
BENCHMARK(fluid_block_pairs)->ArgName("N")->Arg(4096)->Arg(16384)->UseRealTime();
