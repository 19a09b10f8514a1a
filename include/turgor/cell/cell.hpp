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
#include "turgor/fluid/smoothing_length.hpp"
#include "turgor/fluid/sph.hpp"
#include "turgor/geometry/polygon.hpp"
#include "turgor/terms/context.hpp"
#include "turgor/wall/dashpot.hpp"
#include "turgor/wall/neo_hookean.hpp"

namespace turgor {

template <CellPolicies Policies = DefaultCellPolicies>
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
    fluid_.pressure.assign(nf, p.turgor);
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

  // ---- state ----------------------------------------------------------------------------
  [[nodiscard]] const FluidParticles& fluid() const noexcept { return fluid_; }
  [[nodiscard]] const WallParticles& wall() const noexcept { return wall_; }
  /// The neighbour search of the latest rate evaluation (e.g. a VerletList's rebuild count).
  [[nodiscard]] const Neighbors& neighbors() const noexcept { return neighbors_; }
  [[nodiscard]] FluidParticles& fluid() noexcept { return fluid_; }
  [[nodiscard]] WallParticles& wall() noexcept { return wall_; }
  [[nodiscard]] const CellParameters& parameters() const noexcept { return params_; }
  [[nodiscard]] const DerivedNumerics& numerics() const noexcept { return numerics_; }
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
    detail::require_in_half_open("X/X0", s.x_over_x0, 0.0, 1.0);
    if (!std::isfinite(s.turgor)) throw ParameterError("turgor P_T [Pa]", s.turgor, "finite");
    if (!(s.osmotic_potential <= 0.0))
      throw ParameterError("osmotic potential Pi [Pa]", s.osmotic_potential, "(-inf, 0]");
    detail::require_non_negative("permeability L_p [m/(Pa s)]", s.permeability);
    detail::require_non_negative("attraction_strength_ratio", s.attraction_strength_ratio);
    if (!(s.attraction_cutoff_ratio > 1.0))
      throw ParameterError("attraction_cutoff_ratio (rc/r0)", s.attraction_cutoff_ratio,
                           "(1, inf)");
    state_ = s;
    compute_rates();
  }

  /// Sets the mass of every wall particle [kg] and the dashpot gamma that follows from it
  /// (gamma = damping_ratio 2 sqrt(k m_w): gamma follows the wall mass, docs/model.md).
  void set_wall_mass(double mass) {
    detail::require_positive("wall particle mass [kg]", mass);
    wall_.mass = mass;
    damping_ = LinearDashpot::from_critical_ratio(params_.damping_ratio, numerics_.wall_stiffness, mass);
  }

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
  /// constants exactly as for the saved cell, then the saved state replaces the initial one.
  template <class Reader>
  [[nodiscard]] static BasicCell from_checkpoint(Reader& r) {
    CellParameters p;
    visit_fields(r, p);
    try {
      p.validate();
    } catch (const ParameterError& e) {
      r.fail(std::string("invalid parameter: ") + e.what());
    }
    BasicCell c(p);
    c.visit_state(r);
    const std::size_t nf = c.fluid_.size(), nw = c.wall_.size();
    const auto bad_size = [&](std::size_t n, std::size_t expected) { return n != expected; };
    if (nf < 3 || bad_size(c.fluid_.velocity.size(), nf) || bad_size(c.fluid_.acceleration.size(), nf) ||
        bad_size(c.fluid_.density.size(), nf) || bad_size(c.fluid_.density_rate.size(), nf) ||
        bad_size(c.fluid_.mass.size(), nf) || bad_size(c.fluid_.mass_rate.size(), nf) ||
        bad_size(c.fluid_.pressure.size(), nf))
      r.fail("fluid arrays of unequal length");
    if (nw != static_cast<std::size_t>(p.wall_particles) || bad_size(c.wall_.velocity.size(), nw) ||
        bad_size(c.wall_.acceleration.size(), nw) || bad_size(c.wall_.virtual_position.size(), nw) ||
        (!c.fresh_.segment_lengths.empty() && bad_size(c.fresh_.segment_lengths.size(), nw)))
      r.fail("wall arrays do not match wall_particles = " + std::to_string(p.wall_particles));
    c.points_.resize(nf + 2 * nw);
    return c;
  }

  // ---- diagnostics ---------------------------------------------------------------------
  /// Signed shoelace area of the wall polygon [m^2] (positive: counter-clockwise).
  [[nodiscard]] double polygon_area() const noexcept {
    double a = 0.0;
    const std::size_t n = wall_.size();
    for (std::size_t k = 0; k < n; ++k) a += cross(wall_.position[k], wall_.position[(k + 1) % n]);
    return 0.5 * a;
  }
  [[nodiscard]] double wall_perimeter() const noexcept {
    double p = 0.0;
    const std::size_t n = wall_.size();
    for (std::size_t k = 0; k < n; ++k) p += (wall_.position[(k + 1) % n] - wall_.position[k]).norm();
    return p;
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
  /// Mean fluid pressure [Pa]: the measured turgor.
  [[nodiscard]] double mean_pressure() const noexcept {
    double s = 0.0;
    for (double p : fluid_.pressure) s += p;
    return s / static_cast<double>(fluid_.size());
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
        term_context(wall_perimeter(), std::abs(polygon_area())));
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
  /// What the terms read, from the current state (geometry as given).
  [[nodiscard]] CellTermContext term_context(double perimeter, double area) const noexcept {
    return CellTermContext{params_, numerics_, state_, fresh_, fluid_, length_scale_, damping_, h_, height_,
                           1.0 / height_, perimeter, area, pressure_term_, inverse_density_};
  }

  /// Throws InstabilityError naming the step and the first non-finite particle quantity.
  [[noreturn]] void throw_instability() const {
    std::ostringstream msg;
    msg.precision(6);
    msg << "turgor: cell state became non-finite at step " << steps_ << " (t = " << time_
        << " s): ";
    const auto bad = [](const Vec2& v) { return !std::isfinite(v.x()) || !std::isfinite(v.y()); };
    for (std::size_t k = 0; k < wall_.size(); ++k) {
      if (bad(wall_.position[k])) {
        msg << "wall particle " << k << " position = (" << wall_.position[k].x() << ", "
            << wall_.position[k].y() << ")";
        throw InstabilityError(msg.str());
      }
    }
    for (std::size_t i = 0; i < fluid_.size(); ++i) {
      if (bad(fluid_.position[i]) || !std::isfinite(fluid_.density[i])) {
        msg << "fluid particle " << i << " position = (" << fluid_.position[i].x() << ", "
            << fluid_.position[i].y() << "), density = " << fluid_.density[i];
        throw InstabilityError(msg.str());
      }
    }
    msg << "the wall polygon area is " << polygon_area() << " m^2 (the wall folded onto itself)";
    throw InstabilityError(msg.str());
  }

  template <class Archive>
  void visit_state(Archive& ar) {
    ar("state.x_over_x0", state_.x_over_x0);
    ar("state.turgor", state_.turgor);
    ar("state.osmotic_potential", state_.osmotic_potential);
    ar("state.permeability", state_.permeability);
    ar("state.attraction_strength_ratio", state_.attraction_strength_ratio);
    ar("state.attraction_cutoff_ratio", state_.attraction_cutoff_ratio);
    ar("fresh.segment_lengths", fresh_.segment_lengths);
    ar("fresh.fluid_mass", fresh_.fluid_mass);
    ar("fresh.wall_particle_mass", fresh_.wall_particle_mass);
    ar("fresh.area", fresh_.area);
    ar("fresh.volume", fresh_.volume);
    ar("fluid.position", fluid_.position);
    ar("fluid.velocity", fluid_.velocity);
    ar("fluid.acceleration", fluid_.acceleration);
    ar("fluid.density", fluid_.density);
    ar("fluid.density_rate", fluid_.density_rate);
    ar("fluid.mass", fluid_.mass);
    ar("fluid.mass_rate", fluid_.mass_rate);
    ar("fluid.pressure", fluid_.pressure);
    ar("wall.position", wall_.position);
    ar("wall.velocity", wall_.velocity);
    ar("wall.acceleration", wall_.acceleration);
    ar("wall.virtual_position", wall_.virtual_position);
    ar("wall.mass", wall_.mass);
    ar("damping", damping_);
    ar("initial_diameter", initial_diameter_);
    ar("height", height_);
    ar("previous_height", previous_height_);
    ar("smoothing_length", h_);
    ar("length_scale", length_scale_);
    ar("last_dt", last_dt_);
    ar("time", time_);
    ar("steps", steps_);
  }

  CellParameters params_;
  DerivedNumerics numerics_;
  Eos eos_;
  NeoHookeanWall wall_law_;
  CellState state_{};
  FreshReference fresh_{};
  FluidParticles fluid_{};
  WallParticles wall_{};
  Neighbors neighbors_{};
  std::vector<Vec2> points_;      // fluid, wall, virtual: the neighbour-search input
  std::vector<Vec2> force_wall_;  // scratch: forces on wall particles [N]
  std::vector<double> pressure_term_, inverse_density_;  // scratch: P/rho^2, 1/rho per fluid particle
  std::vector<Vec2> stored_fluid_acceleration_, stored_wall_acceleration_;  // PredictorLeapfrog
  std::vector<double> stored_density_rate_, stored_mass_rate_;
  double damping_ = 0.0;
  double initial_diameter_ = 0.0;
  double height_ = 0.0;
  double previous_height_ = 0.0;
  double h_ = 0.0;
  double length_scale_ = 1.0;
  double last_dt_ = 0.0;
  double time_ = 0.0;
  std::size_t steps_ = 0;
};

template <CellPolicies Policies>
void BasicCell<Policies>::compute_rates() {
  const std::size_t nf = fluid_.size();
  const std::size_t nw = wall_.size();

  // Geometry of the wall: area, diameter, smoothing length (A.12), height (A.17), dZ/dt (A.16).
  const double area = polygon_area();
  const double perimeter = wall_perimeter();
  const double diameter = std::sqrt(4.0 * std::abs(area) / pi);
  if (!std::isfinite(diameter) || !(diameter > 0.0)) throw_instability();
  length_scale_ = turgor::length_scale(diameter, initial_diameter_);
  h_ = length_scale_ * numerics_.smoothing_length;  // A.12
  const double lambda_mean = perimeter / (static_cast<double>(nw) * numerics_.segment_length);
  height_ = typename Policies::height_law{}.height(lambda_mean, params_.height);
  const double z = height_;
  const double z_rate = height_rate(height_, previous_height_, last_dt_);
  previous_height_ = height_;

  // Particle pass: pressures (A.13) and the per-particle factors of the pair terms.
  if (pressure_term_.size() != nf) {
    pressure_term_.resize(nf);
    inverse_density_.resize(nf);
  }
  for (std::size_t i = 0; i < nf; ++i) {
    fluid_.pressure[i] = eos_.pressure(fluid_.density[i], state_.turgor);
    pressure_term_[i] = sph::pressure_term(fluid_.pressure[i], fluid_.density[i]);
    inverse_density_[i] = 1.0 / fluid_.density[i];
    fluid_.acceleration[i].setZero();
    fluid_.density_rate[i] = 0.0;  // accumulates d rho*/dt first
  }
  for (std::size_t k = 0; k < nw; ++k) {
    wall_.virtual_position[k] = 0.5 * (wall_.position[k] + wall_.position[(k + 1) % nw]);
    force_wall_[k].setZero();
  }

  // The terms of this evaluation, and one search over fluid, wall and virtual particles.
  const CellTermContext ctx = term_context(perimeter, std::abs(area));
  const auto fluid_pair = make_terms<typename Policies::fluid_pair_terms>(ctx);
  const auto fluid_wall = make_terms<typename Policies::fluid_wall_terms>(ctx);
  const auto wall_pair = make_terms<typename Policies::wall_pair_terms>(ctx);
  std::copy(fluid_.position.begin(), fluid_.position.end(), points_.begin());
  std::copy(wall_.position.begin(), wall_.position.end(), points_.begin() + static_cast<std::ptrdiff_t>(nf));
  std::copy(wall_.virtual_position.begin(), wall_.virtual_position.end(),
            points_.begin() + static_cast<std::ptrdiff_t>(nf + nw));
  const double cutoff =
      std::max({Kernel::support_radius * h_, detail::largest_range(fluid_wall), detail::largest_range(wall_pair)});
  const std::span<const Vec2> points(points_);
  neighbors_.build(points, cutoff);
  detail::cell_pair_pass<Kernel>(neighbors_, points, static_cast<int>(nf), static_cast<int>(nw), h_,
                                 fluid_.mass.data(), fluid_.velocity.data(), fluid_pair, fluid_wall, wall_pair,
                                 {fluid_.acceleration.data(), fluid_.density_rate.data(), force_wall_});

  // Bonded wall terms (A.2, A.8, A.4) and vertex terms (A.7); A.1 sums them per wall particle.
  const std::span<const Vec2> wx(wall_.position);
  detail::wall_bond_pass(wx, std::span<const Vec2>(wall_.velocity),
                         make_terms<typename Policies::bond_terms>(ctx), force_wall_);
  detail::wall_vertex_pass(wx, make_terms<typename Policies::vertex_terms>(ctx), force_wall_);
  for (std::size_t k = 0; k < nw; ++k) wall_.acceleration[k] = force_wall_[k] / wall_.mass;

  // Per-particle rates: mass transfer (A.18) and the density rate (A.14).
  const auto particle = make_terms<typename Policies::particle_terms>(ctx);
  for (std::size_t i = 0; i < nf; ++i) {
    double dm = 0.0;
    if constexpr (transfers_mass) {
      dm = sum_terms<AnyTerm>(particle, 0.0, [&](const auto& t) { return t.mass_rate(i); });
      fluid_.mass_rate[i] = dm;
    }
    fluid_.density_rate[i] =
        sph::density_rate(fluid_.density[i], fluid_.mass[i], z, fluid_.density_rate[i], z_rate, dm);
  }
}

template <CellPolicies Policies>
TimeStepLimits BasicCell<Policies>::time_step_limits() const {
  TimeStepLimits t;
  double rho_max = 0.0, v2_max = 0.0, m_f_min = INFINITY, a2_max = 0.0;
  for (std::size_t i = 0; i < fluid_.size(); ++i) {
    rho_max = std::max(rho_max, fluid_.density[i]);
    v2_max = std::max(v2_max, fluid_.velocity[i].squaredNorm());
    m_f_min = std::min(m_f_min, fluid_.mass[i]);
    a2_max = std::max(a2_max, fluid_.acceleration[i].squaredNorm());
  }
  if (a2_max > 0.0) t.force = TimeStepLimits::force_factor * std::sqrt(h_ / std::sqrt(a2_max));
  const double c = eos_.sound_speed(std::max(rho_max, eos_.reference_density()));
  t.acoustic = TimeStepLimits::cfl * h_ / (c + std::sqrt(v2_max));
  if (params_.viscosity > 0.0)
    t.viscous = TimeStepLimits::viscous_factor * h_ * h_ * eos_.reference_density() / params_.viscosity;
  double k_max = 0.0, len_min = INFINITY;
  const std::size_t nw = wall_.size();
  for (std::size_t k = 0; k < nw; ++k) {
    const double len = (wall_.position[(k + 1) % nw] - wall_.position[k]).norm();
    len_min = std::min(len_min, len);
    k_max = std::max(k_max, wall_law_.stiffness(len / numerics_.segment_length, numerics_.segment_length));
  }
  if constexpr (has_term<typename Policies::bond_terms, WallContraction>) {
    if (has_fresh_reference()) k_max += numerics_.contraction_stiffness;
  }
  if constexpr (has_term<typename Policies::vertex_terms, WallBending>)
    k_max += 8.0 * numerics_.bending_stiffness / (len_min * len_min);
  t.wall_spring = TimeStepLimits::spring_factor * std::sqrt(wall_.mass / k_max);
  if (damping_ > 0.0) t.dashpot = wall_.mass / (4.0 * damping_);
  const LennardJonesRepulsion contact(numerics_.contact_strength,
                                      length_scale_ * numerics_.fluid_wall_length);
  double k_contact = contact.stiffness(0.9);
  k_contact *= std::max(1.0, state_.attraction_strength_ratio);
  t.contact = TimeStepLimits::spring_factor * std::sqrt(std::min(m_f_min, wall_.mass) / k_contact);
  if constexpr (has_term<typename Policies::particle_terms, Osmosis>) {
    if (state_.permeability > 0.0 && !fluid_.position.empty()) {
      const double area = std::abs(polygon_area());
      const double surface = cylinder_surface_area(wall_perimeter(), height_, area);
      const double rho = std::max(rho_max, eos_.reference_density());
      const double lambda = surface * state_.permeability * rho * rho * c * c /
                            (static_cast<double>(fluid_.size()) * m_f_min);
      if (lambda > 0.0) t.osmosis = 1.0 / lambda;
    }
  }
  return t;
}

/// The paper's cell.
using Cell = BasicCell<DefaultCellPolicies>;

}  // namespace turgor
