#pragma once
/// \file
/// The stable time step of an explicit cell step, from every stiff term.
///
///   acoustic     C_cfl h / (c_max + |v|_max)          C_cfl = 0.25
///   viscous      0.125 h^2 rho0 / mu
///   wall spring  0.3 sqrt(m_w / (k_axial + k_wc + 8 k_b / L^2))   stiffest segment
///   dashpot      m_w / (4 gamma)    (the explicit limit of a chain with dashpots on both
///                                    sides of a particle is m_w/(2 gamma); the trial cell
///                                    needed the extra factor 1/2: docs/model.md §7)
///   contact      0.3 sqrt(m / k_LJ)  k_LJ the LJ stiffness at 0.9 r0, m the lighter particle
///   force        0.25 sqrt(h / |a|_max) over the fluid particles (Monaghan's force condition):
///                from rest a particle moves at most h/32 in one step. It matters where a
///                fluid particle starts deep inside the wall's LJ range: the lattice rule
///                keeps fluid 0.2 dx from the hexagon's edges while r0 = 0.5 dx, and at 192
///                wall particles the closest sits at 0.21 dx, where the contact force is 11x
///                the 96-particle start's and the first steps at the other limits blew up.
///   osmosis      1 / lambda, lambda = A_c L_p rho_max^2 c^2 / (n_f m_min): the rate at which
///                A.18 pulls a particle's pressure toward -Pi. Linearised, dm_i/dt =
///                -(A_c L_p rho_i / n_f)(P_i + Pi) adds (rho_i / m_i) dm_i/dt to d rho_i/dt
///                (A.14) and dP = c^2 d rho, so a pressure error decays as exp(-lambda t); the
///                explicit update of it is stable for lambda dt < 2, and the limit keeps
///                lambda dt <= 1 (no overshoot). With K = 60 MPa it is 5x the stable step
///                in the fresh apple cell at 96 wall particles, 2.4x at 48, and at 24 it
///                ties with the acoustic limit (docs/decisions.md, "Stable dt").
///
/// With a heavier fluid while relaxing (BasicCell::set_fluid_inertia, factor F): c is c / sqrt(F)
/// in the acoustic limit, the viscous limit is F times longer, and a fluid particle's m in the
/// contact limit is F m; the force limit follows the accelerations, which are a / F.
///
/// All limits are reported so a user sees which term sets dt.
#include <algorithm>
#include <limits>
#include <string_view>

namespace turgor {

/// Largest factor on the fluid's viscosity while the quasi-static solver relaxes
/// (FireSettings::fluid_damping, BasicCell::set_fluid_damping); the viscous limit follows it.
inline constexpr double max_fluid_damping = 1000.0;
/// Smallest such factor. Below 1 the viscosity is lowered while relaxing, which speeds the
/// fluid's creeping flow to rest; with the predictor leapfrog 0.1 is the measured choice, and
/// at 0.01 the one state tried settled more slowly than at 0.1 (139,950 steps against 59,000;
/// the cause was not looked into: docs/solver.md, "The residual at rest, and the fluid's creep").
inline constexpr double min_fluid_damping = 0.01;

/// Largest factor on the fluid particles' inertia while the quasi-static solver relaxes
/// (FireSettings::fluid_inertia, BasicCell::set_fluid_inertia); the acoustic, viscous and
/// contact limits follow it. The density diffusion (delta-SPH) acts on the density, not on the
/// motion, so its own explicit limit, about 0.125 h / (delta c0) (1.25 h / c0 at delta = 0.1)
/// and not among the step's limits, does not grow with the factor: the acoustic limit,
/// 0.25 sqrt(factor) h / c at rest, would pass it near a factor of 25. The study was run at 3,
/// a rate test at 4 (docs/solver.md).
inline constexpr double max_fluid_inertia = 10.0;

/// Largest factor on the wall permeability L_p (A.18) while the quasi-static solver relaxes
/// (FireSettings::permeability_factor, BasicCell::set_permeability_factor); the osmosis limit
/// follows it.
inline constexpr double max_permeability_factor = 1000.0;

/// Whether `f` is a valid FireSettings::permeability_factor: 0 (automatic) or [1,
/// max_permeability_factor]. One rule for the settings and the scene.
[[nodiscard]] constexpr bool is_valid_permeability_factor(double f) noexcept {
  return f == 0.0 || (f >= 1.0 && f <= max_permeability_factor);
}
/// That rule as the error messages of the settings, the scene and the programs state it.
inline constexpr std::string_view permeability_factor_rule = "0 (automatic) or [1, 1000]";
static_assert(max_permeability_factor == 1000.0, "permeability_factor_rule states the bound");

struct TimeStepLimits {
  static constexpr double cfl = 0.25;
  static constexpr double spring_factor = 0.3;
  static constexpr double viscous_factor = 0.125;

  double acoustic = std::numeric_limits<double>::infinity();     ///< [s]
  double viscous = std::numeric_limits<double>::infinity();      ///< [s]
  double wall_spring = std::numeric_limits<double>::infinity();  ///< [s]
  double dashpot = std::numeric_limits<double>::infinity();      ///< [s]
  double contact = std::numeric_limits<double>::infinity();      ///< [s]
  double osmosis = std::numeric_limits<double>::infinity();      ///< [s]
  double force = std::numeric_limits<double>::infinity();        ///< [s]
  static constexpr double force_factor = 0.25;

  /// Each limit becomes the smaller of its own and `o`'s (a tissue's limits over its cells).
  void take_smaller(const TimeStepLimits& o) noexcept {
    acoustic = std::min(acoustic, o.acoustic);
    viscous = std::min(viscous, o.viscous);
    wall_spring = std::min(wall_spring, o.wall_spring);
    dashpot = std::min(dashpot, o.dashpot);
    contact = std::min(contact, o.contact);
    osmosis = std::min(osmosis, o.osmosis);
    force = std::min(force, o.force);
  }

  /// The smallest limit [s].
  [[nodiscard]] double stable() const noexcept { return stable_with_damping_scaled(1.0); }
  /// The stable step of PredictorLeapfrog: the limits of the damping and decay terms
  /// (viscous, dashpot, osmosis) halved. The predictor's rates at the end of a step are
  /// those of the predicted values, which the next step kicks with; for a first-order field
  /// that decays at rate lambda this is stable for lambda dt < 1, half the leapfrog's 2, and
  /// the osmosis and dashpot limits sit at lambda dt = 1 (tests/integrators/leapfrog.cpp).
  [[nodiscard]] double stable_for_predictor() const noexcept { return stable_with_damping_scaled(0.5); }
  /// The smallest limit with those of the damping and decay terms times `f`.
  [[nodiscard]] double stable_with_damping_scaled(double f) const noexcept {
    return std::min({acoustic, f * viscous, wall_spring, f * dashpot, contact, f * osmosis, force});
  }
  /// Name of the term that sets the stable step.
  [[nodiscard]] std::string_view limiting() const noexcept { return limiting_with_damping_scaled(1.0); }
  /// Name of the term that sets stable_for_predictor().
  [[nodiscard]] std::string_view limiting_for_predictor() const noexcept { return limiting_with_damping_scaled(0.5); }
  /// Name of the term that sets stable_with_damping_scaled(f).
  [[nodiscard]] std::string_view limiting_with_damping_scaled(double f) const noexcept {
    const double s = stable_with_damping_scaled(f);
    if (s == f * dashpot) return "dashpot";
    if (s == wall_spring) return "wall_spring";
    if (s == acoustic) return "acoustic";
    if (s == contact) return "contact";
    if (s == f * osmosis) return "osmosis";
    if (s == force) return "force";
    return "viscous";
  }
};

}  // namespace turgor
