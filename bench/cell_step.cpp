// One step of a single apple cell with every term, and with each optional term dropped at
// compile time. A dropped term must save its share: compare the rows as ratios in one run.
//
//   turgor_bench --benchmark_filter=cell_step
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <random>
#include <vector>

#include <turgor/turgor.hpp>

#include "common.hpp"

namespace {

struct NoBendingPolicies : turgor::DefaultCellPolicies {
  using vertex_terms = turgor::TermList<>;  // no bending
};
struct NoContractionPolicies : turgor::DefaultCellPolicies {
  using bond_terms = turgor::TermList<turgor::WallSpring, turgor::WallDashpot>;  // no contraction
};
struct NoOsmosisPolicies : turgor::DefaultCellPolicies {
  using particle_terms = turgor::TermList<>;  // no mass transfer
};
struct NoAttractionPolicies : turgor::DefaultCellPolicies {
  using fluid_wall_terms = turgor::TermList<turgor::FluidWallRepulsion>;  // no attraction
};
struct BarePolicies : turgor::DefaultCellPolicies {
  using vertex_terms = turgor::TermList<>;  // no bending
  using bond_terms = turgor::TermList<turgor::WallSpring, turgor::WallDashpot>;  // no contraction
  using particle_terms = turgor::TermList<>;  // no mass transfer
  using fluid_wall_terms = turgor::TermList<turgor::FluidWallRepulsion>;  // no attraction
};

// Neighbour search: the cell list rebuilt every step (the search before the Verlet list) and
// the Verlet list at several skins (fractions of the cutoff). Every Verlet row computes
// bitwise the same trajectory; only the cost differs.
struct CellListPolicies : turgor::DefaultCellPolicies {
  using neighbor_search = turgor::CellList;
};
template <int SkinPercent>
struct Skin : turgor::VerletList {
  Skin() : turgor::VerletList(SkinPercent / 100.0) {}
};
template <int SkinPercent>
struct SkinPolicies : turgor::DefaultCellPolicies {
  using neighbor_search = Skin<SkinPercent>;
};

/// A cell in a dried osmotic state (X/X0 = 0.8), so contraction and osmosis are active.
template <class Policies>
turgor::BasicCell<Policies> prepared_cell(int wall_particles) {
  turgor::BasicCell<Policies> cell(turgor::materials::apple(wall_particles));
  const double dt = cell.time_step_limits().stable();
  for (int i = 0; i < 3000; ++i) cell.step(dt);
  cell.set_fresh_reference();
  turgor::prepare_dried_state(cell, 0.8, turgor::OsmoticDrying{});
  const double dried_dt = cell.time_step_limits().stable();  // lighter, contracting wall
  for (int i = 0; i < 500; ++i) cell.step(dried_dt);
  return cell;
}

/// Times steps of `cell` and sets the per-particle counters; returns the particle count.
template <class CellT>
double time_steps(benchmark::State& state, CellT& cell) {
  const double dt = 0.5 * cell.time_step_limits().stable();
  for (auto _ : state) {
    cell.step(dt);
    benchmark::DoNotOptimize(cell.fluid().position.data());
  }
  // fluid + wall + virtual (wall-midpoint) particles: every point of the neighbour search.
  const double particles = static_cast<double>(cell.fluid().size() + 2 * cell.wall().size());
  turgor_bench::set_step_counters(state, particles, static_cast<double>(cell.fluid().size()));
  return particles;
}

template <class Policies>
void cell_step(benchmark::State& state) {
  const double heap0 = turgor_bench::heap_bytes();
  auto cell = prepared_cell<Policies>(static_cast<int>(state.range(0)));
  const double heap = turgor_bench::heap_bytes() - heap0 + static_cast<double>(sizeof(cell));
  const double particles = time_steps(state, cell);
  state.counters["bytes_per_particle"] = heap / particles;
  if constexpr (requires { cell.neighbors().rebuilds(); }) {
    const auto& n = cell.neighbors();
    state.counters["steps_per_rebuild"] =
        static_cast<double>(n.builds()) / static_cast<double>(std::max<std::size_t>(n.rebuilds(), 1));
  }
}

/// Spatial order: the same prepared cell with its fluid particles stored in a random order
/// (fixed seed) instead of the lattice's row order, so every neighbour access jumps in memory.
void cell_step_shuffled(benchmark::State& state) {
  auto cell = prepared_cell<turgor::DefaultCellPolicies>(static_cast<int>(state.range(0)));
  turgor::FluidParticles& f = cell.fluid();
  std::vector<std::size_t> order(f.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::shuffle(order.begin(), order.end(), std::mt19937(42));
  const auto permute = [&](auto& v) {
    auto copy = v;
    for (std::size_t i = 0; i < order.size(); ++i) v[i] = copy[order[i]];
  };
  permute(f.position), permute(f.velocity), permute(f.acceleration), permute(f.density);
  permute(f.density_rate), permute(f.mass), permute(f.mass_rate), permute(f.pressure);
  time_steps(state, cell);
}

/// The step with the velocity-dependent share of the accelerations kept apart
/// (BasicCell::set_split_velocity_forces, what FireSettings::power_at_rest needs), against
/// cell_step/full at the same size.
void cell_step_split(benchmark::State& state) {
  auto cell = prepared_cell<turgor::DefaultCellPolicies>(static_cast<int>(state.range(0)));
  cell.set_split_velocity_forces(true);
  time_steps(state, cell);
}

}  // namespace

BENCHMARK(cell_step_shuffled)->Name("cell_step/shuffled_fluid")->Arg(96)->Arg(192)->UseRealTime();
BENCHMARK(cell_step<turgor::DefaultCellPolicies>)->Name("cell_step/full")->Arg(192)->UseRealTime();
BENCHMARK(cell_step<turgor::DefaultCellPolicies>)->Name("cell_step/full")->Arg(96)->Arg(48)->UseRealTime();
BENCHMARK(cell_step_split)->Name("cell_step/split_velocity_forces")->Arg(96)->UseRealTime();
BENCHMARK(cell_step<CellListPolicies>)->Name("cell_step/cell_list")->Arg(96)->Arg(48)->UseRealTime();
BENCHMARK(cell_step<SkinPolicies<0>>)->Name("cell_step/skin:0.00")->Arg(96)->UseRealTime();
BENCHMARK(cell_step<SkinPolicies<5>>)->Name("cell_step/skin:0.05")->Arg(96)->UseRealTime();
BENCHMARK(cell_step<SkinPolicies<10>>)->Name("cell_step/skin:0.10")->Arg(96)->UseRealTime();
BENCHMARK(cell_step<SkinPolicies<15>>)->Name("cell_step/skin:0.15")->Arg(96)->UseRealTime();
BENCHMARK(cell_step<SkinPolicies<25>>)->Name("cell_step/skin:0.25")->Arg(96)->UseRealTime();
BENCHMARK(cell_step<SkinPolicies<40>>)->Name("cell_step/skin:0.40")->Arg(96)->UseRealTime();
BENCHMARK(cell_step<NoBendingPolicies>)->Name("cell_step/no_bending")->Arg(96)->UseRealTime();
BENCHMARK(cell_step<NoContractionPolicies>)->Name("cell_step/no_contraction")->Arg(96)->UseRealTime();
BENCHMARK(cell_step<NoOsmosisPolicies>)->Name("cell_step/no_osmosis")->Arg(96)->UseRealTime();
BENCHMARK(cell_step<NoAttractionPolicies>)->Name("cell_step/no_attraction")->Arg(96)->UseRealTime();
BENCHMARK(cell_step<BarePolicies>)->Name("cell_step/none_of_the_four")->Arg(96)->UseRealTime();
