// Cost of relax()'s guards (cell/relaxation.hpp): 1,000 relaxation steps of the fresh apple
// cell with the guards off, at their defaults (NaN / kinetic energy / density every 10 steps,
// escape every 100) and at every step. Compare the rows as ratios in one run.
//
//   turgor_bench --benchmark_filter=relax_guards
#include <benchmark/benchmark.h>

#include <turgor/turgor.hpp>

namespace {

/// args: wall particles, guard_interval, escape_interval (0 = off).
void relax_guards(benchmark::State& state) {
  turgor::Cell start(turgor::materials::apple(static_cast<int>(state.range(0))));
  const double dt = start.time_step_limits().stable();
  for (int i = 0; i < 2000; ++i) start.step(dt);  // past the first transient
  turgor::RelaxationSettings s;
  s.max_steps = 1000;
  s.check_interval = 500;
  s.window_steps = 500;
  s.guard_interval = static_cast<std::size_t>(state.range(1));
  s.escape_interval = static_cast<std::size_t>(state.range(2));
  for (auto _ : state) {
    state.PauseTiming();
    turgor::Cell cell = start;
    state.ResumeTiming();
    (void)turgor::relax(cell, s);  // ends at the cap
    benchmark::DoNotOptimize(cell.fluid().position.data());
  }
  state.counters["us_per_step"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * 1000.0 * 1e-6,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(relax_guards)->Name("relax_guards/off")->Args({96, 0, 0})->Args({24, 0, 0})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(relax_guards)->Name("relax_guards/default")->Args({96, 10, 100})->Args({24, 10, 100})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(relax_guards)->Name("relax_guards/every_step")->Args({96, 1, 1})->Args({24, 1, 1})->Unit(benchmark::kMillisecond)->UseRealTime();
