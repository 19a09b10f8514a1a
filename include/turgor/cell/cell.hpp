#pragma once
/// \file
/// One plant cell: SPH fluid (protoplasm) inside a closed DEM wall, composed from a policy
/// bundle (cell/policies.hpp).
///
/// `BasicCell<Policies>` owns the particle state (cell/particles.hpp) and evaluates the rates
/// of A.1-A.20 in one compute_rates(): a geometry pass (wall area, A.12 smoothing length,
/// A.17 height and its rate A.16), a particle pass (A.13 pressures), then the bundle's terms
/// through the loop layer of turgor/detail/ (one fused pass over the neighbour pairs, one over
/// the wall's bonds and one over its vertices), and last the per-particle rates (A.18 mass
/// transfer, A.14 density). The integrator (`Policies::integrator`) only sequences kick /
/// drift / compute_rates.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "turgor/cell/parameters.hpp"
#include "turgor/cell/particles.hpp"
#include "turgor/cell/policies.hpp"
#include "turgor/cell/setup.hpp"
#include "turgor/cell/state.hpp"
#include "turgor/cell/time_step.hpp"
#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"
#include "turgor/detail/cell_pair_loop.hpp"
#include "turgor/detail/wall_loops.hpp"
#include "turgor/fluid/height.hpp"
#include "turgor/fwd.hpp"
#include "turgor/fluid/smoothing_length.hpp"
#include "turgor/fluid/sph.hpp"
#include "turgor/geometry/polygon.hpp"
#include "turgor/kernels/lattice_moment.hpp"
#include "turgor/terms/context.hpp"
#include "turgor/wall/dashpot.hpp"
#include "turgor/wall/neo_hookean.hpp"

namespace turgor {

template <CellPolicies Policies>
class BasicCell {
 public:
  using policies = Policies;
  using Kernel = typename Policies::kernel;
  using Eos = typename Policies::equation_of_state;
  using Neighbors = typename Policies::neighbor_search;
  /// Whether the bundle has per-particle rates (mass transfer): the fluid mass is integrated.
  static constexpr bool transfers_mass = Policies::particle_terms::size > 0;

  /// Builds the initial hexagon (centred at `centre`) with the fresh state of `p` imposed:
  /// X/X0 = 1, P_T = p.turgor, Pi = p.osmotic_potential, L_p = p.permeability. `search` is the
  /// neighbour search with its run-time settings (e.g. `VerletList(skin_fraction)`).
  explicit BasicCell(const CellParameters& p, const Vec2& centre = Vec2::Zero(), Neighbors search = {})
      : params_(p),
        numerics_(derive_numerics(p)),
        pressure_force_scale_(p.pressure_moment_correction
                                  ? 1.0 / square_lattice_gradient_moment<Kernel>(p.smoothing_ratio)
                                  : 1.0),
        eos_(p.fluid_density, p.compression_modulus),
        wall_law_(p.shear_modulus, p.height, p.wall_thickness, p.beta),
        neighbors_(std::move(search)) {
    wall_.position = hexagon_wall(centre, p.hexagon_perimeter, p.wall_particles);
    fluid_.position = hexagon_fluid_lattice(centre, p.hexagon_perimeter, numerics_.spacing);
    const std::size_t nf = fluid_.position.size();
    const std::size_t nw = wall_.position.size();
    if (nf < 3)
      throw ParameterError("wall_particles (n_w)", p.wall_particles,
                           "[12, inf): the hexagon holds fewer than 3 fluid particles");
    fluid_.velocity.assign(nf, Vec2::Zero());
    fluid_.acceleration.assign(nf, Vec2::Zero());
    fluid_.density.assign(nf, p.fluid_density);
    fluid_.density_rate.assign(nf, 0.0);
    fluid_.mass.assign(nf, numerics_.fluid_mass);
    fluid_.mass_rate.assign(nf, 0.0);
    fluid_.pressure.assign(nf, p.ambient_pressure + p.turgor);
    wall_.velocity.assign(nw, Vec2::Zero());
    wall_.acceleration.assign(nw, Vec2::Zero());
    wall_.virtual_position.assign(nw, Vec2::Zero());
    wall_.mass = numerics_.wall_mass;
    damping_ = numerics_.damping;
    initial_diameter_ = std::sqrt(4.0 * polygon_area() / pi);
    state_.x_over_x0 = 1.0;
    state_.turgor = p.turgor;
    state_.osmotic_potential = p.osmotic_potential;
    state_.permeability = p.permeability;
    state_.attraction_strength_ratio = p.attraction_strength_ratio;
    state_.attraction_cutoff_ratio = p.attraction_cutoff_ratio;
    height_ = typename Policies::height_law{}.height(1.0, p.height);
    previous_height_ = height_;
    points_.resize(nf + 2 * nw);
    force_wall_.assign(nw, Vec2::Zero());
    compute_rates();
  }

  // ---- integrator contract (KickDriftSystem) ------------------------------------------------
  void kick(double dt) {
    const std::size_t nf = fluid_.size();
    for (std::size_t i = 0; i < nf; ++i) {
      fluid_.velocity[i] += dt * fluid_.acceleration[i];
      fluid_.density[i] += dt * fluid_.density_rate[i];
      if constexpr (transfers_mass) fluid_.mass[i] += dt * fluid_.mass_rate[i];
    }
    for (std::size_t k = 0; k < wall_.size(); ++k) wall_.velocity[k] += dt * wall_.acceleration[k];
  }

  /// Stores the current rates (PredictorLeapfrog).
  void store_rates() {
    stored_fluid_acceleration_ = fluid_.acceleration;
    stored_density_rate_ = fluid_.density_rate;
    stored_wall_acceleration_ = wall_.acceleration;
    if constexpr (transfers_mass) stored_mass_rate_ = fluid_.mass_rate;
  }

  /// Kicks by dt times (current - stored) rates (PredictorLeapfrog).
  void kick_rate_change(double dt) {
    const std::size_t nf = fluid_.size();
    for (std::size_t i = 0; i < nf; ++i) {
      fluid_.velocity[i] += dt * (fluid_.acceleration[i] - stored_fluid_acceleration_[i]);
      fluid_.density[i] += dt * (fluid_.density_rate[i] - stored_density_rate_[i]);
      if constexpr (transfers_mass)
        fluid_.mass[i] += dt * (fluid_.mass_rate[i] - stored_mass_rate_[i]);
    }
    for (std::size_t k = 0; k < wall_.size(); ++k)
      wall_.velocity[k] += dt * (wall_.acceleration[k] - stored_wall_acceleration_[k]);
  }

  void drift(double dt) {
    for (std::size_t i = 0; i < fluid_.size(); ++i) fluid_.position[i] += dt * fluid_.velocity[i];
    for (std::size_t k = 0; k < wall_.size(); ++k) wall_.position[k] += dt * wall_.velocity[k];
    last_dt_ = dt;
    time_ += dt;
  }

  /// Evaluates every rate of A.1-A.20 at the current state.
  void compute_rates();

  /// One step of Policies::integrator (rates must be current; they are left current).
  void step(double dt) {
    typename Policies::integrator{}.step(*this, dt);
    ++steps_;
  }
  /// One step with another integrator than the policy's (relax() with
  /// RelaxationSettings::integrator), counted like step().
  template <class I>
  void step_with(const I& integrator, double dt) {
    integrator.step(*this, dt);
    ++steps_;
  }

  // ---- state ----------------------------------------------------------------------------
  [[nodiscard]] const FluidParticles& fluid() const noexcept { return fluid_; }
  [[nodiscard]] const WallParticles& wall() const noexcept { return wall_; }
  /// The neighbour search of the latest rate evaluation (e.g. a VerletList's rebuild count).
  [[nodiscard]] const Neighbors& neighbors() const noexcept { return neighbors_; }
  [[nodiscard]] FluidParticles& fluid() noexcept { return fluid_; }
  [[nodiscard]] WallParticles& wall() noexcept { return wall_; }
  [[nodiscard]] const CellParameters& parameters() const noexcept { return params_; }
  [[nodiscard]] const DerivedNumerics& numerics() const noexcept { return numerics_; }
  /// The factor on A.10: 1 / square_lattice_gradient_moment of the kernel at h0/dx with
  /// CellParameters::pressure_moment_correction, else 1.
  [[nodiscard]] double pressure_force_scale() const noexcept { return pressure_force_scale_; }
  [[nodiscard]] const CellState& state() const noexcept { return state_; }
  [[nodiscard]] const FreshReference& fresh() const noexcept { return fresh_; }
  [[nodiscard]] bool has_fresh_reference() const noexcept { return !fresh_.segment_lengths.empty(); }
  [[nodiscard]] double time() const noexcept { return time_; }
  [[nodiscard]] std::size_t steps() const noexcept { return steps_; }
  [[nodiscard]] double height() const noexcept { return height_; }
  [[nodiscard]] double smoothing_length() const noexcept { return h_; }
  /// D / D0 of A.12 (D0 the initial hexagon's): h and every LJ length are h0 and r0 times it.
  [[nodiscard]] double length_scale() const noexcept { return length_scale_; }
  [[nodiscard]] double damping() const noexcept { return damping_; }
  [[nodiscard]] double initial_diameter() const noexcept { return initial_diameter_; }
  [[nodiscard]] const Eos& equation_of_state() const noexcept { return eos_; }
  [[nodiscard]] const NeoHookeanWall& wall_law() const noexcept { return wall_law_; }

  /// Imposes a drying state (validated). Recomputes rates.
  void set_state(const CellState& s) {
    s.validate();  // every value by name, value and range (state_fields)
    state_ = s;
    compute_rates();
  }

  /// Sets the mass of every wall particle [kg] and the dashpot gamma that follows from it
  /// (gamma = damping_ratio 2 sqrt(k m_w): gamma follows the wall mass, docs/model.md).
  void set_wall_mass(double mass) {
    detail::require_positive("wall particle mass [kg]", mass);
    wall_.mass = mass;
    damping_ = dissipation_ * LinearDashpot::from_critical_ratio(params_.damping_ratio, numerics_.wall_stiffness, mass);
  }

  /// Scales every velocity-dependent force, the wall dashpots (A.4) and the viscosity (A.11),
  /// by `factor` in [0, 1] (1 = the model). They vanish at rest, so no equilibrium depends on
  /// them (the quasi-static solver can turn them off while it relaxes, FireSettings::
  /// dissipation, and puts them back at the end). Not part of a checkpoint: save at 1.
  void set_dissipation(double factor) {
    detail::require_in_closed("dissipation factor", factor, 0.0, 1.0);
    dissipation_ = factor;
    damping_ = factor * LinearDashpot::from_critical_ratio(params_.damping_ratio, numerics_.wall_stiffness, wall_.mass);
  }
  [[nodiscard]] double dissipation() const noexcept { return dissipation_; }

  /// Multiplies the fluid's viscosity (A.11) by `factor` in [min_fluid_damping,
  /// max_fluid_damping], on top of set_dissipation, and its stable-step limit with it. Like the
  /// dissipation it vanishes at rest (though the continuity density remembers the path it
  /// shaped, docs/solver.md); the quasi-static solver sets it while it relaxes
  /// (FireSettings::fluid_damping) and puts it back at the end. Not part of a checkpoint: save at 1.
  void set_fluid_damping(double factor) {
    detail::require_in_closed("fluid damping factor", factor, min_fluid_damping, max_fluid_damping);
    fluid_damping_ = factor;
  }
  [[nodiscard]] double fluid_damping() const noexcept { return fluid_damping_; }

  /// Gives the fluid particles `factor` in [1, max_fluid_inertia] times their inertia: every
  /// rate evaluation divides their accelerations (and the velocity-dependent share of them) by
  /// it. Their mass, which enters the density (A.14) and every force, is unchanged, so are the
  /// forces and every state at rest; equilibrium_residuals() counts the force, the factor times
  /// m a. The stable-step limits that follow a fluid particle's inertia follow the factor: the
  /// acoustic (c / sqrt(factor)), the viscous (x factor) and the fluid-wall contact (the
  /// lightest particle's mass x factor). FIRE's sums and the kinetic energy (every KE criterion
  /// and gate) keep the particles' masses, so there the fluid counts 1/factor of its inertial
  /// weight. The quasi-static solver sets it while it relaxes (FireSettings::fluid_inertia;
  /// fresh_inflation_settings() keeps it at 1) and puts it back at the end. Not part of a
  /// checkpoint: save at 1.
  void set_fluid_inertia(double factor) {
    detail::require_in_closed("fluid inertia factor", factor, 1.0, max_fluid_inertia);
    fluid_inertia_ = factor;
  }
  [[nodiscard]] double fluid_inertia() const noexcept { return fluid_inertia_; }

  /// Multiplies the wall permeability L_p of A.18 (the state's, both directions and the valve)
  /// by `factor` in [1, max_permeability_factor], and its stable-step limit with it. The mass
  /// transfer stops where its drive does, so no equilibrium depends on the rate, only on the
  /// path to it (the valve lets out what it lets out on the way); the quasi-static solver
  /// raises it while it relaxes (FireSettings::permeability_factor) and puts it back at the
  /// end. Not part of a checkpoint: save at 1.
  void set_permeability_factor(double factor) {
    detail::require_in_closed("permeability factor", factor, 1.0, max_permeability_factor);
    permeability_factor_ = factor;
  }
  [[nodiscard]] double permeability_factor() const noexcept { return permeability_factor_; }

  /// From the next rate evaluation on, keeps the velocity-dependent forces' share of the
  /// accelerations apart as well (FluidParticles and WallParticles::velocity_acceleration:
  /// the viscosity, A.11, and the wall dashpots, A.4; a tissue adds its pectin dashpots), so
  /// that acceleration minus it is the acceleration at rest at the same positions and
  /// densities, without a second rate evaluation. The accelerations themselves are unchanged
  /// but for rounding. Off (the default), the arrays are empty. The quasi-static solver turns
  /// it on while it relaxes with FireSettings::power_at_rest. Not part of a checkpoint.
  void set_split_velocity_forces(bool on) {
    split_velocity_forces_ = on;
    if (!on) {
      fluid_.velocity_acceleration.clear();
      wall_.velocity_acceleration.clear();
      velocity_force_wall_.clear();
    }
  }
  [[nodiscard]] bool split_velocity_forces() const noexcept { return split_velocity_forces_; }

  /// Records the current (relaxed fresh) state as the reference of every later state.
  void set_fresh_reference() {
    const std::size_t nw = wall_.size();
    fresh_.segment_lengths.resize(nw);
    for (std::size_t k = 0; k < nw; ++k)
      fresh_.segment_lengths[k] = (wall_.position[(k + 1) % nw] - wall_.position[k]).norm();
    fresh_.fluid_mass = total_fluid_mass();
    fresh_.wall_particle_mass = wall_.mass;
    fresh_.area = polygon_area();
    fresh_.volume = fresh_.area * height_;
  }

  /// Scales every fluid particle mass by `mass_factor` and moves all particles affinely about
  /// the wall centroid by sqrt(mass_factor), so the fluid keeps its density.
  /// Velocities are zeroed.
  void rescale_fluid_mass(double mass_factor) {
    detail::require_positive("fluid mass factor", mass_factor);
    const Vec2 c = geometry::centroid(std::span<const Vec2>(wall_.position));
    const double s = std::sqrt(mass_factor);
    for (std::size_t i = 0; i < fluid_.size(); ++i) {
      fluid_.mass[i] *= mass_factor;
      fluid_.position[i] = c + s * (fluid_.position[i] - c);
      fluid_.velocity[i].setZero();
    }
    for (std::size_t k = 0; k < wall_.size(); ++k) {
      wall_.position[k] = c + s * (wall_.position[k] - c);
      wall_.velocity[k].setZero();
    }
    previous_height_ = height_;
    compute_rates();
  }

  /// Zeroes every particle velocity (kinetic damping in relax(); positions and rates stay).
  void stop_motion() noexcept {
    for (Vec2& v : fluid_.velocity) v.setZero();
    for (Vec2& v : wall_.velocity) v.setZero();
  }

  /// Moves every particle by `shift` [m] (a rigid translation; rates are not recomputed).
  void translate(const Vec2& shift) {
    for (Vec2& x : fluid_.position) x += shift;
    for (Vec2& x : wall_.position) x += shift;
  }

  // ---- checkpoint (io/checkpoint.hpp) ----------------------------------------------------
  [[nodiscard]] static constexpr const char* checkpoint_kind() noexcept { return "cell"; }
  /// Passes the primary parameters, then every state field, to `ar` (writing or reading).
  template <class Archive>
  void visit_checkpoint(Archive& ar) {
    visit_fields(ar, params_);
    visit_state(ar);
  }
  /// Rebuilds a cell from a reader positioned at its parameters: the constructor derives the
  /// constants exactly as for the saved cell, then the saved state replaces the initial one
  /// (cell/cell_checkpoint.hpp).
  template <class Reader>
  [[nodiscard]] static BasicCell from_checkpoint(Reader& r);

  // ---- diagnostics ---------------------------------------------------------------------
  /// Signed shoelace area of the wall polygon [m^2] (positive: counter-clockwise).
  /// Its own shoelace sum, not geometry's origin-shifted one: the cell's trajectory depends on
  /// these bits (length scale, h, height), and the shifted form moved a 23-cell tissue's
  /// positions by 1.5e-8 m in 500 steps (docs/decisions.md "Wall area").
  [[nodiscard]] double polygon_area() const noexcept {
    double a = 0.0;
    const std::size_t n = wall_.size();
    for (std::size_t k = 0; k < n; ++k) a += cross(wall_.position[k], wall_.position[(k + 1) % n]);
    return 0.5 * a;
  }
  [[nodiscard]] double wall_perimeter() const noexcept {
    return geometry::detail::perimeter_unchecked(std::span<const Vec2>(wall_.position));
  }
  [[nodiscard]] geometry::ShapeMetrics shape() const {
    return geometry::measure(std::span<const Vec2>(wall_.position));
  }
  [[nodiscard]] double total_fluid_mass() const noexcept {
    double m = 0.0;
    for (double mi : fluid_.mass) m += mi;
    return m;
  }
  /// Fluid volume sum(m_i / rho_i) over the cell volume A Z: 1 when the fluid fills the wall,
  /// below 1 when it has pulled away from part of it (voids).
  [[nodiscard]] double fluid_fill() const noexcept {
    double v = 0.0;
    for (std::size_t i = 0; i < fluid_.size(); ++i) v += fluid_.mass[i] / fluid_.density[i];
    return v / (std::abs(polygon_area()) * height_);
  }
  /// Mean gauge pressure of the fluid, P - P_amb [Pa]: the measured turgor.
  [[nodiscard]] double mean_pressure() const noexcept {
    double s = 0.0;
    for (double p : fluid_.pressure) s += p;
    return s / static_cast<double>(fluid_.size()) - params_.ambient_pressure;
  }
  /// Smallest absolute fluid pressure [Pa] (P_amb included): below 0 the fluid is in tension,
  /// where weakly compressible SPH has the tensile instability.
  [[nodiscard]] double min_absolute_pressure() const noexcept {
    double m = INFINITY;
    for (double p : fluid_.pressure) m = std::min(m, p);
    return m;
  }
  /// max |rho/rho0 - 1|.
  [[nodiscard]] double density_error() const noexcept {
    double e = 0.0;
    for (double r : fluid_.density) e = std::max(e, std::abs(r / eos_.reference_density() - 1.0));
    return e;
  }
  /// Kinetic energy of fluid and wall [J].
  [[nodiscard]] double kinetic_energy() const noexcept {
    double e = 0.0;
    for (std::size_t i = 0; i < fluid_.size(); ++i) e += fluid_.mass[i] * fluid_.velocity[i].squaredNorm();
    for (const Vec2& v : wall_.velocity) e += wall_.mass * v.squaredNorm();
    return 0.5 * e;
  }
  /// Total linear momentum [kg m/s].
  [[nodiscard]] Vec2 momentum() const noexcept {
    Vec2 p = Vec2::Zero();
    for (std::size_t i = 0; i < fluid_.size(); ++i) p += fluid_.mass[i] * fluid_.velocity[i];
    for (const Vec2& v : wall_.velocity) p += wall_.mass * v;
    return p;
  }
  /// Total angular momentum about the origin [kg m^2/s].
  [[nodiscard]] double angular_momentum() const noexcept {
    double l = 0.0;
    for (std::size_t i = 0; i < fluid_.size(); ++i)
      l += fluid_.mass[i] * cross(fluid_.position[i], fluid_.velocity[i]);
    for (std::size_t k = 0; k < wall_.size(); ++k)
      l += wall_.mass * cross(wall_.position[k], wall_.velocity[k]);
    return l;
  }
  /// Axial tension of every wall segment [N]: the sum of the bond terms' tensions (A.2 + A.8).
  [[nodiscard]] std::vector<double> segment_tensions() const {
    const std::size_t n = wall_.size();
    const auto bonds = make_terms<typename Policies::bond_terms>(
        term_context(wall_perimeter(), polygon_area()));
    std::vector<double> t(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      const double len = (wall_.position[(k + 1) % n] - wall_.position[k]).norm();
      t[k] = sum_terms<detail::IsAxialBondTerm>(bonds, 0.0, [&](const auto& term) { return term.tension(len, k); });
    }
    return t;
  }
  /// Axial tension of segment k [N] (see segment_tensions).
  [[nodiscard]] double segment_tension(std::size_t k) const { return segment_tensions().at(k); }
  /// Mean wall tension over segments [N].
  [[nodiscard]] double mean_wall_tension() const {
    double t = 0.0;
    for (double tk : segment_tensions()) t += tk;
    return t / static_cast<double>(wall_.size());
  }
  /// Number of fluid particles outside the wall polygon.
  [[nodiscard]] std::size_t escaped_fluid_count() const {
    std::size_t n = 0;
    const std::span<const Vec2> poly(wall_.position);
    for (const Vec2& x : fluid_.position)
      if (!geometry::contains(poly, x)) ++n;
    return n;
  }
  /// Mean extension ratio of the wall segments against the hexagon spacing L0.
  [[nodiscard]] double mean_stretch() const noexcept {
    return wall_perimeter() / (static_cast<double>(wall_.size()) * numerics_.segment_length);
  }

  /// Every stable-step limit at the current state.
  [[nodiscard]] TimeStepLimits time_step_limits() const;

 private:
  /// What the terms read, from the current state (geometry as given; `signed_area` > 0 for a
  /// counter-clockwise wall).
  [[nodiscard]] CellTermContext term_context(double perimeter, double signed_area) const noexcept {
    return CellTermContext{params_,        numerics_,       state_,          fresh_,
                           fluid_,         length_scale_,   damping_,        h_,
                           height_,        1.0 / height_,   perimeter,       std::abs(signed_area),
                           signed_area < 0.0 ? -1.0 : 1.0,  pressure_term_, inverse_density_,
                           dissipation_,   fluid_damping_,  permeability_factor_};
  }

  /// Throws InstabilityError naming the step and the first non-finite particle quantity.
  [[noreturn]] void throw_instability() const;

  template <class Archive>
  void visit_state(Archive& ar);

  CellParameters params_;
  DerivedNumerics numerics_;
  double pressure_force_scale_;  // 1/M with pressure_moment_correction, else 1 (exact: no change)
  Eos eos_;
  NeoHookeanWall wall_law_;
  CellState state_{};
  FreshReference fresh_{};
  FluidParticles fluid_{};
  WallParticles wall_{};
  Neighbors neighbors_{};
  std::vector<Vec2> points_;      // fluid, wall, virtual: the neighbour-search input
  std::vector<Vec2> force_wall_;  // scratch: forces on wall particles [N]
  std::vector<Vec2> velocity_force_wall_;  // scratch: their velocity-dependent share (split)
  std::vector<double> pressure_term_, inverse_density_;  // scratch: P/rho^2, 1/rho per fluid particle
  std::vector<Vec2> stored_fluid_acceleration_, stored_wall_acceleration_;  // PredictorLeapfrog
  std::vector<double> stored_density_rate_, stored_mass_rate_;
  double damping_ = 0.0;
  double dissipation_ = 1.0;
  double fluid_damping_ = 1.0;
  double fluid_inertia_ = 1.0;  // set_fluid_inertia
  double permeability_factor_ = 1.0;
  bool split_velocity_forces_ = false;
  double initial_diameter_ = 0.0;
  double height_ = 0.0;
  double previous_height_ = 0.0;
  double h_ = 0.0;
  double length_scale_ = 1.0;
  double last_dt_ = 0.0;
  double time_ = 0.0;
  std::size_t steps_ = 0;
};


}  // namespace turgor

#include "turgor/cell/cell_checkpoint.hpp"  // IWYU pragma: export
#include "turgor/cell/cell_rates.hpp"       // IWYU pragma: export
