#pragma once
/// \file
/// What a cell's terms may read when they are built for one rate evaluation.
///
/// BasicCell::compute_rates fills one CellTermContext after its geometry pass (area, A.12
/// smoothing length, A.17 height) and its particle pass (A.13 pressures), then builds every
/// term of its lists from it (`Term::make(ctx)`); the loops of turgor/detail/ evaluate them.
#include <span>

#include "turgor/cell/parameters.hpp"
#include "turgor/cell/particles.hpp"
#include "turgor/cell/state.hpp"

namespace turgor {

struct CellTermContext {
  const CellParameters& parameters;
  const DerivedNumerics& numerics;
  const CellState& state;
  const FreshReference& fresh;  ///< segment_lengths empty until the fresh state is recorded
  const FluidParticles& fluid;
  double length_scale;      ///< D / D0 of A.12: every LJ length follows it
  double damping;           ///< gamma of A.4 [N s/m]
  double smoothing_length;  ///< h [m] (A.12)
  double height;            ///< Z [m] (A.17)
  double inverse_height;    ///< 1 / Z [1/m]
  double perimeter;         ///< wall polygon perimeter [m]
  double area;              ///< |wall polygon area| [m^2]
  double orientation;       ///< +1 for a counter-clockwise wall, -1 for a clockwise one
  std::span<const double> pressure_term;    ///< P/rho^2 per fluid particle (A.10)
  std::span<const double> inverse_density;  ///< 1/rho per fluid particle (A.11)
  /// Factor on every velocity-dependent force (A.4 dashpots, A.11 viscosity): 1 always, except
  /// where a caller scales them (BasicCell::set_dissipation, FireSettings::dissipation).
  double dissipation = 1.0;
  /// Further factor on the viscosity (A.11) alone: 1 always, except while the quasi-static
  /// solver relaxes with FireSettings::fluid_damping (BasicCell::set_fluid_damping).
  double fluid_damping = 1.0;
  /// Factor on the state's wall permeability (A.18): 1 always, except while the quasi-static
  /// solver relaxes with FireSettings::permeability_factor (BasicCell::set_permeability_factor).
  double permeability_factor = 1.0;

  [[nodiscard]] bool has_fresh_reference() const noexcept { return !fresh.segment_lengths.empty(); }
};

}  // namespace turgor
