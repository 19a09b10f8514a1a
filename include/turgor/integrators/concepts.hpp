#pragma once
/// \file
/// Contract between integrators and the systems they advance (Boost.Odeint style: the
/// integrator knows nothing of the physics).
#include <concepts>

namespace turgor {

/// A second-order system split into kick / drift / rate evaluation.
///  - compute_rates(): accelerations and first-order rates from the current state;
///  - kick(dt): velocities (and first-order fields such as density and mass) += dt * rate;
///  - drift(dt): positions += dt * velocity.
template <class S>
concept KickDriftSystem = requires(S& s, double dt) {
  s.compute_rates();
  s.kick(dt);
  s.drift(dt);
};

/// A system whose end-of-step rates can be evaluated at predicted values: it stores the
/// current rates and later kicks by the difference between the new and the stored rates.
template <class S>
concept PredictableSystem = KickDriftSystem<S> && requires(S& s, double dt) {
  s.store_rates();
  s.kick_rate_change(dt);
};

/// An integrator advances a KickDriftSystem by one step of size dt. It assumes the rates of
/// the current state are already computed and leaves them computed for the new state.
template <class I, class S>
concept Integrator = KickDriftSystem<S> && requires(const I& i, S& s, double dt) {
  i.step(s, dt);
};

}  // namespace turgor
