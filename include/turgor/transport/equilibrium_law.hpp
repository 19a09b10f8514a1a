#pragma once
/// \file
/// The water potential of cells whose pressure comes from a mechanical equilibrium
/// (drying in time, docs/transport.md §2):
///
///   psi_i(W) = P_i + s_i (W - W_i) + Pi0 W0_i / W,
///
/// the gauge pressure P_i of the last equilibrium, at water W_i, continued linearly with the
/// slope s_i = dP/dW, plus the van 't Hoff osmotic potential of the cell's solutes
/// (Pi0 < 0 at the fresh water W0_i). Between two equilibria the transport sees this law;
/// after each, update() moves (W_i, P_i) to the new equilibrium and s_i to the secant of the
/// last two (kept in [-max_slope, max_slope]; a step too small for a secant keeps the slope).
/// The first slope comes from the round-cell equilibrium of the material (round_cell_slope,
/// turgor/transport/round_cell_law.hpp), the taut cell's; a wrinkled cell's pressure hardly
/// changes with its water, and the secant finds that.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "turgor/core/error.hpp"
#include "turgor/transport/round_cell_law.hpp"
#include "turgor/transport/water_potential.hpp"
#include "turgor/transport/water_transport.hpp"

namespace turgor::transport {

struct EquilibriumWaterLaw {
  std::vector<double> fresh_water;  ///< W0_i [kg]
  std::vector<double> water;        ///< W_i of the last equilibrium [kg]
  std::vector<double> pressure;     ///< P_i, gauge, of the last equilibrium [Pa]
  std::vector<double> slope;        ///< s_i = dP/dW [Pa kg^-1]; < 0 where the wall contracts faster
  double fresh_osmotic_potential = 0.0;  ///< Pi0 [Pa] (< 0)
  double max_slope = 0.0;                ///< bound of |s_i| [Pa kg^-1]

  [[nodiscard]] CellPotential potential(int i, double w) const {
    const auto k = static_cast<std::size_t>(i);
    const double pi = osmotic_potential(fresh_osmotic_potential, fresh_water[k], w);
    return {pressure[k] + slope[k] * (w - water[k]) + pi, slope[k] - pi / w};
  }
  [[nodiscard]] double predicted_pressure(int i, double w) const {
    const auto k = static_cast<std::size_t>(i);
    return pressure[k] + slope[k] * (w - water[k]);
  }
  /// Cell i has reached a new equilibrium: water w [kg], gauge pressure p [Pa]; its mechanics
  /// ran at mechanical X/X0 x_mech, where it was at x_mech_before at the last one.
  void update(int i, double w, double p, double x_mech, double x_mech_before) {
    const auto k = static_cast<std::size_t>(i);
    const double dw = (x_mech - x_mech_before) * fresh_water[k];
    if (std::abs(x_mech - x_mech_before) >= 1e-3) slope[k] = std::clamp((p - pressure[k]) / dw, -max_slope, max_slope);
    water[k] = w;
    pressure[k] = p;
  }
  /// Throws ParameterError unless every vector has n entries and the constants are valid.
  void validate(std::size_t n) const {
    for (const auto* v : {&fresh_water, &water, &pressure, &slope})
      if (v->size() != n)
        throw ParameterError("water law vector size", static_cast<double>(v->size()), "the cell count " + std::to_string(n));
    if (!(fresh_osmotic_potential < 0.0))
      throw ParameterError("fresh osmotic potential Pi0 [Pa]", fresh_osmotic_potential, "(-inf, 0)");
    detail::require_non_negative("max_slope [Pa/kg]", max_slope);
  }
};
static_assert(WaterPotentialLaw<EquilibriumWaterLaw>);

}  // namespace turgor::transport
