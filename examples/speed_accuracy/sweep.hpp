#pragma once
// The speed_accuracy sweep: the settings it varies around a baseline (sweep()), one run of a
// setting on the apple cell or the 23-cell tissue over the drying protocol
// (turgor/protocol/series.hpp: fresh, then X/X0 = 0.8, 0.6, 0.4, 0.3 or straight to 0.3), and
// the table of the runs (write_csv). main.cpp holds the options and the loop.
//
// Two cases, the apple single cell and the 23-cell apple tissue (uniform drying, osmotic),
// relaxed fresh and then dried to X/X0 = 0.3. Around a baseline (the study's defaults at the
// case's base resolution) one setting changes at a time:
//   resolution      wall particles per cell: base / 2 (if >= 24), base, 2 base (fluid by the
//                   lattice rule)
//   kernel          quartic (baseline), cubic_spline, wendland_c2
//   dt_factor       the factor on the stable step (the CFL-type factor on every dt limit): 1, 0.5
//   K               the fluid's compression modulus: x0.5, x1, x2
//   tolerance       both convergence tolerances (area drift, KE): x10, x1, x0.1
//   kinetic_damping on (10, dried states, the study's default) / off
//   continuation    on (through 0.8, 0.6, 0.4 to 0.3, as the study) / off (straight to 0.3)
//   wall_inertia    x1 (baseline) / x4 (the wall-mass-scaling lever)
// Every row is measured against one reference run per case: finest resolution, smallest
// dt_factor, largest K, tightest tolerance, quartic kernel, every lever off (the tissue's
// keeps continuation and kinetic damping: see sweep() below).
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <sstream>
#include <stop_token>
#include <string>
#include <vector>

#include <turgor/materials/materials.hpp>
#include <turgor/protocol/checkpoints.hpp>
#include <turgor/protocol/series.hpp>
#include <turgor/turgor.hpp>

namespace speed_accuracy {

namespace fs = std::filesystem;

using Observer = std::function<void(const turgor::RelaxationProgress&)>;

/// One point of the sweep: everything a run depends on.
struct Config {
  int wall_particles = 96;
  std::string kernel = "quartic";
  double dt_factor = 1.0;
  double k_scale = 1.0;
  double tolerance_scale = 1.0;
  bool kinetic_damping = true;
  bool continuation = true;
  double wall_inertia = 1.0;
  turgor::RelaxationSolver relaxation = turgor::RelaxationSolver::quasi_static;
};

struct Point {
  std::string setting;  // the one setting changed ("baseline", "reference" for the others)
  std::string value;
  Config config;
};

/// The baseline and one-at-a-time variations around it, then the reference. The tissue's
/// reference keeps continuation and kinetic damping on: taken straight from fresh to 0.3 at
/// its settings, fluid escaped the centre cell's wall (escape guard, step 7,100 of the dried
/// state), and without kinetic damping the tissue's slow fluid sloshing holds KE/E_ref near
/// 1e-6, ten times the reference's tolerance (docs/speed_accuracy.md). The reference keeps
/// the preset's K (60 MPa, where the density error is already <= 1 % at 96 wall particles): at
/// K x 2 the coarse cell taken straight to 0.3 did not converge to the tolerance x 0.1, its
/// force residual still at 1-4e-3 after 2,000,000 steps (smoke run, 48 wall particles).
std::vector<Point> sweep(int base, const std::set<std::string>& settings, bool tissue,
                         turgor::RelaxationSolver solver = turgor::RelaxationSolver::quasi_static) {
  const Config b{.wall_particles = base, .relaxation = solver};
  const turgor::RelaxationSolver other = solver == turgor::RelaxationSolver::quasi_static
                                             ? turgor::RelaxationSolver::dynamic
                                             : turgor::RelaxationSolver::quasi_static;
  std::vector<Point> pts{{"baseline", "paper", b}};
  const auto add = [&](const std::string& s, const std::string& v, auto&& change) {
    if (!settings.empty() && !settings.contains(s)) return;
    Config c = b;
    change(c);
    pts.push_back({s, v, c});
  };
  if (base / 2 >= 24) {  // below 24 wall particles (4 a side) a cell is not worth timing
    add("resolution", std::to_string(base / 2), [&](Config& c) { c.wall_particles = base / 2; });
  } else if (settings.empty() || settings.contains("resolution")) {
    std::fprintf(stderr, "speed_accuracy: base %d: no resolution point at %d (< 24 wall particles)\n",
                 base, base / 2);
  }
  add("resolution", std::to_string(2 * base), [&](Config& c) { c.wall_particles = 2 * base; });
  add("kernel", "cubic_spline", [](Config& c) { c.kernel = "cubic_spline"; });
  add("kernel", "wendland_c2", [](Config& c) { c.kernel = "wendland_c2"; });
  add("dt_factor", "0.5", [](Config& c) { c.dt_factor = 0.5; });
  add("K", "x0.5", [](Config& c) { c.k_scale = 0.5; });
  add("K", "x2", [](Config& c) { c.k_scale = 2.0; });
  add("tolerance", "x10", [](Config& c) { c.tolerance_scale = 10.0; });
  add("tolerance", "x0.1", [](Config& c) { c.tolerance_scale = 0.1; });
  add("kinetic_damping", "off", [](Config& c) { c.kinetic_damping = false; });
  add("continuation", "off", [](Config& c) { c.continuation = false; });
  add("wall_inertia", "x4", [](Config& c) { c.wall_inertia = 4.0; });
  add("relaxation", std::string(turgor::name(other)), [&](Config& c) { c.relaxation = other; });
  pts.push_back({"reference", "all", Config{.wall_particles = 2 * base,
                                            .kernel = "quartic",
                                            .dt_factor = 0.5,
                                            .k_scale = 1.0,
                                            .tolerance_scale = 0.1,
                                            .kinetic_damping = tissue,
                                            .continuation = tissue,
                                            .wall_inertia = 1.0,
                                            .relaxation = solver}});
  return pts;
}

template <class K>
struct KernelPolicies : turgor::DefaultCellPolicies {
  using kernel = K;
};

/// What a run measured: the case's means at X/X0 = 0.3 of each cell's ratio to its own fresh
/// state (solidity: the mean itself).
struct Outcome {
  double wall_s = 0.0;
  std::size_t steps = 0;
  double a = 0.0, p = 0.0, r = 0.0, solidity = 0.0;
  bool converged = true;
  bool interrupted = false;
  std::size_t resumed_states = 0;  // loaded from their checkpoints (--resume): wall_s leaves them out
  std::string failure;  // an InstabilityError's message: the run stopped, no metrics
};

turgor::materials::Material material_for(const Config& c) {
  turgor::materials::Material m = turgor::materials::material("apple", c.wall_particles);
  m.cell.compression_modulus *= c.k_scale;
  m.cell.wall_inertia_scale = c.wall_inertia;
  return m;
}

turgor::RelaxationSettings settings_for(const Config& c, std::size_t max_steps) {
  // The programs' relaxation (scene::relaxation_settings): the residual criterion for both
  // solvers, every tolerance scaled together, and the programs' step and viscosity while FIRE
  // relaxes a dried state (quasi_static_settings(): the predictor leapfrog, x 0.1; the fresh
  // inflation goes back to the leapfrog). Unlike the programs, no FIRE fallback in the fresh state.
  turgor::RelaxationSettings s;
  s.solver = c.relaxation;
  s.integrator = turgor::quasi_static_settings().integrator;
  s.fire.fluid_damping = turgor::quasi_static_settings().fire.fluid_damping;
  s.max_steps = max_steps;
  s.force_tolerance = 1e-3 * c.tolerance_scale;
  s.pressure_tolerance *= c.tolerance_scale;
  s.kinetic_energy_tolerance *= c.tolerance_scale;
  s.check_interval = 50;
  s.dt_factor = c.dt_factor;
  return s;
}

std::vector<double> states_for(const Config& c) {
  return c.continuation ? std::vector<double>{0.8, 0.6, 0.4, 0.3} : std::vector<double>{0.3};
}

/// The drying protocol (turgor/protocol/series.hpp) for one run: each state's steps are
/// summed into `out` and a step cap is reported.
inline turgor::protocol::DryingProtocol protocol_for(std::stop_source& stop, Outcome& out,
                                                    const turgor::protocol::CheckpointStore* store) {
  turgor::protocol::DryingProtocol p(stop.get_token(), store);
  p.on_state = [&out](const std::string&, const turgor::protocol::StateOutcome& o) {
    out.steps += o.steps;
    if (o.loaded) ++out.resumed_states;
    if (o.status == turgor::RelaxationStatus::step_cap) std::fprintf(stderr, "      %s\n", o.message.c_str());
  };
  return p;
}

/// Relaxes `system` (a cell or a tissue) fresh, then dries it through the states of `c`
/// (osmotic); returns each cell's fresh shape, or nothing when interrupted.
template <class System, class Prepare>
std::optional<std::vector<turgor::geometry::ShapeMetrics>> dry(System& system, const Config& c, std::size_t max_steps,
                                                               std::stop_source& stop, const Observer& observer,
                                                               const turgor::protocol::CheckpointStore* store,
                                                               Outcome& out, Prepare&& prepare) {
  const turgor::protocol::DryingProtocol p = protocol_for(stop, out, store);
  turgor::RelaxationSettings s = settings_for(c, max_steps);
  s.observer = observer;
  const auto fresh_run = p.relax_fresh(system, "fresh", "fresh", turgor::fresh_inflation_settings(s));
  out.converged = fresh_run.converged() && out.converged;
  out.interrupted = fresh_run.interrupted();
  if (out.interrupted) return std::nullopt;
  std::vector<turgor::geometry::ShapeMetrics> fresh;
  if constexpr (requires { system.cells(); }) {
    for (const auto& cell : system.cells()) fresh.push_back(cell.shape());
  } else {
    fresh.push_back(system.shape());
  }
  s.kinetic_damping_interval = c.kinetic_damping && c.relaxation == turgor::RelaxationSolver::dynamic ? 10 : 0;
  const auto name = [](double x) { return turgor::protocol::state_tag(x); };
  out.interrupted = !p.dry_through(system, states_for(c), prepare, name, name, s,
                                   [&](double, const turgor::protocol::StateOutcome& o) {
                                     out.converged = o.converged() && out.converged;
                                   });
  if (out.interrupted) return std::nullopt;
  return fresh;
}

template <class Policies>
Outcome run_cell(const Config& c, std::size_t max_steps, std::stop_source& stop,
                 const Observer& observer, const turgor::protocol::CheckpointStore* store) {
  Outcome out;
  turgor::BasicCell<Policies> cell(material_for(c).cell);
  const auto reading = turgor::materials::for_material(turgor::WaterContentDrying{}, material_for(c));
  const auto fresh = dry(cell, c, max_steps, stop, observer, store, out, [&](auto& s, double x) {
    turgor::prepare_dried_state(s, x, reading);
  });
  if (!fresh) return out;
  const turgor::geometry::ShapeMetrics now = cell.shape();
  out.a = now.area / (*fresh)[0].area;
  out.p = now.perimeter / (*fresh)[0].perimeter;
  out.r = now.roundness / (*fresh)[0].roundness;
  out.solidity = now.solidity;
  return out;
}

template <class Policies>
Outcome run_tissue(const Config& c, std::size_t max_steps, std::stop_source& stop,
                   const Observer& observer, const turgor::protocol::CheckpointStore* store) {
  Outcome out;
  const turgor::materials::Material m = material_for(c);
  const turgor::TissueLayout layout = turgor::paper_tissue_layout(
      turgor::lattice_pitch(m.cell.hexagon_perimeter, m.tissue.pectin_thickness));
  turgor::BasicTissue<Policies> t(m.cell, layout, m.tissue);
  const turgor::CaseHardeningProfile uniform = turgor::CaseHardeningProfile::uniform();
  const auto fresh = dry(t, c, max_steps, stop, observer, store, out, [&](auto& s, double x) {
    s.prepare_dried_state(x, uniform, turgor::materials::for_material(turgor::WaterContentDrying{}, m));
  });
  if (!fresh) return out;
  const double n = static_cast<double>(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const turgor::geometry::ShapeMetrics now = t.cells()[i].shape();
    out.a += now.area / (*fresh)[i].area / n;
    out.p += now.perimeter / (*fresh)[i].perimeter / n;
    out.r += now.roundness / (*fresh)[i].roundness / n;
    out.solidity += now.solidity / n;
  }
  return out;
}

/// Runs `c` with its kernel; `store` (may be null) checkpoints every finished state of the run
/// and, resuming, loads it (an interrupted sweep keeps the states it finished).
template <template <class> class Run>
Outcome run_with_kernel(const Config& c, std::size_t max_steps, std::stop_source& stop,
                        const Observer& observer, const turgor::protocol::CheckpointStore* store = nullptr) {
  if (c.kernel == "quartic") return Run<turgor::DefaultCellPolicies>{}(c, max_steps, stop, observer, store);
  if (c.kernel == "cubic_spline")
    return Run<KernelPolicies<turgor::CubicSplineKernel>>{}(c, max_steps, stop, observer, store);
  return Run<KernelPolicies<turgor::WendlandC2Kernel>>{}(c, max_steps, stop, observer, store);
}
template <class P>
struct CellRun {
  Outcome operator()(const Config& c, std::size_t n, std::stop_source& s, const Observer& o,
                     const turgor::protocol::CheckpointStore* store) const {
    return run_cell<P>(c, n, s, o, store);
  }
};
template <class P>
struct TissueRun {
  Outcome operator()(const Config& c, std::size_t n, std::stop_source& s, const Observer& o,
                     const turgor::protocol::CheckpointStore* store) const {
    return run_tissue<P>(c, n, s, o, store);
  }
};

/// What a point's checkpoints must agree on with the run that resumes from them.
inline turgor::io::CheckpointMetadata fingerprint(const std::string& case_name, const Point& pt, std::size_t max_steps) {
  const Config& c = pt.config;
  char buf[256];
  std::snprintf(buf, sizeof buf, "n_w %d kernel %s dt %.17g K %.17g tol %.17g kd %d cont %d wi %.17g relax %s max_steps %zu",
                c.wall_particles, c.kernel.c_str(), c.dt_factor, c.k_scale, c.tolerance_scale, c.kinetic_damping ? 1 : 0,
                c.continuation ? 1 : 0, c.wall_inertia, std::string(turgor::name(c.relaxation)).c_str(), max_steps);
  const turgor::RelaxationSettings s = settings_for(c, max_steps);
  // "criterion": points judged before version 0.7 were not confirmed at rest (docs/solver.md).
  return {{"format", "speed_accuracy 1"}, {"case", case_name}, {"point", pt.setting + "=" + pt.value}, {"config", buf},
          {"criterion", std::string(turgor::criterion_name(s))},
          // the step: before version 0.14 the dynamic solver stepped with the leapfrog
          {"integrator", std::string(turgor::name(turgor::resolved_integrator(s)))}};
}

struct Row {
  std::string case_name;
  Point point;
  Outcome outcome;
};

/// Writes the rows as DIR/speed_accuracy.csv: a complete sweep's table always, a partial one
/// (`complete` false: a sweep still going or interrupted) only when the file there does not
/// hold more rows (io::CsvTable::write_unless_shorter).
inline void write_csv(const std::vector<Row>& rows, const fs::path& path, bool complete) {
  turgor::io::CsvTable table({"case", "setting", "value", "wall_s", "steps", "A_A0", "P_P0", "R_R0",
                              "solidity", "err_A", "err_P", "err_R", "err_solidity", "converged",
                              "wall_particles", "relaxation", "resumed_states", "outcome"});
  for (const Row& r : rows) {
    // The reference of the row's case, when it has run (it runs last).
    const Row* ref = nullptr;
    for (const Row& q : rows)
      if (q.case_name == r.case_name && q.point.setting == "reference") ref = &q;
    const auto err = [&](double v, double rv) -> std::optional<double> {
      if (ref == nullptr || !std::isfinite(v) || !std::isfinite(rv)) return std::nullopt;
      return std::abs(v - rv);
    };
    const auto value = [](double v) -> std::optional<double> {
      if (!std::isfinite(v)) return std::nullopt;
      return v;
    };
    const Outcome& o = r.outcome;
    const std::string outcome =
        !o.failure.empty() ? "unstable" : (o.converged ? "equilibrium" : "step_cap");
    table.add_row({r.case_name, r.point.setting, r.point.value, o.wall_s, o.steps, value(o.a),
                   value(o.p), value(o.r), value(o.solidity), err(o.a, ref ? ref->outcome.a : 0.0),
                   err(o.p, ref ? ref->outcome.p : 0.0), err(o.r, ref ? ref->outcome.r : 0.0),
                   err(o.solidity, ref ? ref->outcome.solidity : 0.0), o.converged,
                   r.point.config.wall_particles, std::string(turgor::name(r.point.config.relaxation)), o.resumed_states, outcome});
  }
  if (complete) table.write(path);
  else (void)table.write_unless_shorter(path);
}

/// The comma-separated items of `s`, empty ones dropped.
inline std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace speed_accuracy
