#pragma once
/// \file
/// A tissue dried in time (docs/transport.md): water transport between cells and to the air
/// (turgor/transport/) alternating with the mechanical equilibrium of the tissue at the new
/// water contents. The program examples/drying_in_time wraps it with outputs and checkpoints.
///
/// One step(): the transport advances every cell's water W_i under the law of
/// transport/equilibrium_law.hpp (the pressure of the last equilibrium, continued with its
/// slope), cut so that no cell's mechanical X/X0 (W_i / W0_i, clamped to [mechanics_floor, 1])
/// changes by more than max_water_step; then
/// every cell is prepared at its new X/X0 with TransportDrying (fluid mass by ideal shrinkage,
/// A.18 closed, the equation of state referenced to the cell's last pressure) and the tissue
/// relaxes to equilibrium; the cells' new pressures update the law. The split is valid while
/// the mechanical relaxation is fast against the transport (docs/transport.md §2: microseconds
/// against tens of seconds), and its error is measured at every step (split_error: how far the
/// new pressures are from the law's prediction).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <stop_token>
#include <utility>
#include <vector>

#include "turgor/cell/drying.hpp"
#include "turgor/cell/relaxation.hpp"
#include "turgor/core/error.hpp"
#include "turgor/fluid/height.hpp"
#include "turgor/materials/materials.hpp"
#include "turgor/tissue/tissue.hpp"
#include "turgor/transport/conditions.hpp"
#include "turgor/transport/equilibrium_law.hpp"
#include "turgor/transport/network.hpp"
#include "turgor/transport/round_cell_law.hpp"
#include "turgor/transport/surface.hpp"
#include "turgor/transport/water_transport.hpp"

namespace turgor::protocol {

/// Everything of a drying run besides the tissue (a checkpoint holds both).
struct DryingRunState {
  double time = 0.0;         ///< model time [s]
  double evaporated = 0.0;   ///< time integral of the evaporation [kg]
  double next_step = 0.0;    ///< transport step the next step() tries [s]; 0: chosen afresh
  double transport_step = 0.0;  ///< the integrator's own next step [s] (WaterTransport::next_step)
  double split_error = 0.0;  ///< max |P - P predicted| over the cells at the last equilibrium [Pa]
  std::size_t equilibria = 0;
  std::size_t relaxation_steps = 0;
  bool converged = true;     ///< every equilibrium so far reached its criterion
  std::vector<double> water; ///< W_i [kg]
  transport::EquilibriumWaterLaw law;
};

/// The fresh state of a run on `tissue`, relaxed fresh with its fresh reference set. W0_i is
/// the water's share of the cell's fresh contents by volume (`rule.water_volume_fraction()`,
/// ideal shrinkage); P_i the cell's mean gauge pressure; Pi0 the cells' fresh osmotic
/// potential (CellParameters::osmotic_potential, -P_T0 in every preset: the fresh cell at
/// psi = 0, in equilibrium with pure water); the first slope the round cell's
/// (round_cell_slope, with the cells' own height law).
[[nodiscard]] inline DryingRunState fresh_drying_state(const Tissue& tissue, const FluidMassRule& rule) {
  if (tissue.size() == 0) throw Error("turgor: fresh_drying_state: the tissue has no cells");
  const CellParameters& p = tissue.cell(0).parameters();
  const double rho_w = rule.water_density;
  const double water_fraction = rule.water_volume_fraction();
  using HeightLaw = typename Tissue::CellType::policies::height_law;
  const auto height = [&](double lambda) { return HeightLaw{}.height(lambda, p.height); };
  const double slope0 = transport::round_cell_slope(p, height, water_fraction, rho_w);
  // The slope without A.8's contraction bounds the secants (10x): a stiffer wall than that is
  // noise of the equilibria, not mechanics.
  CellParameters spring_only = p;
  spring_only.contraction_ratio = 0.0;
  const double stiff = transport::round_cell_slope(spring_only, height, water_fraction, rho_w);
  DryingRunState s;
  s.law.fresh_osmotic_potential = p.osmotic_potential;
  s.law.max_slope = 10.0 * std::abs(stiff);
  for (std::size_t i = 0; i < tissue.size(); ++i) {
    const auto& c = tissue.cell(i);
    if (!c.has_fresh_reference())
      throw Error("turgor: fresh_drying_state: relax the fresh tissue and call set_fresh_reference() first");
    const double w0 = rho_w * water_fraction * c.fresh().fluid_mass / p.fluid_density;
    s.water.push_back(w0);
    s.law.fresh_water.push_back(w0);
    s.law.water.push_back(w0);
    s.law.pressure.push_back(c.mean_pressure());
    s.law.slope.push_back(slope0);
  }
  return s;
}

class DryingInTime {
 public:
  using Transport = transport::WaterTransport<transport::EquilibriumWaterLaw, transport::VapourExchange>;

  /// `tissue` (held by reference) must be the state `state` belongs to: fresh and relaxed with
  /// fresh_drying_state(tissue, ...), or both loaded from one checkpoint. Throws ParameterError
  /// for invalid conditions or a state of another cell count.
  DryingInTime(Tissue& tissue, const materials::Material& material, const transport::DryingConditions& conditions,
               RelaxationSettings settings, DryingRunState state)
      : tissue_(tissue),
        method_(materials::for_material(TransportDrying{}, material)),
        conditions_(validated(conditions)),
        settings_(std::move(settings)),
        state_(std::move(state)),
        transport_(network(tissue, material, conditions, state_), state_.law, transport::VapourExchange{conditions.air_temperature_k(), conditions.relative_humidity},
                   transport_settings(state_)) {
    if (state_.water.size() != tissue.size())
      throw ParameterError("drying state cell count", static_cast<double>(state_.water.size()),
                           "the tissue's " + std::to_string(tissue.size()));
    state_.law.validate(tissue.size());
    // A resumed run continues with the integrator's step of the stopped one: bitwise the same run.
    if (state_.transport_step > 0.0) transport_.set_next_step(state_.transport_step);
  }

  [[nodiscard]] const DryingRunState& state() const noexcept { return state_; }
  [[nodiscard]] const Transport& transport() const noexcept { return transport_; }
  [[nodiscard]] const transport::DryingConditions& conditions() const noexcept { return conditions_; }
  [[nodiscard]] const TransportDrying& method() const noexcept { return method_; }
  [[nodiscard]] double fresh_water_total() const {
    return std::accumulate(state_.law.fresh_water.begin(), state_.law.fresh_water.end(), 0.0);
  }
  [[nodiscard]] double water_total() const { return std::accumulate(state_.water.begin(), state_.water.end(), 0.0); }
  /// Tissue-average X/X0: the cells' water over their fresh water.
  [[nodiscard]] double mean_x() const { return water_total() / fresh_water_total(); }
  /// X/X0 = W_i / W0_i of cell i.
  [[nodiscard]] double cell_x(std::size_t i) const { return state_.water.at(i) / state_.law.fresh_water.at(i); }
  /// The X/X0 cell i's mechanics is run at: cell_x clamped to [mechanics_floor, 1].
  [[nodiscard]] double mechanics_x(std::size_t i) const {
    return mechanical_x(i, state_.water.at(i));
  }
  /// The shortest time in which any cell would lose its water at the present evaporation [s].
  [[nodiscard]] double fastest_drying_time() const {
    const std::vector<double> e = transport_.evaporation(state_.water);
    double t = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < e.size(); ++i)
      if (e[i] > 0.0) t = std::min(t, state_.water[i] / e[i]);
    return t;
  }

  /// One transport step of at most max_dt [s] and the tissue's equilibrium after it; returns the
  /// step taken. A stop request ends the relaxation early (the state is then not an
  /// equilibrium: stop the run and resume from a checkpoint).
  double step(double max_dt, std::stop_token stop = {}) {
    detail::require_positive("drying step max_dt [s]", max_dt);
    const std::size_t n = state_.water.size();
    const double wanted = state_.next_step > 0.0 ? state_.next_step : max_dt;
    double dt = std::min(wanted, max_dt);
    bool clipped = wanted > max_dt;  // cut short by the caller (an output time), not by the water
    std::vector<double> trial;
    double evaporated = 0.0;
    for (;;) {
      trial = state_.water;
      evaporated = transport_.advance(trial, dt);
      // Only what the mechanics sees counts: a cell below mechanics_floor keeps its state.
      double change = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        change = std::max(change, std::abs(mechanical_x(i, trial[i]) - mechanics_x(i)));
      if (change <= conditions_.max_water_step) {
        // The next try grows towards the step that would change a cell by 0.8 max_water_step;
        // a step the caller cut short says nothing against the one that was wanted.
        const double grown = dt * std::clamp(0.8 * conditions_.max_water_step / std::max(change, 1e-300), 0.5, 2.0);
        const bool keep_wanted = clipped && change * wanted / dt <= conditions_.max_water_step;
        state_.next_step = keep_wanted ? std::max(grown, wanted) : grown;
        break;
      }
      dt *= 0.5 * conditions_.max_water_step / change;
      clipped = false;
    }
    state_.water = std::move(trial);
    state_.transport_step = transport_.next_step();
    state_.evaporated += evaporated;
    state_.time += dt;
    std::vector<double> xs(n), reference(n), before(n);
    for (std::size_t i = 0; i < n; ++i) {
      before[i] = mechanical_x(i, state_.law.water[i]);
      xs[i] = mechanics_x(i);
      reference[i] = state_.law.pressure[i];
    }
    tissue_.prepare_cell_states(xs, method_, reference);
    const RelaxationReport r = relax(tissue_, settings_, stop);
    last_report_ = r;
    state_.converged = state_.converged && r.status == RelaxationStatus::converged;
    ++state_.equilibria;
    state_.relaxation_steps += r.steps;
    state_.split_error = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double p = tissue_.cell(i).mean_pressure();
      const int id = static_cast<int>(i);
      state_.split_error = std::max(state_.split_error, std::abs(p - state_.law.predicted_pressure(id, state_.water[i])));
      state_.law.update(id, state_.water[i], p, xs[i], before[i]);
    }
    transport_.law() = state_.law;
    return dt;
  }
  /// The relaxation report of the last step().
  [[nodiscard]] const RelaxationReport& last_relaxation() const noexcept { return last_report_; }

 private:
  // The tissue's water network, with moisture-dependent membranes when the conditions ask.
  static transport::WaterNetwork network(const Tissue& tissue, const materials::Material& material,
                                         const transport::DryingConditions& c, const DryingRunState& state) {
    if (state.water.size() != tissue.size() || state.law.fresh_water.size() != tissue.size())
      throw ParameterError("drying state cell count", static_cast<double>(state.water.size()),
                           "the tissue's " + std::to_string(tissue.size()));
    transport::WaterNetwork net = transport::hexagonal_network(tissue.layout(), material.cell.hexagon_perimeter,
                                                               material.cell.height, c.membrane_permeability,
                                                               c.mass_transfer_coefficient, c.faces);
    net.membranes.moisture_scale = c.permeability_moisture_scale;
    net.membranes.fresh_moisture = material.fresh_moisture_dry_basis;
    net.membranes.fresh_water = state.law.fresh_water;
    return net;
  }
  // The X/X0 cell i's mechanics runs at when it holds water w: w / W0_i in [mechanics_floor, 1].
  [[nodiscard]] double mechanical_x(std::size_t i, double w) const {
    return std::clamp(w / state_.law.fresh_water.at(i), conditions_.mechanics_floor, 1.0);
  }
  static const transport::DryingConditions& validated(const transport::DryingConditions& c) {
    c.validate();
    return c;
  }
  // The error of the transport is measured against the wettest cell's fresh water, fixed for
  // the run (so that a resumed run measures it as the stopped one did).
  static transport::TransportSettings transport_settings(const DryingRunState& s) {
    transport::TransportSettings t;
    if (s.law.fresh_water.empty()) throw Error("turgor: DryingInTime: the drying state has no cells");
    t.water_scale = *std::max_element(s.law.fresh_water.begin(), s.law.fresh_water.end());
    return t;
  }

  Tissue& tissue_;
  TransportDrying method_;
  transport::DryingConditions conditions_;
  RelaxationSettings settings_;
  DryingRunState state_;
  Transport transport_;
  RelaxationReport last_report_{};
};

}  // namespace turgor::protocol
