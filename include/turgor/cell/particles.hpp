#pragma once
/// \file
/// The particle state of one cell, as structures of arrays.
///
/// Particle kinds: fluid [0, n_f), wall [0, n_w) on a closed counter-clockwise chain, and n_w
/// zero-mass virtual particles at the segment midpoints that repel fluid (their reaction is
/// split half and half onto the two wall particles of the segment).
#include <cstddef>
#include <vector>

#include "turgor/core/types.hpp"

namespace turgor {

/// Structure-of-arrays fluid state.
struct FluidParticles {
  std::vector<Vec2> position, velocity, acceleration;  ///< [m], [m/s], [m/s^2]
  std::vector<double> density, density_rate;           ///< rho [kg/m^3], d rho/dt
  std::vector<double> mass, mass_rate;                 ///< m [kg], dm/dt [kg/s]
  std::vector<double> pressure;                        ///< P [Pa] at the last rate evaluation
  /// The velocity-dependent forces' share of `acceleration` (viscosity, A.11) [m/s^2]; empty
  /// unless the cell keeps it (BasicCell::set_split_velocity_forces). Not in a checkpoint.
  std::vector<Vec2> velocity_acceleration;
  [[nodiscard]] std::size_t size() const noexcept { return position.size(); }
};

/// Structure-of-arrays wall state (all wall particles share one mass).
struct WallParticles {
  std::vector<Vec2> position, velocity, acceleration;
  std::vector<Vec2> virtual_position;  ///< segment midpoints (zero mass)
  double mass = 0.0;                   ///< per particle [kg]
  /// The velocity-dependent forces' share of `acceleration` (the dashpots, A.4 and the
  /// pectin's) [m/s^2]; empty unless the cell keeps it (BasicCell::set_split_velocity_forces).
  std::vector<Vec2> velocity_acceleration;
  [[nodiscard]] std::size_t size() const noexcept { return position.size(); }
};

}  // namespace turgor
