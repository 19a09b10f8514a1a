#pragma once
/// \file
/// Relaxation of a cell or tissue to the equilibrium of its current state, by one of two
/// solvers (`RelaxationSettings::solver`, docs/solver.md): `dynamic`, the time-accurate step
/// (PredictorLeapfrog, `RelaxationSettings::integrator`) with optional kinetic damping, or
/// `quasi_static`, FIRE on the system's own step or the predictor leapfrog (cell/quasi_static.hpp;
/// the programs' dried states take the latter, quasi_static_settings()). A quasi-static relaxation may hand a state FIRE has not settled
/// within `fire.steps_before_fallback` steps to the dynamic solver for the rest
/// (FireSettings::steps_before_fallback; the programs do so in the fresh inflation only).
///
/// With `force_tolerance` > 0 (the residual criterion, the programs' choice; required by the
/// quasi-static solver) a state is converged when, at a check, the rms force residual is below
/// `force_tolerance`, the pressure balance below `pressure_tolerance` (equilibrium_residuals)
/// and KE/E_ref below `kinetic_energy_tolerance`, and (with `confirm_at_rest`, the default)
/// when the rms force of the same configuration at rest is below `force_tolerance` too. With `force_tolerance` = 0 (the library
/// default) it is converged when, at a check, both
///  - the relative drift of the wall-polygon area over the last `window_steps` steps,
///    |A(now) - A(now - window)| / A(now), is below `area_drift_tolerance`, and
///  - the dimensionless kinetic energy KE / E_ref is below `kinetic_energy_tolerance`, with
///    E_ref = |P_T0| A_hex Z0 (the fresh turgor times the initial cell volume), which stays
///    positive when a dried state's turgor is zero.
/// Pressure alone is not a criterion: a stiff fluid keeps P close to P_T while mass is still
/// flowing. The report's `status` is the one outcome of a relaxation that ran: `converged`,
/// `step_cap` (max_steps reached first: not an error, the report carries both residuals and
/// `outcome_message` words them) or `stopped` (a std::stop_token request, honoured between
/// steps). A state that cannot be continued - a non-finite kinetic energy, a guard that stops
/// the run - throws InstabilityError naming the step. Progress goes to an optional observer;
/// the library never prints.
///
/// Kinetic damping (Cundall's dynamic relaxation; off unless `kinetic_damping_interval` > 0):
/// every `kinetic_damping_interval` steps the kinetic energy is sampled, and when it has fallen
/// since the last sample (a peak has passed) every velocity is zeroed. It removes the slow,
/// lightly damped sloshing of the fluid that otherwise keeps KE/E_ref near 1e-5 in dried tissue
/// for 10^5 steps; it changes the path, not the equilibrium (tested in levers_physics). With
/// it on, the kinetic-energy criterion uses the largest sample since the previous check, so a
/// check just after a reset cannot pass on a momentarily still system.
///
/// Guards (docs/decisions.md "Guards"): the NaN, kinetic-energy and density guards run every
/// `guard_interval` steps (default 10) and the escape guard every `escape_interval` steps
/// (default 100, it costs O(n_f n_w)); 0 turns either off. An instability of an explicit step
/// grows within tens of steps (dt = 2x the dashpot limit: NaN by step 48), so the guards that
/// can act must look often. Each inspects every cell (a Tissue's cells one by one) and either
/// stops the run with an InstabilityError that names the step, the cell and particle where
/// known, the quantity and its value, or reduces dt:
///  - non-finite state (NaN/Inf in a position, velocity, density or mass): stop. Nothing of a
///    non-finite state can be saved, and there is no earlier state to return to.
///  - runaway kinetic energy, KE/E_ref above `max_kinetic_energy`, or above
///    `kinetic_energy_growth_floor` and grown by more than `kinetic_energy_growth` since the
///    previous guard check: reduce dt. dt_factor (or fixed_dt) is halved and every velocity
///    zeroed (the energy of the growing mode is removed, as kinetic damping does: it changes
///    the path, not the equilibrium); after `max_dt_reductions` halvings the next firing stops.
///    This is the one guard a smaller step can cure: an explicit step past its stable limit
///    shows first as exponentially growing kinetic energy.
///  - density error max |rho/rho0 - 1| above `max_density_error`: stop. At 30 % compression
///    the Tait fluid is no longer the weakly compressible protoplasm the model assumes (P - P_T
///    = 5.3 K); a smaller step does not decompress it.
///  - a fluid particle outside its own wall polygon: stop. The wall repels it from outside
///    as well, so it cannot come back, and it no longer loads its wall.
/// An InstabilityError raised inside a step (the cell's own check, a neighbour search refusing a
/// NaN position) is rethrown with the relaxation step and the first non-finite quantity. The
/// guards change nothing while they do not fire. Their cost is measured by bench/guards.cpp
/// (docs/extremes.md); RelaxationReport carries the peaks they saw, to judge the bounds.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <deque>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <stop_token>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "turgor/cell/quasi_static.hpp"
#include "turgor/cell/time_step.hpp"
#include "turgor/core/types.hpp"
#include "turgor/core/error.hpp"
#include "turgor/integrators/leapfrog.hpp"
#include "turgor/protocol/guards.hpp"

namespace turgor {

struct RelaxationProgress {
  std::size_t steps = 0;     ///< steps taken in this relaxation
  double time = 0.0;         ///< simulated time of this relaxation [s]
  double dt = 0.0;           ///< current step [s]
  double area = 0.0;         ///< wall polygon area [m^2]
  double area_drift = 0.0;   ///< relative area drift over the window (inf until a window exists)
  double kinetic_energy = 0.0;  ///< KE / E_ref
  std::size_t max_steps = 0;
  double force_residual = NAN;    ///< rms force residual (residual criterion only)
  double pressure_balance = NAN;  ///< pressure-balance residual (residual criterion only)
};

/// Which solver relax() uses (file comment).
enum class RelaxationSolver {
  dynamic,       ///< the time-accurate step (RelaxationSettings::integrator), optional kinetic damping
  quasi_static,  ///< FIRE on the same step, heavier wall particles (cell/quasi_static.hpp)
};

[[nodiscard]] constexpr std::string_view name(RelaxationSolver s) noexcept {
  return s == RelaxationSolver::dynamic ? "dynamic" : "quasi_static";
}

/// What advances the system one step in relax() (RelaxationSettings::integrator).
enum class TimeIntegrator {
  automatic,           ///< predictor_leapfrog for the dynamic solver, leapfrog for the quasi-static one
  leapfrog,            ///< the system's own step, Policies::integrator (Leapfrog in DefaultCellPolicies)
  predictor_leapfrog,  ///< PredictorLeapfrog, at TimeStepLimits::stable_for_predictor()
};

[[nodiscard]] constexpr std::string_view name(TimeIntegrator i) noexcept {
  switch (i) {
    case TimeIntegrator::leapfrog: return "leapfrog";
    case TimeIntegrator::predictor_leapfrog: return "predictor_leapfrog";
    case TimeIntegrator::automatic: break;
  }
  return "automatic";
}

struct RelaxationSettings {
  std::size_t max_steps = 400000;       ///< step cap
  std::size_t check_interval = 500;     ///< steps between convergence checks
  std::size_t window_steps = 5000;      ///< area-drift window (a multiple of check_interval)
  std::size_t min_steps = 0;            ///< never converge before this many steps
  double area_drift_tolerance = 1e-4;   ///< relative area change allowed over the window
  double kinetic_energy_tolerance = 1e-6;  ///< KE / E_ref allowed (rms fluid speed ~2 cm/s in the apple cell)
  double dt_factor = 1.0;               ///< dt = dt_factor * stable dt (recomputed periodically)
  std::size_t dt_update_interval = 100; ///< steps between stable-dt updates
  double fixed_dt = 0.0;                ///< if > 0, use this dt and never update it [s]
  std::size_t kinetic_damping_interval = 0;  ///< steps between kinetic-damping samples; 0 = off (dynamic only)
  RelaxationSolver solver = RelaxationSolver::dynamic;
  /// The step. The leapfrog half-kicks the continuity density with the rate of the last
  /// evaluation, which saw the half-kicked velocity: for the density and the velocity of an
  /// acoustic mode that is forward Euler, whose amplitude grows by sqrt(1 + (omega dt)^2) per
  /// step at any dt (tests/integrators/leapfrog.cpp). Only the viscosity and the density
  /// diffusion hold it, and with K = 60 MPa they did not in most dried states: a free cell ran
  /// into a pressure oscillation of several MPa, the coarse study into its step cap in four
  /// of eight. FIRE, which settles them, resets the motion whenever the power turns negative.
  /// The predictor leapfrog's growth is O((omega dt)^4) per step, and the dynamic solver settles
  /// dried cells with it (docs/solver.md, "The leapfrog's density"). `automatic` keeps
  /// the quasi-static solver, and FIRE's fallback to the dynamic one, on the system's own step.
  TimeIntegrator integrator = TimeIntegrator::automatic;
  /// Residual criterion (cell/quasi_static.hpp): converged when the rms force residual is
  /// below this, the pressure balance below `pressure_tolerance` and KE/E_ref below
  /// `kinetic_energy_tolerance`. 0 selects the area-drift criterion instead (dynamic only).
  double force_tolerance = 0.0;
  double pressure_tolerance = 1e-3;     ///< pressure balance allowed (residual criterion)
  /// Residual criterion: a check that passes is confirmed at rest. The forces of the same
  /// configuration with every velocity zero must also have their rms below
  /// `force_tolerance` (RelaxationReport::static_residuals), or the relaxation goes on from
  /// where it was (the measurement is made on a copy, so the path is the one it would have
  /// taken).
  /// Without it the criterion judges the net force as stepped, viscous drag included, and a
  /// fluid that still flows can pass it: the coarse apple study with `fluid_damping` = 20 ended
  /// every dried state with forces at rest 4-22 times the tolerance (docs/solver.md). Costs one
  /// rate evaluation and a copy of the system per passing check.
  bool confirm_at_rest = true;
  /// Quasi-static: every wall particle's inertia times this while relaxing (its mass is put
  /// back at the end; no equilibrium depends on it). 0: chosen so that the wall's spring and
  /// dashpot limits reach the fluid's acoustic one, at most `max_wall_inertia`. Measured on
  /// the coarse apple tissue (docs/solver.md): the fresh inflation took 31k steps with 0 and
  /// over 100k with 1, but a wrinkling dried state 72k with 0 and 39k with 1, because its
  /// slow fold modes carry the wall's inertia (K = 6 MPa; with 60 MPa the acoustic limit is
  /// the shorter, and 0 gives 1). 1 by default; the programs use 0 for fresh states.
  double wall_inertia = 1.0;
  double max_wall_inertia = 100.0;
  FireSettings fire{};                  ///< quasi-static: FIRE's parameters
  // --- guards (file comment; docs/decisions.md "Guards") ---------------------------------
  std::size_t guard_interval = 10;      ///< steps between NaN, kinetic-energy and density checks; 0 = off
  std::size_t escape_interval = 100;    ///< steps between escape checks (O(n_f n_w)); 0 = off
  double max_density_error = 0.3;       ///< density guard (stop): max |rho/rho0 - 1| allowed
  /// KE guard (reduce dt): KE/E_ref allowed. A backstop for what the growth test misses:
  /// 100 E_ref was the fluid moving at about the sound speed with K = 6 MPa (KE/E_ref ~
  /// 7K/(2 P_T0) = 105 for apple; 1,050 at today's 60 MPa, so 100 E_ref is a tenth of it).
  /// It was 1: a 7-cell tissue taken from fresh straight to X/X0 = 0.3 peaks at
  /// KE/E_ref = 1.0003 in its legitimate first transient; the guard fired four times, cut dt
  /// 16-fold and then stopped the run (tests/tissue/tissue_physics.cpp).
  double max_kinetic_energy = 100.0;
  double kinetic_energy_growth = 10.0;  ///< KE guard (reduce dt): growth allowed between guard checks
  double kinetic_energy_growth_floor = 1e-3;  ///< KE/E_ref below which growth is not judged
  std::size_t max_dt_reductions = 4;    ///< dt halvings allowed before the KE guard stops the run
  std::function<void(const RelaxationProgress&)> observer;  ///< called at every check
};

/// How a relaxation ended (file comment).
enum class RelaxationStatus {
  converged,  ///< both criteria met
  step_cap,   ///< max_steps reached first; the report holds the residuals at the cap
  stopped,    ///< a stop request ended it between steps
};

[[nodiscard]] constexpr std::string_view name(RelaxationStatus s) noexcept {
  switch (s) {
    case RelaxationStatus::converged: return "converged";
    case RelaxationStatus::step_cap: return "step_cap";
    case RelaxationStatus::stopped: return "stopped";
  }
  return "?";
}

struct RelaxationReport {
  RelaxationStatus status = RelaxationStatus::step_cap;  ///< the outcome
  [[nodiscard]] bool converged() const noexcept { return status == RelaxationStatus::converged; }
  std::size_t steps = 0;
  double time = 0.0;          ///< simulated time [s]
  double dt = 0.0;            ///< last step [s]
  double min_dt = 0.0;        ///< smallest step used [s]
  double area_drift = 0.0;
  double kinetic_energy = 0.0;  ///< KE / E_ref
  std::size_t kinetic_damping_resets = 0;  ///< velocity resets by kinetic damping
  RelaxationSolver solver = RelaxationSolver::dynamic;
  TimeIntegrator integrator = TimeIntegrator::leapfrog;  ///< the step used (never automatic)
  std::size_t fire_resets = 0;   ///< quasi-static: FIRE's velocity resets (P <= 0)
  std::size_t move_capped = 0;   ///< quasi-static: steps shortened by FIRE's move cap
  double wall_inertia = 1.0;     ///< quasi-static: the wall-inertia factor used
  double permeability_factor = 1.0;  ///< quasi-static: the largest factor on L_p used (FireSettings)
  EquilibriumResiduals residuals{};  ///< at the last check (computed at every check)
  /// At the end, at rest and with the model's own parameters: the residuals of the same
  /// configuration with every velocity zero (so the dashpots and the viscosity, A.4 and A.11,
  /// give nothing) and without the quasi-static solver's factors (fluid damping, fluid inertia,
  /// wall inertia, permeability factor). `residuals` is judged on the forces as the solver
  /// stepped them; a flow whose viscous drag balances its pressure forces has a small
  /// `residuals.force` and a large `static_residuals.force`. A dynamic state keeps its
  /// velocities (they are zeroed for the measurement only).
  EquilibriumResiduals static_residuals{};
  /// Checks that passed as stepped and were tested at rest (RelaxationSettings::confirm_at_rest);
  /// in a converged state all but the last failed there.
  std::size_t rest_checks = 0;
  /// Quasi-static: the FIRE steps after which the dynamic solver took over
  /// (FireSettings::steps_before_fallback); 0 where FIRE settled the state itself (or was not used).
  std::size_t fire_steps_before_fallback = 0;
  std::size_t guard_checks = 0;  ///< guard checks made
  std::size_t dt_reductions = 0; ///< dt halvings by the kinetic-energy guard
  double dt_scale = 1.0;         ///< 0.5^dt_reductions: dt relative to the requested step (after
                                 ///< FIRE's fallback: the dynamic part's own halvings only)
  double peak_kinetic_energy = 0.0;    ///< largest KE/E_ref at a guard check
  double peak_kinetic_energy_growth = 0.0;  ///< largest KE growth between guard checks above the floor
  double peak_density_error = 0.0;     ///< largest max |rho/rho0 - 1| at a guard check
  TimeStepLimits limits{};    ///< stable-step limits at the end
};

namespace detail {
/// The residuals of `system` with every velocity zero, measured on a copy so that `system`
/// (its velocities, rates and every cached quantity) is left exactly as it was.
template <class S>
[[nodiscard]] EquilibriumResiduals residuals_at_rest(const S& system) {
  S at_rest = system;
  at_rest.stop_motion();
  at_rest.compute_rates();
  return equilibrium_residuals(at_rest);
}

inline void validate(const RelaxationSettings& s) {
  if (s.max_steps == 0) throw ParameterError("max_steps", 0, "[1, inf)");
  if (s.check_interval == 0) throw ParameterError("check_interval", 0, "[1, inf)");
  if (s.window_steps < s.check_interval)
    throw ParameterError("window_steps", static_cast<double>(s.window_steps),
                         "[check_interval, inf)");
  detail::require_positive("area_drift_tolerance", s.area_drift_tolerance);
  detail::require_positive("kinetic_energy_tolerance", s.kinetic_energy_tolerance);
  detail::require_in_half_open("dt_factor", s.dt_factor, 0.0, 10.0);
  if (s.dt_update_interval == 0) throw ParameterError("dt_update_interval", 0, "[1, inf)");
  detail::require_non_negative("fixed_dt [s]", s.fixed_dt);
  detail::require_non_negative("force_tolerance", s.force_tolerance);
  if (s.solver == RelaxationSolver::quasi_static) {
    if (!(s.force_tolerance > 0.0))
      throw ParameterError("force_tolerance (the quasi-static solver needs the residual criterion)",
                           s.force_tolerance, "(0, inf)");
    if (!(s.max_wall_inertia >= 1.0) || !std::isfinite(s.max_wall_inertia))
      throw ParameterError("max_wall_inertia", s.max_wall_inertia, "[1, inf)");
    if (!(s.wall_inertia == 0.0 || (s.wall_inertia >= 1.0 && s.wall_inertia <= s.max_wall_inertia)))
      throw ParameterError("wall_inertia (0 = auto)", s.wall_inertia, "0 or [1, max_wall_inertia]");
    if (s.fixed_dt > 0.0)
      throw ParameterError("fixed_dt [s] (the quasi-static solver chooses its own step)", s.fixed_dt, "0");
    detail::require_in_half_open("fire.dt_max (/ stable dt)", s.fire.dt_max, 0.0, 10.0);
    detail::require_in_half_open("fire.dt_min (/ stable dt)", s.fire.dt_min, 0.0, s.fire.dt_max);
    detail::require_in_closed("fire.dt_start (/ stable dt)", s.fire.dt_start, s.fire.dt_min, s.fire.dt_max);
    detail::require_positive("fire.max_move (/ L0)", s.fire.max_move);
    detail::require_in_closed("fire.dissipation", s.fire.dissipation, 0.0, 1.0);
    detail::require_in_closed("fire.fluid_damping", s.fire.fluid_damping, min_fluid_damping, max_fluid_damping);
    detail::require_in_closed("fire.fluid_inertia", s.fire.fluid_inertia, 1.0, max_fluid_inertia);
    if (!is_valid_permeability_factor(s.fire.permeability_factor))
      throw ParameterError("fire.permeability_factor", s.fire.permeability_factor,
                           std::string(permeability_factor_rule));
    detail::require_in_half_open("fire.alpha_start", s.fire.alpha_start, 0.0, 1.0);
    detail::require_in_half_open("fire.alpha_shrink", s.fire.alpha_shrink, 0.0, 1.0);
    detail::require_in_half_open("fire.dt_shrink", s.fire.dt_shrink, 0.0, 1.0);
    if (!(s.fire.dt_grow >= 1.0) || !std::isfinite(s.fire.dt_grow))
      throw ParameterError("fire.dt_grow", s.fire.dt_grow, "[1, inf)");
  }
  if (s.force_tolerance > 0.0) detail::require_positive("pressure_tolerance", s.pressure_tolerance);
  if (s.guard_interval > 0) {
    detail::require_positive("max_density_error", s.max_density_error);
    detail::require_positive("max_kinetic_energy (KE/E_ref)", s.max_kinetic_energy);
    if (!(s.kinetic_energy_growth > 1.0) || !std::isfinite(s.kinetic_energy_growth))
      throw ParameterError("kinetic_energy_growth", s.kinetic_energy_growth, "(1, inf)");
    detail::require_positive("kinetic_energy_growth_floor (KE/E_ref)", s.kinetic_energy_growth_floor);
    if (s.max_dt_reductions > 30)
      throw ParameterError("max_dt_reductions", static_cast<double>(s.max_dt_reductions), "[0, 30]");
  }
}

}  // namespace detail

/// Reference energy E_ref = |P_T0| A_hex Z0 [J] of a cell.
template <class CellT>
[[nodiscard]] double reference_energy(const CellT& cell) {
  const double d0 = cell.initial_diameter();
  return std::abs(cell.parameters().turgor) * (pi * d0 * d0 / 4.0) * cell.parameters().height;
}

namespace detail {

/// The quasi-static solver's changes to a system while it relaxes, undone by restore() or the
/// destructor: every wall particle's mass times `inertia` (gamma follows the mass,
/// set_wall_mass), every velocity-dependent force times `dissipation` (set_dissipation) and
/// the fluid's viscosity times `fluid_damping` besides (set_fluid_damping), the fluid
/// particles' inertia times `fluid_inertia` (set_fluid_inertia), the wall
/// permeability times `permeability_factor` (set_permeability_factor), and with
/// `split_velocity_forces` the velocity-dependent share of the accelerations kept apart
/// (set_split_velocity_forces, for FireSettings::power_at_rest). None enters the
/// forces at rest, but the continuity density carries the path they shape (docs/solver.md:
/// fluid damping moved potato's A/A0 by up to 4.7e-3).
template <class S>
class QuasiStaticScope {
 public:
  QuasiStaticScope(S& system, double inertia, double dissipation, double fluid_damping = 1.0,
                   double permeability_factor = 1.0, bool split_velocity_forces = false,
                   double fluid_inertia = 1.0)
      : system_(system), split_(split_velocity_forces) {
    previous_dissipation_ = system_.dissipation();
    for_each_guarded_cell(system_, [&](std::size_t, auto& c) {
      masses_.push_back(c.wall().mass);
      fluid_damping_.push_back(c.fluid_damping());
      fluid_inertia_.push_back(c.fluid_inertia());
      permeability_factor_.push_back(c.permeability_factor());
    });
    active_ = true;
    if (inertia != 1.0)
      for_each_guarded_cell(system_, [&](std::size_t i, auto& c) { c.set_wall_mass(masses_[i] * inertia); });
    system_.set_dissipation(dissipation);
    previous_split_ = system_.split_velocity_forces();
    if (split_) system_.set_split_velocity_forces(true);
    for_each_guarded_cell(system_, [&](std::size_t, auto& c) {
      c.set_fluid_damping(fluid_damping);
      c.set_fluid_inertia(fluid_inertia);
      c.set_permeability_factor(permeability_factor > 0.0 ? permeability_factor : 1.0);
    });
    automatic_permeability_ = permeability_factor == 0.0;
  }
  /// Where the permeability factor is automatic (FireSettings::permeability_factor = 0), sets
  /// every cell's: its osmosis limit at the model's L_p over the stable step of the system's
  /// other limits, in [1, max_permeability_factor]; returns whether it did. The force limit
  /// reads the accelerations, so the caller evaluates the rates with this scope's wall mass,
  /// fluid inertia, dissipation and fluid damping first, and the rates the permeability enters
  /// again after it. Calling it twice chooses the same factors.
  bool choose_permeability_factor() {
    if (!automatic_permeability_) return false;
    for_each_guarded_cell(system_, [&](std::size_t, auto& c) { c.set_permeability_factor(1.0); });
    TimeStepLimits others = system_.time_step_limits();
    others.osmosis = std::numeric_limits<double>::infinity();
    const double target = others.stable();
    for_each_guarded_cell(system_, [&](std::size_t, auto& c) {
      const double f = c.time_step_limits().osmosis / target;
      c.set_permeability_factor(std::isfinite(f) ? std::clamp(f, 1.0, max_permeability_factor) : 1.0);
    });
    return true;
  }
  /// The largest permeability factor the scope set on a cell (1 after restore()).
  [[nodiscard]] double max_permeability_factor_in_use() const {
    double f = 1.0;
    for_each_guarded_cell(system_, [&](std::size_t, const auto& c) { f = std::max(f, c.permeability_factor()); });
    return f;
  }
  ~QuasiStaticScope() {
    try {
      restore();
    } catch (...) {  // the stored masses were valid: nothing to report from a destructor
    }
  }
  QuasiStaticScope(const QuasiStaticScope&) = delete;
  QuasiStaticScope& operator=(const QuasiStaticScope&) = delete;
  void restore() {
    if (!active_) return;
    system_.set_dissipation(previous_dissipation_);
    if (split_) system_.set_split_velocity_forces(previous_split_);
    for_each_guarded_cell(system_, [&](std::size_t i, auto& c) {
      c.set_wall_mass(masses_[i]);
      c.set_fluid_damping(fluid_damping_[i]);
      c.set_fluid_inertia(fluid_inertia_[i]);
      c.set_permeability_factor(permeability_factor_[i]);
    });
    active_ = false;
  }

 private:
  S& system_;
  std::vector<double> masses_;
  std::vector<double> fluid_damping_;
  std::vector<double> fluid_inertia_;
  std::vector<double> permeability_factor_;
  double previous_dissipation_ = 1.0;
  bool split_ = false;
  bool previous_split_ = false;
  bool active_ = false;
  bool automatic_permeability_ = false;
};

/// The quasi-static wall-inertia factor of `s` for limits `t` (RelaxationSettings::wall_inertia).
[[nodiscard]] inline double wall_inertia_factor(const RelaxationSettings& s, const TimeStepLimits& t) {
  if (s.wall_inertia > 0.0) return s.wall_inertia;
  const double wall = std::min(t.wall_spring, t.dashpot);
  if (!(wall > 0.0) || !std::isfinite(wall) || !std::isfinite(t.acoustic)) return 1.0;
  const double f = (t.acoustic / wall) * (t.acoustic / wall);
  return std::clamp(f, 1.0, s.max_wall_inertia);
}

}  // namespace detail

/// The programs' settings (docs/solver.md): the quasi-static solver with the residual
/// criterion, force and pressure tolerances 1e-3, checked every 50 steps (a check costs one
/// pass over the particles). FIRE steps the predictor leapfrog with the fluid's viscosity
/// x 0.1 (FireSettings::fluid_damping): the fluid's creep to rest, which held the long dried
/// states at the check at rest, ends sooner, and the coarse studies' dried states took 1.9 to
/// 4.0 times fewer steps, apple's uniform path at 96 wall particles 8.4 times (docs/solver.md,
/// "The residual at rest, and the fluid's creep"; version 0.16). The fresh inflation goes back
/// to the leapfrog and the model's viscosity (fresh_inflation_settings()). The permeability
/// factor stays an option (docs/solver.md, "Why the two factors stay options").
[[nodiscard]] inline RelaxationSettings quasi_static_settings() {
  RelaxationSettings s;
  s.solver = RelaxationSolver::quasi_static;
  s.integrator = TimeIntegrator::predictor_leapfrog;
  s.fire.fluid_damping = 0.1;
  s.force_tolerance = 1e-3;
  s.pressure_tolerance = 1e-3;
  s.check_interval = 50;
  s.fire.fresh_steps_before_fallback = 200000;  // FIRE's fallback in the fresh inflation (FireSettings)
  return s;
}

/// `s` for a fresh inflation: the quasi-static solver's wall inertia chosen to match the fluid's
/// step (wall_inertia = 0), which the dried states do without (RelaxationSettings::wall_inertia),
/// and the model's viscosity, fluid inertia and L_p (fluid_damping = fluid_inertia =
/// permeability_factor = 1). The fresh
/// inflation's per-particle osmosis leaves a mass distribution that depends on its path, and
/// with it the pressure the fluid carries to the wall: one free apple cell at 96 wall
/// particles inflated to 0.5 % less area with the viscosity x 5 and 0.9 % less with x 20, at the
/// same mean pressure, where the model's lies 0.7 % below the analytic round cell; in the
/// tissue at 96 the automatic permeability factor took 0.9 % more off (docs/solver.md).
/// With the quasi-static solver the integrator goes back to `automatic` (FIRE on the system's
/// own leapfrog): on the predictor leapfrog the fresh inflation took 1.15 to 1.8 times the
/// leapfrog's steps in each of the four materials' coarse tissues (in grape and potato FIRE
/// used its 200,000-step budget either way, and the difference is in the dynamic fallback,
/// which keeps the integrator), while it cut the dried states' (docs/solver.md, "The residual
/// at rest, and the fluid's creep"). The dynamic solver keeps the integrator it was given.
[[nodiscard]] inline RelaxationSettings fresh_inflation_settings(RelaxationSettings s) {
  if (s.solver == RelaxationSolver::quasi_static) s.integrator = TimeIntegrator::automatic;
  s.wall_inertia = 0.0;
  s.fire.fluid_damping = 1.0;
  s.fire.fluid_inertia = 1.0;
  s.fire.permeability_factor = 1.0;
  s.fire.steps_before_fallback = s.fire.fresh_steps_before_fallback;
  s.fire.power_at_rest = false;
  return s;
}

/// The integrator `s` asks for, with `automatic` resolved by its solver.
[[nodiscard]] constexpr TimeIntegrator resolved_integrator(const RelaxationSettings& s) noexcept {
  if (s.integrator != TimeIntegrator::automatic) return s.integrator;
  return s.solver == RelaxationSolver::dynamic ? TimeIntegrator::predictor_leapfrog : TimeIntegrator::leapfrog;
}

/// The stable step of limits `l` for integrator `i` (resolved; `automatic` counts as the
/// leapfrog): the predictor leapfrog's halves the damping and decay limits
/// (TimeStepLimits::stable_for_predictor).
[[nodiscard]] inline double stable_step_for(const TimeStepLimits& l, TimeIntegrator i) noexcept {
  return i == TimeIntegrator::predictor_leapfrog ? l.stable_for_predictor() : l.stable();
}
/// The name of the term that sets stable_step_for(l, i).
[[nodiscard]] inline std::string_view limiting_term_for(const TimeStepLimits& l, TimeIntegrator i) noexcept {
  return i == TimeIntegrator::predictor_leapfrog ? l.limiting_for_predictor() : l.limiting();
}

namespace detail {
/// relax() with one solver throughout (no FIRE fallback).
template <class CellT>
RelaxationReport relax_with_one_solver(CellT& cell, const RelaxationSettings& s, std::stop_token stop) {
  const bool quasi_static = s.solver == RelaxationSolver::quasi_static;
  const bool residual_criterion = s.force_tolerance > 0.0;
  const double e_ref = reference_energy(cell);
  RelaxationReport r;
  r.solver = s.solver;
  r.integrator = resolved_integrator(s);
  const bool predictor = r.integrator == TimeIntegrator::predictor_leapfrog;
  const auto stable_step = [&] { return stable_step_for(cell.time_step_limits(), r.integrator); };
  r.wall_inertia = quasi_static ? detail::wall_inertia_factor(s, cell.time_step_limits()) : 1.0;
  std::optional<detail::QuasiStaticScope<CellT>> scope;
  if (quasi_static) {
    scope.emplace(cell, r.wall_inertia, s.fire.dissipation, s.fire.fluid_damping, s.fire.permeability_factor,
                  s.fire.power_at_rest, s.fire.fluid_inertia);
    cell.stop_motion();    // pseudo-time: the state's velocities mean nothing to it
    cell.compute_rates();  // the accelerations with the scope's masses, fluid inertia and dissipation
    if (scope->choose_permeability_factor())  // from the limits of those accelerations
      cell.compute_rates();                     // the mass transfer with the chosen factor
    r.permeability_factor = scope->max_permeability_factor_in_use();
  }
  detail::Fire fire(s.fire);
  std::deque<double> areas;  // area at each check, newest last
  const std::size_t window_checks = s.window_steps / s.check_interval;
  double dt_stable = s.fixed_dt > 0.0 ? s.fixed_dt : stable_step();
  double dt = quasi_static ? dt_stable : s.fixed_dt > 0.0 ? s.fixed_dt : s.dt_factor * dt_stable;
  r.min_dt = dt;
  areas.push_back(std::abs(cell.polygon_area()));
  double ke_last_sample = 0.0;  // kinetic damping: KE at the previous sample [J]
  double ke_peak = 0.0;         // largest sample since the previous check [J]
  double ke_guard_last = 0.0;   // KE/E_ref at the previous guard check
  for (std::size_t n = 1; n <= s.max_steps; ++n) {
    if (stop.stop_requested()) {
      r.status = RelaxationStatus::stopped;
      break;
    }
    if (s.fixed_dt <= 0.0 && n % s.dt_update_interval == 0) {
      dt_stable = stable_step();
      if (!quasi_static) dt = r.dt_scale * s.dt_factor * dt_stable;
    }
    if (quasi_static) {
      dt = fire.before_step(cell, s.dt_factor * dt_stable);
      if (fire.just_reset()) ke_guard_last = 0.0;  // growth from rest is not a runaway
    }
    r.min_dt = std::min(r.min_dt, dt);
    try {
      if (predictor)
        cell.step_with(PredictorLeapfrog{}, dt);
      else
        cell.step(dt);
    } catch (const InstabilityError& e) {
      detail::rethrow_with_step(cell, n, dt, e);
    }
    r.time += dt;
    r.steps = n;
    if (quasi_static && s.fire.project_mass)
      detail::for_each_guarded_cell(cell, [](std::size_t, auto& c) { detail::project_mass(c); });
    if (s.guard_interval > 0 && n % s.guard_interval == 0) {
      ++r.guard_checks;
      detail::guard_finite(cell, n, dt);
      const double ke_g = cell.kinetic_energy() / e_ref;
      const bool judged = ke_g > s.kinetic_energy_growth_floor && ke_guard_last > 0.0;
      const double growth = judged ? ke_g / ke_guard_last : 0.0;
      const bool too_high = ke_g > s.max_kinetic_energy;
      const bool growing = growth > s.kinetic_energy_growth;
      r.peak_kinetic_energy = std::max(r.peak_kinetic_energy, ke_g);
      r.peak_kinetic_energy_growth = std::max(r.peak_kinetic_energy_growth, growth);
      ke_guard_last = ke_g;
      if (too_high || growing) {
        std::ostringstream bound;
        bound << "KE/E_ref <= " << s.max_kinetic_energy << " (max_kinetic_energy) and growth <= "
              << s.kinetic_energy_growth << " per " << s.guard_interval << " steps above "
              << s.kinetic_energy_growth_floor;
        if (r.dt_reductions >= s.max_dt_reductions)
          detail::throw_guard(n, dt, "", too_high ? "kinetic energy KE/E_ref" : "kinetic energy growth, KE/E_ref",
                              ke_g, bound.str(),
                              "runaway kinetic energy after " + std::to_string(r.dt_reductions) +
                                  " dt halvings (max_dt_reductions): check the parameters");
        // Reduce dt: halve it, and remove the energy of the growing mode. FIRE keeps its own
        // step: it halves that, and may grow it again.
        ++r.dt_reductions;
        if (quasi_static) {
          fire.halve();
        } else {
          r.dt_scale *= 0.5;
          dt *= 0.5;
          r.min_dt = std::min(r.min_dt, dt);
        }
        cell.stop_motion();
        ke_guard_last = 0.0;
        ke_last_sample = 0.0;
        ke_peak = 0.0;
      } else {
        r.peak_density_error =
            std::max(r.peak_density_error, detail::guard_density(cell, n, dt, s.max_density_error));
      }
    }
    if (s.escape_interval > 0 && n % s.escape_interval == 0) detail::guard_escape(cell, n, dt);
    if (!quasi_static && s.kinetic_damping_interval > 0 && n % s.kinetic_damping_interval == 0) {
      const double e = cell.kinetic_energy();
      ke_peak = std::max(ke_peak, e);
      if (e < ke_last_sample) {
        cell.stop_motion();
        ++r.kinetic_damping_resets;
        ke_last_sample = 0.0;
      } else {
        ke_last_sample = e;
      }
    }
    if (n % s.check_interval != 0) continue;
    const double ke = std::max(cell.kinetic_energy(), ke_peak) / e_ref;
    ke_peak = 0.0;
    if (!std::isfinite(ke)) {
      std::ostringstream msg;
      msg << "turgor: relaxation became unstable at step " << n << " (dt = " << dt
          << " s): kinetic energy = " << ke << "; reduce dt_factor or check the parameters";
      throw InstabilityError(msg.str());
    }
    const double area = std::abs(cell.polygon_area());
    areas.push_back(area);
    if (areas.size() > window_checks + 1) areas.pop_front();
    const bool full = areas.size() == window_checks + 1;
    r.area_drift = full ? std::abs(area - areas.front()) / area : INFINITY;
    r.kinetic_energy = ke;
    r.dt = dt;
    r.residuals = equilibrium_residuals(cell);
    if (s.observer) {
      RelaxationProgress p{n, r.time, dt, area, r.area_drift, ke, s.max_steps};
      if (residual_criterion) {
        p.force_residual = r.residuals.force;
        p.pressure_balance = r.residuals.pressure_balance;
      }
      s.observer(p);
    }
    const bool balanced = residual_criterion
                              ? r.residuals.force < s.force_tolerance &&
                                    r.residuals.pressure_balance < s.pressure_tolerance
                              : full && r.area_drift < s.area_drift_tolerance;
    if (n >= s.min_steps && balanced && ke < s.kinetic_energy_tolerance) {
      const bool confirm = residual_criterion && s.confirm_at_rest;
      if (confirm) {
        ++r.rest_checks;
        r.static_residuals = detail::residuals_at_rest(cell);
      }
      if (!confirm || r.static_residuals.force < s.force_tolerance) {
        r.status = RelaxationStatus::converged;
        break;
      }
    }
  }
  r.fire_resets = fire.resets();
  r.move_capped = fire.capped();
  if (scope) scope->restore();
  if (quasi_static) {
    // A quasi-static state is at rest; its pseudo-velocities were FIRE's, not the fluid's.
    cell.stop_motion();
    cell.compute_rates();
    r.static_residuals = equilibrium_residuals(cell);
  } else {
    r.static_residuals = detail::residuals_at_rest(cell);  // the end state keeps its velocities
  }
  r.dt = dt;
  r.limits = cell.time_step_limits();
  return r;
}
}  // namespace detail

/// Relaxes `cell` in its current state. See the file comment for the criteria and solvers;
/// with the quasi-static solver, FIRE takes at most FireSettings::steps_before_fallback steps
/// (0: all) and the dynamic solver the rest (RelaxationReport::fire_steps_before_fallback).
template <class CellT>
RelaxationReport relax(CellT& cell, const RelaxationSettings& s = {}, std::stop_token stop = {}) {
  detail::validate(s);
  const std::size_t fire_steps = s.fire.steps_before_fallback;
  if (s.solver != RelaxationSolver::quasi_static || fire_steps == 0 || fire_steps >= s.max_steps)
    return detail::relax_with_one_solver(cell, s, stop);
  RelaxationSettings first = s;
  first.max_steps = fire_steps;
  if (s.observer)  // the progress of the whole state: its cap is max_steps
    first.observer = [&s](RelaxationProgress p) {
      p.max_steps = s.max_steps;
      s.observer(p);
    };
  RelaxationReport a = detail::relax_with_one_solver(cell, first, stop);
  if (a.status != RelaxationStatus::step_cap) return a;
  RelaxationSettings rest = s;
  rest.solver = RelaxationSolver::dynamic;
  rest.integrator = resolved_integrator(s);  // the quasi-static solver's step goes on
  rest.max_steps = s.max_steps - a.steps;
  rest.min_steps = s.min_steps > a.steps ? s.min_steps - a.steps : 0;
  if (s.observer)  // steps counted from the start of the state
    rest.observer = [&s, offset = a.steps, time = a.time](RelaxationProgress p) {
      p.steps += offset;
      p.time += time;
      p.max_steps = s.max_steps;
      s.observer(p);
    };
  RelaxationReport r = detail::relax_with_one_solver(cell, rest, stop);
  if (r.steps < rest.check_interval) {  // no check in the dynamic part: FIRE's last one stands
    r.residuals = a.residuals;
    r.kinetic_energy = a.kinetic_energy;
    r.area_drift = a.area_drift;
  }
  // A quasi-static state ends at rest, as FIRE's do (the dynamic part's velocities are small:
  // its criterion held KE/E_ref below kinetic_energy_tolerance where it converged).
  cell.stop_motion();
  cell.compute_rates();
  r.solver = RelaxationSolver::quasi_static;
  r.fire_steps_before_fallback = a.steps;
  r.steps += a.steps;
  r.time += a.time;
  r.min_dt = std::min(r.min_dt, a.min_dt);
  r.fire_resets = a.fire_resets;
  r.move_capped = a.move_capped;
  r.wall_inertia = a.wall_inertia;
  r.permeability_factor = a.permeability_factor;
  r.rest_checks += a.rest_checks;
  r.guard_checks += a.guard_checks;
  r.dt_reductions += a.dt_reductions;  // dt_scale stays the dynamic part's own
  r.peak_kinetic_energy = std::max(r.peak_kinetic_energy, a.peak_kinetic_energy);
  r.peak_kinetic_energy_growth = std::max(r.peak_kinetic_energy_growth, a.peak_kinetic_energy_growth);
  r.peak_density_error = std::max(r.peak_density_error, a.peak_density_error);
  return r;
}

/// The convergence criterion that `s` judges by, in words: what a checkpoint's fingerprint
/// records, so that a state judged by one criterion is not resumed into a run judged by another.
[[nodiscard]] inline std::string_view criterion_name(const RelaxationSettings& s) noexcept {
  if (!(s.force_tolerance > 0.0)) return "area drift";
  return s.confirm_at_rest ? "residual, confirmed at rest" : "residual";
}

/// The outcome of `r` (relaxed with settings `s`) in words, e.g. for a step cap "turgor:
/// relaxation did not converge within max_steps = 3000: area drift 2e-3 (tolerance 1e-4),
/// kinetic energy 4e-3 (tolerance 1e-6)".
[[nodiscard]] inline std::string outcome_message(const RelaxationReport& r, const RelaxationSettings& s) {
  std::ostringstream msg;
  switch (r.status) {
    case RelaxationStatus::converged: msg << "turgor: relaxation converged after " << r.steps << " steps"; break;
    case RelaxationStatus::stopped: msg << "turgor: relaxation stopped on request after " << r.steps << " steps"; break;
    case RelaxationStatus::step_cap:
      msg << "turgor: relaxation did not converge within max_steps = " << s.max_steps << ": ";
      if (s.force_tolerance > 0.0) {
        msg << "force residual " << r.residuals.force << " (force_tolerance " << s.force_tolerance
            << "), pressure balance " << r.residuals.pressure_balance << " (pressure_tolerance "
            << s.pressure_tolerance << ")";
        if (s.confirm_at_rest)
          msg << ", force residual at rest " << r.static_residuals.force << " (force_tolerance "
              << s.force_tolerance << "; " << r.rest_checks << " checks at rest)";
        if (r.fire_steps_before_fallback > 0)
          msg << "; FIRE for " << r.fire_steps_before_fallback
              << " steps (fire.steps_before_fallback), then the dynamic solver";
      } else {
        msg << "area drift " << r.area_drift << " (tolerance " << s.area_drift_tolerance << ")";
      }
      msg << ", kinetic energy " << r.kinetic_energy << " (tolerance " << s.kinetic_energy_tolerance << ")";
      break;
  }
  return msg.str();
}

}  // namespace turgor
