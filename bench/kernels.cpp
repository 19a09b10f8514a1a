// Value + derivative of each smoothing kernel, ns per evaluation (a raw loop as baseline).
//
//   turgor_bench --benchmark_filter=kernel
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <turgor/turgor.hpp>

namespace {

std::vector<double> radii() {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 2.2);
  std::vector<double> r(4096);
  for (double& x : r) x = u(rng);
  return r;
}

template <class Kernel>
void kernel_value_and_derivative(benchmark::State& state) {
  const std::vector<double> r = radii();
  const Kernel k{};
  double sink = 0.0;
  for (auto _ : state) {
    for (double x : r) {
      const auto s = k.value_and_derivative(x, 1.0);
      sink += s.value + s.derivative;
    }
    benchmark::DoNotOptimize(sink);
  }
  state.counters["ns_per_evaluation"] = benchmark::Counter(
      static_cast<double>(r.size()) * static_cast<double>(state.iterations()) * 1e-9,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

/// Baseline: a loop that only reads the radii.
void kernel_baseline_sum(benchmark::State& state) {
  const std::vector<double> r = radii();
  double sink = 0.0;
  for (auto _ : state) {
    for (double x : r) sink += x;
    benchmark::DoNotOptimize(sink);
  }
  state.counters["ns_per_evaluation"] = benchmark::Counter(
      static_cast<double>(r.size()) * static_cast<double>(state.iterations()) * 1e-9,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(kernel_value_and_derivative<turgor::QuarticKernel>)->Name("kernel/quartic");
BENCHMARK(kernel_value_and_derivative<turgor::CubicSplineKernel>)->Name("kernel/cubic_spline");
BENCHMARK(kernel_value_and_derivative<turgor::WendlandC2Kernel>)->Name("kernel/wendland_c2");
BENCHMARK(kernel_baseline_sum)->Name("kernel/baseline_read");
