// Value + derivative (kernel/NAME) and value + gradient vector (kernel/NAME/value_gradient) of
// each smoothing kernel, ns per evaluation (a raw loop as baseline).
//
//   turgor_bench --benchmark_filter=kernel
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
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

/// W plus grad_i W (the vector the SPH pair loop needs) for separations x_ij at random angles.
template <class Kernel>
void kernel_value_and_gradient(benchmark::State& state) {
  const std::vector<double> r = radii();
  std::vector<turgor::Vec2> x;
  x.reserve(r.size());
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * turgor::pi);
  for (double ri : r) {
    const double a = angle(rng);
    x.emplace_back(ri * std::cos(a), ri * std::sin(a));
  }
  const Kernel k{};
  turgor::Vec2 sink = turgor::Vec2::Zero();
  for (auto _ : state) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const turgor::Vec2 g = k.gradient(x[i], r[i], 1.0);
      sink += g;
      sink.x() += k.value(r[i], 1.0);
    }
    benchmark::DoNotOptimize(sink.data());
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
BENCHMARK(kernel_value_and_gradient<turgor::QuarticKernel>)->Name("kernel/quartic/value_gradient");
BENCHMARK(kernel_value_and_gradient<turgor::CubicSplineKernel>)->Name("kernel/cubic_spline/value_gradient");
BENCHMARK(kernel_value_and_gradient<turgor::WendlandC2Kernel>)->Name("kernel/wendland_c2/value_gradient");
BENCHMARK(kernel_baseline_sum)->Name("kernel/baseline_read");
