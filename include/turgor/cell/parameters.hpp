#pragma once
/// \file
/// Primary parameters of one cell (SI units) and the numerics derived from them.
///
/// Two layers (docs/model.md §7): `CellParameters` holds what a researcher sets - sizes, moduli,
/// turgor, permeability, contact strengths as dimensionless multiples of physical scales - and
/// `DerivedNumerics` what follows from them for a given resolution (spacing, masses, h0, gamma,
/// k_wc, f0, k_b). A 20 um and a 500 um cell are then the same scene at another size, not a
/// retuning exercise. Defaults are the fresh apple cell of `materials/apple.hpp`.
#include <array>
#include <cmath>
#include <string>

#include "turgor/core/error.hpp"
#include "turgor/core/field.hpp"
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
  /// sets dt (docs/model.md §7) and inertia does not move an equilibrium, so a scale s > 1
  /// raises the wall's stable step by sqrt(s), same end state (tests/cell/levers_physics.cpp).
  double wall_inertia_scale = 1.0;
  double bending_scale = 1.0;       ///< k_b as a multiple of the beam value E Z0 T0^3/(6 L0), E = 3G
  double contraction_rigidity = 0.152;  ///< k_wc L0 [N]; A.8's k_wc = this / L0 (resolution-free)
  double contraction_ratio = 0.5;      ///< a/b of A.8
  // --- fluid ----------------------------------------------------------------------------
  double fluid_density = 1000.0;       ///< rho0 [kg m^-3]
  double compression_modulus = 60.0e6;  ///< K [Pa]
  double viscosity = 0.05;             ///< mu [Pa s]
  /// delta of the delta-SPH density diffusion (terms/density_diffusion.hpp); 0 turns it off.
  double density_diffusion = 0.1;
  double turgor = 200.0e3;             ///< P_T0, fresh turgor [Pa]
  double osmotic_potential = -200.0e3; ///< Pi of the fresh state [Pa] (negative)
  double permeability = 4.0e-6;        ///< L_p [m Pa^-1 s^-1] (inflated, see materials/apple.hpp)
  /// A.18 driven by each particle's own pressure P_i (true, default: the paper's letter) or by
  /// the cell's mean pressure (false). Per particle, osmosis also heals each particle's density
  /// error near the wall, where the truncated kernel biases the continuity equation; with the
  /// mean pressure those errors persisted (3 % in the wall layer, measured) and the relaxed
  /// cell kept moving. Both have the same cell-level equilibrium P = -Pi (docs/decisions.md).
  bool osmosis_per_particle = true;
  /// Divide A.10 by M, the kernel gradient's second moment on the fluid's starting square
  /// lattice at h0/dx (kernels/lattice_moment.hpp; 0.9775 for the quartic at 1.3). Off (the
  /// paper's A.10, the default), the fluid carries its absolute pressure across a line as
  /// M (P + P_amb), and a cell's pressure stands 2-3 % above Young-Laplace on its wall line; on,
  /// 0.6-1.9 % below it, and the drying cell's water capacity is within 0.5 % of the round
  /// cell's at 192 wall particles (docs/transport.md §3). Not a gradient correction: the truncated kernel next to
  /// the wall still carries the fluid's push onto it.
  bool pressure_moment_correction = false;
  /// P_amb [Pa]: the pressure of the cell's surroundings (air, apoplast). It is the reference
  /// of the equation of state (P = P_amb + P_T + K[(rho/rho0)^7 - 1]) and an equal inward load
  /// on every wall segment, so the wall and A.18 feel only the gauge pressure P - P_amb while
  /// the fluid stays in absolute compression down to a gauge of -P_amb (docs/model.md §3.4).
  /// 0 gives the paper's A.13 literally. Default: the standard atmosphere, 101.325 kPa.
  double ambient_pressure = 101.325e3;
  // --- contacts (A.5, A.6, A.19, A.20) -----------------------------------------------------
  double contact_strength_ratio = 1.0;   ///< f0 / ((P_T0 + P_amb) dx Z0 r0): LJ strength per pressure load
  double fluid_wall_contact_ratio = 0.5; ///< r0 / dx for fluid-wall and fluid-virtual repulsion
  double wall_wall_contact_ratio = 0.8;  ///< r0 / L0 for non-bonded wall-wall repulsion
  double attraction_strength_ratio = 1.0;  ///< f0a / f0 of the fluid-wall attraction
  double attraction_cutoff_ratio = 2.0;    ///< rc / r0 of the fluid-wall attraction

  /// Throws ParameterError naming the first invalid parameter, its value and valid range
  /// (the ranges of `cell_fields`).
  void validate() const;
  friend bool operator==(const CellParameters&, const CellParameters&) = default;
};

/// Every primary parameter of a cell, in checkpoint and scene order: name, symbol, SI unit,
/// valid range, meaning and scene key. Validation, checkpoints (`visit_fields`), scene files
/// (scene/) and docs/scene.md are all read from this table; a field added to CellParameters
/// is added here and nowhere else.
inline constexpr std::array<Field<CellParameters>, 28> cell_fields{{
    {.name = "wall_particles", .member = &CellParameters::wall_particles, .symbol = "n_w",
     .range = range::at_least(12, "fewer cannot close a wall around a fluid lattice"),
     .meaning = "wall particles per cell (a multiple of 6 for tissues)",
     .scene = {"wall_particles"}},
    {.name = "smoothing_ratio", .member = &CellParameters::smoothing_ratio, .symbol = "h0/dx",
     .range = range::closed(0.5, 3.0), .meaning = "smoothing length per fluid spacing",
     .scene = {"smoothing_ratio"}},
    {.name = "hexagon_perimeter", .member = &CellParameters::hexagon_perimeter, .unit = "m",
     .range = range::positive(), .meaning = "perimeter of the initial hexagon",
     .scene = {"hexagon_perimeter_um", "um", -6}},
    {.name = "height", .member = &CellParameters::height, .symbol = "Z0", .unit = "m",
     .range = range::positive(), .meaning = "initial cell height",
     .scene = {"height_um", "um", -6}},
    {.name = "wall_thickness", .member = &CellParameters::wall_thickness, .symbol = "T0",
     .unit = "m", .range = range::positive(), .meaning = "wall thickness",
     .scene = {"wall_thickness_um", "um", -6}},
    {.name = "shear_modulus", .member = &CellParameters::shear_modulus, .symbol = "G",
     .unit = "Pa", .range = range::positive(), .meaning = "wall shear modulus",
     .scene = {"shear_modulus_mpa", "MPa", 6}},
    {.name = "beta", .member = &CellParameters::beta, .symbol = "(A.3)", .range = range::closed(0.0, 1.0),
     .meaning = "beta of A.3 (0.5: cylindrical cells)", .scene = {"beta"}},
    {.name = "wall_density", .member = &CellParameters::wall_density, .unit = "kg/m^3",
     .range = range::positive(), .meaning = "wall density (sets wall inertia only)",
     .scene = {"wall_density_kg_per_m3", "kg/m^3"}},
    {.name = "damping_ratio", .member = &CellParameters::damping_ratio,
     .range = range::non_negative(),
     .meaning = "wall dashpot gamma as a fraction of critical damping 2 sqrt(k m)",
     .scene = {"damping_ratio"}},
    {.name = "wall_inertia_scale", .member = &CellParameters::wall_inertia_scale,
     .range = range::closed(1e-3, 1e6),
     .meaning = "relaxation lever: wall mass multiplier (gamma scales with its sqrt)",
     .scene = {"wall_inertia_scale"}},
    {.name = "bending_scale", .member = &CellParameters::bending_scale,
     .range = range::non_negative(), .meaning = "k_b per beam value E Z0 T0^3/(6 L0), E = 3G",
     .scene = {"bending_scale"}},
    {.name = "contraction_rigidity", .member = &CellParameters::contraction_rigidity,
     .symbol = "k_wc L0", .unit = "N", .range = range::non_negative(),
     .meaning = "wall contraction of A.8, resolution-free (k_wc = this / L0)",
     .scene = {"contraction_rigidity_n", "N"}},
    {.name = "contraction_ratio", .member = &CellParameters::contraction_ratio, .symbol = "a/b",
     .range = range::closed(0.0, 1.0), .meaning = "shape ratio of the wall contraction of A.8", .scene = {"contraction_ratio"}},
    {.name = "fluid_density", .member = &CellParameters::fluid_density, .symbol = "rho0",
     .unit = "kg/m^3", .range = range::positive(), .meaning = "fluid density",
     .scene = {"fluid_density_kg_per_m3", "kg/m^3"}},
    {.name = "compression_modulus", .member = &CellParameters::compression_modulus,
     .symbol = "K", .unit = "Pa", .range = range::positive(),
     .meaning = "fluid compression modulus", .scene = {"compression_modulus_mpa", "MPa", 6}},
    {.name = "viscosity", .member = &CellParameters::viscosity, .symbol = "mu", .unit = "Pa s",
     .range = range::non_negative(), .meaning = "fluid viscosity",
     .scene = {"viscosity_pa_s", "Pa s"}},
    {.name = "density_diffusion", .member = &CellParameters::density_diffusion, .symbol = "delta",
     .range = range::closed(0.0, 1.0),
     .meaning = "delta-SPH density diffusion (Molteni & Colagrossi 2009; 0 = off)",
     .scene = {"density_diffusion"}},
    {.name = "turgor", .member = &CellParameters::turgor, .symbol = "P_T0", .unit = "Pa",
     .range = range::positive(), .meaning = "fresh turgor", .scene = {"turgor_kpa", "kPa", 3}},
    {.name = "osmotic_potential", .member = &CellParameters::osmotic_potential, .symbol = "Pi",
     .unit = "Pa", .range = range::non_positive(), .meaning = "osmotic potential of the fresh state",
     .scene = {"osmotic_potential_kpa", "kPa", 3}},
    {.name = "permeability", .member = &CellParameters::permeability, .symbol = "L_p",
     .unit = "m/(Pa s)", .range = range::non_negative(),
     .meaning = "wall permeability (inflated: sets only how fast osmosis equilibrates)",
     .scene = {"permeability_m_per_pa_s", "m/(Pa s)"}},
    {.name = "osmosis_per_particle", .member = &CellParameters::osmosis_per_particle,
     .meaning = "A.18 driven by each particle's pressure (true) or the cell's mean (false)",
     .scene = {"osmosis_per_particle"}},
    {.name = "pressure_moment_correction", .member = &CellParameters::pressure_moment_correction,
     .meaning = "A.10 divided by the kernel gradient's lattice moment M (pressure level at Young-Laplace)",
     .scene = {"pressure_moment_correction"}},
    {.name = "ambient_pressure", .member = &CellParameters::ambient_pressure, .symbol = "P_amb",
     .unit = "Pa", .range = range::non_negative(),
     .meaning = "pressure of the surroundings: reference of A.13 and inward load on the wall (0: the paper's A.13)",
     .scene = {"ambient_pressure_kpa", "kPa", 3}},
    {.name = "contact_strength_ratio", .member = &CellParameters::contact_strength_ratio,
     .range = range::positive(), .meaning = "LJ strength f0 / ((P_T0 + P_amb) dx Z0 r0)",
     .scene = {"contact_strength_ratio"}},
    {.name = "fluid_wall_contact_ratio", .member = &CellParameters::fluid_wall_contact_ratio,
     .symbol = "r0/dx", .range = range::half_open(0.0, 1.0),
     .meaning = "contact length of fluid-wall and fluid-virtual repulsion per spacing",
     .scene = {"fluid_wall_contact_ratio"}},
    {.name = "wall_wall_contact_ratio", .member = &CellParameters::wall_wall_contact_ratio,
     .symbol = "r0/L0", .range = range::half_open(0.0, 1.0),
     .meaning = "contact length of non-bonded wall-wall repulsion per segment", .scene = {"wall_wall_contact_ratio"}},
    {.name = "attraction_strength_ratio", .member = &CellParameters::attraction_strength_ratio,
     .symbol = "f0a/f0", .range = range::non_negative(),
     .meaning = "strength of the fluid-wall attraction", .scene = {"attraction_strength_ratio"}},
    {.name = "attraction_cutoff_ratio", .member = &CellParameters::attraction_cutoff_ratio,
     .symbol = "rc/r0", .range = range::above(1.0),
     .meaning = "cutoff of the fluid-wall attraction", .scene = {"attraction_cutoff_ratio"}},
}};

inline void CellParameters::validate() const { validate_fields(cell_fields, *this); }

/// Passes every primary parameter to `ar(name, field)` (io/checkpoint.hpp's archive
/// interface) as "cell.<name>", in the order of `cell_fields`.
template <class Archive>
void visit_fields(Archive& ar, CellParameters& p) {
  visit_field_table(ar, cell_fields, p, "cell.");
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
  // The LJ contact must be able to carry the absolute pressure load of one particle's face,
  // (P_T0 + P_amb) dx Z0, at a compression of order r0: f0 = ratio (P_T0 + P_amb) dx Z0 r0.
  // The ambient load on the wall balances P_amb, but the fluid presses on the wall with its
  // absolute pressure, so without P_amb here fluid escapes through the wall.
  d.contact_strength = p.contact_strength_ratio * (p.turgor + p.ambient_pressure) * d.spacing *
                       p.height * d.fluid_wall_length;
  return d;
}

}  // namespace turgor
