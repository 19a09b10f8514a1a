#pragma once
/// \file
/// A weakly compressible SPH box: the scene every SPH code can run, so that turgor's cost per
/// particle-step can be set beside other codes' (bench/fluid_block.cpp). A benchmark fixture,
/// not part of the library: a fluid made of the cell's own terms (turgor/terms/) evaluated by
/// the library's loop layer (turgor/detail/), in either of its two pair loops.
///
/// N = side^2 fluid particles start on a square lattice of spacing dx filling [0, L]^2,
/// L = side dx (particle (i, j) at ((i + 1/2) dx, (j + 1/2) dx)), each displaced by a uniform
/// random amount in [-a, a] dx per axis and given a uniform random velocity in [-u, u] c0 per
/// axis (c0 the reference sound speed; fixed seed, so every run is the same scene). A fixed
/// ring of wall particles at spacing dx/2 lies on the box boundary and repels fluid with the
/// cell's fluid-wall law (A.6, LJ 8-4, r0 = 0.5 dx, f0 = P_w dx Z r0): the outermost lattice
/// row sits exactly r0 from the wall, so the unperturbed block feels no wall force.
///
/// Rates are the cell's (turgor/terms/pressure_gradient.hpp, viscosity.hpp, continuity.hpp) with the quartic kernel and the Tait EOS
/// (P = P_b + K((rho/rho0)^7 - 1), P_b the background pressure, default 0):
///   a_i        = sum_j m_j [ s_ij grad_i W_ij + v_ij (mu_i + mu_j)/(rho_i rho_j) (1/Z)(1/r) dW/dr ]
///                + sum_walls f(r) x_iw / m_i
///   d rho_i/dt = (1/Z) sum_j m_j v_ij . grad_i W_ij
/// with Z the height factor of the cell (default 1 m: plain 2-D SPH, m = rho0 dx^2 Z) and the
/// smoothing length h = 1.3 dx (about 20 neighbours). The wall particles never move; the
/// step is the kick-drift-kick Leapfrog of turgor/integrators/leapfrog.hpp at time_step(),
/// a quarter of the cell's stable-step rule (see time_step_fraction).
///
/// Threads. With OpenMP, compute_rates() runs in parallel over fluid particles in the
/// `gather` loop: each particle sums over its own neighbours (a GatherVerletList row, in
/// ascending index), and nothing is scattered, so the state is bitwise the same for any thread
/// count. That evaluates every pair twice; the serial `pairs` loop evaluates each pair once
/// and applies it to both particles (as BasicCell does, through a VerletList), in another
/// summation order, so its state differs from the gather loop's in the last bits. Both lists
/// are reused between steps while valid (turgor/neighbors/verlet_list.hpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <span>
#include <tuple>
#include <vector>

#include "turgor/cell/time_step.hpp"
#include "turgor/detail/cell_pair_loop.hpp"
#include "turgor/detail/gather_pair_loop.hpp"
#include "turgor/terms/continuity.hpp"
#include "turgor/terms/pressure_gradient.hpp"
#include "turgor/terms/viscosity.hpp"
#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"
#include "turgor/fluid/sph.hpp"
#include "turgor/fluid/tait.hpp"
#include "turgor/integrators/leapfrog.hpp"
#include "turgor/kernels/quartic.hpp"
#include "turgor/neighbors/verlet_list.hpp"
#include "turgor/wall/lennard_jones.hpp"

namespace turgor {

/// How compute_rates() visits the particle pairs (see the file comment).
enum class FluidBlockLoop {
  gather,  ///< per particle over its neighbours; parallel under OpenMP, thread-count independent
  pairs,   ///< each pair once, applied to both particles; serial
};

/// Parameters of the SPH box. Defaults: the apple cell's fluid (rho0, K, mu) at the paper
/// resolution's spacing (dx = 4.76 um), Z = 1 m.
struct FluidBlockParameters {
  int side = 64;                     ///< fluid particles per side; N = side^2
  double spacing = 4.76e-6;          ///< dx [m]
  double smoothing_ratio = 1.3;      ///< h / dx (about 20 neighbours with the quartic kernel)
  double density = 1000.0;           ///< rho0 [kg/m^3]
  double compression_modulus = 3.0e6;///< K [Pa]
  double background_pressure = 0.0;  ///< P_b [Pa]
  double viscosity = 0.05;           ///< mu [Pa s]
  double height = 1.0;               ///< Z [m], the 1/Z factor of turgor/fluid/sph.hpp
  double position_perturbation = 0.05;  ///< a: displacement per axis up to a dx
  double velocity_perturbation = 1e-3;  ///< u: velocity per axis up to u c0
  double wall_pressure = 2.0e5;      ///< P_w [Pa]: LJ strength f0 = P_w dx Z r0 (the cell's rule)
  double wall_contact_ratio = 0.5;   ///< r0 / dx of the wall repulsion
  unsigned seed = 12345;             ///< of the perturbation
  FluidBlockLoop loop = FluidBlockLoop::gather;

  void validate() const {
    if (side < 2) throw ParameterError("fluid block side", static_cast<double>(side), "[2, inf)");
    detail::require_positive("fluid block spacing dx [m]", spacing);
    detail::require_positive("smoothing_ratio (h/dx)", smoothing_ratio);
    detail::require_positive("fluid density rho0 [kg/m^3]", density);
    detail::require_positive("fluid compression modulus K [Pa]", compression_modulus);
    if (!std::isfinite(background_pressure))
      throw ParameterError("background pressure P_b [Pa]", background_pressure, "finite");
    detail::require_non_negative("viscosity mu [Pa s]", viscosity);
    detail::require_positive("height Z [m]", height);
    detail::require_in_closed("position_perturbation (a)", position_perturbation, 0.0, 0.45);
    detail::require_non_negative("velocity_perturbation (u)", velocity_perturbation);
    detail::require_positive("wall_pressure P_w [Pa]", wall_pressure);
    detail::require_positive("wall_contact_ratio (r0/dx)", wall_contact_ratio);
  }
};

/// The SPH box; a KickDriftSystem (one step: step(dt)).
class FluidBlock {
 public:
  explicit FluidBlock(const FluidBlockParameters& p)
      : p_(validated(p)), eos_(p.density, p.compression_modulus),
        h_(p.smoothing_ratio * p.spacing),
        r0_(p.wall_contact_ratio * p.spacing),
        mass_(p.density * p.spacing * p.spacing * p.height),
        wall_law_(p.wall_pressure * p.spacing * p.height * r0_, r0_) {
    const auto side = static_cast<std::size_t>(p.side);
    const double dx = p.spacing;
    const double length = static_cast<double>(p.side) * dx;
    const double c0 = eos_.sound_speed(p.density);
    std::mt19937_64 rng(p.seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    position_.reserve(side * side);
    velocity_.reserve(side * side);
    for (std::size_t j = 0; j < side; ++j) {
      for (std::size_t i = 0; i < side; ++i) {
        const double dxp = unit(rng), dyp = unit(rng), du = unit(rng), dv = unit(rng);
        position_.emplace_back((static_cast<double>(i) + 0.5 + p.position_perturbation * dxp) * dx,
                               (static_cast<double>(j) + 0.5 + p.position_perturbation * dyp) * dx);
        velocity_.emplace_back(p.velocity_perturbation * c0 * du, p.velocity_perturbation * c0 * dv);
      }
    }
    const std::size_t nf = position_.size();
    acceleration_.assign(nf, Vec2::Zero());
    density_.assign(nf, p.density);
    density_rate_.assign(nf, 0.0);
    pressure_.assign(nf, p.background_pressure);
    pressure_term_.assign(nf, 0.0);
    inverse_density_.assign(nf, 1.0 / p.density);
    // Wall ring: 2 side particles per edge at spacing dx/2, starting at each corner.
    points_ = position_;
    const std::size_t per_edge = 2 * side;
    const double s = 0.5 * dx;
    for (std::size_t k = 0; k < per_edge; ++k) points_.emplace_back(static_cast<double>(k) * s, 0.0);
    for (std::size_t k = 0; k < per_edge; ++k) points_.emplace_back(length, static_cast<double>(k) * s);
    for (std::size_t k = 0; k < per_edge; ++k) points_.emplace_back(length - static_cast<double>(k) * s, length);
    for (std::size_t k = 0; k < per_edge; ++k) points_.emplace_back(0.0, length - static_cast<double>(k) * s);
    compute_rates();
  }

  // ---- KickDriftSystem -------------------------------------------------------------
  void kick(double dt) {
    const auto n = static_cast<std::ptrdiff_t>(position_.size());
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) if (p_.loop == FluidBlockLoop::gather)
#endif
    for (std::ptrdiff_t s = 0; s < n; ++s) {
      const auto i = static_cast<std::size_t>(s);
      velocity_[i] += dt * acceleration_[i];
      density_[i] += dt * density_rate_[i];
    }
  }
  void drift(double dt) {
    const auto n = static_cast<std::ptrdiff_t>(position_.size());
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) if (p_.loop == FluidBlockLoop::gather)
#endif
    for (std::ptrdiff_t s = 0; s < n; ++s) {
      const auto i = static_cast<std::size_t>(s);
      position_[i] += dt * velocity_[i];
    }
    time_ += dt;
  }
  void compute_rates();
  void step(double dt) {
    Leapfrog{}.step(*this, dt);
    ++steps_;
  }

  // ---- state -----------------------------------------------------------------------
  [[nodiscard]] const FluidBlockParameters& parameters() const noexcept { return p_; }
  [[nodiscard]] std::size_t size() const noexcept { return position_.size(); }  ///< fluid particles
  [[nodiscard]] std::size_t wall_size() const noexcept { return points_.size() - position_.size(); }
  [[nodiscard]] const std::vector<Vec2>& position() const noexcept { return position_; }
  [[nodiscard]] const std::vector<Vec2>& velocity() const noexcept { return velocity_; }
  [[nodiscard]] const std::vector<double>& density() const noexcept { return density_; }
  [[nodiscard]] std::span<const Vec2> wall_position() const noexcept {
    return std::span<const Vec2>(points_).subspan(position_.size());
  }
  [[nodiscard]] double smoothing_length() const noexcept { return h_; }
  [[nodiscard]] double particle_mass() const noexcept { return mass_; }
  [[nodiscard]] double time() const noexcept { return time_; }
  [[nodiscard]] std::size_t steps() const noexcept { return steps_; }
  /// The neighbour lists of the two loops (only the one of parameters().loop is used).
  [[nodiscard]] const GatherVerletList& gather_neighbors() const noexcept { return gather_; }
  [[nodiscard]] const VerletList& pair_neighbors() const noexcept { return pairs_; }

  /// Heap bytes held by the particle arrays (capacities; the cell list's buffers excluded).
  [[nodiscard]] std::size_t array_bytes() const noexcept {
    return sizeof(Vec2) * (position_.capacity() + velocity_.capacity() + acceleration_.capacity() +
                           points_.capacity()) +
           sizeof(double) * (density_.capacity() + density_rate_.capacity() + pressure_.capacity() +
                             pressure_term_.capacity() + inverse_density_.capacity());
  }
  [[nodiscard]] Vec2 momentum() const noexcept {
    Vec2 m = Vec2::Zero();
    for (const Vec2& v : velocity_) m += mass_ * v;
    return m;
  }
  [[nodiscard]] double kinetic_energy() const noexcept {
    double e = 0.0;
    for (const Vec2& v : velocity_) e += 0.5 * mass_ * v.squaredNorm();
    return e;
  }
  /// max |rho / rho0 - 1| over fluid particles.
  [[nodiscard]] double max_density_error() const noexcept {
    double e = 0.0;
    for (double r : density_) e = std::max(e, std::abs(r / p_.density - 1.0));
    return e;
  }

  /// Fraction of the cell's stable-step rule that time_step() takes. Measured on 16^2
  /// particles (a = 0.05, u = 1e-3): at the full rule the block blows up within 300 steps, at
  /// 1/2 its kinetic energy grows 400-fold in 1,600 steps, at 1/4 it decays. The reason is the
  /// leapfrog, not the rule: for the density and the velocity it is forward Euler, which grows
  /// at any step until the viscosity damps it (turgor/integrators/leapfrog.hpp). The cost of a
  /// step does not depend on dt.
  static constexpr double time_step_fraction = 0.25;

  /// The cell's stable-step rule (cell/time_step.hpp): acoustic, viscous and contact limits.
  [[nodiscard]] double stable_time_step() const noexcept {
    double rho_max = p_.density, v2 = 0.0;
    for (std::size_t i = 0; i < size(); ++i) {
      rho_max = std::max(rho_max, density_[i]);
      v2 = std::max(v2, velocity_[i].squaredNorm());
    }
    double dt = TimeStepLimits::cfl * h_ / (eos_.sound_speed(rho_max) + std::sqrt(v2));
    if (p_.viscosity > 0.0)
      dt = std::min(dt, TimeStepLimits::viscous_factor * h_ * h_ * p_.density / p_.viscosity);
    dt = std::min(dt, TimeStepLimits::spring_factor * std::sqrt(mass_ / wall_law_.stiffness(0.9)));
    return dt;
  }
  /// The step the block is run at: time_step_fraction x stable_time_step().
  [[nodiscard]] double time_step() const noexcept { return time_step_fraction * stable_time_step(); }

 private:
  [[nodiscard]] static const FluidBlockParameters& validated(const FluidBlockParameters& p) {
    p.validate();
    return p;
  }

  FluidBlockParameters p_;
  TaitEquationOfState eos_;
  double h_;
  double r0_;
  double mass_;
  LennardJonesRepulsion wall_law_;
  std::vector<Vec2> position_, velocity_, acceleration_;
  std::vector<double> density_, density_rate_, pressure_;
  std::vector<double> pressure_term_, inverse_density_;  // P/rho^2 and 1/rho, per step (sph.hpp)
  std::vector<Vec2> points_;  // fluid positions (copied each step), then the fixed wall ring
  GatherVerletList gather_;
  VerletList pairs_;
  std::vector<double> mass_array_;  // the pairs loop's per-particle masses (all m)
  std::vector<Vec2> wall_force_;    // the pairs loop's wall reactions (unused: the ring is fixed)
  double time_ = 0.0;
  std::size_t steps_ = 0;
};

inline void FluidBlock::compute_rates() {
  const std::size_t nf = position_.size();
  const auto n = static_cast<std::ptrdiff_t>(nf);
  const bool parallel = p_.loop == FluidBlockLoop::gather;
  (void)parallel;
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) if (parallel)
#endif
  for (std::ptrdiff_t s = 0; s < n; ++s) {
    const auto i = static_cast<std::size_t>(s);
    pressure_[i] = eos_.pressure(density_[i], p_.background_pressure);
    pressure_term_[i] = sph::pressure_term(pressure_[i], density_[i]);
    inverse_density_[i] = 1.0 / density_[i];
    points_[i] = position_[i];
  }
  const double support = QuarticKernel::support_radius * h_;
  const std::span<const Vec2> pts(points_);
  const double cutoff = std::max(support, r0_);

  // The cell's own terms (A.10, A.11, A.15; A.19 for the wall), built from this block's state.
  const double z = p_.height;
  const double inv_z = 1.0 / z;
  const std::tuple<PressureGradient, Viscosity, Continuity> fluid_pair{
      PressureGradient{pressure_term_.data(), inv_z},
      Viscosity{inverse_density_.data(), 2.0 * p_.viscosity * inv_z, p_.viscosity > 0.0}, Continuity{}};
  const std::tuple<LennardJonesRepulsion> fluid_wall{wall_law_};
  const double m = mass_;
  const double* rho = density_.data();

  if (p_.loop == FluidBlockLoop::gather) {
    gather_.build(pts, nf, cutoff);
    Vec2* acc_out = acceleration_.data();
    double* drho_out = density_rate_.data();
    detail::gather_pair_pass<QuarticKernel>(gather_, pts, nf, h_, m, velocity_.data(), fluid_pair, fluid_wall,
                                            [&](std::size_t i, const Vec2& a, double d) {
                                              acc_out[i] = a;
                                              drho_out[i] = sph::density_rate(rho[i], m, z, d, 0.0, 0.0);
                                            });
    return;
  }

  pairs_.build(pts, cutoff);
  for (std::size_t i = 0; i < nf; ++i) {
    acceleration_[i].setZero();
    density_rate_[i] = 0.0;
  }
  mass_array_.assign(nf, m);
  wall_force_.assign(points_.size() - nf, Vec2::Zero());  // the ring is fixed: reactions unused
  detail::cell_pair_pass<QuarticKernel>(pairs_, pts, static_cast<int>(nf), static_cast<int>(points_.size() - nf), h_,
                                        mass_array_.data(), velocity_.data(), fluid_pair, fluid_wall, std::tuple<>{},
                                        {acceleration_.data(), density_rate_.data(), wall_force_});
  for (std::size_t i = 0; i < nf; ++i)
    density_rate_[i] = sph::density_rate(rho[i], m, z, density_rate_[i], 0.0, 0.0);
}

}  // namespace turgor
