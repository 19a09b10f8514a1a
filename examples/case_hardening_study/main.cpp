// case_hardening_study: the paper's four-material study (Sections 2.2-3.5, Figs. 5-24).
//
// For each material the 23-cell tissue is relaxed fresh once; both conditions (uniform and
// case hardened: layers 0/1/2 dry 100/87.5/75 % of the boundary's moisture loss) start from
// that fresh state and step through the boundary states X/X0, each state relaxing from the
// previous equilibrium (turgor/protocol/study.hpp runs it). Per-cell metrics go to
// DIR/study.csv, per-layer means of each cell's ratio to its own fresh state to
// DIR/summary.csv, snapshots to DIR/snapshots (ParaView .vtp + .pvd, extended XYZ) and figures
// to DIR/figures (matplotlib, scripts/plot_study.py).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <turgor/protocol/study.hpp>
#include <turgor/scene/scene.hpp>
#include <turgor/turgor.hpp>

#include "../common/figures.hpp"
#include "../common/signal_stop.hpp"

namespace {

namespace sc = turgor::scene;

struct Options {  // the command line; the effective values are read back from the scene
  std::string out = "study", resolution = "paper", method = "water_content", relaxation = "quasi_static";
  std::vector<std::string> materials{"apple", "potato", "carrot", "grape"};
  std::vector<double> states{1.0, 0.8, 0.6, 0.4, 0.3};
  std::size_t max_steps = 1000000;  // apple at 96 wall particles: uniform X/X0 = 0.4 takes 501,350 (docs/solver.md)
  std::size_t kinetic_damping = 10;  // dried states only (turgor/protocol/study.hpp)
  double fluid_damping = turgor::quasi_static_settings().fire.fluid_damping;
  double permeability_factor = turgor::quasi_static_settings().fire.permeability_factor;
  double fluid_inertia = turgor::quasi_static_settings().fire.fluid_inertia;
  double force_tolerance = turgor::quasi_static_settings().force_tolerance;
  bool figures = true, resume = false;
};

/// The study of the effective scene: each material resolved (the scene's own material keeps
/// the file's overrides; another one named by --materials restarts [cell] and [tissue] from
/// its preset, keeping the rest), and what a checkpoint must agree on with the run that
/// resumes from it (where and whether figures go does not change a state).
turgor::protocol::StudyPlan plan_of(const sc::Scene& scene, const std::vector<std::string>& materials, bool resume) {
  turgor::protocol::StudyPlan plan;
  plan.out = scene.output.directory;
  plan.states = scene.states;
  plan.relaxation = sc::relaxation_settings(scene);
  plan.kinetic_damping = static_cast<std::size_t>(scene.relaxation.kinetic_damping);
  plan.resume = resume;
  plan.scene_toml = sc::to_toml(scene);
  for (const std::string& name : materials) {
    const sc::Scene per = name == scene.material
                              ? scene
                              : sc::parse_scene("material = \"" + name + "\"\n", "--materials", scene);
    const turgor::materials::Material m = sc::to_material(per);
    plan.materials.push_back({name, m, sc::tissue_layout(per, m), sc::case_hardening_profile(per)});
  }
  sc::Scene physics = scene;
  physics.output = {};
  const auto res = sc::resolution_of(scene);
  plan.fingerprint = {{"resolution", res ? std::string(sc::name(*res)) : std::to_string(scene.cell.wall_particles)},
                      {"method", std::string(sc::name(scene.method))}, {"scene", sc::to_toml(physics, sc::Comments::no)},
                      {"kinetic_damping", std::to_string(plan.kinetic_damping)}, {"format", "case_hardening_study 1"},
                      // States judged before version 0.7 were not confirmed at rest (docs/solver.md).
                      {"criterion", std::string(turgor::criterion_name(plan.relaxation))}};
  plan.log = [](const std::string& line) { std::fputs(line.c_str(), stderr); };
  return plan;
}

template <class Method>
int run(const turgor::protocol::StudyPlan& plan, const Method& method, bool figures) {
  // SIGINT/SIGTERM stop the relaxation between steps; finished states are already on disk.
  turgor_examples::SignalStop signal_stop("case_hardening_study");
  const auto r = turgor::protocol::run_study(plan, method, signal_stop.source().get_token());
  if (r.interrupted) {
    std::fprintf(stderr,
                 "case_hardening_study: interrupted after %zu of %zu states (%.0f s); finished "
                 "states are in %s; run again with --resume to continue\n",
                 r.done_states, r.total_states, r.seconds, plan.out.c_str());
    return 130;
  }
  std::fprintf(stderr, "case_hardening_study: %zu states in %.0f s; wrote %s\n", r.done_states, r.seconds,
               plan.out.c_str());
  if (figures) turgor_examples::draw_figures("case_hardening_study", "plot_study.py", plan.out);
  return r.all_converged ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The four-material case-hardening study on the paper's 23-cell tissue"};
  Options opt;
  std::string scene_file;
  bool print_scene = false;
  app.add_option("--scene", scene_file, "TOML scene file (docs/scene.md); options given override it");
  app.add_flag("--print-scene", print_scene, "print the effective scene (TOML) and exit");
  auto* o_out = app.add_option("--out", opt.out, "output directory")->capture_default_str();
  auto* o_res = app.add_option("--resolution", opt.resolution, "48 / 96 / 192 wall particles per cell")
      ->check(CLI::IsMember({"coarse", "paper", "fine"}))->capture_default_str();
  auto* o_mat = app.add_option("--materials", opt.materials, "comma-separated subset of apple,potato,carrot,grape")
      ->delimiter(',')->check(CLI::IsMember({"apple", "potato", "carrot", "grape"}));
  auto* o_states = app.add_option("--states", opt.states, "boundary X/X0 states in (0, 1] (1.0 is always computed)")
      ->delimiter(',')->check(CLI::Range(1e-9, 1.0));
  auto* o_method = app.add_option("--method", opt.method, "drying method")
      ->check(CLI::IsMember({"water_content", "osmotic", "fixed_mass"}))->capture_default_str();
  auto* o_relax = app.add_option("--relaxation", opt.relaxation,
                                 "equilibrium solver of every state: quasi_static (FIRE) or dynamic (time-accurate, predictor leapfrog)")
      ->check(CLI::IsMember({"quasi_static", "dynamic"}))->capture_default_str();
  auto* o_steps = app.add_option("--max-steps", opt.max_steps, "step cap per state")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}))->capture_default_str();
  auto* o_kd = app.add_option("--kinetic-damping", opt.kinetic_damping,
                 "steps between kinetic-damping samples in the dried states (0 = off)")
      ->check(CLI::Range(std::size_t{0}, std::size_t{1000000}))->capture_default_str();
  o_kd->description("steps between kinetic-damping samples in the dried states of --relaxation dynamic (0 = off)");
  auto* o_tol = app.add_option("--force-tolerance", opt.force_tolerance,
                               "force residual at rest that counts as converged, rms |m a| / (P_T0 Z0 L0), both solvers "
                               "(0, the area-drift criterion, only through a scene) "
                               "(3e-3: the coarse apple study in 4.1x fewer steps, its means within 1e-3 "
                               "in A/A0 but 0.5-1.3 more folds per cell: docs/solver.md)")
      ->check(CLI::Range(1e-6, 1e-1))->capture_default_str();
  auto* o_fd = app.add_option("--fluid-damping", opt.fluid_damping,
                              "factor on the fluid's viscosity while the quasi-static solver relaxes a dried "
                              "state (1 = the model's; above 1 it mostly costs steps; the default 0.1, on the default "
                              "predictor leapfrog, took the coarse apple study's dried states in 4.02x fewer steps "
                              "than 1 on the leapfrog: docs/solver.md)")
      ->check(CLI::Range(turgor::min_fluid_damping, turgor::max_fluid_damping))->capture_default_str();
  auto* o_fi = app.add_option("--fluid-inertia", opt.fluid_inertia,
                              "factor on the fluid particles' inertia (not their mass or any force) while the "
                              "quasi-static solver relaxes a dried state (1 = off; 3: the coarse apple study's "
                              "dried states in 1.96x fewer steps, A/A0 within 3e-4 and solidity within 6.1e-3 "
                              "of the default, but grape's and carrot's in more: docs/solver.md)")
      ->check(CLI::Range(1.0, turgor::max_fluid_inertia))->capture_default_str();
  auto* o_pf = app.add_option("--permeability-factor", opt.permeability_factor,
                              "factor on the wall permeability while the quasi-static solver relaxes a dried "
                              "state, 0 = as fast as the step allows (faster valve-limited states; 1 = the "
                              "model's; docs/solver.md)")
      ->check(CLI::Validator(
          [](std::string& v) -> std::string {
            double f = std::numeric_limits<double>::quiet_NaN();  // stays NaN unless v is a number
            try {
              std::size_t used = 0;
              const double parsed = std::stod(v, &used);
              if (used == v.size()) f = parsed;
            } catch (const std::exception&) {  // not a number, or beyond double's range
            }
            if (turgor::is_valid_permeability_factor(f)) return {};
            return "permeability factor '" + v + "' is not in " + std::string(turgor::permeability_factor_rule);
          },
          std::string(turgor::permeability_factor_rule)))
      ->capture_default_str();
  auto* o_fig = app.add_flag("!--no-figures", opt.figures, "skip the matplotlib figures");
  app.add_flag("--resume", opt.resume, "continue a stopped run: states with a checkpoint in "
                                       "DIR/checkpoints are loaded, not recomputed");
  CLI11_PARSE(app, argc, argv);
  // Built-in defaults, then the scene file, then only the options actually given; everything
  // is checked before anything is created or written.
  sc::Scene scene;
  turgor::protocol::StudyPlan plan;
  try {
    scene.method = sc::Method::water_content;
    scene.output.directory = "study";
    scene.relaxation.kinetic_damping = static_cast<std::int64_t>(Options{}.kinetic_damping);
    scene.relaxation.max_steps = static_cast<std::int64_t>(Options{}.max_steps);
    if (!scene_file.empty()) scene = sc::load_scene(scene_file, scene);
    if (o_out->count()) scene.output.directory = opt.out;
    if (o_res->count()) scene.cell.wall_particles = opt.resolution == "coarse" ? 48 : opt.resolution == "fine" ? 192 : 96;
    if (o_states->count()) scene.states = opt.states;
    if (o_method->count()) scene.method = *sc::method_from_name(opt.method);
    if (o_relax->count()) scene.relaxation.solver = *sc::solver_from_name(opt.relaxation);
    if (o_steps->count()) scene.relaxation.max_steps = static_cast<std::int64_t>(opt.max_steps);
    if (o_kd->count()) scene.relaxation.kinetic_damping = static_cast<std::int64_t>(opt.kinetic_damping);
    if (o_tol->count()) scene.relaxation.force_tolerance = opt.force_tolerance;
    if (o_fd->count()) scene.relaxation.fluid_damping = opt.fluid_damping;
    if (o_fi->count()) scene.relaxation.fluid_inertia = opt.fluid_inertia;
    if (o_pf->count())  // -0 is 0, with one spelling in the scene and the resume fingerprint
      scene.relaxation.permeability_factor = opt.permeability_factor == 0.0 ? 0.0 : opt.permeability_factor;
    if (o_fig->count()) scene.output.figures = opt.figures;
    sc::validate(scene, scene_file.empty() ? std::string("the command line")
                                           : scene_file + " and the command line");
    if (!o_mat->count() && !scene_file.empty()) opt.materials = {scene.material};
    if (scene.cell.wall_particles % 6 != 0)
      throw turgor::ParameterError("cell.wall_particles (a tissue needs a multiple of 6)",
                                   scene.cell.wall_particles, "{12, 18, 24, ...}");
    plan = plan_of(scene, opt.materials, opt.resume);  // each material's preset must be valid too
    if (print_scene) {
      std::fputs(sc::to_toml(scene).c_str(), stdout);
      return 0;
    }
  } catch (const turgor::Error& e) {
    std::fprintf(stderr, "case_hardening_study: error: %s\n", e.what());
    return 1;
  }
  try {
    return sc::with_drying_method(scene, [&](const auto& m) { return run(plan, m, scene.output.figures); });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "case_hardening_study: error: %s\n", e.what());
    return 1;
  }
}
