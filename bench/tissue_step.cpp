// One step of a tissue of 23 (the paper's layout), 100, 400 and 1,600 cells (10 x 10, 20 x 20,
// 40 x 40 blocks) of apple cells at the paper's resolution (96 wall particles per cell).
// Relaxing a tissue takes far longer than a benchmark may, so each is timed after
// `warmup_steps` steps from the initial hexagons at the stable step (the cells have started
// to round off; the neighbour counts, which set the cost, are those of a working tissue).
// Particle counts, as for cell_step: fluid + wall + virtual (wall-midpoint) particles.
//
//   turgor_bench --benchmark_filter=tissue_step
// scripts/bench_report.py fits the growth exponent of cost with particle count.
#include <benchmark/benchmark.h>

#include <memory>

#include <turgor/materials/apple.hpp>
#include <turgor/tissue/tissue.hpp>

#include "common.hpp"

namespace {

constexpr int warmup_steps = 200;

turgor::TissueLayout layout_of(int cells, double pitch) {
  switch (cells) {
    case 23: return turgor::paper_tissue_layout(pitch);
    case 100: return turgor::block_layout(10, 10, pitch);
    case 400: return turgor::block_layout(20, 20, pitch);
    case 1600: return turgor::block_layout(40, 40, pitch);
    default: return turgor::block_layout(1, cells, pitch);
  }
}

template <class T>
struct Prepared {
  int cells = 0;
  int wall = 0;
  double heap = 0.0;  // bytes held by the tissue
  std::unique_ptr<T> tissue;
};

/// The warmed-up tissue of the last request, reused by the next benchmark of the same size
/// (the threads:1 and threads:2 rows share one warm-up; the state keeps evolving).
template <class T>
T& prepared_tissue(int cells, int wall, double& heap) {
  static Prepared<T> cache;
  if (cache.tissue && cache.cells == cells && cache.wall == wall) {
    heap = cache.heap;
    return *cache.tissue;
  }
  cache.tissue.reset();
  const double heap0 = turgor_bench::heap_bytes();
  const turgor::CellParameters p = turgor::materials::apple(wall);
  const turgor::TissueParameters tp{};
  auto t = std::make_unique<T>(
      p, layout_of(cells, turgor::lattice_pitch(p.hexagon_perimeter, tp.pectin_thickness)), tp);
  const double dt = t->time_step_limits().stable();
  for (int i = 0; i < warmup_steps; ++i) t->step(dt);
  cache = Prepared<T>{cells, wall, turgor_bench::heap_bytes() - heap0, std::move(t)};
  heap = cache.heap;
  return *cache.tissue;
}

template <class T>
void tissue_step(benchmark::State& state) {
  const int cells = static_cast<int>(state.range(0));
  const int wall = static_cast<int>(state.range(1));
  const turgor_bench::ScopedThreads scoped(static_cast<int>(state.range(2)));
  double heap = 0.0;
  T& tissue = prepared_tissue<T>(cells, wall, heap);
  const double dt = tissue.time_step_limits().stable();
  for (auto _ : state) {
    tissue.step(dt);
    benchmark::DoNotOptimize(tissue.cells().data());
  }
  double particles = 0.0, fluid = 0.0;
  for (const auto& c : tissue.cells()) {
    fluid += static_cast<double>(c.fluid().size());
    particles += static_cast<double>(c.fluid().size() + 2 * c.wall().size());
  }
  turgor_bench::set_step_counters(state, particles, fluid);
  state.counters["cells"] = cells;
  state.counters["threads"] = turgor_bench::ScopedThreads::current();
  state.counters["warmup_steps"] = warmup_steps;
  state.counters["bytes_per_particle"] = heap / particles;
}

}  // namespace

// The neighbour search before the Verlet list: every cell's cell list rebuilt every step.
struct CellListPolicies : turgor::DefaultCellPolicies {
  using neighbor_search = turgor::CellList;
};
BENCHMARK(tissue_step<turgor::BasicTissue<CellListPolicies>>)
    ->Name("tissue_step_cell_list")
    ->ArgNames({"cells", "wall", "threads"})
    ->Args({23, 96, 1})
    ->Args({23, 96, 2})
    ->UseRealTime();

BENCHMARK(tissue_step<turgor::Tissue>)
    ->Name("tissue_step")
    ->ArgNames({"cells", "wall", "threads"})
    ->Args({23, 96, 1})
    ->Args({23, 96, 2})
    ->Args({100, 96, 1})
    ->Args({100, 96, 2})
    ->Args({400, 96, 1})
    ->Args({400, 96, 2})
    ->Args({1600, 96, 1})
    ->Args({1600, 96, 2})
    ->UseRealTime();
