#pragma once
/// \file
/// Leapfrog integrators in kick-drift-kick form (velocity Verlet):
///
///   v_{n+1/2} = v_n + dt/2 a_n,  x_{n+1} = x_n + dt v_{n+1/2},  a_{n+1} = a(x_{n+1}, ...),
///   v_{n+1} = v_{n+1/2} + dt/2 a_{n+1}.
///
/// First-order fields (density, mass) are half-kicked like the velocity.
///
/// `Leapfrog` evaluates a_{n+1} with v_{n+1/2} and rho_{n+1/2}: second order (and symplectic)
/// for position-only forces, but only first order when rates depend on velocity or density,
/// as SPH's continuity equation does (measured on the undamped cell: order 0.93-1.2). Worse,
/// for two first-order fields that drive each other, such as the density and the velocity of
/// an acoustic mode, the values at successive evaluations follow forward Euler, whose
/// amplitude grows by sqrt(1 + (omega dt)^2) per step at any dt: only dissipation (the
/// viscosity, the density diffusion) holds it (tests/integrators/leapfrog.cpp, docs/solver.md
/// "The leapfrog's density").
///
/// `PredictorLeapfrog` is the same update with a_{n+1} evaluated at the predicted
/// v* = v_{n+1/2} + dt/2 a_n and rho* = rho_{n+1/2} + dt/2 rho'_n, which are second-order
/// accurate at t_{n+1}; the final kick then adds dt/2 (a_{n+1} - a_n), so
/// v_{n+1} = v_{n+1/2} + dt/2 a_{n+1} as above. It costs one extra pass over the rate arrays
/// and restores second order on the full cell (tests/cell/conservation.cpp). On the acoustic
/// pair its growth per step is 1 + O((omega dt)^4). The next step kicks with the rates of the
/// predicted values, so a decaying first-order field is stable only for lambda dt < 1, half
/// the leapfrog's bound: TimeStepLimits::stable_for_predictor() halves the limits of the
/// damping and decay terms for it.
#include "turgor/integrators/concepts.hpp"

namespace turgor {

struct Leapfrog {
  static constexpr const char* name = "leapfrog";
  template <KickDriftSystem S>
  void step(S& system, double dt) const {
    system.kick(0.5 * dt);
    system.drift(dt);
    system.compute_rates();
    system.kick(0.5 * dt);
  }
};

struct PredictorLeapfrog {
  static constexpr const char* name = "predictor_leapfrog";
  template <PredictableSystem S>
  void step(S& system, double dt) const {
    system.kick(0.5 * dt);
    system.drift(dt);
    system.kick(0.5 * dt);  // predictor: values at t_{n+1} from the old rates
    system.store_rates();
    system.compute_rates();
    system.kick_rate_change(0.5 * dt);  // corrector: replace the old rates by the new
  }
};

}  // namespace turgor
