// single_cell: one apple cell, relaxed fresh, then dried to X/X0 = 0.8, 0.6, 0.4, 0.3.
//
// Each dried state starts from the previous equilibrium (DESIGN.md "Drying"): the fluid and
// wall masses are set for the state, the drying method imposes turgor, osmotic potential and
// permeability, and the cell relaxes again. The table on stdout and DIR/single_cell.csv have
// one row per state, fresh first; DIR/single_cell_<x>.vtp are ParaView snapshots.
//
// Every parameter can come from a TOML scene file (--scene FILE, docs/scene.md); options given
// on the command line override the file, and --print-scene prints the merged scene and exits.
// DIR/scene.toml records the effective scene of each run.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <turgor/turgor.hpp>
#include <turgor/materials/materials.hpp>
#include <turgor/scene/scene.hpp>

namespace {

struct Row {
  double x = 1.0;
  turgor::geometry::ShapeMetrics shape{};
  double mean_pressure = 0.0, imposed_turgor = 0.0, fluid_mass_ratio = 1.0, density_error = 0.0;
  double laplace_ratio = NAN, dt = 0.0, height = 0.0, seconds = 0.0, fluid_fill = 1.0;
  double mass_spread = 1.0;
  std::size_t steps = 0, escaped = 0;
  bool converged = false;
  std::string limiting;
};

template <class CellT>
Row measure(const CellT& cell, double x, std::size_t steps, bool converged, double dt,
            double seconds, double fresh_mass, const std::string& limiting) {
  Row r;
  r.x = x;
  r.shape = cell.shape();
  r.mean_pressure = cell.mean_pressure();
  r.imposed_turgor = cell.state().turgor;
  r.fluid_mass_ratio = fresh_mass > 0.0 ? cell.total_fluid_mass() / fresh_mass : 1.0;
  r.density_error = cell.density_error();
  // Young-Laplace: mean wall tension against P R Z with R the equivalent radius; empty when
  // the state imposes no turgor (the fixed-mass reading), where the law does not apply.
  const double load = r.mean_pressure * 0.5 * r.shape.feret_diameter * cell.height();
  if (cell.state().turgor > 0.0) r.laplace_ratio = cell.mean_wall_tension() / load;
  r.dt = dt;
  r.height = cell.height();
  r.steps = steps;
  r.converged = converged;
  r.escaped = cell.escaped_fluid_count();
  r.fluid_fill = cell.fluid_fill();
  const auto [lo, hi] = std::minmax_element(cell.fluid().mass.begin(), cell.fluid().mass.end());
  r.mass_spread = *hi / *lo;
  r.seconds = seconds;
  r.limiting = limiting;
  return r;
}

std::string state_tag(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  return buf;
}

/// The built-in defaults: the apple cell at 96 wall particles, fixed-mass drying to
/// X/X0 = 0.8, 0.6, 0.4, 0.3. A scene file and the command line change them.
turgor::scene::Scene default_scene() {
  turgor::scene::Scene s;
  s.material = "apple";
  s.method = turgor::scene::Method::fixed_mass;
  s.states = {1.0, 0.8, 0.6, 0.4, 0.3};
  s.output.directory = "single_cell_out";
  s.relaxation.max_steps = 400000;
  return s;
}

/// Draws DIR/single_cell.png with scripts/plot_single_cell.py when Debian's Python and
/// matplotlib are there; says so and carries on when they are not.
void plot(const std::filesystem::path& out) {
  const std::filesystem::path script = std::filesystem::path(TURGOR_SCRIPTS_DIR) / "plot_single_cell.py";
  if (!std::filesystem::exists("/usr/bin/python3") || !std::filesystem::exists(script)) {
    std::fprintf(stderr, "single_cell: no /usr/bin/python3 or %s: skipping the figure\n",
                 script.c_str());
    return;
  }
  const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + out.string() + "'";
  if (std::system(cmd.c_str()) != 0)
    std::fprintf(stderr, "single_cell: the figure script failed (is python3-matplotlib installed?)\n");
}

template <class Method>
int run(const Method& method, const turgor::scene::Scene& scene) {
  using clock = std::chrono::steady_clock;
  const std::filesystem::path out = scene.output.directory;
  const turgor::CellParameters params = turgor::scene::to_material(scene).cell;
  turgor::Cell cell(params);
  std::filesystem::create_directories(out);
  turgor::io::write_atomically(out / "scene.toml",
                               [&](std::ostream& o) { o << turgor::scene::to_toml(scene); });
  std::fprintf(stderr, "single_cell: %zu fluid + %zu wall particles, method %s\n",
               cell.fluid().size(), cell.wall().size(), std::string(Method::name).c_str());

  // The fresh state first, then the scene's dried states from wettest to driest, each
  // starting from the previous equilibrium.
  std::vector<double> states{1.0};
  for (double x : scene.states)
    if (x < 1.0) states.push_back(x);
  std::sort(states.begin() + 1, states.end(), std::greater<>());
  states.erase(std::unique(states.begin(), states.end()), states.end());
  std::vector<Row> rows;
  bool all_converged = true;
  for (double x : states) {
    turgor::RelaxationSettings settings;
    settings.max_steps = static_cast<std::size_t>(scene.relaxation.max_steps);
    settings.area_drift_tolerance = scene.relaxation.area_drift_tolerance;
    settings.kinetic_energy_tolerance = scene.relaxation.kinetic_energy_tolerance;
    const auto t0 = clock::now();
    settings.observer = [&](const turgor::RelaxationProgress& p) {
      if (p.steps % 10000 != 0) return;
      std::fprintf(stderr, "  X/X0 = %.2f  step %7zu  dt %.2f ns  area drift %.2e  KE %.2e\n", x,
                   p.steps, p.dt * 1e9, p.area_drift, p.kinetic_energy);
    };
    if (x < 1.0) turgor::prepare_dried_state(cell, x, method);
    const turgor::TimeStepLimits lim = cell.time_step_limits();
    std::fprintf(stderr,
                 "X/X0 = %.2f: stable dt %.3f ns set by %s (acoustic %.2f, viscous %.1f, wall "
                 "spring %.2f, dashpot %.2f, contact %.2f, osmosis %.3g ns)\n",
                 x, lim.stable() * 1e9, std::string(lim.limiting()).c_str(), lim.acoustic * 1e9,
                 lim.viscous * 1e9, lim.wall_spring * 1e9, lim.dashpot * 1e9, lim.contact * 1e9,
                 lim.osmosis * 1e9);
    const turgor::RelaxationReport rep = turgor::relax(cell, settings);
    const std::size_t steps = rep.steps;
    const bool converged = rep.converged();
    // At a step cap the table's dt is the stable step at the cap (as it always was).
    const double dt = converged ? rep.dt : cell.time_step_limits().stable();
    if (!converged) std::fprintf(stderr, "  %s\n", turgor::outcome_message(rep, settings).c_str());
    all_converged = all_converged && converged;
    const std::string limiting(cell.time_step_limits().limiting());  // before L0' is set
    if (x == 1.0) cell.set_fresh_reference();
    const double secs = std::chrono::duration<double>(clock::now() - t0).count();
    rows.push_back(measure(cell, x, steps, converged, dt, secs, cell.fresh().fluid_mass, limiting));
    turgor::io::write_vtp(out / ("single_cell_" + state_tag(x) + ".vtp"), turgor::io::cell_poly_data(cell, x, true));
  }

  const Row& f = rows.front();
  turgor::io::CsvTable table({"x_over_x0", "area_um2", "perimeter_um", "feret_um", "roundness",
                              "elongation", "compactness", "turgor_kpa", "steps", "solidity",
                              "concave_vertices", "imposed_turgor_kpa", "fluid_mass_ratio",
                              "density_error", "laplace_ratio", "dt_ns", "converged", "A_A0",
                              "P_P0", "D_D0", "R_R0", "height_um", "escaped_fluid",
                              "dt_limit", "fluid_fill", "mass_max_over_min", "wall_seconds"});
  std::printf("%6s %10s %9s %8s %7s %6s %6s %9s %7s %8s %6s %6s %6s %6s %5s\n", "X/X0", "A[um2]",
              "P[um]", "D[um]", "R", "EL", "C", "P[kPa]", "steps", "solidity", "A/A0",
              "P/P0", "D/D0", "R/R0", "conv");
  for (const Row& r : rows) {
    const auto& s = r.shape;
    std::optional<double> laplace;
    if (std::isfinite(r.laplace_ratio)) laplace = r.laplace_ratio;
    table.add_row({r.x, s.area * 1e12, s.perimeter * 1e6, s.feret_diameter * 1e6, s.roundness,
                   s.elongation, s.compactness, r.mean_pressure * 1e-3, r.steps, s.solidity,
                   s.concave_vertices, r.imposed_turgor * 1e-3, r.fluid_mass_ratio,
                   r.density_error, laplace, r.dt * 1e9, r.converged, s.area / f.shape.area,
                   s.perimeter / f.shape.perimeter, s.feret_diameter / f.shape.feret_diameter,
                   s.roundness / f.shape.roundness, r.height * 1e6, r.escaped, r.limiting,
                   r.fluid_fill, r.mass_spread, r.seconds});
    std::printf("%6.2f %10.1f %9.2f %8.2f %7.4f %6.3f %6.3f %9.2f %7zu %8.4f %6.3f %6.3f %6.3f %6.3f %5s\n",
                r.x, s.area * 1e12, s.perimeter * 1e6, s.feret_diameter * 1e6, s.roundness,
                s.elongation, s.compactness, r.mean_pressure * 1e-3, r.steps, s.solidity,
                s.area / f.shape.area, s.perimeter / f.shape.perimeter,
                s.feret_diameter / f.shape.feret_diameter, s.roundness / f.shape.roundness,
                r.converged ? "yes" : "no");
  }
  table.write(out / "single_cell.csv");
  std::fprintf(stderr, "single_cell: wrote %s and %zu snapshots (.vtp, ParaView)\n",
               (out / "single_cell.csv").c_str(), rows.size());
  if (scene.output.figures) plot(out);
  return all_converged ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  namespace sc = turgor::scene;
  CLI::App app{"One cell relaxed fresh and dried (default: apple, X/X0 = 0.8, 0.6, 0.4, 0.3)"};
  // The variables start at the built-in defaults so that --help shows them; only the options
  // actually given (count() > 0) are applied, on top of the scene file.
  const sc::Scene defaults = default_scene();
  std::string scene_file;
  bool print_scene = false;
  std::string method(sc::name(defaults.method));
  std::string out = defaults.output.directory;
  int wall_particles = defaults.cell.wall_particles;
  double area_tolerance = defaults.relaxation.area_drift_tolerance;
  double ke_tolerance = defaults.relaxation.kinetic_energy_tolerance;
  double wall_inertia_scale = defaults.cell.wall_inertia_scale;
  double contraction_ratio = defaults.cell.contraction_ratio;
  std::size_t max_steps = static_cast<std::size_t>(defaults.relaxation.max_steps);
  app.add_option("--scene", scene_file,
                 "TOML scene file (docs/scene.md); the options below override it");
  app.add_flag("--print-scene", print_scene,
               "print the effective scene (defaults, file and options merged) and exit");
  CLI::Option* o_method = app.add_option("--method", method, "drying method")
      ->check(CLI::IsMember({"osmotic", "fixed_mass"}))
      ->capture_default_str();
  CLI::Option* o_out = app.add_option("--out", out, "output directory")->capture_default_str();
  CLI::Option* o_nw = app.add_option("--wall-particles", wall_particles, "wall particles per cell (>= 12)")
      ->check(CLI::Range(12, 100000))
      ->capture_default_str();
  CLI::Option* o_area = app.add_option("--area-tolerance", area_tolerance,
                 "relative area drift over the 5000-step window that counts as converged")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI::Option* o_ke = app.add_option("--ke-tolerance", ke_tolerance,
                 "kinetic energy / (P_T0 A_hex Z0) that counts as converged")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI::Option* o_inertia = app.add_option("--wall-inertia-scale", wall_inertia_scale,
                 "relaxation lever: multiply the wall mass (raises the wall's stable dt)")
      ->check(CLI::Range(1e-3, 1e6))
      ->capture_default_str();
  CLI::Option* o_contraction = app.add_option("--contraction-ratio", contraction_ratio,
                 "a/b of A.8 (calibration; default: the material preset's)")
      ->check(CLI::Range(0.0, 1.0));
  CLI::Option* o_steps = app.add_option("--max-steps", max_steps, "step cap per state")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  sc::Scene scene = defaults;
  try {
    // Everything is read and checked before anything is simulated or written.
    if (!scene_file.empty()) scene = sc::load_scene(scene_file, defaults);
    if (o_method->count() > 0) scene.method = *sc::method_from_name(method);
    if (o_out->count() > 0) scene.output.directory = out;
    if (o_nw->count() > 0) scene.cell.wall_particles = wall_particles;
    if (o_area->count() > 0) scene.relaxation.area_drift_tolerance = area_tolerance;
    if (o_ke->count() > 0) scene.relaxation.kinetic_energy_tolerance = ke_tolerance;
    if (o_inertia->count() > 0) scene.cell.wall_inertia_scale = wall_inertia_scale;
    if (o_contraction->count() > 0) scene.cell.contraction_ratio = contraction_ratio;
    if (o_steps->count() > 0) scene.relaxation.max_steps = static_cast<std::int64_t>(max_steps);
    sc::validate(scene, scene_file.empty() ? "command line" : scene_file + " and the command line");
  } catch (const turgor::Error& e) {
    std::fprintf(stderr, "single_cell: error: %s\n", e.what());
    return 1;
  }
  if (print_scene) {
    std::fputs(sc::to_toml(scene).c_str(), stdout);
    return 0;
  }
  try {
    if (scene.method == sc::Method::osmotic) return run(turgor::OsmoticDrying{}, scene);
    return run(turgor::FixedMassDrying{}, scene);
  } catch (const turgor::Error& e) {
    std::fprintf(stderr, "single_cell: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "single_cell: error: %s\n", e.what());
    return 1;
  }
}
