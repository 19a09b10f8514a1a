#pragma once
/// \file
/// Relaxation of a cell to the equilibrium of its current state.
///
/// Converged when, at a check, both
///  - the relative drift of the wall-polygon area over the last `window_steps` steps,
///    |A(now) - A(now - window)| / A(now), is below `area_drift_tolerance`, and
///  - the dimensionless kinetic energy KE / E_ref is below `kinetic_energy_tolerance`, with
///    E_ref = |P_T0| A_hex Z0 (the fresh turgor times the initial cell volume), which stays
///    positive when a dried state's turgor is zero.
/// Pressure alone is not a criterion: a stiff fluid keeps P close to P_T while mass is still
/// flowing (trial-cell.md §4.3). Reaching `max_steps` first throws ConvergenceError with both
/// residuals (DESIGN.md §5.9); a stop request (std::stop_token) is honoured between steps and
/// returns with `stopped` set. A non-finite kinetic energy throws InstabilityError naming the
/// step. Progress goes to an optional observer; the library never prints.
///
/// Kinetic damping (Cundall's dynamic relaxation; off unless `kinetic_damping_interval` > 0):
/// every `kinetic_damping_interval` steps the kinetic energy is sampled, and when it has fallen
/// since the last sample (a peak has passed) every velocity is zeroed. It removes the slow,
/// lightly damped sloshing of the fluid that otherwise keeps KE/E_ref near 1e-5 in dried tissue
/// for 10^5 steps; it changes the path, not the equilibrium (tested in levers_physics). With
/// it on, the kinetic-energy criterion uses the largest sample since the previous check, so a
/// check just after a reset cannot pass on a momentarily still system.
#include <cmath>
#include <cstddef>
#include <deque>
#include <functional>
#include <sstream>
#include <stop_token>
#include <utility>

#include "turgor/cell/time_step.hpp"
#include "turgor/core/types.hpp"
#include "turgor/core/error.hpp"

namespace turgor {

struct RelaxationProgress {
  std::size_t steps = 0;     ///< steps taken in this relaxation
  double time = 0.0;         ///< simulated time of this relaxation [s]
  double dt = 0.0;           ///< current step [s]
  double area = 0.0;         ///< wall polygon area [m^2]
  double area_drift = 0.0;   ///< relative area drift over the window (inf until a window exists)
  double kinetic_energy = 0.0;  ///< KE / E_ref
  std::size_t max_steps = 0;
};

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
  std::size_t kinetic_damping_interval = 0;  ///< steps between kinetic-damping samples; 0 = off
  std::function<void(const RelaxationProgress&)> observer;  ///< called at every check
};

struct RelaxationReport {
  bool converged = false;
  bool stopped = false;
  std::size_t steps = 0;
  double time = 0.0;          ///< simulated time [s]
  double dt = 0.0;            ///< last step [s]
  double min_dt = 0.0;        ///< smallest step used [s]
  double area_drift = 0.0;
  double kinetic_energy = 0.0;  ///< KE / E_ref
  std::size_t kinetic_damping_resets = 0;  ///< velocity resets by kinetic damping
  TimeStepLimits limits{};    ///< stable-step limits at the end
};

namespace detail {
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
}
}  // namespace detail

/// Reference energy E_ref = |P_T0| A_hex Z0 [J] of a cell.
template <class CellT>
[[nodiscard]] double reference_energy(const CellT& cell) {
  const double d0 = cell.initial_diameter();
  return std::abs(cell.parameters().turgor) * (pi * d0 * d0 / 4.0) * cell.parameters().height;
}

/// Relaxes `cell` in its current state. See the file comment for the criteria.
template <class CellT>
RelaxationReport relax(CellT& cell, const RelaxationSettings& s = {}, std::stop_token stop = {}) {
  detail::validate(s);
  const double e_ref = reference_energy(cell);
  RelaxationReport r;
  std::deque<double> areas;  // area at each check, newest last
  const std::size_t window_checks = s.window_steps / s.check_interval;
  double dt = s.fixed_dt > 0.0 ? s.fixed_dt : s.dt_factor * cell.time_step_limits().stable();
  r.min_dt = dt;
  areas.push_back(std::abs(cell.polygon_area()));
  double ke_last_sample = 0.0;  // kinetic damping: KE at the previous sample [J]
  double ke_peak = 0.0;         // largest sample since the previous check [J]
  for (std::size_t n = 1; n <= s.max_steps; ++n) {
    if (stop.stop_requested()) {
      r.stopped = true;
      break;
    }
    if (s.fixed_dt <= 0.0 && n % s.dt_update_interval == 0) {
      dt = s.dt_factor * cell.time_step_limits().stable();
      r.min_dt = std::min(r.min_dt, dt);
    }
    cell.step(dt);
    r.time += dt;
    r.steps = n;
    if (s.kinetic_damping_interval > 0 && n % s.kinetic_damping_interval == 0) {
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
    if (s.observer) s.observer(RelaxationProgress{n, r.time, dt, area, r.area_drift, ke, s.max_steps});
    if (full && n >= s.min_steps && r.area_drift < s.area_drift_tolerance &&
        ke < s.kinetic_energy_tolerance) {
      r.converged = true;
      break;
    }
  }
  r.dt = dt;
  r.limits = cell.time_step_limits();
  if (!r.converged && !r.stopped) {
    std::ostringstream msg;
    msg << "turgor: relaxation did not converge within max_steps = " << s.max_steps
        << ": area drift " << r.area_drift << " (tolerance " << s.area_drift_tolerance
        << "), kinetic energy " << r.kinetic_energy << " (tolerance "
        << s.kinetic_energy_tolerance << ")";
    throw ConvergenceError(msg.str(), r.steps, r.area_drift, r.kinetic_energy);
  }
  return r;
}

}  // namespace turgor
