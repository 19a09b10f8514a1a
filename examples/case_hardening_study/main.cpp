// case_hardening_study: the paper's four-material study (Sections 2.2-3.5, Figs. 5-24).
//
// For each material the 23-cell tissue is relaxed fresh once; both conditions (uniform and
// case hardened: layers 0/1/2 dry 100/87.5/75 % of the boundary's moisture loss) start from
// that fresh state and step through the boundary states X/X0, each state relaxing from the
// previous equilibrium. Per-cell metrics go to DIR/study.csv, per-layer means of each cell's
// ratio to its own fresh state to DIR/summary.csv, snapshots to DIR/snapshots (ParaView .vtp +
// .pvd, OVITO extended XYZ) and figures to DIR/figures (matplotlib, scripts/plot_study.py).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <stop_token>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <turgor/io/checkpoint.hpp>
#include <turgor/io/xyz.hpp>
#include <turgor/materials/materials.hpp>
#include <turgor/protocol/checkpoints.hpp>
#include <turgor/scene/scene.hpp>
#include <turgor/turgor.hpp>

#include "../common/signal_stop.hpp"

namespace fs = std::filesystem;

namespace {

struct Options {
  fs::path out = "study";
  std::string resolution = "paper";
  std::vector<std::string> materials{"apple", "potato", "carrot", "grape"};
  std::vector<double> states{1.0, 0.8, 0.6, 0.4, 0.3};
  // The tissue default is the osmotic reading, the one with clean physics (no voids, no
  // squeezed fluid); fixed mass, which wrinkles, also runs in a tissue (docs/decisions.md).
  std::string method = "osmotic";
  std::size_t max_steps = 400000;
  /// Steps between kinetic-damping samples in the dried states (0 = off; relaxation.hpp).
  /// On the coarse apple tissue it cut the dried states from 119k-142k steps to 28k-43k for
  /// the same A/A0 within 5e-4 (docs/decisions.md); the fresh inflation keeps plain dynamics.
  std::size_t kinetic_damping = 10;
  bool figures = true;
  bool resume = false;  ///< reuse DIR/checkpoints of a stopped run with the same options
  /// The effective scene (built-in defaults, then --scene FILE, then the options given): the
  /// fields above are read back from it; it also carries material overrides, the layout, the
  /// case-hardening profile and the relaxation tolerances.
  turgor::scene::Scene scene;
};

/// The study's built-in defaults as a scene (docs/scene.md).
turgor::scene::Scene default_scene() {
  turgor::scene::Scene s;
  s.method = turgor::scene::Method::osmotic;
  s.output.directory = "study";
  s.relaxation.kinetic_damping = static_cast<std::int64_t>(Options{}.kinetic_damping);
  s.relaxation.max_steps = static_cast<std::int64_t>(Options{}.max_steps);
  return s;
}

int wall_particles_for(const std::string& resolution) {
  if (resolution == "coarse") return 48;
  if (resolution == "fine") return 192;
  return 96;
}

/// One cell's measured state.
struct CellRow {
  std::string material, condition;
  double boundary_x = 1.0, cell_x = 1.0;
  int cell_id = 0, layer = 0;
  turgor::geometry::ShapeMetrics shape{};
  double turgor_pa = 0.0, density_error = 0.0, fluid_fill = 1.0;
  std::size_t escaped = 0, steps = 0;
  bool converged = true;
  turgor::Vec2 centroid = turgor::Vec2::Zero();
};

std::string tag(double x) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  return buf;
}

/// Writes the tissue as one .vtp (io::tissue_poly_data: cell id, layer, X/X0, kind, pressure
/// per particle; wall outlines as polylines) and appends a frame to an extended-XYZ series.
void write_snapshot(const turgor::Tissue& t, const std::vector<double>& xs, const fs::path& vtp,
                    turgor::io::XyzSeries& xyz, double boundary_x) {
  const turgor::io::PolyData pd = turgor::io::tissue_poly_data(t, xs, boundary_x);
  turgor::io::write_vtp(vtp, pd);
  const auto array = [](const auto& arrays, std::string_view name) -> const auto& {
    for (const auto& [n, v] : arrays)
      if (n == name) return v;
    throw turgor::Error("no array " + std::string(name));
  };
  const auto& kind = array(pd.point_ints, "kind");
  const auto& pressure = array(pd.point_scalars, "pressure_Pa");
  turgor::io::XyzFrame f;
  std::vector<std::int64_t> cell_id, layer;
  std::vector<double> kpa;
  for (std::size_t k = 0; k < pd.points.size(); ++k) {
    f.species.push_back(kind[k] == 0 ? "F" : "W");
    f.positions.push_back(pd.points[k] * 1e6);
    cell_id.push_back(array(pd.point_ints, "cell_id")[k]);
    layer.push_back(array(pd.point_ints, "layer")[k]);
    kpa.push_back(pressure[k] * 1e-3);
  }
  f.columns = {{"cell_id", cell_id}, {"layer", layer}, {"x_over_x0", array(pd.point_scalars, "x_over_x0")},
               {"pressure_kPa", kpa}};
  std::ostringstream bx;
  bx << boundary_x;
  f.info = {{"boundary_x_over_x0", bx.str()}, {"units", "um"}};
  xyz.add(f);
}

void append_rows(std::vector<CellRow>& rows, const turgor::Tissue& t, const std::string& material,
                 const std::string& condition, double boundary_x, const std::vector<double>& xs,
                 std::size_t steps, bool converged) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto& c = t.cell(i);
    CellRow r;
    r.material = material;
    r.condition = condition;
    r.boundary_x = boundary_x;
    r.cell_x = xs[i];
    r.cell_id = static_cast<int>(i);
    r.layer = t.layout().layer[i];
    r.shape = c.shape();
    r.turgor_pa = c.mean_pressure();
    r.density_error = c.density_error();
    r.fluid_fill = c.fluid_fill();
    r.escaped = c.escaped_fluid_count();
    r.steps = steps;
    r.converged = converged;
    r.centroid = turgor::geometry::centroid(std::span<const turgor::Vec2>(c.wall().position));
    rows.push_back(r);
  }
}

/// Writes DIR/study.csv: the complete table of a finished run always, a partial one (`complete`
/// false) only when it does not hold fewer rows than the file there (CsvTable::write_unless_shorter).
bool write_study(const std::vector<CellRow>& rows, const fs::path& path, bool complete) {
  turgor::io::CsvTable table({"material", "condition", "x_over_x0_boundary", "x_over_x0_cell",
                              "cell_id", "layer", "area_um2", "perimeter_um", "feret_um",
                              "roundness", "elongation", "compactness", "turgor_kpa", "solidity",
                              "concave_vertices", "converged", "steps", "density_error",
                              "fluid_fill", "escaped_fluid", "centroid_x_um", "centroid_y_um"});
  for (const CellRow& r : rows) {
    const auto& s = r.shape;
    table.add_row({r.material, r.condition, r.boundary_x, r.cell_x, r.cell_id, r.layer,
                   s.area * 1e12, s.perimeter * 1e6, s.feret_diameter * 1e6, s.roundness,
                   s.elongation, s.compactness, r.turgor_pa * 1e-3, s.solidity, s.concave_vertices,
                   r.converged, r.steps, r.density_error, r.fluid_fill, r.escaped,
                   r.centroid.x() * 1e6, r.centroid.y() * 1e6});
  }
  if (!complete) return table.write_unless_shorter(path);
  table.write(path);
  return true;
}

/// Per material x condition x state, for all cells and per layer: the mean of each cell's ratio
/// to its own fresh state (solidity: the mean itself).
bool write_summary(const std::vector<CellRow>& rows, const fs::path& path, bool complete) {
  turgor::io::CsvTable table({"material", "condition", "x_over_x0_boundary", "x_over_x0_mean",
                              "layer", "A_A0", "D_D0", "P_P0", "R_R0", "EL_EL0", "C_C0", "solidity"});
  std::map<std::tuple<std::string, std::string, int>, const CellRow*> fresh;
  for (const CellRow& r : rows)
    if (r.boundary_x == 1.0) fresh[{r.material, r.condition, r.cell_id}] = &r;
  // group keys in first-seen order
  std::vector<std::tuple<std::string, std::string, double>> groups;
  for (const CellRow& r : rows) {
    const auto key = std::make_tuple(r.material, r.condition, r.boundary_x);
    if (std::find(groups.begin(), groups.end(), key) == groups.end()) groups.push_back(key);
  }
  for (const auto& [material, condition, bx] : groups) {
    std::vector<const CellRow*> members;
    int max_layer = 0;
    for (const CellRow& r : rows)
      if (r.material == material && r.condition == condition && r.boundary_x == bx) {
        members.push_back(&r);
        max_layer = std::max(max_layer, r.layer);
      }
    double xmean = 0.0;
    for (const CellRow* r : members) xmean += r->cell_x;
    xmean /= static_cast<double>(members.size());
    for (int layer = -1; layer <= max_layer; ++layer) {
      double a = 0, d = 0, p = 0, rr = 0, el = 0, c = 0, sol = 0;
      int n = 0;
      for (const CellRow* r : members) {
        if (layer >= 0 && r->layer != layer) continue;
        const CellRow& f = *fresh.at({material, condition, r->cell_id});
        a += r->shape.area / f.shape.area;
        d += r->shape.feret_diameter / f.shape.feret_diameter;
        p += r->shape.perimeter / f.shape.perimeter;
        rr += r->shape.roundness / f.shape.roundness;
        el += r->shape.elongation / f.shape.elongation;
        c += r->shape.compactness / f.shape.compactness;
        sol += r->shape.solidity;
        ++n;
      }
      if (n == 0) continue;
      const double k = 1.0 / n;
      table.add_row({material, condition, bx, xmean,
                     layer < 0 ? std::string("all") : std::to_string(layer), a * k, d * k, p * k,
                     rr * k, el * k, c * k, sol * k});
    }
  }
  if (!complete) return table.write_unless_shorter(path);
  table.write(path);
  return true;
}

/// What a checkpoint must agree on with the run that resumes from it.
turgor::io::CheckpointMetadata fingerprint(const Options& opt) {
  turgor::scene::Scene physics = opt.scene;
  physics.output = {};  // where and whether figures go does not change a state
  return {{"resolution", opt.resolution},
          {"method", opt.method},
          {"kinetic_damping", std::to_string(opt.kinetic_damping)},
          {"scene", turgor::scene::to_toml(physics)},
          {"format", "case_hardening_study 1"}};
}

template <class Method>
int run(const Options& opt, const Method& method) {
  using clock = std::chrono::steady_clock;
  const auto started = clock::now();
  fs::create_directories(opt.out / "snapshots");
  fs::create_directories(opt.out / "figures");
  fs::create_directories(opt.out / "checkpoints");
  turgor::io::write_atomically(opt.out / "scene.toml",
                               [&](std::ostream& o) { o << turgor::scene::to_toml(opt.scene); });
  std::vector<double> dried;
  for (double x : opt.states)
    if (x < 1.0) dried.push_back(x);
  std::sort(dried.begin(), dried.end(), std::greater<>());
  dried.erase(std::unique(dried.begin(), dried.end()), dried.end());
  const std::size_t total_states = opt.materials.size() * (1 + 2 * dried.size());
  std::size_t done_states = 0;
  // Time left: fresh states (one per material) cost several dried ones (paper apple: 230 s
  // against about 60 s), so each kind is extrapolated from its own finished states; until one
  // of a kind has run, the estimate is unknown and says so.
  std::size_t fresh_done = 0, dried_done = 0, fresh_run_n = 0, dried_run_n = 0;
  double fresh_seconds = 0.0, dried_seconds = 0.0;
  const std::size_t total_dried = total_states - opt.materials.size();
  const auto progress = [&](const std::string& what) {
    const double elapsed = std::chrono::duration<double>(clock::now() - started).count();
    const std::size_t fresh_left = opt.materials.size() - fresh_done;
    const std::size_t dried_left = total_dried - dried_done;
    const double per_fresh = fresh_run_n > 0 ? fresh_seconds / static_cast<double>(fresh_run_n) : NAN;
    const double per_dried = dried_run_n > 0 ? dried_seconds / static_cast<double>(dried_run_n) : NAN;
    const double left = (fresh_left > 0 ? static_cast<double>(fresh_left) * per_fresh : 0.0) +
                        (dried_left > 0 ? static_cast<double>(dried_left) * per_dried : 0.0);
    char eta[64];
    if (std::isfinite(left))
      std::snprintf(eta, sizeof eta, "~%.0f s left", left);
    else
      std::snprintf(eta, sizeof eta, "time left known after the first %s state",
                    fresh_left > 0 && fresh_run_n == 0 ? "fresh" : "dried");
    std::fprintf(stderr, "[%zu/%zu states, %.0f s elapsed, %s] %s\n", done_states, total_states,
                 elapsed, eta, what.c_str());
  };

  // SIGINT/SIGTERM stop the relaxation between steps; finished states are already on disk,
  // the current one is dropped.
  turgor_examples::SignalStop signal_stop("case_hardening_study");
  std::stop_source& stop = signal_stop.source();

  const turgor::protocol::CheckpointStore store(opt.out / "checkpoints", fingerprint(opt), opt.resume);
  // A finished state: relaxed now, or loaded from its checkpoint under --resume.
  struct Finished {
    std::size_t steps = 0;
    bool converged = false;
    bool interrupted = false;
  };

  std::vector<CellRow> rows;
  bool all_converged = true, interrupted = false;
  for (const std::string& name : opt.materials) {
    if (interrupted) break;
    // This material's scene: the scene's own material keeps the file's overrides; another one
    // named by --materials restarts [cell] and [tissue] from its preset, keeping the rest.
    const turgor::scene::Scene per =
        name == opt.scene.material
            ? opt.scene
            : turgor::scene::parse_scene("material = \"" + name + "\"\n", "--materials", opt.scene);
    const turgor::materials::Material m = turgor::scene::to_material(per);
    const turgor::TissueLayout layout = turgor::scene::tissue_layout(per, m);
    const turgor::CaseHardeningProfile hardened = turgor::scene::case_hardening_profile(per);
    turgor::RelaxationSettings settings;
    settings.max_steps = opt.max_steps;
    settings.area_drift_tolerance = per.relaxation.area_drift_tolerance;
    settings.kinetic_energy_tolerance = per.relaxation.kinetic_energy_tolerance;
    std::string current;
    settings.observer = [&](const turgor::RelaxationProgress& p) {
      if (p.steps % 20000 == 0)
        std::fprintf(stderr, "    %s: step %zu, dt %.2f ns, area drift %.1e, KE %.1e\n",
                     current.c_str(), p.steps, p.dt * 1e9, p.area_drift, p.kinetic_energy);
    };
    // Relaxes t (or, resuming, loads the state saved under `key`) and checkpoints the result.
    const auto settle = [&](turgor::Tissue& t, const std::string& key, const std::string& what) {
      const bool is_fresh = key.ends_with("_fresh");
      if (const auto loaded = store.load(key, what, t)) {
        ++done_states;
        ++(is_fresh ? fresh_done : dried_done);
        std::fprintf(stderr, "    %s: resumed from %s\n", what.c_str(), store.path(key).c_str());
        return Finished{loaded->steps, loaded->converged, false};
      }
      current = what;
      progress(what);
      const auto t0 = clock::now();
      Finished f;
      const auto r = turgor::relax(t, settings, stop.get_token());
      if (r.status == turgor::RelaxationStatus::stopped) return Finished{r.steps, false, true};
      if (r.status == turgor::RelaxationStatus::step_cap)
        std::fprintf(stderr, "    %s: %s\n", what.c_str(), turgor::outcome_message(r, settings).c_str());
      f = {r.steps, r.converged(), false};
      store.save(key, t, {f.steps, f.converged});
      ++done_states;
      ++(is_fresh ? fresh_done : dried_done);
      ++(is_fresh ? fresh_run_n : dried_run_n);
      (is_fresh ? fresh_seconds : dried_seconds) += std::chrono::duration<double>(clock::now() - t0).count();
      return f;
    };
    turgor::Tissue fresh(m.cell, layout, m.tissue);
    settings.kinetic_damping_interval = 0;  // the fresh inflation is a large transient
    const Finished fresh_run = settle(fresh, name + "_fresh", name + " fresh");
    if (fresh_run.interrupted) {
      interrupted = true;
      break;
    }
    all_converged = all_converged && fresh_run.converged;
    fresh.set_fresh_reference();
    const std::vector<double> ones(fresh.size(), 1.0);
    for (const std::string condition : {"uniform", "case_hardened"}) {
      const turgor::CaseHardeningProfile profile =
          condition == std::string("uniform") ? turgor::CaseHardeningProfile{{1.0}} : hardened;
      turgor::io::XyzSeries xyz;
      std::vector<std::pair<double, std::string>> series;
      const std::string stem = name + "_" + condition;
      append_rows(rows, fresh, name, condition, 1.0, ones, fresh_run.steps, fresh_run.converged);
      write_snapshot(fresh, ones, opt.out / "snapshots" / (stem + "_1.00.vtp"), xyz, 1.0);
      series.emplace_back(1.0, stem + "_1.00.vtp");
      turgor::Tissue t = fresh;
      settings.kinetic_damping_interval = opt.kinetic_damping;
      for (double x : dried) {
        Finished f;
        try {
          t.prepare_dried_state(x, profile, method);
          f = settle(t, stem + "_" + tag(x), name + " " + condition + " X/X0 = " + tag(x));
        } catch (const turgor::InstabilityError& e) {
          // A state that blows up cannot be measured: the condition stops there, is reported,
          // and the study exits non-zero; what finished before is kept.
          std::fprintf(stderr, "    %s %s X/X0 = %s: %s; skipping the rest of this condition\n",
                       name.c_str(), condition.c_str(), tag(x).c_str(), e.what());
          all_converged = false;
          ++done_states;
          break;
        }
        if (f.interrupted) {
          interrupted = true;
          break;
        }
        all_converged = all_converged && f.converged;
        const std::vector<double> xs = turgor::cell_moistures(profile, layout.layer, x);
        append_rows(rows, t, name, condition, x, xs, f.steps, f.converged);
        write_snapshot(t, xs, opt.out / "snapshots" / (stem + "_" + tag(x) + ".vtp"), xyz, x);
        series.emplace_back(x, stem + "_" + tag(x) + ".vtp");
        // Finished states are kept as they come, never replacing a longer table.
        (void)write_study(rows, opt.out / "study.csv", false);
        (void)write_summary(rows, opt.out / "summary.csv", false);
      }
      turgor::io::write_pvd(opt.out / "snapshots" / (stem + ".pvd"), series);
      xyz.write(opt.out / "snapshots" / (stem + ".xyz"));
      if (interrupted) break;
    }
  }
  // An interrupted run's tables are partial: they never replace longer ones (a --resume
  // stopped before it passed the previous run's rows leaves that run's tables as they were).
  const bool study_written = write_study(rows, opt.out / "study.csv", !interrupted);
  const bool summary_written = write_summary(rows, opt.out / "summary.csv", !interrupted);
  if (!study_written || !summary_written)
    std::fprintf(stderr, "case_hardening_study: kept the longer study.csv and summary.csv already in %s\n",
                 opt.out.c_str());
  const double elapsed = std::chrono::duration<double>(clock::now() - started).count();
  if (interrupted) {
    std::fprintf(stderr,
                 "case_hardening_study: interrupted after %zu of %zu states (%.0f s); finished "
                 "states are in %s; run again with --resume to continue\n",
                 done_states, total_states, elapsed, opt.out.c_str());
    return 130;
  }
  std::fprintf(stderr, "case_hardening_study: %zu states in %.0f s; wrote %s\n", done_states,
               elapsed, opt.out.c_str());
  if (opt.figures) {
    const fs::path script = fs::path(TURGOR_SCRIPTS_DIR) / "plot_study.py";
    if (fs::exists("/usr/bin/python3") && fs::exists(script)) {
      const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + opt.out.string() + "'";
      if (std::system(cmd.c_str()) != 0)
        std::fprintf(stderr, "case_hardening_study: the figure script failed (python3-matplotlib?)\n");
    } else {
      std::fprintf(stderr, "case_hardening_study: no /usr/bin/python3 or %s: no figures\n", script.c_str());
    }
  }
  return all_converged ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The four-material case-hardening study on the paper's 23-cell tissue"};
  Options opt;
  std::string out = opt.out.string();
  std::string scene_file;
  bool print_scene = false;
  app.add_option("--scene", scene_file, "TOML scene file (docs/scene.md); options given override it");
  app.add_flag("--print-scene", print_scene, "print the effective scene (TOML) and exit");
  auto* o_out = app.add_option("--out", out, "output directory")->capture_default_str();
  auto* o_res = app.add_option("--resolution", opt.resolution, "48 / 96 / 192 wall particles per cell")
      ->check(CLI::IsMember({"coarse", "paper", "fine"}))
      ->capture_default_str();
  auto* o_mat = app.add_option("--materials", opt.materials, "comma-separated subset of apple,potato,carrot,grape")
      ->delimiter(',')
      ->check(CLI::IsMember({"apple", "potato", "carrot", "grape"}));
  auto* o_states = app.add_option("--states", opt.states, "boundary X/X0 states in (0, 1] (1.0 is always computed)")
      ->delimiter(',')
      ->check(CLI::Range(1e-9, 1.0));
  auto* o_method = app.add_option("--method", opt.method, "drying method")
      ->check(CLI::IsMember({"osmotic", "fixed_mass"}))
      ->capture_default_str();
  auto* o_steps = app.add_option("--max-steps", opt.max_steps, "step cap per state")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}))
      ->capture_default_str();
  auto* o_kd = app.add_option("--kinetic-damping", opt.kinetic_damping,
                 "steps between kinetic-damping samples in the dried states (0 = off)")
      ->check(CLI::Range(std::size_t{0}, std::size_t{1000000}))
      ->capture_default_str();
  auto* o_fig = app.add_flag("!--no-figures", opt.figures, "skip the matplotlib figures");
  app.add_flag("--resume", opt.resume,
               "continue a stopped run: states with a checkpoint in DIR/checkpoints are loaded, "
               "not recomputed");
  CLI11_PARSE(app, argc, argv);
  // Built-in defaults, then the scene file, then only the options actually given; everything
  // is checked before anything is created or written.
  namespace sc = turgor::scene;
  try {
    sc::Scene scene = default_scene();
    if (!scene_file.empty()) scene = sc::load_scene(scene_file, scene);
    if (o_out->count()) scene.output.directory = out;
    if (o_res->count()) scene.cell.wall_particles = wall_particles_for(opt.resolution);
    if (o_states->count()) scene.states = opt.states;
    if (o_method->count()) scene.method = *sc::method_from_name(opt.method);
    if (o_steps->count()) scene.relaxation.max_steps = static_cast<std::int64_t>(opt.max_steps);
    if (o_kd->count()) scene.relaxation.kinetic_damping = static_cast<std::int64_t>(opt.kinetic_damping);
    if (o_fig->count()) scene.output.figures = opt.figures;
    sc::validate(scene, scene_file.empty() ? std::string("the command line")
                                           : scene_file + " and the command line");
    if (!o_mat->count() && !scene_file.empty()) opt.materials = {scene.material};
    for (const std::string& name : opt.materials)  // each material's preset must be valid too
      if (name != scene.material)
        (void)sc::to_material(sc::parse_scene("material = \"" + name + "\"\n", "--materials", scene));
    if (scene.cell.wall_particles % 6 != 0)
      throw turgor::ParameterError("cell.wall_particles (a tissue needs a multiple of 6)",
                                   scene.cell.wall_particles, "{12, 18, 24, ...}");
    if (print_scene) {
      std::fputs(sc::to_toml(scene).c_str(), stdout);
      return 0;
    }
    opt.out = scene.output.directory;
    opt.states = scene.states;
    opt.method = std::string(sc::name(scene.method));
    opt.max_steps = static_cast<std::size_t>(scene.relaxation.max_steps);
    opt.kinetic_damping = static_cast<std::size_t>(scene.relaxation.kinetic_damping);
    opt.figures = scene.output.figures;
    const auto res = sc::resolution_of(scene);
    opt.resolution = res ? std::string(sc::name(*res)) : std::to_string(scene.cell.wall_particles);
    opt.scene = std::move(scene);
  } catch (const turgor::Error& e) {
    std::fprintf(stderr, "case_hardening_study: error: %s\n", e.what());
    return 1;
  }
  try {
    if (opt.method == "osmotic") return run(opt, turgor::OsmoticDrying{});
    return run(opt, turgor::FixedMassDrying{});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "case_hardening_study: error: %s\n", e.what());
    return 1;
  }
}
