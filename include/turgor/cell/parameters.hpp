#pragma once
/// \file
/// Primary parameters of one cell (SI units) and the numerics derived from them.
///
/// Two layers (DESIGN.md §3): `CellParameters` holds what a researcher sets - sizes, moduli,
/// turgor, permeability, contact strengths as dimensionless multiples of physical scales - and
/// `DerivedNumerics` what follows from them for a given resolution (spacing, masses, h0, gamma,
/// k_wc, f0, k_b). A 20 um and a 500 um cell are then the same scene at another size, not a
/// retuning exercise. Defaults are the fresh apple cell of `materials/apple.hpp`.
#include <cmath>
#include <string>

#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"
#include "turgor/wall/neo_hookean.hpp"

namespace turgor {

struct CellParameters {
  // --- discretisation -------------------------------------------------------------------
  int wall_particles = 96;            ///< n_w, wall particles on the initial hexagon (>= 12)
  double smoothing_ratio = 1.3;       ///< h0 / dx (about 20 neighbours with the quartic kernel)
  // --- geometry -------------------------------------------------------------------------
  double hexagon_perimeter = 457.0e-6;  ///< perimeter of the initial hexagon [m]
  double height = 106.7e-6;             ///< Z0, initial cell height [m]
  // --- wall -----------------------------------------------------------------------------
  double wall_thickness = 2.0e-6;   ///< T0 [m]
  double shear_modulus = 22.3e6;    ///< G [Pa]
  double beta = 0.5;                ///< beta of A.3 (cylindrical cells)
  double wall_density = 1000.0;     ///< wall material density [kg m^-3] (sets wall inertia only)
  double damping_ratio = 0.5;       ///< gamma as a fraction of the critical damping 2 sqrt(k m)
  /// Relaxation lever: multiplies the wall particle mass (and gamma with it, as sqrt). The wall
  /// sets dt (trial-cell.md §3) and inertia does not move an equilibrium, so a scale s > 1
  /// raises the wall's stable step by sqrt(s), same end state (tests/cell/levers_physics.cpp).
  double wall_inertia_scale = 1.0;
  double bending_scale = 1.0;       ///< k_b as a multiple of the beam value E Z0 T0^3/(6 L0), E = 3G
  double contraction_rigidity = 0.152;  ///< k_wc L0 [N]; A.8's k_wc = this / L0 (resolution-free)
  double contraction_ratio = 0.5;      ///< a/b of A.8
  // --- fluid ----------------------------------------------------------------------------
  double fluid_density = 1000.0;       ///< rho0 [kg m^-3]
  double compression_modulus = 3.0e6;  ///< K [Pa]
  double viscosity = 0.05;             ///< mu [Pa s]
  double turgor = 200.0e3;             ///< P_T0, fresh turgor [Pa]
  double osmotic_potential = -200.0e3; ///< Pi of the fresh state [Pa] (negative)
  double permeability = 4.0e-6;        ///< L_p [m Pa^-1 s^-1] (inflated, see materials/apple.hpp)
  /// A.18 driven by each particle's own pressure P_i (true, default: the paper's letter) or by
  /// the cell's mean pressure (false). Per particle, osmosis also heals each particle's density
  /// error near the wall, where the truncated kernel biases the continuity equation; with the
  /// mean pressure those errors persisted (3 % in the wall layer, measured) and the relaxed
  /// cell kept moving. Both have the same cell-level equilibrium P = -Pi (docs/decisions.md).
  bool osmosis_per_particle = true;
  // --- contacts (A.5, A.6, A.19, A.20) -----------------------------------------------------
  double contact_strength_ratio = 1.0;   ///< f0 / (|P_T0| dx Z0 r0): LJ strength per pressure load
  double fluid_wall_contact_ratio = 0.5; ///< r0 / dx for fluid-wall and fluid-virtual repulsion
  double wall_wall_contact_ratio = 0.8;  ///< r0 / L0 for non-bonded wall-wall repulsion
  double attraction_strength_ratio = 1.0;  ///< f0a / f0 of the fluid-wall attraction
  double attraction_cutoff_ratio = 2.0;    ///< rc / r0 of the fluid-wall attraction

  /// Throws ParameterError naming the first invalid parameter, its value and valid range.
  void validate() const {
    if (wall_particles < 12)
      throw ParameterError("wall_particles (n_w)", wall_particles,
                           "[12, inf): fewer cannot close a wall around a fluid lattice");
    detail::require_in_closed("smoothing_ratio (h0/dx)", smoothing_ratio, 0.5, 3.0);
    detail::require_positive("hexagon_perimeter [m]", hexagon_perimeter);
    detail::require_positive("height Z0 [m]", height);
    detail::require_positive("wall_thickness T0 [m]", wall_thickness);
    detail::require_positive("shear_modulus G [Pa]", shear_modulus);
    detail::require_in_closed("beta (A.3)", beta, 0.0, 1.0);
    detail::require_positive("wall_density [kg/m^3]", wall_density);
    detail::require_non_negative("damping_ratio", damping_ratio);
    detail::require_in_closed("wall_inertia_scale", wall_inertia_scale, 1e-3, 1e6);
    detail::require_non_negative("bending_scale", bending_scale);
    detail::require_non_negative("contraction_rigidity k_wc L0 [N]", contraction_rigidity);
    detail::require_in_closed("contraction_ratio a/b", contraction_ratio, 0.0, 1.0);
    detail::require_positive("fluid_density rho0 [kg/m^3]", fluid_density);
    detail::require_positive("compression_modulus K [Pa]", compression_modulus);
    detail::require_non_negative("viscosity mu [Pa s]", viscosity);
    detail::require_positive("turgor P_T0 [Pa]", turgor);
    if (!(osmotic_potential <= 0.0) || !std::isfinite(osmotic_potential))
      throw ParameterError("osmotic_potential Pi [Pa]", osmotic_potential, "(-inf, 0]");
    detail::require_non_negative("permeability L_p [m/(Pa s)]", permeability);
    detail::require_positive("contact_strength_ratio", contact_strength_ratio);
    detail::require_in_half_open("fluid_wall_contact_ratio (r0/dx)", fluid_wall_contact_ratio,
                                 0.0, 1.0);
    detail::require_in_half_open("wall_wall_contact_ratio (r0/L0)", wall_wall_contact_ratio, 0.0,
                                 1.0);
    detail::require_non_negative("attraction_strength_ratio", attraction_strength_ratio);
    if (!(attraction_cutoff_ratio > 1.0) || !std::isfinite(attraction_cutoff_ratio))
      throw ParameterError("attraction_cutoff_ratio (rc/r0)", attraction_cutoff_ratio,
                           "(1, inf)");
  }
};

/// Passes every primary parameter to `ar(name, field)` (io/checkpoint.hpp's archive
/// interface), in a fixed order. A field added to CellParameters must be added here too.
template <class Archive>
void visit_fields(Archive& ar, CellParameters& p) {
  ar("cell.wall_particles", p.wall_particles);
  ar("cell.smoothing_ratio", p.smoothing_ratio);
  ar("cell.hexagon_perimeter", p.hexagon_perimeter);
  ar("cell.height", p.height);
  ar("cell.wall_thickness", p.wall_thickness);
  ar("cell.shear_modulus", p.shear_modulus);
  ar("cell.beta", p.beta);
  ar("cell.wall_density", p.wall_density);
  ar("cell.damping_ratio", p.damping_ratio);
  ar("cell.wall_inertia_scale", p.wall_inertia_scale);
  ar("cell.bending_scale", p.bending_scale);
  ar("cell.contraction_rigidity", p.contraction_rigidity);
  ar("cell.contraction_ratio", p.contraction_ratio);
  ar("cell.fluid_density", p.fluid_density);
  ar("cell.compression_modulus", p.compression_modulus);
  ar("cell.viscosity", p.viscosity);
  ar("cell.turgor", p.turgor);
  ar("cell.osmotic_potential", p.osmotic_potential);
  ar("cell.permeability", p.permeability);
  ar("cell.osmosis_per_particle", p.osmosis_per_particle);
  ar("cell.contact_strength_ratio", p.contact_strength_ratio);
  ar("cell.fluid_wall_contact_ratio", p.fluid_wall_contact_ratio);
  ar("cell.wall_wall_contact_ratio", p.wall_wall_contact_ratio);
  ar("cell.attraction_strength_ratio", p.attraction_strength_ratio);
  ar("cell.attraction_cutoff_ratio", p.attraction_cutoff_ratio);
}

/// Numerics that follow from CellParameters (all SI).
struct DerivedNumerics {
  double segment_length;      ///< L0 = hexagon perimeter / n_w [m]
  double spacing;             ///< dx = L0, fluid lattice spacing [m]
  double smoothing_length;    ///< h0 = smoothing_ratio dx [m]
  double fluid_mass;          ///< rho0 dx^2 Z0 per fluid particle [kg]
  double wall_mass;           ///< wall_inertia_scale rho_w L0 T0 Z0 per wall particle [kg]
  double wall_stiffness;      ///< G Z0 T0 f'(1) / L0, axial stiffness at lambda = 1 [N/m]
  double damping;             ///< gamma = damping_ratio 2 sqrt(k m_w) [N s/m]
  double bending_stiffness;   ///< k_b [N m]
  double contraction_stiffness;  ///< k_wc [N/m]
  double fluid_wall_length;   ///< r0 of fluid-wall contacts [m]
  double wall_wall_length;    ///< r0 of wall-wall contacts [m]
  double contact_strength;    ///< f0 [N m]
};

[[nodiscard]] inline DerivedNumerics derive_numerics(const CellParameters& p) {
  p.validate();
  DerivedNumerics d{};
  d.segment_length = p.hexagon_perimeter / p.wall_particles;
  d.spacing = d.segment_length;
  d.smoothing_length = p.smoothing_ratio * d.spacing;
  d.fluid_mass = p.fluid_density * d.spacing * d.spacing * p.height;
  d.wall_mass =
      p.wall_inertia_scale * p.wall_density * d.segment_length * p.wall_thickness * p.height;
  const NeoHookeanWall wall(p.shear_modulus, p.height, p.wall_thickness, p.beta);
  d.wall_stiffness = wall.stiffness(1.0, d.segment_length);
  d.damping = p.damping_ratio * 2.0 * std::sqrt(d.wall_stiffness * d.wall_mass);
  // Euler-Bernoulli estimate: discrete energy k_b dtheta^2/4 per vertex equals the beam's
  // E I kappa^2 L / 2 with kappa = dtheta / L and I = Z0 T0^3 / 12, so k_b = E Z0 T0^3 / (6 L0).
  d.bending_stiffness = p.bending_scale * 3.0 * p.shear_modulus * p.height *
                        std::pow(p.wall_thickness, 3) / (6.0 * d.segment_length);
  d.contraction_stiffness = p.contraction_rigidity / d.segment_length;
  d.fluid_wall_length = p.fluid_wall_contact_ratio * d.spacing;
  d.wall_wall_length = p.wall_wall_contact_ratio * d.segment_length;
  // The LJ contact must be able to carry the pressure load of one particle's face,
  // P dx Z0, at a compression of order r0: f0 = ratio |P_T0| dx Z0 r0.
  d.contact_strength =
      p.contact_strength_ratio * p.turgor * d.spacing * p.height * d.fluid_wall_length;
  return d;
}

}  // namespace turgor
