#pragma once
/// \file
/// Fresh apple (Gala parenchyma) cell parameters, each with its provenance.
///
/// The paper's Table 1 is missing (§1 of docs/parameters.md), so every value below is a
/// cited value, a derivation, or the trial cell's set (§3 of docs/parameters.md) that was
/// run and checked; docs/parameters.md has the same table. Labels follow parameters.md:
/// FOUND (cited), PAPER (the paper's text), INFERRED (derived), PRIOR (common value, source
/// unchecked), TRIAL (the trial cell, chosen and verified by a run).
#include "turgor/cell/parameters.hpp"
#include "turgor/core/types.hpp"
#include "turgor/wall/neo_hookean.hpp"

namespace turgor::materials {

/// Measured fresh Gala cell (FOUND: Drying Technology 32(4):455-468, 2014, abstract):
/// Feret diameter 160 um, area 20,000 um^2, perimeter 600 um.
inline constexpr double apple_fresh_diameter = 160.0e-6;  ///< [m]
inline constexpr double apple_fresh_area = 20000.0e-12;   ///< [m^2]
/// Wall stretch of the relaxed fresh cell that the hexagon is sized for (TRIAL: 1.099 reached).
inline constexpr double apple_fresh_stretch = 1.10;

[[nodiscard]] inline CellParameters apple(int wall_particles = 96) {
  CellParameters p;
  const double radius = apple_fresh_diameter / 2.0;
  // PAPER: 96 wall particles per cell (resolution is the caller's choice).
  p.wall_particles = wall_particles;
  // TRIAL: h0 = 1.3 dx gives about 20 neighbours with the quartic kernel (paper, A.12 text).
  p.smoothing_ratio = 1.3;
  // INFERRED (docs/model.md §1): a measured perimeter belongs to irregular real cells (roundness
  // 0.76), so the hexagon is sized for the relaxed cell instead: perimeter 2 pi R / lambda0,
  // R = 80 um, lambda0 = 1.10, so the wall stretched to lambda0 encloses D = 160 um.
  p.hexagon_perimeter = 2.0 * pi * radius / apple_fresh_stretch;  // 457.0 um
  // PAPER §2.6: cylinder volume = volume of the spherical real cell: Z0 = 4R/3.
  p.height = 4.0 * radius / 3.0;  // 106.7 um
  // UNKNOWN in the literature for apple; real primary walls are 1-2 um (§5 of docs/parameters.md,
  // potato 0.8-1.36 um FOUND). 2 um chosen (TRIAL).
  p.wall_thickness = 2.0e-6;
  // INFERRED from the Laplace relation (§2 of docs/parameters.md): G T0 = P_T0 R / f(lambda0) with
  // f(1.10) = 0.358 (alpha from A.3): G = 2e5 * 80e-6 / 0.358 / 2e-6 = 22.3 MPa.
  p.beta = 0.5;  // PAPER (A.3, cylindrical cells)
  p.turgor = 200.0e3;  // PRIOR: commonly quoted fresh-apple turgor, range 100-300 kPa
  {
    const NeoHookeanWall unit(1.0, 1.0, 1.0, p.beta);
    p.shear_modulus = p.turgor * radius / unit.strain_function(apple_fresh_stretch) / p.wall_thickness;
  }
  // PAPER §2.6: |Pi| = fresh turgor for every material.
  p.osmotic_potential = -p.turgor;
  // PRIOR: water-like density of the protoplasm and (assumed) of the wall; the wall density
  // only sets wall inertia, which does not change an equilibrium.
  p.fluid_density = 1000.0;
  p.wall_density = 1000.0;
  // CALIBRATED (docs/decisions.md, "K = 60 MPa at 96 wall particles"; docs/findings.md): K is
  // a numerical stiffness, the weakly compressible stand-in for water's 2.2 GPa, chosen by the
  // density bound max |rho/rho0 - 1| <= 3 % in every cell of every state of the four-material
  // study at 96 wall particles. At 6 MPa (the earlier default, chosen on the single apple cell)
  // the tissues reached 4.0-10.6 % (carrot 5.7 % once the valve shared its outflow by mass), in
  // light particles of the layer next to the wall; at 60 MPa they stay at 0.3-1.1 %. 20 MPa
  // was measured on the coarse carrot study only (4.2 %). The cost: the acoustic step (2.4 ns
  // at 96) now sets dt in the fresh cell, and the fresh inflation takes about 3x the steps. With
  // the leapfrog the time-accurate (dynamic) solver did not settle in the dried states tried at
  // 48 wall particles; with the predictor leapfrog, its step since version 0.14, it does
  // (docs/solver.md, "The leapfrog's density").
  p.compression_modulus = 60.0e6;
  // FOUND (qualitative): "higher viscosity compared to water"; 0.05 Pa s chosen (TRIAL).
  p.viscosity = 0.05;
  // FOUND (numerical): delta = 0.1, the value Molteni & Colagrossi (2009) and Antuono et al.
  // (2010) recommend for delta-SPH; it damps the wall layer's density drift (docs/decisions.md).
  p.density_diffusion = 0.1;
  // INFERRED: physical L_p is 2e-14..4e-13 m/(Pa s) (§6 of docs/parameters.md, FOUND range); the
  // model uses 4e-6 (TRIAL), about 1e7 times more, because L_p sets only how fast osmosis
  // equilibrates, never the equilibrium.
  p.permeability = 4.0e-6;
  // TRIAL: gamma = 0.5 x critical damping of a wall particle on its axial spring.
  p.damping_ratio = 0.5;
  // INFERRED: beam estimate k_b = E Z0 T0^3 / (6 L0), E = 3G (TRIAL: x0 or x10 moves the fresh
  // area by <= 0.1 %).
  p.bending_scale = 1.0;
  // TRIAL (§2): a/b = 0.5 and k_wc = 10 k_w, k_w = G Z0 T0 f'(lambda0) / L0 = 3.2e3 N/m at the
  // paper's resolution (L0 = 4.76 um): k_wc L0 = 10 G Z0 T0 f'(1.10) = 0.152 N.
  p.contraction_ratio = 0.5;
  {
    const NeoHookeanWall wall(p.shear_modulus, p.height, p.wall_thickness, p.beta);
    p.contraction_rigidity = 10.0 * wall.stiffness(apple_fresh_stretch, 1.0);
  }
  // FOUND: the surroundings at the standard atmosphere, 101.325 kPa (ISO 2533); the reference of
  // A.13 and an inward load on the wall (docs/model.md §3.4: it keeps the fluid of a slack,
  // wrinkled cell in absolute compression, where weakly compressible SPH is stable).
  p.ambient_pressure = 101.325e3;
  // TRIAL: LJ strength f0 = (P_T0 + P_amb) dx Z0 r0 (the trial's f0 = P_T0 dx Z0 r0 at P_amb = 0;
  // 1.5 x that with P_amb = 100 kPa in the ambient-pressure trial), r0 = 0.5 dx fluid-wall and
  // 0.8 L0 wall-wall.
  p.contact_strength_ratio = 1.0;
  p.fluid_wall_contact_ratio = 0.5;
  p.wall_wall_contact_ratio = 0.8;
  // Chosen here: a fresh-state fluid-wall attraction as strong as the repulsion, reaching to
  // 2 r0; it keeps wall and fluid together and does not move the turgid equilibrium.
  p.attraction_strength_ratio = 1.0;
  p.attraction_cutoff_ratio = 2.0;
  return p;
}

}  // namespace turgor::materials
