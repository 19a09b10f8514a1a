// speed_accuracy: what each numerical setting costs and what it buys.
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
// keeps continuation and kinetic damping: see sweep()).
//
// Writes DIR/speed_accuracy.csv (one row per case x setting, rewritten after each run) and,
// through scripts/plot_speed_accuracy.py (matplotlib), DIR/pareto.png.
//   speed_accuracy [--out DIR] [--cases cell,tissue] [--settings resolution,kernel,...]
//                  [--cell-base 96] [--tissue-base 96] [--max-steps N]
// Exit status 0 when every run converged, 2 when one did not (its row is still written,
// converged = false, outcome = step_cap or unstable: a guard stopped it, no metrics), 1 on bad
// input, 130 on SIGINT/SIGTERM (finished rows kept).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <sstream>
#include <stop_token>
#include <string>
#include <vector>

#include <turgor/materials/materials.hpp>
#include <turgor/turgor.hpp>

#include "../common/signal_stop.hpp"

namespace fs = std::filesystem;

namespace {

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
/// 1e-6, ten times the reference's tolerance (docs/speed_accuracy.md).
std::vector<Point> sweep(int base, const std::set<std::string>& settings, bool tissue) {
  const Config b{.wall_particles = base};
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
  pts.push_back({"reference", "all", Config{.wall_particles = 2 * base,
                                            .kernel = "quartic",
                                            .dt_factor = 0.5,
                                            .k_scale = 2.0,
                                            .tolerance_scale = 0.1,
                                            .kinetic_damping = tissue,
                                            .continuation = tissue,
                                            .wall_inertia = 1.0}});
  return pts;
}

template <class K>
struct KernelPolicies : turgor::DefaultCellPolicies {
  using Kernel = K;
};

/// What a run measured: the case's means at X/X0 = 0.3 of each cell's ratio to its own fresh
/// state (solidity: the mean itself).
struct Outcome {
  double wall_s = 0.0;
  std::size_t steps = 0;
  double a = 0.0, p = 0.0, r = 0.0, solidity = 0.0;
  bool converged = true;
  bool interrupted = false;
  std::string failure;  // an InstabilityError's message: the run stopped, no metrics
};

turgor::materials::Material material_for(const Config& c) {
  turgor::materials::Material m = turgor::materials::material("apple", c.wall_particles);
  m.cell.compression_modulus *= c.k_scale;
  m.cell.wall_inertia_scale = c.wall_inertia;
  return m;
}

turgor::RelaxationSettings settings_for(const Config& c, std::size_t max_steps) {
  turgor::RelaxationSettings s;
  s.max_steps = max_steps;
  s.area_drift_tolerance *= c.tolerance_scale;
  s.kinetic_energy_tolerance *= c.tolerance_scale;
  s.dt_factor = c.dt_factor;
  return s;
}

std::vector<double> states_for(const Config& c) {
  return c.continuation ? std::vector<double>{0.8, 0.6, 0.4, 0.3} : std::vector<double>{0.3};
}

/// Relaxes `thing` (a cell or a tissue); false when the step cap was reached.
template <class T>
bool settle(T& thing, const turgor::RelaxationSettings& s, std::stop_source& stop, Outcome& out) {
  const auto r = turgor::relax(thing, s, stop.get_token());
  out.steps += r.steps;
  if (r.status == turgor::RelaxationStatus::stopped) out.interrupted = true;
  if (r.status == turgor::RelaxationStatus::step_cap)
    std::fprintf(stderr, "      %s\n", turgor::outcome_message(r, s).c_str());
  return r.converged();
}

template <class Policies>
Outcome run_cell(const Config& c, std::size_t max_steps, std::stop_source& stop,
                 const Observer& observer) {
  Outcome out;
  turgor::BasicCell<Policies> cell(material_for(c).cell);
  turgor::RelaxationSettings s = settings_for(c, max_steps);
  s.observer = observer;
  out.converged = settle(cell, s, stop, out) && out.converged;
  if (out.interrupted) return out;
  cell.set_fresh_reference();
  const turgor::geometry::ShapeMetrics fresh = cell.shape();
  s.kinetic_damping_interval = c.kinetic_damping ? 10 : 0;
  for (double x : states_for(c)) {
    turgor::prepare_dried_state(cell, x, turgor::OsmoticDrying{});
    out.converged = settle(cell, s, stop, out) && out.converged;
    if (out.interrupted) return out;
  }
  const turgor::geometry::ShapeMetrics now = cell.shape();
  out.a = now.area / fresh.area;
  out.p = now.perimeter / fresh.perimeter;
  out.r = now.roundness / fresh.roundness;
  out.solidity = now.solidity;
  return out;
}

template <class Policies>
Outcome run_tissue(const Config& c, std::size_t max_steps, std::stop_source& stop,
                   const Observer& observer) {
  Outcome out;
  const turgor::materials::Material m = material_for(c);
  const turgor::TissueLayout layout = turgor::paper_tissue_layout(
      turgor::lattice_pitch(m.cell.hexagon_perimeter, m.tissue.pectin_thickness));
  turgor::BasicTissue<Policies> t(m.cell, layout, m.tissue);
  turgor::RelaxationSettings s = settings_for(c, max_steps);
  s.observer = observer;
  out.converged = settle(t, s, stop, out) && out.converged;
  if (out.interrupted) return out;
  t.set_fresh_reference();
  std::vector<turgor::geometry::ShapeMetrics> fresh;
  for (const auto& cell : t.cells()) fresh.push_back(cell.shape());
  s.kinetic_damping_interval = c.kinetic_damping ? 10 : 0;
  const turgor::CaseHardeningProfile uniform = turgor::CaseHardeningProfile::uniform();
  for (double x : states_for(c)) {
    t.prepare_dried_state(x, uniform, turgor::OsmoticDrying{});
    out.converged = settle(t, s, stop, out) && out.converged;
    if (out.interrupted) return out;
  }
  const double n = static_cast<double>(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const turgor::geometry::ShapeMetrics now = t.cells()[i].shape();
    out.a += now.area / fresh[i].area / n;
    out.p += now.perimeter / fresh[i].perimeter / n;
    out.r += now.roundness / fresh[i].roundness / n;
    out.solidity += now.solidity / n;
  }
  return out;
}

template <template <class> class Run>
Outcome run_with_kernel(const Config& c, std::size_t max_steps, std::stop_source& stop,
                        const Observer& observer) {
  if (c.kernel == "quartic") return Run<turgor::DefaultCellPolicies>{}(c, max_steps, stop, observer);
  if (c.kernel == "cubic_spline")
    return Run<KernelPolicies<turgor::CubicSplineKernel>>{}(c, max_steps, stop, observer);
  return Run<KernelPolicies<turgor::WendlandC2Kernel>>{}(c, max_steps, stop, observer);
}
template <class P>
struct CellRun {
  Outcome operator()(const Config& c, std::size_t n, std::stop_source& s,
                     const Observer& o) const {
    return run_cell<P>(c, n, s, o);
  }
};
template <class P>
struct TissueRun {
  Outcome operator()(const Config& c, std::size_t n, std::stop_source& s,
                     const Observer& o) const {
    return run_tissue<P>(c, n, s, o);
  }
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

struct Row {
  std::string case_name;
  Point point;
  Outcome outcome;
};

void write_csv(const std::vector<Row>& rows, const fs::path& path) {
  turgor::io::CsvTable table({"case", "setting", "value", "wall_s", "steps", "A_A0", "P_P0", "R_R0",
                              "solidity", "err_A", "err_P", "err_R", "err_solidity", "converged",
                              "wall_particles", "outcome"});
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
                   r.point.config.wall_particles, outcome});
  }
  table.write(path);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"What each numerical setting costs and buys: apple cell and 23-cell tissue at X/X0 = 0.3"};
  fs::path out = "speed_accuracy";
  std::string cases_arg = "cell,tissue";
  std::string settings_arg;
  int cell_base = 96, tissue_base = 96;
  std::size_t max_steps = 2000000;
  app.add_option("--out", out, "output directory")->capture_default_str();
  app.add_option("--cases", cases_arg, "comma-separated: cell, tissue")->capture_default_str();
  app.add_option("--settings", settings_arg,
                 "comma-separated subset of resolution,kernel,dt_factor,K,tolerance,"
                 "kinetic_damping,continuation,wall_inertia (default: all; baseline and "
                 "reference always run)");
  app.add_option("--cell-base", cell_base, "the single cell's base resolution (wall particles)")
      ->capture_default_str()
      ->check(CLI::Range(24, 1536));
  app.add_option("--tissue-base", tissue_base, "the tissue's base resolution (wall particles)")
      ->capture_default_str()
      ->check(CLI::Range(24, 1536));
  app.add_option("--max-steps", max_steps, "step cap of every relaxation")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const std::set<std::string> known{"resolution", "kernel", "dt_factor", "K", "tolerance",
                                    "kinetic_damping", "continuation", "wall_inertia"};
  std::set<std::string> chosen;
  for (const std::string& s : split(settings_arg)) {
    if (!known.contains(s)) {
      std::fprintf(stderr, "speed_accuracy: --settings: unknown setting '%s' (valid: resolution, "
                           "kernel, dt_factor, K, tolerance, kinetic_damping, continuation, "
                           "wall_inertia)\n", s.c_str());
      return 1;
    }
    chosen.insert(s);
  }
  const std::vector<std::string> cases = split(cases_arg);
  for (const std::string& c : cases) {
    if (c != "cell" && c != "tissue") {
      std::fprintf(stderr, "speed_accuracy: --cases: unknown case '%s' (valid: cell, tissue)\n", c.c_str());
      return 1;
    }
  }
  if (cases.empty()) {
    std::fprintf(stderr, "speed_accuracy: --cases: empty (valid: cell, tissue)\n");
    return 1;
  }
  for (const auto& [name, base] : {std::pair{"--cell-base", cell_base}, std::pair{"--tissue-base", tissue_base}}) {
    if (base % 12 != 0) {  // base / 2 must be a multiple of 6 (the hexagon's sides)
      std::fprintf(stderr, "speed_accuracy: %s = %d: must be a multiple of 12 in [24, 1536]\n", name, base);
      return 1;
    }
  }

  turgor_examples::SignalStop signal_stop("speed_accuracy");
  std::stop_source& stop = signal_stop.source();

  try {
    fs::create_directories(out);
    std::vector<Row> rows;
    std::size_t total = 0, done = 0;
    std::vector<std::pair<std::string, std::vector<Point>>> plan;
    for (const std::string& c : cases) {
      plan.emplace_back(c, sweep(c == "cell" ? cell_base : tissue_base, chosen, c == "tissue"));
      total += plan.back().second.size();
    }
    bool all_converged = true;
    const auto t_start = std::chrono::steady_clock::now();
    for (const auto& [case_name, points] : plan) {
      for (const Point& pt : points) {
        ++done;
        std::fprintf(stderr, "[%zu/%zu, %.0f s elapsed] %s: %s = %s (%d wall particles)\n", done, total,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count(),
                     case_name.c_str(), pt.setting.c_str(), pt.value.c_str(), pt.config.wall_particles);
        const Observer observer = [&](const turgor::RelaxationProgress& p) {
          if (p.steps % 50000 == 0)
            std::fprintf(stderr, "      step %zu, dt %.2f ns, area drift %.1e, KE %.1e\n", p.steps,
                         p.dt * 1e9, p.area_drift, p.kinetic_energy);
        };
        const auto t0 = std::chrono::steady_clock::now();
        Outcome o;
        try {
          o = case_name == "cell" ? run_with_kernel<CellRun>(pt.config, max_steps, stop, observer)
                                  : run_with_kernel<TissueRun>(pt.config, max_steps, stop, observer);
        } catch (const turgor::InstabilityError& e) {
          // A setting that cannot run is a result too: its row says so, the sweep goes on.
          o = Outcome{};
          o.converged = false;
          o.failure = e.what();
          o.a = o.p = o.r = o.solidity = std::nan("");
          std::fprintf(stderr, "    UNSTABLE: %s\n", e.what());
        }
        o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (o.interrupted) {
          write_csv(rows, out / "speed_accuracy.csv");
          std::fprintf(stderr, "speed_accuracy: interrupted; %zu finished rows kept in %s\n", rows.size(),
                       (out / "speed_accuracy.csv").c_str());
          return 130;
        }
        all_converged = all_converged && o.converged;
        if (o.failure.empty())
          std::fprintf(stderr, "    %.1f s, %zu steps, A/A0 %.5f, P/P0 %.5f, R/R0 %.5f, solidity %.5f%s\n",
                       o.wall_s, o.steps, o.a, o.p, o.r, o.solidity, o.converged ? "" : " (NOT converged)");
        rows.push_back({case_name, pt, o});
        write_csv(rows, out / "speed_accuracy.csv");
      }
    }
    std::fprintf(stderr, "speed_accuracy: wrote %s\n", (out / "speed_accuracy.csv").c_str());
    const fs::path script = fs::path(TURGOR_SCRIPTS_DIR) / "plot_speed_accuracy.py";
    if (fs::exists("/usr/bin/python3") && fs::exists(script)) {
      const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + out.string() + "'";
      if (std::system(cmd.c_str()) != 0)
        std::fprintf(stderr, "speed_accuracy: the plot script failed (python3-matplotlib?)\n");
    } else {
      std::fprintf(stderr, "speed_accuracy: no /usr/bin/python3 or %s: no plot\n", script.c_str());
    }
    return all_converged ? 0 : 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "speed_accuracy: %s\n", e.what());
    return 1;
  }
}
