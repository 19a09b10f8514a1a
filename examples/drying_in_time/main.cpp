// drying_in_time: a tissue dried in time, with the water of every cell set by transport
// (docs/transport.md). Water moves between neighbouring cells by the difference of their water
// potentials psi = P + Pi across the shared walls, and boundary cells lose it to the air; each
// transport step is followed by the mechanical equilibrium of the tissue at the new water
// contents (quasi-static solver), which gives every cell's pressure P for the next step. Case
// hardening is not prescribed: the outer cells dry first because they are the ones that
// evaporate.
//
// Outputs in DIR: drying.csv (one row per output time and cell), tissue.csv (one row per
// output time), outlines.csv (every cell's wall polygon per output, for the figures),
// snapshots/drying_<k>.vtp with snapshots/drying.pvd (ParaView, time in seconds), scene.toml,
// and figures/ (scripts/plot_drying.py). --resume continues from DIR/checkpoints.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <turgor/materials/materials.hpp>
#include <turgor/io/checkpoint.hpp>
#include <turgor/io/csv.hpp>
#include <turgor/protocol/diagnostics.hpp>
#include <turgor/protocol/drying_in_time.hpp>
#include <turgor/tissue/tissue_checkpoint.hpp>
#include <turgor/scene/scene.hpp>
#include <turgor/transport/equilibrium_law.hpp>
#include <turgor/transport/network.hpp>
#include <turgor/transport/surface.hpp>
#include <turgor/transport/water_potential.hpp>
#include <turgor/transport/water_transport.hpp>
#include <turgor/turgor.hpp>

#include "../common/figures.hpp"
#include "../common/signal_stop.hpp"

namespace {

namespace tt = turgor::transport;
using clock_type = std::chrono::steady_clock;

/// Built-in defaults: apple, the paper's 23-cell tissue at 48 wall particles (a drying run
/// needs an equilibrium per transport step), the conditions of transport/conditions.hpp.
turgor::scene::Scene default_scene() {
  turgor::scene::Scene s;
  s.material = "apple";
  s.cell.wall_particles = 48;
  turgor::scene::detail::set_preset(s, s.material, 48);
  s.output.directory = "drying_out";
  s.relaxation.max_steps = 400000;
  return s;
}

/// A text table kept as lines and written whole, atomically, at every output.
struct Lines {
  std::vector<std::string> rows;  // rows[0] is the header
  void write(const std::filesystem::path& path) const {
    turgor::io::write_atomically(path, [&](std::ostream& o) {
      for (const std::string& r : rows) o << r << '\n';
    });
  }
  /// Reads `path` back keeping the header and the rows whose first field is <= t_max.
  void read_until(const std::filesystem::path& path, double t_max) {
    std::ifstream in(path);
    if (!in) throw turgor::IoError("drying_in_time: --resume: cannot read " + path.string());
    std::string line;
    rows.clear();
    while (std::getline(in, line)) {
      if (rows.empty()) {
        rows.push_back(line);
        continue;
      }
      if (std::stod(line.substr(0, line.find(','))) <= t_max) rows.push_back(line);  // times read back exactly
    }
  }
};

/// One CSV row, each number in the shortest form that reads back to the same double (the
/// formatting of io::CsvTable).
std::string csv(std::initializer_list<double> values) {
  std::string row;
  for (double v : values) {
    if (!row.empty()) row += ',';
    turgor::io::detail::append_csv_number(row, v);
  }
  return row;
}

/// What a checkpoint holds besides the tissue: the run's state and the outputs' bookkeeping.
struct RunState {
  turgor::protocol::DryingRunState run;
  double next_output = 0.0, last_output_x = 1.0;
  double wall_seconds = 0.0;  ///< wall time of the run so far, over every --resume
  std::size_t output_index = 0;
  std::vector<double> fresh_area, fresh_roundness;  ///< per cell, of the relaxed fresh tissue
};

// State 6: a fresh inflation FIRE has not settled goes on with the dynamic solver (version 0.8);
// state 5 confirmed the equilibria at rest (version 0.7, docs/solver.md). A run of an earlier
// state, relaxed otherwise, is not resumed into one.
void save_state(const std::filesystem::path& path, const RunState& s, const std::string& scene) {
  const auto& r = s.run;
  turgor::io::write_atomically(path, [&](std::ostream& o) {
    o << std::setprecision(17) << "turgor drying_in_time state 6\n"
      << r.time << ' ' << r.evaporated << ' ' << r.next_step << ' ' << r.transport_step << ' ' << r.split_error << ' ' << r.equilibria << ' '
      << r.relaxation_steps << ' ' << r.converged << ' ' << s.next_output << ' ' << s.last_output_x << ' '
      << s.output_index << ' ' << s.wall_seconds << ' ' << r.water.size() << ' ' << r.law.fresh_osmotic_potential
      << ' ' << r.law.max_slope << '\n';
    for (std::size_t i = 0; i < r.water.size(); ++i)
      o << r.water[i] << ' ' << r.law.fresh_water[i] << ' ' << r.law.water[i] << ' ' << r.law.pressure[i] << ' '
        << r.law.slope[i] << ' ' << s.fresh_area[i] << ' ' << s.fresh_roundness[i] << '\n';
    o << scene;
  });
}

RunState load_state(const std::filesystem::path& path, std::string& scene) {
  std::ifstream in(path);
  std::string magic;
  std::getline(in, magic);
  if (!in || magic != "turgor drying_in_time state 6")
    throw turgor::IoError("drying_in_time: --resume: " + path.string() + " is not a drying_in_time state of this version");
  RunState s;
  auto& r = s.run;
  std::size_t n = 0;
  in >> r.time >> r.evaporated >> r.next_step >> r.transport_step >> r.split_error >> r.equilibria >> r.relaxation_steps >> r.converged >>
      s.next_output >> s.last_output_x >> s.output_index >> s.wall_seconds >> n >> r.law.fresh_osmotic_potential >>
      r.law.max_slope;
  if (!in || n == 0 || n > 1000000) throw turgor::IoError("drying_in_time: --resume: " + path.string() + " is corrupt");
  for (auto* v : {&r.water, &r.law.fresh_water, &r.law.water, &r.law.pressure, &r.law.slope, &s.fresh_area,
                  &s.fresh_roundness})
    v->resize(n);
  for (std::size_t i = 0; i < n; ++i)
    in >> r.water[i] >> r.law.fresh_water[i] >> r.law.water[i] >> r.law.pressure[i] >> r.law.slope[i] >>
        s.fresh_area[i] >> s.fresh_roundness[i];
  if (!in) throw turgor::IoError("drying_in_time: --resume: " + path.string() + " is truncated");
  in.ignore(1);
  scene.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return s;
}

/// The scene as it must match on --resume: everything but how long to dry.
std::string resume_key(turgor::scene::Scene s) {
  s.drying.hours = 1.0;
  s.drying.until_x = 0.5;
  s.output.figures = true;
  return turgor::scene::to_toml(s);
}

int run(const turgor::scene::Scene& scene, bool resume) {
  namespace fs = std::filesystem;
  const fs::path out = scene.output.directory;
  const tt::DryingConditions& cond = scene.drying;
  const turgor::materials::Material material = turgor::scene::to_material(scene);
  const turgor::TissueLayout layout = turgor::scene::tissue_layout(scene, material);
  const turgor::TransportDrying method = turgor::materials::for_material(turgor::TransportDrying{}, material);
  const turgor::FluidMassRule& rule = method.mass_rule;
  const std::size_t n = static_cast<std::size_t>(layout.cell_count());
  const double temperature = cond.air_temperature_k();
  const tt::VapourExchange air{temperature, cond.relative_humidity};
  const std::string scene_text = turgor::scene::to_toml(scene);
  // The tissue of output k is checkpoints/tissue_<k>.ckpt; state.txt, written after it, holds
  // k: a run stopped between the two resumes from the pair of the previous output.
  const auto tissue_ckpt = [&](std::size_t k) { return out / "checkpoints" / ("tissue_" + std::to_string(k) + ".ckpt"); };
  const fs::path state_file = out / "checkpoints" / "state.txt";

  const turgor::RelaxationSettings settings = turgor::scene::relaxation_settings(scene);
  turgor::Tissue tissue(material.cell, layout, material.tissue);
  // Only once the tissue is built: a parameter it refuses leaves no output folders behind.
  fs::create_directories(out / "snapshots");
  fs::create_directories(out / "checkpoints");
  fs::create_directories(out / "figures");
  RunState st;
  Lines drying_csv, tissue_csv, outlines_csv;
  std::vector<std::pair<double, std::string>> series;
  const auto started = clock_type::now();
  const auto seconds_since = [](clock_type::time_point t0) {
    return std::chrono::duration<double>(clock_type::now() - t0).count();
  };
  if (resume) {
    std::string stored;
    st = load_state(state_file, stored);
    if (resume_key(turgor::scene::parse_scene(stored, state_file.string())) != resume_key(scene))
      throw turgor::IoError("drying_in_time: --resume: the scene differs from the stopped run's (" +
                            state_file.string() + "); only hours and until_x may change");
    if (st.output_index == 0) throw turgor::IoError("drying_in_time: --resume: " + state_file.string() + " has no output");
    tissue = turgor::io::load_checkpoint<turgor::Tissue>(tissue_ckpt(st.output_index - 1));
    drying_csv.read_until(out / "drying.csv", st.run.time);
    tissue_csv.read_until(out / "tissue.csv", st.run.time);
    outlines_csv.read_until(out / "outlines.csv", st.run.time);
    if (tissue_csv.rows.size() != st.output_index + 1)
      throw turgor::IoError("drying_in_time: --resume: " + (out / "tissue.csv").string() + " has " +
                            std::to_string(tissue_csv.rows.size() - 1) + " outputs up to the checkpoint, expected " +
                            std::to_string(st.output_index));
    for (std::size_t k = 0; k < st.output_index; ++k) {
      const std::string& row = tissue_csv.rows[k + 1];
      series.emplace_back(std::stod(row.substr(0, row.find(','))), "drying_" + std::to_string(k) + ".vtp");
    }
    std::fprintf(stderr, "drying_in_time: resumed at t = %.0f s (%zu outputs)\n", st.run.time, st.output_index);
  }
  // Written once the scene is accepted (a refused --resume leaves the stopped run's).
  turgor::io::write_atomically(out / "scene.toml", [&](std::ostream& o) { o << scene_text; });
  if (!resume) {
    std::fprintf(stderr, "drying_in_time: %s, %zu cells, %d wall particles; relaxing the fresh tissue\n",
                 scene.material.c_str(), n, material.cell.wall_particles);
    const turgor::RelaxationSettings fresh_settings = turgor::fresh_inflation_settings(settings);
    const turgor::RelaxationReport fresh = turgor::relax(tissue, fresh_settings);
    if (fresh.status != turgor::RelaxationStatus::converged)
      throw turgor::Error("drying_in_time: the fresh tissue did not settle: " +
                          turgor::outcome_message(fresh, fresh_settings));
    tissue.set_fresh_reference();
    st.run = turgor::protocol::fresh_drying_state(tissue, rule);
    st.run.relaxation_steps = fresh.steps;
    for (std::size_t i = 0; i < n; ++i) {
      const auto shape = tissue.cell(i).shape();
      st.fresh_area.push_back(shape.area);
      st.fresh_roundness.push_back(shape.roundness);
    }
    drying_csv.rows = {"time_s,cell_id,layer,x_over_x0,turgor_kpa,area_um2,water_kg,osmotic_potential_kpa,"
                       "water_potential_kpa,water_activity,evaporation_kg_per_s,mechanics_x,a_over_a0,r_over_r0,"
                       "solidity,perimeter_um,roundness,elongation,folds,fluid_mass_ratio,density_error,fluid_fill,"
                       "void_fraction,centroid_x_um,centroid_y_um"};
    tissue_csv.rows = {"time_s,x_over_x0_mean,water_lost_kg,evaporated_kg,water_kg,balance_error,"
                       "x_over_x0_layer0,x_over_x0_interior,equilibria,relaxation_steps,wall_seconds,"
                       "split_error_kpa"};
    outlines_csv.rows = {"time_s,cell_id,vertex,x_um,y_um"};
  }
  const double wall_before = st.wall_seconds;  // of the stopped run, on --resume
  turgor::protocol::DryingInTime run(tissue, material, cond, settings, st.run);
  const double t_end = cond.hours * 3600.0;
  std::fprintf(stderr,
               "drying_in_time: air %.1f degC, RH %.2f (psi_air %.1f MPa), h_m %.3g m/s, L_p %.3g m/(s Pa); "
               "fastest exchange time %.3g s, fastest drying time of a cell %.3g s; until %.2f h or X/X0 <= %.3f\n",
               cond.air_temperature_c, cond.relative_humidity, air.equilibrium_potential() * 1e-6,
               cond.mass_transfer_coefficient, cond.membrane_permeability,
               run.transport().fastest_time_scale(run.state().water), run.fastest_drying_time(), cond.hours,
               cond.until_x);

  const auto output = [&] {
    const auto& rs = run.state();
    const std::vector<double> evap = run.transport().evaporation(rs.water);
    std::vector<double> xs(n);
    double w_outer = 0.0, w_inner = 0.0, w0_outer = 0.0, w0_inner = 0.0;  // water and fresh water per layer
    for (std::size_t i = 0; i < n; ++i) {
      const auto& c = tissue.cell(i);
      const double x = run.cell_x(i);
      xs[i] = x;
      // Layer means weighted by the water, as the tissue's x_over_x0_mean is.
      (layout.layer[i] == 0 ? w_outer : w_inner) += rs.water[i];
      (layout.layer[i] == 0 ? w0_outer : w0_inner) += rs.law.fresh_water[i];
      const tt::CellPotential psi = rs.law.potential(static_cast<int>(i), rs.water[i]);
      const double pi = tt::osmotic_potential(rs.law.fresh_osmotic_potential, rs.law.fresh_water[i], rs.water[i]);
      const auto s = c.shape();
      const auto f = turgor::protocol::measure_fluid(c, rule);
      const auto centre = turgor::geometry::centroid(std::span<const turgor::Vec2>(c.wall().position));
      drying_csv.rows.push_back(
          csv({rs.time, static_cast<double>(i), static_cast<double>(layout.layer[i]), x, c.mean_pressure() * 1e-3,
               s.area * 1e12, rs.water[i], pi * 1e-3, psi.psi * 1e-3, tt::water_activity(psi.psi, temperature),
               evap[i], run.mechanics_x(i), s.area / st.fresh_area[i], s.roundness / st.fresh_roundness[i],
               s.solidity, s.perimeter * 1e6, s.roundness, s.elongation, static_cast<double>(s.folds),
               f.fluid_mass_ratio, f.density_error, f.fluid_fill, f.void_fraction, centre.x() * 1e6,
               centre.y() * 1e6}));
      const auto& wall = c.wall().position;
      for (std::size_t k = 0; k < wall.size(); ++k)
        outlines_csv.rows.push_back(
            csv({rs.time, static_cast<double>(i), static_cast<double>(k), wall[k].x() * 1e6, wall[k].y() * 1e6}));
    }
    const double water = run.water_total(), w0 = run.fresh_water_total();
    const double lost = w0 - water;
    tissue_csv.rows.push_back(csv({rs.time, water / w0, lost, rs.evaporated, water, (lost - rs.evaporated) / w0,
                                   w0_outer > 0 ? w_outer / w0_outer : NAN, w0_inner > 0 ? w_inner / w0_inner : NAN,
                                   static_cast<double>(rs.equilibria), static_cast<double>(rs.relaxation_steps),
                                   wall_before + seconds_since(started), rs.split_error * 1e-3}));
    const std::string vtp = "drying_" + std::to_string(st.output_index) + ".vtp";
    turgor::io::write_vtp(out / "snapshots" / vtp, turgor::io::tissue_poly_data(tissue, xs, water / w0));
    series.emplace_back(rs.time, vtp);
    turgor::io::write_pvd(out / "snapshots" / "drying.pvd", series);
    drying_csv.write(out / "drying.csv");
    tissue_csv.write(out / "tissue.csv");
    outlines_csv.write(out / "outlines.csv");
    ++st.output_index;
    st.next_output = rs.time + cond.output_interval;
    st.last_output_x = water / w0;
    st.run = rs;
    st.wall_seconds = wall_before + seconds_since(started);
    // The checkpoint last: a run stopped between the tables and it resumes from the previous one.
    turgor::io::save_checkpoint(tissue_ckpt(st.output_index - 1), tissue);
    save_state(state_file, st, scene_text);
    if (st.output_index >= 2) {
      std::error_code ignored;  // the previous pair's tissue is no longer needed
      fs::remove(tissue_ckpt(st.output_index - 2), ignored);
    }
  };
  if (!resume) output();

  turgor_examples::SignalStop stop("drying_in_time");
  double last_report = -1.0;
  while (run.state().time < t_end && run.mean_x() > cond.until_x) {
    const double dt = run.step(std::min(st.next_output, t_end) - run.state().time, stop.source().get_token());
    if (stop.source().stop_requested()) {
      std::fprintf(stderr, "drying_in_time: stopped at t = %.0f s; --resume continues from the last output\n",
                   run.state().time);
      return 130;
    }
    const auto& rs = run.state();
    if (run.last_relaxation().status != turgor::RelaxationStatus::converged)
      std::fprintf(stderr, "drying_in_time: t = %.0f s: equilibrium not reached (%s)\n", rs.time,
                   turgor::outcome_message(run.last_relaxation(), settings).c_str());
    const double wall = seconds_since(started);
    const double x = run.mean_x();
    const bool due = rs.time >= st.next_output * (1.0 - 1e-12) || rs.time >= t_end || x <= cond.until_x ||
                     st.last_output_x - x >= cond.output_every_x;
    if (wall - last_report > 10.0 || due) {
      last_report = wall;
      const double done = std::max(rs.time / t_end, (1.0 - x) / (1.0 - cond.until_x));
      std::fprintf(stderr,
                   "  t = %8.0f s  X/X0 %.3f  step %.3g s  %zu equilibria  %zu steps  split %.1f kPa  %.0f s "
                   "elapsed, ~%.0f s left\n",
                   rs.time, x, dt, rs.equilibria, rs.relaxation_steps, rs.split_error * 1e-3, wall_before + wall,
                   done > 0 ? (wall_before + wall) * (1 - done) / done : NAN);
    }
    if (due) output();
  }
  const auto& rs = run.state();
  std::fprintf(stderr, "drying_in_time: t = %.0f s, X/X0 %.3f, %zu equilibria, %zu relaxation steps, %.0f s; wrote %s\n",
               rs.time, run.mean_x(), rs.equilibria, rs.relaxation_steps, seconds_since(started), out.c_str());
  if (scene.output.figures) turgor_examples::draw_figures("drying_in_time", "plot_drying.py", out);
  return rs.converged ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  namespace sc = turgor::scene;
  CLI::App app{"A tissue dried in time: water transport between cells and to the air, each step a mechanical "
               "equilibrium (default: apple, the paper's 23 cells, 48 wall particles)"};
  const sc::Scene defaults = default_scene();
  std::string scene_file;
  bool print_scene = false, resume = false, no_figures = false;
  std::string out = defaults.output.directory, material = defaults.material, faces(tt::name(defaults.drying.faces));
  std::string resolution = "coarse";
  int rows = 10, columns = 10;
  tt::DryingConditions c = defaults.drying;
  app.add_option("--scene", scene_file, "TOML scene file (docs/scene.md, section [drying]); options override it");
  app.add_flag("--print-scene", print_scene, "print the effective scene and exit");
  CLI::Option* o_out = app.add_option("--out", out, "output directory")->capture_default_str();
  CLI::Option* o_mat = app.add_option("--material", material, "material preset")
      ->check(CLI::IsMember({"apple", "potato", "carrot", "grape"}))->capture_default_str();
  CLI::Option* o_res = app.add_option("--resolution", resolution, "48 / 96 / 192 wall particles per cell")
      ->check(CLI::IsMember({"coarse", "paper", "fine"}))->capture_default_str();
  int wall_particles = defaults.cell.wall_particles;
  CLI::Option* o_nw = app.add_option("--wall-particles", wall_particles,
                                     "wall particles per cell, a multiple of 6 (instead of --resolution)")
      ->check(CLI::Range(12, 100000))->excludes(o_res)->capture_default_str();
  CLI::Option* o_rows = app.add_option("--rows", rows, "block of R rows (with --columns) instead of the 23 cells")
      ->check(CLI::Range(1, 1000));
  CLI::Option* o_cols = app.add_option("--columns", columns, "block of C columns (with --rows)")->check(CLI::Range(1, 1000));
  CLI::Option* o_t = app.add_option("--air-temperature", c.air_temperature_c, "air temperature [degC]")
      ->check(CLI::Range(0.0, 80.0))->capture_default_str();
  CLI::Option* o_rh = app.add_option("--humidity", c.relative_humidity, "air relative humidity (0, 1]")
      ->capture_default_str();
  CLI::Option* o_hm = app.add_option("--mass-transfer-coefficient", c.mass_transfer_coefficient,
                                     "surface mass-transfer coefficient h_m [m/s]")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  CLI::Option* o_lp = app.add_option("--permeability", c.membrane_permeability,
                                     "membrane hydraulic conductivity L_p [m/(s Pa)] of the cell-to-cell path")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  CLI::Option* o_b = app.add_option("--permeability-moisture-scale", c.permeability_moisture_scale,
                                    "b [kg/kg]: membranes close as their cell dries, L_p exp(-b (1/X - 1/X0)); 0 = off")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  CLI::Option* o_h = app.add_option("--hours", c.hours, "drying time [h]")->check(CLI::PositiveNumber)->capture_default_str();
  CLI::Option* o_x = app.add_option("--until-x", c.until_x, "stop at this tissue-average X/X0")->capture_default_str();
  CLI::Option* o_dt = app.add_option("--output-interval", c.output_interval, "model time between outputs [s]")
      ->check(CLI::PositiveNumber)->capture_default_str();
  CLI::Option* o_dx = app.add_option("--max-water-step", c.max_water_step,
                                     "largest change of a cell's X/X0 between two equilibria")->capture_default_str();
  CLI::Option* o_floor = app.add_option("--mechanics-floor", c.mechanics_floor,
                                        "driest X/X0 at which a cell's mechanics is run")->capture_default_str();
  CLI::Option* o_f = app.add_option("--faces", faces, "evaporating faces: all | top (a slab)")
      ->check(CLI::IsMember({"all", "top"}))->capture_default_str();
  app.add_flag("--resume", resume, "continue a stopped run from DIR/checkpoints (hours and until_x may change)");
  app.add_flag("--no-figures", no_figures, "skip the matplotlib figures");
  CLI11_PARSE(app, argc, argv);
  try {
    sc::Scene scene = defaults;
    if (!scene_file.empty()) scene = sc::load_scene(scene_file, defaults);
    if (o_mat->count() > 0) sc::detail::set_preset(scene, material, scene.cell.wall_particles);
    if (o_res->count() > 0) {
      scene.cell.wall_particles = sc::wall_particles(*sc::resolution_from_name(resolution));
      sc::detail::set_preset(scene, scene.material, scene.cell.wall_particles);
    }
    if (o_nw->count() > 0) scene.cell.wall_particles = wall_particles;  // the preset's values do not depend on it
    if ((o_rows->count() > 0) != (o_cols->count() > 0))
      throw turgor::ParameterError("--rows and --columns (give both)", o_rows->count() > 0 ? rows : columns,
                                   "both or neither");
    if (o_rows->count() > 0) {
      scene.layout.kind = sc::LayoutKind::block;
      scene.layout.rows = rows;
      scene.layout.columns = columns;
    }
    if (o_out->count() > 0) scene.output.directory = out;
    if (o_t->count() > 0) scene.drying.air_temperature_c = c.air_temperature_c;
    if (o_rh->count() > 0) scene.drying.relative_humidity = c.relative_humidity;
    if (o_hm->count() > 0) scene.drying.mass_transfer_coefficient = c.mass_transfer_coefficient;
    if (o_lp->count() > 0) scene.drying.membrane_permeability = c.membrane_permeability;
    if (o_b->count() > 0) scene.drying.permeability_moisture_scale = c.permeability_moisture_scale;
    if (o_h->count() > 0) scene.drying.hours = c.hours;
    if (o_x->count() > 0) scene.drying.until_x = c.until_x;
    if (o_dt->count() > 0) scene.drying.output_interval = c.output_interval;
    if (o_dx->count() > 0) scene.drying.max_water_step = c.max_water_step;
    if (o_floor->count() > 0) scene.drying.mechanics_floor = c.mechanics_floor;
    if (o_f->count() > 0) (void)tt::faces_from_name(faces, scene.drying.faces);
    if (no_figures) scene.output.figures = false;
    sc::validate(scene, scene_file.empty() ? "command line" : scene_file + " and the command line");
    if (print_scene) {
      std::fputs(sc::to_toml(scene).c_str(), stdout);
      return 0;
    }
    return run(scene, resume);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "drying_in_time: error: %s\n", e.what());
    return 1;
  }
}
