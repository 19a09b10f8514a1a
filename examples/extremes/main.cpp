// extremes: every extreme case of docs/extremes.md at full (paper) resolution.
//
// Each case changes one thing against the fresh apple cell and ends in one documented way:
// equilibrium, an InstabilityError naming step, particle, quantity and value, the step cap
// (outcome "ConvergenceError"), or a ParameterError refusing the input. The program
// prints a table and writes DIR/extremes.csv (all-or-nothing). tests/cell/extremes_physics.cpp
// runs the same cases (turgor/protocol/extreme_cases.hpp) at coarse resolution with step caps.
//
//   extremes [--scene FILE] [--wall-particles 96] [--max-steps 400000] [--tissue 20x20]
//            [--tissue-max-steps 2000] [--only SUBSTRING] [--out DIR]
// --scene takes the base material (and its wall-particle count) from a scene file
// (docs/scene.md); every case then changes one thing of that material instead of apple's.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include <turgor/io/csv.hpp>
#include <turgor/scene/scene.hpp>

#include <turgor/protocol/extreme_cases.hpp>

int main(int argc, char** argv) {
  CLI::App app{"The extreme cases of docs/extremes.md: which of the documented outcomes each has"};
  turgor::protocol::extremes::Resolution res;
  std::string out = "extremes_out";
  std::string only;
  int tissue_rows = res.tissue_rows, tissue_columns = res.tissue_columns;
  std::string scene_file;
  app.add_option("--scene", scene_file, "scene file whose material the cases start from (docs/scene.md)");
  auto* o_wp = app.add_option("--wall-particles", res.wall_particles, "wall particles per cell (>= 12)")
      ->check(CLI::Range(12, 100000))
      ->capture_default_str();
  app.add_option("--max-steps", res.max_steps, "step cap per relaxation")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}))
      ->capture_default_str();
  app.add_option("--tissue-rows", tissue_rows, "rows of the large tissue")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--tissue-columns", tissue_columns, "columns of the large tissue")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--tissue-max-steps", res.tissue_max_steps, "step cap of the large tissue")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}))
      ->capture_default_str();
  app.add_option("--only", only, "run only the cases whose name contains this text");
  app.add_option("--out", out, "output directory")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (!scene_file.empty()) {
    try {  // checked before anything runs or is written
      const turgor::scene::Scene scene = turgor::scene::load_scene(scene_file);
      const turgor::CellParameters cell = turgor::scene::to_material(scene).cell;
      if (!o_wp->count()) res.wall_particles = scene.cell.wall_particles;
      res.base = [cell](int n) {
        turgor::CellParameters p = cell;  // the presets depend on n only through n itself
        p.wall_particles = n;
        return p;
      };
    } catch (const turgor::Error& e) {
      std::fprintf(stderr, "extremes: error: %s\n", e.what());
      return 1;
    }
  }
  res.tissue_rows = tissue_rows;
  res.tissue_columns = tissue_columns;

  turgor::io::CsvTable table({"case", "change", "outcome", "steps", "last_relaxation_steps",
                              "A_over_hexagon", "A_over_fresh", "density_error", "escaped_fluid",
                              "finite", "dt_reductions", "dt_ns", "dt_limit", "seconds",
                              "message"});
  std::printf("%-32s %-17s %9s %8s %8s %8s %4s %7s  %s\n", "case", "outcome", "steps", "A/A_hex",
              "A/A_fr", "rho_err", "dtR", "sec", "error");
  bool violation = false;
  try {
    std::filesystem::create_directories(out);
    for (const turgor::protocol::extremes::Case& c : turgor::protocol::extremes::cases()) {
      if (!only.empty() && c.name.find(only) == std::string::npos) continue;
      std::fprintf(stderr, "extremes: %s (%s)...\n", c.name.c_str(), c.change.c_str());
      const turgor::protocol::extremes::Result r = c.run(res);
      violation = violation || r.outcome == turgor::protocol::extremes::Outcome::violation;
      const auto opt = [](double x) { return std::isfinite(x) ? std::optional<double>(x) : std::nullopt; };
      table.add_row({r.name, c.change, std::string(turgor::protocol::extremes::name(r.outcome)), r.steps,
                     r.relaxation_steps, opt(r.area_over_hexagon), opt(r.area_over_fresh),
                     opt(r.density_error), r.escaped, r.finite, r.dt_reductions,
                     opt(r.dt * 1e9), r.limiting, r.seconds, r.message});
      std::printf("%-32s %-17s %9zu %8.4f %8.4f %8.2e %4zu %7.1f  %s\n", r.name.c_str(),
                  std::string(turgor::protocol::extremes::name(r.outcome)).c_str(), r.steps, r.area_over_hexagon,
                  r.area_over_fresh, r.density_error, r.dt_reductions, r.seconds,
                  r.message.c_str());
      std::fflush(stdout);
      // After every case, never replacing a longer table (a failed run keeps the last one's).
      (void)table.write_unless_shorter(std::filesystem::path(out) / "extremes.csv");
    }
    table.write(std::filesystem::path(out) / "extremes.csv");  // the complete table
  } catch (const std::exception& e) {
    std::fprintf(stderr, "extremes: error: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "extremes: wrote %s\n", (std::filesystem::path(out) / "extremes.csv").c_str());
  return violation ? 3 : 0;
}
