#pragma once
/// \file
/// Leapfrog in kick-drift-kick form (velocity Verlet):
///
///   v_{n+1/2} = v_n + dt/2 a_n,  x_{n+1} = x_n + dt v_{n+1/2},  a_{n+1} = a(x_{n+1}, ...),
///   v_{n+1} = v_{n+1/2} + dt/2 a_{n+1}.
///
/// First-order fields (density, mass) are half-kicked like the velocity. Rates that depend on
/// velocity (viscosity, dashpot, continuity) are evaluated with v_{n+1/2}; the scheme is
/// second order for position-only forces and symplectic for conservative ones.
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

}  // namespace turgor
