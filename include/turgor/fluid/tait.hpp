#pragma once
/// \file
/// Tait-type equation of state of the cell fluid (paper Eq. A.13):
///
///   P_i = P_ref + K [ (rho_i / rho_0)^7 - 1 ],   P_ref = P_amb + P_T
///
/// P_i absolute pressure of fluid particle i [Pa], P_T the state's turgor [Pa], P_amb the
/// ambient pressure of the surroundings [Pa] (0 in the paper's A.13; docs/model.md §3.4), K the fluid compression
/// modulus [Pa], rho_i the particle's (3-D) density [kg m^-3], rho_0 the reference density
/// [kg m^-3]. The fluid is at pressure P_ref when it is at its reference density; K only sets
/// how strongly density deviations are penalised (and the sound speed c = sqrt(dP/drho)).
#include <cmath>

#include "turgor/core/error.hpp"

namespace turgor {

class TaitEquationOfState {
 public:
  static constexpr double exponent = 7.0;

  /// \param reference_density rho_0 [kg m^-3], > 0
  /// \param compression_modulus K [Pa], > 0
  TaitEquationOfState(double reference_density, double compression_modulus)
      : rho0_(reference_density), k_(compression_modulus) {
    detail::require_positive("fluid reference density rho0 [kg/m^3]", reference_density);
    detail::require_positive("fluid compression modulus K [Pa]", compression_modulus);
  }

  /// Pressure [Pa] at density rho [kg m^-3] with reference pressure P_ref = P_amb + P_T [Pa] (A.13).
  [[nodiscard]] double pressure(double rho, double reference_pressure) const noexcept {
    const double r = rho / rho0_;
    const double r2 = r * r;
    const double r7 = r2 * r2 * r2 * r;
    return reference_pressure + k_ * (r7 - 1.0);
  }

  /// Sound speed c = sqrt(dP/drho) = sqrt(7 K rho^6 / rho0^7) [m s^-1].
  [[nodiscard]] double sound_speed(double rho) const noexcept {
    const double r = rho / rho0_;
    return std::sqrt(exponent * k_ / rho0_ * std::pow(r, 6.0));
  }

  [[nodiscard]] double reference_density() const noexcept { return rho0_; }
  [[nodiscard]] double compression_modulus() const noexcept { return k_; }

 private:
  double rho0_;
  double k_;
};

}  // namespace turgor
