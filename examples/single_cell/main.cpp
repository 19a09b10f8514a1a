// single_cell: one apple cell, relaxed fresh, then dried to X/X0 = 0.8, 0.6, 0.4, 0.3, each
// state from the previous equilibrium (turgor/protocol/series.hpp). The table on stdout and
// DIR/single_cell.csv have one row per state, fresh first (turgor/protocol/cell_table.hpp);
// DIR/single_cell_<x>.vtp are ParaView snapshots. Every parameter can come from a TOML scene
// file (--scene FILE, docs/scene.md); options given override it, --print-scene prints the
// merged scene and exits, and DIR/scene.toml records the effective scene of each run.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include <turgor/materials/materials.hpp>
#include <turgor/protocol/cell_table.hpp>
#include <turgor/protocol/series.hpp>
#include <turgor/scene/scene.hpp>
#include <turgor/turgor.hpp>

#include "../common/figures.hpp"

namespace {

/// The built-in defaults (apple, 96 wall particles, the water-content reading); a scene file and
/// options change them.
turgor::scene::Scene default_scene() {
  turgor::scene::Scene s;
  s.material = "apple";
  s.method = turgor::scene::Method::water_content;
  s.states = {1.0, 0.8, 0.6, 0.4, 0.3};
  s.output.directory = "single_cell_out";
  s.relaxation.max_steps = 400000;
  return s;
}

template <class Method>
int run(const Method& reading, const turgor::scene::Scene& scene) {
  namespace tp = turgor::protocol;
  const std::filesystem::path out = scene.output.directory;
  const turgor::materials::Material material = turgor::scene::to_material(scene);
  const Method method = turgor::materials::for_material(reading, material);
  turgor::Cell cell(material.cell);
  std::filesystem::create_directories(out);
  turgor::io::write_atomically(out / "scene.toml", [&](std::ostream& o) { o << turgor::scene::to_toml(scene); });
  std::fprintf(stderr, "single_cell: %zu fluid + %zu wall particles, method %s\n", cell.fluid().size(),
               cell.wall().size(), std::string(Method::name).c_str());
  double x = 1.0;  // the state being relaxed
  turgor::RelaxationSettings settings = turgor::scene::relaxation_settings(scene);
  settings.observer = [&](const turgor::RelaxationProgress& p) {
    if (p.steps % 10000 != 0) return;
    if (std::isfinite(p.force_residual))
      std::fprintf(stderr, "  X/X0 = %.2f  step %7zu  dt %.2f ns  force residual %.2e  pressure balance %.2e  KE %.2e\n",
                   x, p.steps, p.dt * 1e9, p.force_residual, p.pressure_balance, p.kinetic_energy);
    else
      std::fprintf(stderr, "  X/X0 = %.2f  step %7zu  dt %.2f ns  area drift %.2e  KE %.2e\n", x, p.steps,
                   p.dt * 1e9, p.area_drift, p.kinetic_energy);
  };
  tp::DryingProtocol protocol;  // no checkpoints: a single cell takes minutes
  protocol.on_relax = [&](const std::string&) {
    const turgor::TimeStepLimits lim = cell.time_step_limits();
    // The step this state is relaxed with: the fresh inflation's leapfrog, or the dried states'
    // (the predictor leapfrog by default, whose damping and decay limits are halved). The
    // limits are the model's, before a relaxation scope changes the viscosity or the masses.
    const turgor::TimeIntegrator step = turgor::resolved_integrator(
        x == 1.0 ? turgor::fresh_inflation_settings(settings) : settings);
    std::fprintf(stderr,
                 "X/X0 = %.2f: stable dt %.3f ns (%s) set by %s (acoustic %.2f, viscous %.1f, wall spring %.2f, "
                 "dashpot %.2f, contact %.2f, osmosis %.3g ns)\n",
                 x, turgor::stable_step_for(lim, step) * 1e9, std::string(turgor::name(step)).c_str(),
                 std::string(turgor::limiting_term_for(lim, step)).c_str(), lim.acoustic * 1e9, lim.viscous * 1e9,
                 lim.wall_spring * 1e9, lim.dashpot * 1e9, lim.contact * 1e9, lim.osmosis * 1e9);
  };
  std::vector<tp::CellStateRow> rows;
  bool all_converged = true;
  // Measures the state just relaxed; the fresh one then becomes the reference.
  const auto record = [&](const tp::StateOutcome& o) {
    if (!o.converged()) std::fprintf(stderr, "  %s\n", o.message.c_str());
    all_converged = all_converged && o.converged();
    // At a step cap the table's dt is the stable step at the cap of the state's own step
    // (the predictor leapfrog's halves the damping and decay limits).
    const turgor::TimeStepLimits lim = cell.time_step_limits();  // before L0' is set
    const double dt = o.converged() ? o.report.dt : turgor::stable_step_for(lim, o.report.integrator);
    const std::string limiting(turgor::limiting_term_for(lim, o.report.integrator));
    if (x == 1.0) cell.set_fresh_reference();
    rows.push_back(tp::measure_cell_state(cell, x, o.steps, o.converged(), dt, o.seconds, method.mass_rule,
                                          limiting));
    turgor::io::write_vtp(out / ("single_cell_" + tp::state_tag(x) + ".vtp"), turgor::io::cell_poly_data(cell, x, true));
  };
  record(protocol.settle(cell, "fresh", "fresh", turgor::fresh_inflation_settings(settings)));
  (void)protocol.dry_through(
      cell, tp::dried_states(scene.states),
      [&](turgor::Cell& c, double state) {
        x = state;
        turgor::prepare_dried_state(c, state, method);
      },
      [](double s) { return tp::state_tag(s); }, [](double s) { return "X/X0 = " + tp::state_tag(s); }, settings,
      [&](double, const tp::StateOutcome& o) { record(o); });
  std::fputs(tp::cell_state_console(rows).c_str(), stdout);
  tp::cell_state_table(rows).write(out / "single_cell.csv");
  std::fprintf(stderr, "single_cell: wrote %s and %zu snapshots (.vtp, ParaView)\n", (out / "single_cell.csv").c_str(),
               rows.size());
  if (scene.output.figures) turgor_examples::draw_figures("single_cell", "plot_single_cell.py", out);
  return all_converged ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  namespace sc = turgor::scene;
  CLI::App app{"One cell relaxed fresh and dried (default: apple, X/X0 = 0.8, 0.6, 0.4, 0.3)"};
  // The variables start at the built-in defaults so that --help shows them; only the options
  // actually given (count() > 0) are applied, on top of the scene file.
  const sc::Scene defaults = default_scene();
  std::string scene_file;  // empty: none
  bool print_scene = false;
  std::string method(sc::name(defaults.method));
  std::string relaxation(turgor::name(defaults.relaxation.solver));
  double force_tolerance = defaults.relaxation.force_tolerance;
  std::string out = defaults.output.directory;
  int wall_particles = defaults.cell.wall_particles;
  double area_tolerance = defaults.relaxation.area_drift_tolerance, wall_inertia_scale = defaults.cell.wall_inertia_scale;
  double ke_tolerance = defaults.relaxation.kinetic_energy_tolerance, contraction_ratio = defaults.cell.contraction_ratio;
  std::size_t max_steps = static_cast<std::size_t>(defaults.relaxation.max_steps);
  app.add_option("--scene", scene_file, "TOML scene file (docs/scene.md); the options below override it");
  app.add_flag("--print-scene", print_scene, "print the effective scene (defaults, file and options merged) and exit");
  CLI::Option* o_method = app.add_option("--method", method, "drying method")
      ->check(CLI::IsMember({"water_content", "osmotic", "fixed_mass"}))->capture_default_str();
  CLI::Option* o_out = app.add_option("--out", out, "output directory")->capture_default_str();
  CLI::Option* o_relax = app.add_option("--relaxation", relaxation,
                 "equilibrium solver of every state: quasi_static (FIRE) or dynamic (time-accurate, predictor leapfrog)")
      ->check(CLI::IsMember({"quasi_static", "dynamic"}))->capture_default_str();
  CLI::Option* o_ftol = app.add_option("--force-tolerance", force_tolerance,
                 "rms net force per particle / (P_T0 Z0 L0) that counts as converged (0: area drift, dynamic only)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  CLI::Option* o_nw = app.add_option("--wall-particles", wall_particles, "wall particles per cell (>= 12)")
      ->check(CLI::Range(12, 100000))->capture_default_str();
  CLI::Option* o_area = app.add_option("--area-tolerance", area_tolerance,
                 "relative area drift over the 5000-step window that counts as converged (--force-tolerance 0)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  CLI::Option* o_ke = app.add_option("--ke-tolerance", ke_tolerance,
                 "kinetic energy / (P_T0 A_hex Z0) that counts as converged")
      ->check(CLI::PositiveNumber)->capture_default_str();
  CLI::Option* o_inertia = app.add_option("--wall-inertia-scale", wall_inertia_scale,
                 "relaxation lever: multiply the wall mass (raises the wall's stable dt)")
      ->check(CLI::Range(1e-3, 1e6))->capture_default_str();
  CLI::Option* o_contraction = app.add_option("--contraction-ratio", contraction_ratio,
                 "a/b of A.8 (calibration; default: the material preset's)")
      ->check(CLI::Range(0.0, 1.0));
  CLI::Option* o_steps = app.add_option("--max-steps", max_steps, "step cap per state")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}))->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  sc::Scene scene = defaults;
  try {
    // Everything is read and checked before anything is simulated or written.
    if (!scene_file.empty()) scene = sc::load_scene(scene_file, defaults);
    if (o_method->count() > 0) scene.method = *sc::method_from_name(method);
    if (o_out->count() > 0) scene.output.directory = out;
    if (o_relax->count() > 0) scene.relaxation.solver = *sc::solver_from_name(relaxation);
    if (o_ftol->count() > 0) scene.relaxation.force_tolerance = force_tolerance;
    if (o_nw->count() > 0) scene.cell.wall_particles = wall_particles;
    if (o_area->count() > 0) scene.relaxation.area_drift_tolerance = area_tolerance;
    if (o_ke->count() > 0) scene.relaxation.kinetic_energy_tolerance = ke_tolerance;
    if (o_inertia->count() > 0) scene.cell.wall_inertia_scale = wall_inertia_scale;
    if (o_contraction->count() > 0) scene.cell.contraction_ratio = contraction_ratio;
    if (o_steps->count() > 0) scene.relaxation.max_steps = static_cast<std::int64_t>(max_steps);
    sc::validate(scene, scene_file.empty() ? "command line" : scene_file + " and the command line");
    if (print_scene) {
      std::fputs(sc::to_toml(scene).c_str(), stdout);
      return 0;
    }
    return sc::with_drying_method(scene, [&](const auto& m) { return run(m, scene); });
  } catch (const std::exception& e) {  // turgor::Error among them
    std::fprintf(stderr, "single_cell: error: %s\n", e.what());
    return 1;
  }
}
