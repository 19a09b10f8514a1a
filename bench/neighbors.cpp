// Neighbour search: build + one pass over every pair within the cutoff, for points on a
// jittered square lattice (spacing 1, jitter 0.05 per axis) with the fluid's cutoff 2h =
// 2.6 (about 20 neighbours per point). Counters: ns_per_particle (build + pairs, per point)
// and pairs_per_particle.
//
//   turgor_bench --benchmark_filter=neighbors
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <span>
#include <vector>

#include <turgor/neighbors/brute_force.hpp>
#include <turgor/neighbors/cell_list.hpp>

namespace {

constexpr double cutoff = 2.6;

std::vector<turgor::Vec2> jittered_lattice(long n) {
  const long side = std::lround(std::ceil(std::sqrt(static_cast<double>(n))));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  std::vector<turgor::Vec2> p;
  p.reserve(static_cast<std::size_t>(n));
  for (long k = 0; k < n; ++k)
    p.emplace_back(static_cast<double>(k % side) + u(rng), static_cast<double>(k / side) + u(rng));
  return p;
}

template <class Search>
void neighbor_search(benchmark::State& state) {
  const std::vector<turgor::Vec2> points = jittered_lattice(state.range(0));
  const std::span<const turgor::Vec2> span(points);
  Search search;
  long pairs = 0;
  for (auto _ : state) {
    search.build(span, cutoff);
    pairs = 0;
    search.for_each_pair(span, [&pairs](int, int, const turgor::Vec2&, double) { ++pairs; });
    benchmark::DoNotOptimize(pairs);
  }
  const auto n = static_cast<double>(points.size());
  state.counters["particles"] = n;
  state.counters["pairs_per_particle"] = static_cast<double>(pairs) / n;
  state.counters["ns_per_particle"] = benchmark::Counter(
      n * static_cast<double>(state.iterations()) * 1e-9,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(neighbor_search<turgor::CellList>)
    ->Name("neighbors/cell_list")
    ->ArgName("N")
    ->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000)
    ->UseRealTime();
BENCHMARK(neighbor_search<turgor::BruteForceNeighbors>)
    ->Name("neighbors/brute_force")
    ->ArgName("N")
    ->Arg(1000)->Arg(3000)->Arg(10000)->Arg(30000)
    ->UseRealTime();
