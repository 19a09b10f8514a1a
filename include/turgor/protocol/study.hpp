#pragma once
/// \file
/// The paper's case-hardening study (Sections 2.2-3.5) as one function, `run_study`.
///
/// For each material the tissue is relaxed fresh once; both conditions (uniform, and case
/// hardened by the material's profile) start from that fresh state and dry through the
/// boundary states X/X0 from wettest to driest, each state relaxing from the previous
/// equilibrium (protocol/series.hpp). Every finished state is checkpointed under
/// DIR/checkpoints and, with `resume`, loaded instead of relaxed (protocol/checkpoints.hpp).
/// Writes DIR/scene.toml, DIR/study.csv, DIR/summary.csv, DIR/relaxations.csv (per state: the
/// solver, its steps, wall time and residuals) (protocol/study_tables.hpp: a
/// failed or interrupted run never shortens them) and DIR/snapshots (per condition one .vtp per
/// state, a .pvd series and an extended-XYZ file). A state that blows up (InstabilityError)
/// ends its condition, reported, and the study goes on; a stop request ends it after the
/// current step, finished states kept. Progress goes to `log`; nothing is printed otherwise.
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <stop_token>
#include <string>
#include <utility>
#include <vector>

#include "turgor/cell/drying.hpp"
#include "turgor/cell/relaxation.hpp"
#include "turgor/core/error.hpp"
#include "turgor/io/atomic_file.hpp"
#include "turgor/io/vtk.hpp"
#include "turgor/io/xyz.hpp"
#include "turgor/materials/materials.hpp"
#include "turgor/protocol/checkpoints.hpp"
#include "turgor/protocol/series.hpp"
#include "turgor/protocol/study_tables.hpp"
#include "turgor/tissue/tissue.hpp"

namespace turgor::protocol {

/// One material of the study, resolved (parameters, layout, case-hardening profile).
struct StudyMaterial {
  std::string name;
  materials::Material material;
  TissueLayout layout;
  CaseHardeningProfile hardened;
};

/// Everything a study run needs.
struct StudyPlan {
  std::filesystem::path out = "study";
  std::vector<StudyMaterial> materials;
  std::vector<double> states{1.0, 0.8, 0.6, 0.4, 0.3};  ///< boundary X/X0 (1.0 is always computed)
  /// Solver, step cap and tolerances of every state (scene::relaxation_settings; the observer
  /// is the study's own; the fresh state runs with fresh_inflation_settings of it).
  RelaxationSettings relaxation = quasi_static_settings();
  /// Steps between kinetic-damping samples in the dried states of the dynamic solver (0 =
  /// off; relaxation.hpp). On the coarse apple tissue it cut the dried states from 119k-142k
  /// steps to 28k-43k for the same A/A0 within 5e-4 (docs/decisions.md); the fresh inflation
  /// keeps plain dynamics.
  std::size_t kinetic_damping = 10;
  bool resume = false;
  std::string scene_toml;                 ///< written to DIR/scene.toml
  io::CheckpointMetadata fingerprint;     ///< stored with each checkpoint, compared on --resume
  std::function<void(const std::string&)> log = [](const std::string&) {};
};

struct StudyOutcome {
  std::size_t done_states = 0, total_states = 0;
  bool interrupted = false;
  bool all_converged = true;
  double seconds = 0.0;
};

namespace detail {

[[nodiscard]] inline std::string format(const char* fmt, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

}  // namespace detail

/// Runs the study of `plan` with the drying `method` (file comment). Throws IoError for an
/// unusable checkpoint under --resume (naming file and state) or an output that cannot be
/// written.
template <class Method>
StudyOutcome run_study(const StudyPlan& plan, const Method& method, std::stop_token stop = {}) {
  using clock = std::chrono::steady_clock;
  const auto started = clock::now();
  const std::filesystem::path& out = plan.out;
  std::filesystem::create_directories(out / "snapshots");
  std::filesystem::create_directories(out / "figures");
  std::filesystem::create_directories(out / "checkpoints");
  io::write_atomically(out / "scene.toml", [&](std::ostream& o) { o << plan.scene_toml; });
  const std::vector<double> dried = dried_states(plan.states);
  StudyOutcome result;
  result.total_states = plan.materials.size() * (1 + 2 * dried.size());
  // Time left: fresh states (one per material) cost several dried ones (paper apple: 230 s
  // against about 60 s), so each kind is extrapolated from its own finished states; until one
  // of a kind has run, the estimate is unknown and says so.
  std::size_t fresh_done = 0, dried_done = 0, fresh_run_n = 0, dried_run_n = 0;
  double fresh_seconds = 0.0, dried_seconds = 0.0;
  const std::size_t total_dried = result.total_states - plan.materials.size();
  const auto progress = [&](const std::string& what) {
    const double elapsed = std::chrono::duration<double>(clock::now() - started).count();
    const std::size_t fresh_left = plan.materials.size() - fresh_done;
    const std::size_t dried_left = total_dried - dried_done;
    const double per_fresh = fresh_run_n > 0 ? fresh_seconds / static_cast<double>(fresh_run_n) : NAN;
    const double per_dried = dried_run_n > 0 ? dried_seconds / static_cast<double>(dried_run_n) : NAN;
    const double left = (fresh_left > 0 ? static_cast<double>(fresh_left) * per_fresh : 0.0) +
                        (dried_left > 0 ? static_cast<double>(dried_left) * per_dried : 0.0);
    const std::string eta = std::isfinite(left)
                                ? detail::format("~%.0f s left", left)
                                : detail::format("time left known after the first %s state",
                                                 fresh_left > 0 && fresh_run_n == 0 ? "fresh" : "dried");
    plan.log(detail::format("[%zu/%zu states, %.0f s elapsed, %s] %s\n", result.done_states, result.total_states,
                            elapsed, eta.c_str(), what.c_str()));
  };

  const CheckpointStore store(out / "checkpoints", plan.fingerprint, plan.resume);
  DryingProtocol protocol(stop, &store);
  std::string current;
  protocol.on_relax = [&](const std::string& what) {
    current = what;
    progress(what);
  };
  // DIR/relaxations.csv: how each state was reached (solver, steps, wall time, residuals).
  io::CsvTable relaxations({"state", "solver", "status", "loaded", "steps", "seconds", "force_residual",
                            "max_force_residual", "pressure_balance", "kinetic_energy", "fire_resets",
                            "kinetic_damping_resets", "wall_inertia", "min_dt_ns",
                            "permeability_factor", "static_force_residual", "rest_checks",
                            "fire_steps_before_fallback", "static_wall_force_residual",
                            "static_fluid_force_residual", "static_pressure_spread", "integrator"});
  protocol.on_state = [&](const std::string& what, const StateOutcome& o) {
    const bool is_fresh = what.ends_with(" fresh");
    ++result.done_states;
    ++(is_fresh ? fresh_done : dried_done);
    const RelaxationReport& rr = o.report;
    // A state loaded from its checkpoint has no report: its residuals are left empty.
    const auto measured = [&](auto v) -> std::optional<decltype(v)> {
      if (o.loaded) return std::nullopt;
      return v;
    };
    relaxations.add_row({what, std::string(name(plan.relaxation.solver)), std::string(name(o.status)), o.loaded,
                         o.steps, o.seconds, measured(rr.residuals.force), measured(rr.residuals.max_force),
                         measured(rr.residuals.pressure_balance), measured(rr.kinetic_energy),
                         measured(static_cast<double>(rr.fire_resets)),
                         measured(static_cast<double>(rr.kinetic_damping_resets)), measured(rr.wall_inertia),
                         measured(rr.min_dt * 1e9), measured(rr.permeability_factor),
                         measured(rr.static_residuals.force), measured(static_cast<double>(rr.rest_checks)),
                         measured(static_cast<std::uint64_t>(rr.fire_steps_before_fallback)),
                         measured(rr.static_residuals.wall_force),
                         measured(rr.static_residuals.fluid_force),
                         measured(rr.static_residuals.pressure_spread),
                         o.loaded ? std::string() : std::string(name(rr.integrator))});
    relaxations.write(out / "relaxations.csv");
    if (o.loaded) {
      plan.log("    " + what + ": resumed from " + o.checkpoint.string() + "\n");
      return;
    }
    plan.log(detail::format("    %s: %s after %zu steps, %.1f s "
                            "(force residual at rest %.1e: wall %.1e, fluid %.1e)\n",
                            what.c_str(), std::string(name(o.status)).c_str(), o.steps, o.seconds,
                            rr.static_residuals.force, rr.static_residuals.wall_force,
                            rr.static_residuals.fluid_force));
    if (o.status == RelaxationStatus::step_cap) plan.log("    " + what + ": " + o.message + "\n");
    ++(is_fresh ? fresh_run_n : dried_run_n);
    (is_fresh ? fresh_seconds : dried_seconds) += o.seconds;
  };

  std::vector<CellRow> rows;
  for (const StudyMaterial& mat : plan.materials) {
    if (result.interrupted) break;
    const std::string& name = mat.name;
    RelaxationSettings settings = plan.relaxation;
    const bool dynamic = settings.solver == RelaxationSolver::dynamic;
    settings.observer = [&](const RelaxationProgress& p) {
      if (p.steps % 20000 != 0) return;
      if (std::isfinite(p.force_residual))
        plan.log(detail::format("    %s: step %zu, dt %.2f ns, force residual %.1e, pressure balance %.1e, KE %.1e\n",
                                current.c_str(), p.steps, p.dt * 1e9, p.force_residual, p.pressure_balance,
                                p.kinetic_energy));
      else
        plan.log(detail::format("    %s: step %zu, dt %.2f ns, area drift %.1e, KE %.1e\n", current.c_str(),
                                p.steps, p.dt * 1e9, p.area_drift, p.kinetic_energy));
    };
    const Method reading = materials::for_material(method, mat.material);
    Tissue fresh(mat.material.cell, mat.layout, mat.material.tissue);
    settings.kinetic_damping_interval = 0;  // the fresh inflation is a large transient
    const StateOutcome fresh_run =
        protocol.relax_fresh(fresh, name + "_fresh", name + " fresh", fresh_inflation_settings(settings));
    if (fresh_run.interrupted()) {
      result.interrupted = true;
      break;
    }
    result.all_converged = result.all_converged && fresh_run.converged();
    const std::vector<double> ones(fresh.size(), 1.0);
    for (const std::string condition : {"uniform", "case_hardened"}) {
      const CaseHardeningProfile profile =
          condition == std::string("uniform") ? CaseHardeningProfile{{1.0}} : mat.hardened;
      io::XyzSeries xyz;
      std::vector<std::pair<double, std::string>> series;
      const std::string stem = name + "_" + condition;
      append_rows(rows, fresh, name, condition, 1.0, ones, fresh_run.steps, fresh_run.converged(),
                  reading.mass_rule);
      write_snapshot(fresh, ones, out / "snapshots" / (stem + "_1.00.vtp"), xyz, 1.0);
      series.emplace_back(1.0, stem + "_1.00.vtp");
      Tissue t = fresh;
      settings.kinetic_damping_interval = dynamic ? plan.kinetic_damping : 0;
      double at = 1.0;
      try {
        const bool finished = protocol.dry_through(
            t, dried,
            [&](Tissue& s, double x) {
              at = x;
              s.prepare_dried_state(x, profile, reading);
            },
            [&](double x) { return stem + "_" + state_tag(x); },
            [&](double x) { return name + " " + condition + " X/X0 = " + state_tag(x); }, settings,
            [&](double x, const StateOutcome& f) {
              result.all_converged = result.all_converged && f.converged();
              const std::vector<double> xs = cell_moistures(profile, mat.layout.layer, x);
              append_rows(rows, t, name, condition, x, xs, f.steps, f.converged(), reading.mass_rule);
              write_snapshot(t, xs, out / "snapshots" / (stem + "_" + state_tag(x) + ".vtp"), xyz, x);
              series.emplace_back(x, stem + "_" + state_tag(x) + ".vtp");
              // Finished states are kept as they come, never replacing a longer table.
              (void)write_study(rows, out / "study.csv", false);
              (void)write_summary(rows, out / "summary.csv", false);
            });
        result.interrupted = !finished;
      } catch (const InstabilityError& e) {
        // A state that blows up cannot be measured: the condition stops there, is reported,
        // and the study exits non-zero; what finished before is kept.
        plan.log(detail::format("    %s %s X/X0 = %s: %s; skipping the rest of this condition\n", name.c_str(),
                                condition.c_str(), state_tag(at).c_str(), e.what()));
        result.all_converged = false;
        ++result.done_states;
      }
      io::write_pvd(out / "snapshots" / (stem + ".pvd"), series);
      xyz.write(out / "snapshots" / (stem + ".xyz"));
      if (result.interrupted) break;
    }
  }
  // An interrupted run's tables are partial: they never replace longer ones (a --resume
  // stopped before it passed the previous run's rows leaves that run's tables as they were).
  const bool study_written = write_study(rows, out / "study.csv", !result.interrupted);
  const bool summary_written = write_summary(rows, out / "summary.csv", !result.interrupted);
  if (!study_written || !summary_written)
    plan.log("case_hardening_study: kept the longer study.csv and summary.csv already in " + out.string() + "\n");
  result.seconds = std::chrono::duration<double>(clock::now() - started).count();
  return result;
}

}  // namespace turgor::protocol
