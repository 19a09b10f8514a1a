#pragma once
/// \file
/// Contracts of the fluid (SPH) module.
#include <concepts>

namespace turgor {

/// An equation of state: pressure from density and the state's turgor, and a sound speed for
/// the acoustic time-step limit.
template <class T>
concept EquationOfState = requires(const T& eos, double rho, double turgor) {
  { eos.pressure(rho, turgor) } -> std::same_as<double>;
  { eos.sound_speed(rho) } -> std::same_as<double>;
  { eos.reference_density() } -> std::same_as<double>;
};

/// A cell-height law: Z from the mean wall extension ratio lambda and the initial height Z0.
template <class T>
concept HeightLaw = requires(const T& law, double lambda, double z0) {
  { law.height(lambda, z0) } -> std::same_as<double>;
};

}  // namespace turgor
