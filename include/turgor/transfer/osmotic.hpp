#pragma once
/// \file
/// Osmotic mass transfer through the semi-permeable wall (paper Eq. A.18):
///
///   dm_i/dt = -(A_c L_p rho_i / n_f) (P_i + Pi)
///
/// A_c the cell's surface area [m^2], L_p the wall permeability [m Pa^-1 s^-1], rho_i the
/// particle density [kg m^-3], n_f the number of fluid particles, P_i the particle pressure
/// [Pa], Pi the (negative) osmotic potential [Pa]. Flow stops when P_i = -Pi.
///
/// Decision (docs/model.md §5.7): A_c is the total surface of the cylindrical cell, P Z + 2A,
/// the paper's words ("total surface area of the cylindrical cell"). It only sets the rate of
/// osmosis, never an equilibrium.
#include "turgor/core/error.hpp"

namespace turgor {

/// A_c = P Z + 2 A [m^2] for perimeter P [m], height Z [m], area A [m^2].
[[nodiscard]] inline double cylinder_surface_area(double perimeter, double height,
                                                  double area) noexcept {
  return perimeter * height + 2.0 * area;
}

class OsmoticMassTransfer {
 public:
  static constexpr const char* name = "osmotic";

  /// \param permeability L_p [m Pa^-1 s^-1], >= 0 (0 switches the flow off at run time).
  explicit OsmoticMassTransfer(double permeability) : lp_(permeability) {
    detail::require_non_negative("wall permeability L_p [m/(Pa s)]", permeability);
  }

  /// dm_i/dt [kg s^-1] of A.18.
  [[nodiscard]] double mass_rate(double surface_area, double rho, double pressure,
                                 double osmotic_potential, int fluid_count) const noexcept {
    return -surface_area * lp_ * rho / static_cast<double>(fluid_count) *
           (pressure + osmotic_potential);
  }
  [[nodiscard]] double permeability() const noexcept { return lp_; }

 private:
  double lp_;
};

}  // namespace turgor
