// speed_accuracy: what each numerical setting costs and what it buys.
//
// Two cases, the apple single cell and the 23-cell apple tissue, relaxed fresh and dried to
// X/X0 = 0.3; around a baseline one setting changes at a time, and every row is measured
// against one reference run per case (the settings and the reference: sweep.hpp).
//
// Writes DIR/speed_accuracy.csv (one row per case x setting, rewritten after each run) and,
// through scripts/plot_speed_accuracy.py (matplotlib), DIR/pareto.png.
//   speed_accuracy [--out DIR] [--cases cell,tissue] [--settings resolution,kernel,...]
//                  [--cell-base 96] [--tissue-base 96] [--max-steps N]
// Exit status 0 when every run converged, 2 when one did not (its row is still written,
// converged = false, outcome = step_cap or unstable: a guard stopped it, no metrics), 1 on bad
// input, 130 on SIGINT/SIGTERM (finished rows kept).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <stop_token>
#include <string>
#include <vector>

#include "../common/figures.hpp"
#include "../common/signal_stop.hpp"
#include "sweep.hpp"

namespace fs = std::filesystem;
using namespace speed_accuracy;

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
                 "kinetic_damping,continuation,wall_inertia,relaxation (default: all; baseline and "
                 "reference always run)");
  app.add_option("--cell-base", cell_base, "the single cell's base resolution (wall particles)")
      ->capture_default_str()
      ->check(CLI::Range(24, 1536));
  app.add_option("--tissue-base", tissue_base, "the tissue's base resolution (wall particles)")
      ->capture_default_str()
      ->check(CLI::Range(24, 1536));
  app.add_option("--max-steps", max_steps, "step cap of every relaxation")->capture_default_str();
  std::string relaxation = "quasi_static";
  bool resume = false;
  app.add_flag("--resume", resume,
               "continue an interrupted sweep: every state with a checkpoint in DIR/checkpoints is loaded, "
               "not recomputed (its row's wall_s leaves it out; resumed_states says how many)");
  app.add_option("--relaxation", relaxation,
                 "the baseline's and the reference's solver; the 'relaxation' point runs the other")
      ->check(CLI::IsMember({"quasi_static", "dynamic"}))->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const std::set<std::string> known{"resolution", "kernel", "dt_factor", "K", "tolerance",
                                    "kinetic_damping", "continuation", "wall_inertia", "relaxation"};
  std::set<std::string> chosen;
  for (const std::string& s : split(settings_arg)) {
    if (!known.contains(s)) {
      std::fprintf(stderr, "speed_accuracy: --settings: unknown setting '%s' (valid: resolution, "
                           "kernel, dt_factor, K, tolerance, kinetic_damping, continuation, "
                           "wall_inertia, relaxation)\n", s.c_str());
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
      plan.emplace_back(c, sweep(c == "cell" ? cell_base : tissue_base, chosen, c == "tissue",
                                    relaxation == "dynamic" ? turgor::RelaxationSolver::dynamic
                                                            : turgor::RelaxationSolver::quasi_static));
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
            std::fprintf(stderr, "      step %zu, dt %.2f ns, force residual %.1e, KE %.1e\n", p.steps,
                         p.dt * 1e9, p.force_residual, p.kinetic_energy);
        };
        const fs::path ckdir = out / "checkpoints" / (case_name + "_" + pt.setting + "_" + pt.value);
        fs::create_directories(ckdir);
        const turgor::protocol::CheckpointStore store(ckdir, fingerprint(case_name, pt, max_steps), resume);
        const auto t0 = std::chrono::steady_clock::now();
        Outcome o;
        try {
          o = case_name == "cell" ? run_with_kernel<CellRun>(pt.config, max_steps, stop, observer, &store)
                                  : run_with_kernel<TissueRun>(pt.config, max_steps, stop, observer, &store);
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
          write_csv(rows, out / "speed_accuracy.csv", false);
          std::fprintf(stderr, "speed_accuracy: interrupted; %zu finished rows kept in %s\n", rows.size(),
                       (out / "speed_accuracy.csv").c_str());
          return 130;
        }
        all_converged = all_converged && o.converged;
        if (o.failure.empty())
          std::fprintf(stderr, "    %.1f s, %zu steps, A/A0 %.5f, P/P0 %.5f, R/R0 %.5f, solidity %.5f%s\n",
                       o.wall_s, o.steps, o.a, o.p, o.r, o.solidity, o.converged ? "" : " (NOT converged)");
        rows.push_back({case_name, pt, o});
        write_csv(rows, out / "speed_accuracy.csv", false);
      }
    }
    write_csv(rows, out / "speed_accuracy.csv", true);
    std::fprintf(stderr, "speed_accuracy: wrote %s\n", (out / "speed_accuracy.csv").c_str());
    turgor_examples::draw_figures("speed_accuracy", "plot_speed_accuracy.py", out);
    return all_converged ? 0 : 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "speed_accuracy: %s\n", e.what());
    return 1;
  }
}
