#pragma once
/// \file
/// What every program reports of a cell's fluid in every state (docs/outputs.md):
///
///  - water_mass_ratio: the water the cell holds over its fresh water, from the fluid mass
///    through the drying reading's mass rule (FluidMassRule::water_ratio);
///  - fluid_mass_ratio: the model fluid's mass over the fresh fluid mass;
///  - density_error: max |rho/rho0 - 1| over the fluid particles;
///  - fluid_fill: sum(m/rho) over the wall's volume A Z (biased above 1 at the wall, where the
///    kernel is truncated: it cannot see small voids);
///  - void_fraction: raster points inside the wall farther than one current particle spacing
///    from every fluid particle (geometry/void_fraction.hpp, raster step a quarter spacing);
///  - min_absolute_pressure: the smallest fluid pressure, P_amb included [Pa]: below 0 the
///    fluid is in tension.
#include <cmath>
#include <span>

#include "turgor/core/types.hpp"
#include "turgor/geometry/void_fraction.hpp"

namespace turgor::protocol {

struct FluidDiagnostics {
  double water_mass_ratio = 1.0;
  double fluid_mass_ratio = 1.0;
  double density_error = 0.0;
  double fluid_fill = 1.0;
  double void_fraction = 0.0;
  double min_absolute_pressure = 0.0;  ///< [Pa]
};

/// The diagnostics of `cell` (which holds its fresh reference, or is the fresh state itself:
/// then the ratios are 1) under the mass rule `rule`.
template <class CellT, class MassRule>
[[nodiscard]] FluidDiagnostics measure_fluid(const CellT& cell, const MassRule& rule) {
  FluidDiagnostics d;
  const double fresh = cell.has_fresh_reference() ? cell.fresh().fluid_mass : cell.total_fluid_mass();
  d.fluid_mass_ratio = cell.total_fluid_mass() / fresh;
  d.water_mass_ratio = rule.water_ratio(d.fluid_mass_ratio);
  d.density_error = cell.density_error();
  d.fluid_fill = cell.fluid_fill();
  const auto& f = cell.fluid();
  // The fluid's area sum(m/rho)/Z, which fluid_fill already holds over the wall's area.
  const double spacing = geometry::mean_spacing(d.fluid_fill * std::abs(cell.polygon_area()), f.size());
  d.void_fraction = geometry::void_fraction(std::span<const Vec2>(cell.wall().position),
                                            std::span<const Vec2>(f.position), spacing);
  d.min_absolute_pressure = cell.min_absolute_pressure();
  return d;
}

}  // namespace turgor::protocol
