#pragma once
/// \file
/// The drying protocol, written once for every program: relax the fresh state, take it as the
/// reference, then dry through the states X/X0 from wettest to driest, each state relaxing
/// from the previous equilibrium (continuation), each finished state checkpointed and, under
/// --resume, loaded instead of relaxed (protocol/checkpoints.hpp).
///
/// `DryingProtocol::settle` is the one step of it: relax a system (a cell or a tissue) in its
/// current state, or load the state from its checkpoint, and report how the state ended. A
/// program strings the steps together: `relax_fresh` (settle, then set_fresh_reference) and
/// `dry_through` (for each state: prepare it, settle it, hand it to the caller). A step cap is
/// an outcome, not an error (RelaxationStatus::step_cap); a stop request (SIGINT through a
/// std::stop_token) ends the series after the current step with the finished states kept; an
/// InstabilityError (a state that cannot be measured) propagates to the caller, which decides
/// whether the rest of its series can go on. The library never prints: the hooks say what
/// happens.
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <stop_token>
#include <string>
#include <utility>
#include <vector>

#include "turgor/cell/relaxation.hpp"
#include "turgor/protocol/checkpoints.hpp"

namespace turgor::protocol {

/// The dried states of `states` (the values below 1), from wettest to driest, each once.
[[nodiscard]] inline std::vector<double> dried_states(const std::vector<double>& states) {
  std::vector<double> d;
  for (double x : states)
    if (x < 1.0) d.push_back(x);
  std::sort(d.begin(), d.end(), std::greater<>());
  d.erase(std::unique(d.begin(), d.end()), d.end());
  return d;
}

/// X/X0 as the file names and messages write it: two decimals ("0.30").
[[nodiscard]] inline std::string state_tag(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  return buf;
}

/// How one state ended.
struct StateOutcome {
  RelaxationStatus status = RelaxationStatus::step_cap;
  std::size_t steps = 0;
  bool loaded = false;       ///< from its checkpoint (--resume), not relaxed now
  double seconds = 0.0;      ///< wall time of the relaxation (0 when loaded)
  RelaxationReport report{}; ///< the relaxation's report (relaxed now only)
  std::string message;       ///< the outcome in words (outcome_message), relaxed now only
  std::filesystem::path checkpoint;  ///< the state's checkpoint file (empty without a store)
  [[nodiscard]] bool converged() const noexcept { return status == RelaxationStatus::converged; }
  [[nodiscard]] bool interrupted() const noexcept { return status == RelaxationStatus::stopped; }
};

class DryingProtocol {
 public:
  /// `stop` ends a relaxation between steps; `store` (may be null: no checkpoints) saves each
  /// finished state and, when resuming, loads it.
  explicit DryingProtocol(std::stop_token stop = {}, const CheckpointStore* store = nullptr)
      : stop_(std::move(stop)), store_(store) {}

  /// Called with the state's name before a state is relaxed (not when it is loaded).
  std::function<void(const std::string& what)> on_relax;
  /// Called after each state, relaxed or loaded (not when interrupted).
  std::function<void(const std::string& what, const StateOutcome&)> on_state;

  /// Relaxes `system` in its current state with `settings`, or, resuming, loads the state
  /// saved under `key`; checkpoints a state relaxed now (not an interrupted one). `what` names
  /// the state in hooks and errors ("apple case_hardened X/X0 = 0.30").
  template <class System>
  StateOutcome settle(System& system, const std::string& key, const std::string& what,
                      const RelaxationSettings& settings) const {
    StateOutcome o;
    if (store_ != nullptr) {
      o.checkpoint = store_->path(key);
      if (const auto loaded = store_->load(key, what, system)) {
        o.status = loaded->converged ? RelaxationStatus::converged : RelaxationStatus::step_cap;
        o.steps = loaded->steps;
        o.loaded = true;
        if (on_state) on_state(what, o);
        return o;
      }
    }
    if (on_relax) on_relax(what);
    const auto t0 = std::chrono::steady_clock::now();
    o.report = relax(system, settings, stop_);
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    o.status = o.report.status;
    o.steps = o.report.steps;
    o.message = outcome_message(o.report, settings);
    if (o.interrupted()) return o;
    if (store_ != nullptr) store_->save(key, system, {o.steps, o.converged()});
    if (on_state) on_state(what, o);
    return o;
  }

  /// settle() of the fresh state, then, unless interrupted, set_fresh_reference().
  template <class System>
  StateOutcome relax_fresh(System& system, const std::string& key, const std::string& what,
                           const RelaxationSettings& settings) const {
    StateOutcome o = settle(system, key, what, settings);
    if (!o.interrupted()) system.set_fresh_reference();
    return o;
  }

  /// For each X/X0 of `states` in order: `prepare(system, x)`, settle() under `key(x)` and
  /// `what(x)`, then `done(x, outcome)`. Returns false when interrupted (`done` is not called
  /// for that state). An exception of prepare, settle or done propagates.
  template <class System, class Prepare, class Key, class What, class Done>
  bool dry_through(System& system, const std::vector<double>& states, Prepare&& prepare, Key&& key,
                   What&& what, const RelaxationSettings& settings, Done&& done) const {
    for (double x : states) {
      prepare(system, x);
      const StateOutcome o = settle(system, key(x), what(x), settings);
      if (o.interrupted()) return false;
      done(x, o);
    }
    return true;
  }

 private:
  std::stop_token stop_;
  const CheckpointStore* store_ = nullptr;
};

}  // namespace turgor::protocol
