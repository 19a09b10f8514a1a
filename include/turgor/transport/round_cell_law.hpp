#pragma once
/// \file
/// The water potential of a cell that stays round while it dries, for water transport on its
/// own, without a mechanical equilibrium per step: the calibration of the transport
/// (examples/calibrate_transport, docs/transport.md §8) fits rows of such cells.
///
///   psi(W) = max(P(W), 0) + Pi0 W0 / W
///
/// P(W) is the gauge pressure of the round cell (turgor/cell/round_cell.hpp: A.2 with alpha^2
/// of A.3, A.8 at X/X0 = W/W0, 2-D Young-Laplace P = T / (R Z)) at the radius whose contents
/// hold W by ideal shrinkage (V = W / rho_w + V_s, V_s the solids' volume). Where the round
/// cell's wall would have to carry compression (T < 0) a real wall buckles instead, so P is 0
/// there; this is the law's one departure from the round cell, and what makes it a model of a
/// cell in a tissue only while that cell is turgid (docs/transport.md §8 says what it misses).
/// Pi is van 't Hoff's (turgor/transport/water_potential.hpp). The round cell's water path
/// (RoundCellWaterPath) also gives drying in time its first pressure slope (round_cell_slope).
#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include "turgor/cell/parameters.hpp"
#include "turgor/cell/round_cell.hpp"
#include "turgor/core/error.hpp"
#include "turgor/transport/water_potential.hpp"
#include "turgor/transport/water_transport.hpp"

namespace turgor::transport {

/// The round cell along the water path of drying: the fresh round equilibrium at P_T0, and the
/// round cell holding water W by ideal shrinkage (V = W / rho_w + V_s) with its fresh segment
/// length as A.8's L0' and X/X0 = W/W0. RoundCellWaterLaw tabulates its pressure;
/// round_cell_slope differences it at the fresh state.
class RoundCellWaterPath {
 public:
  /// `height(lambda)` is the cell's height law [m]; `water_fraction` the water's share of the
  /// fresh contents by volume (FluidMassRule::water_volume_fraction).
  RoundCellWaterPath(const CellParameters& p, std::function<double(double)> height, double water_fraction,
                     double water_density = 1000.0)
      : p_(p), height_(std::move(height)), rho_w_(water_density) {
    detail::require_in_half_open("water volume fraction", water_fraction, 0.0, 1.0);
    detail::require_positive("water density [kg/m^3]", water_density);
    r0_ = solve_round_cell(p_, {p_.turgor, 1.0, 0.0}, height_);
    fresh_segment_ = chord() * r0_;
    const double v0 = volume(r0_);
    w0_ = rho_w_ * water_fraction * v0;
    v_solids_ = (1.0 - water_fraction) * v0;
  }

  [[nodiscard]] const CellParameters& parameters() const noexcept { return p_; }
  [[nodiscard]] double fresh_water() const noexcept { return w0_; }      ///< W0 [kg]
  [[nodiscard]] double fresh_radius() const noexcept { return r0_; }     ///< R0 [m]
  [[nodiscard]] double fresh_height() const { return height_(chord() * r0_ / segment()); }  ///< Z(R0) [m]

  /// Circumradius [m] of the round cell holding water w [kg].
  [[nodiscard]] double radius(double w) const {
    detail::require_positive("cell water W [kg]", w);
    const double v = w / rho_w_ + v_solids_;
    double lo = 1e-3 * r0_, hi = 2.0 * r0_;
    for (int k = 0; volume(hi) < v; ++k) {  // the volume grows with R
      if (k == 60) throw Error("turgor: round cell water path: no radius holds this water (the height law stops the volume growing)");
      hi *= 2.0;
    }
    for (int k = 0; k < 100; ++k) {
      const double m = 0.5 * (lo + hi);
      (volume(m) < v ? lo : hi) = m;
    }
    return 0.5 * (lo + hi);
  }

  /// Gauge pressure [Pa] of the round cell holding water w, T / (R Z): negative where the wall
  /// would carry compression.
  [[nodiscard]] double round_pressure(double w) const {
    const double r = radius(w);
    const double lambda = chord() * r / segment();
    const double t = round_cell_tension(p_, {p_.turgor, w / w0_, fresh_segment_}, r);
    return t / (r * height_(lambda));
  }

 private:
  [[nodiscard]] double chord() const { return 2.0 * std::sin(pi / p_.wall_particles); }
  [[nodiscard]] double segment() const { return p_.hexagon_perimeter / p_.wall_particles; }
  [[nodiscard]] double volume(double r) const {
    return regular_polygon_area(p_.wall_particles, r) * height_(chord() * r / segment());
  }

  CellParameters p_;
  std::function<double(double)> height_;
  double rho_w_;
  double r0_ = 0.0, fresh_segment_ = 0.0, w0_ = 0.0, v_solids_ = 0.0;
};

/// dP/dW [Pa kg^-1] of the material's fresh round cell along the water path of drying in time
/// (RoundCellWaterPath): the difference between the fresh cell and the one holding 0.01 % less
/// water. With a/b > 0 the slope can be negative: the contraction tied to the cell's own X/X0
/// raises its pressure as it loses water.
[[nodiscard]] inline double round_cell_slope(const CellParameters& p, const std::function<double(double)>& height,
                                             double water_fraction, double water_density = 1000.0) {
  const RoundCellWaterPath path(p, height, water_fraction, water_density);
  const double w0 = path.fresh_water(), delta = 1e-4;
  return (path.round_pressure(w0) - path.round_pressure((1.0 - delta) * w0)) / (delta * w0);
}

class RoundCellWaterLaw {
 public:
  /// `height(lambda)` is the cell's height law [m]; `water_fraction` the water's share of the
  /// fresh contents by volume (FluidMassRule::water_volume_fraction). The fresh cell is the
  /// round equilibrium at P_T0 (CellParameters::turgor), and Pi0 is
  /// CellParameters::osmotic_potential.
  RoundCellWaterLaw(const CellParameters& p, std::function<double(double)> height, double water_fraction,
                    double water_density = 1000.0)
      : path_(checked(p), std::move(height), water_fraction, water_density) {
    const double w0 = path_.fresh_water();
    table_.resize(2 * table_steps + 1);
    table_[0] = 0.0;
    for (int k = 1; k <= 2 * table_steps; ++k)
      table_[static_cast<std::size_t>(k)] = exact_pressure(w0 * k / table_steps);
  }

  [[nodiscard]] double fresh_water() const noexcept { return path_.fresh_water(); }    ///< W0 [kg]
  [[nodiscard]] double fresh_radius() const noexcept { return path_.fresh_radius(); }  ///< R0 [m]
  [[nodiscard]] double fresh_height() const { return path_.fresh_height(); }            ///< Z(R0) [m]
  /// Circumradius [m] of the round cell holding water w [kg].
  [[nodiscard]] double radius(double w) const { return path_.radius(w); }

  /// Gauge pressure P(W) [Pa], >= 0 (see the file comment), from the round cell itself.
  [[nodiscard]] double exact_pressure(double w) const { return std::max(0.0, path_.round_pressure(w)); }

  /// P(W) [Pa] and dP/dW: linear interpolation in a table of exact_pressure over
  /// 0 <= W/W0 <= 2 (steps of 1/table_steps; the exact value beyond). A transport run asks
  /// for millions of values, and each exact one solves for the radius by bisection.
  [[nodiscard]] std::pair<double, double> pressure(double w) const {
    const double w0 = path_.fresh_water();
    const double u = w / w0 * table_steps;
    if (!(u >= 0.0) || u >= 2.0 * table_steps) {
      const double dw = 1e-6 * w0;
      return {exact_pressure(w), (exact_pressure(w + dw) - exact_pressure(w - dw)) / (2.0 * dw)};
    }
    const auto k = static_cast<std::size_t>(u);
    const double f = u - static_cast<double>(k);
    const double slope = (table_[k + 1] - table_[k]) * table_steps / w0;
    return {table_[k] + f * (table_[k + 1] - table_[k]), slope};
  }

  /// psi(W) and dpsi/dW.
  [[nodiscard]] CellPotential potential(int /*cell*/, double w) const {
    const double osmotic = osmotic_potential(path_.parameters().osmotic_potential, path_.fresh_water(), w);
    const auto [p, dp] = pressure(w);
    return {p + osmotic, dp - osmotic / w};
  }

  static constexpr int table_steps = 4000;  ///< table points per W0

 private:
  static const CellParameters& checked(const CellParameters& p) {
    if (!(p.osmotic_potential < 0.0))
      throw ParameterError("osmotic potential Pi0 [Pa]", p.osmotic_potential, "(-inf, 0)");
    return p;
  }

  RoundCellWaterPath path_;
  std::vector<double> table_;  ///< exact_pressure at W = k W0 / table_steps
};
static_assert(WaterPotentialLaw<RoundCellWaterLaw>);

}  // namespace turgor::transport
