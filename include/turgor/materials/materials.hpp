#pragma once
/// \file
/// The four plant materials of the case-hardening study: apple, potato, carrot, grape.
///
/// Every value carries a label (docs/parameters.md has the same table): FOUND (cited), PAPER
/// (the paper's text), INFERRED (derived by the stated formula), PRIOR (common value, source
/// unchecked), TRIAL (trial cell, docs/parameters.md; verified by a run), CHOSEN (no source: a
/// value inside the stated range, with the reason). The paper's Tables 1-3 are missing, so no
/// value here is "the paper's number" unless it says PAPER.
///
/// Rules shared by all four (paper §2.2, §2.6, §8.1):
///  - hexagon sized so the relaxed wall, stretched to lambda0 = 1.10, encloses the fresh
///    diameter D0: perimeter = pi D0 / 1.10 (docs/model.md §1; the apple trial reached 1.099);
///  - Z0 = 4R/3 (cylinder volume = sphere volume), R = D0/2;
///  - |Pi| = P_T0;
///  - G T0 from the Laplace relation G T0 f(lambda0) = P_T0 R (§2 of docs/parameters.md), f(1.10) =
///    0.358: for grape and carrot G = E/3 with E = 100 MPa (PAPER) and T0 follows; for apple
///    and potato T0 is chosen and G follows;
///  - one k_wc for all materials (PAPER §8.1): the apple value 3.2e4 N/m at 96 particles;
///  - h0, K, mu, L_p, damping, bending and LJ rules as for apple (materials/apple.hpp).
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

#include "turgor/cell/drying.hpp"
#include "turgor/cell/parameters.hpp"
#include "turgor/core/error.hpp"
#include "turgor/materials/apple.hpp"
#include "turgor/tissue/tissue.hpp"
#include "turgor/wall/neo_hookean.hpp"

namespace turgor::materials {

/// A material: its cell parameters, its pectin layer, the fresh moisture it was dried from
/// and the density of its dry solids (the ideal-shrinkage rule of cell/drying.hpp).
struct Material {
  std::string name;
  CellParameters cell;
  TissueParameters tissue;
  double fresh_moisture_dry_basis = 0.0;  ///< X0 [kg water / kg solids]
  double solids_density = 0.0;            ///< rho_s [kg m^-3]
};

namespace detail {

inline constexpr double fresh_stretch = apple_fresh_stretch;  // lambda0 = 1.10
/// k_wc shared by all materials [N/m] at the paper's resolution (96): the apple trial's
/// 10 k_w(lambda0) (materials/apple.hpp).
[[nodiscard]] inline double common_contraction_stiffness() {
  const CellParameters a = apple(96);
  return a.contraction_rigidity / (a.hexagon_perimeter / 96.0);
}

/// A cell of fresh diameter d0 [m] with the shared rules; wall by (G, T0).
[[nodiscard]] inline CellParameters sized_cell(int wall_particles, double d0, double turgor,
                                               double shear_modulus, double thickness,
                                               double contraction_ratio) {
  CellParameters p = apple(wall_particles);
  const double radius = 0.5 * d0;
  p.hexagon_perimeter = pi * d0 / fresh_stretch;
  p.height = 4.0 * radius / 3.0;
  p.turgor = turgor;
  p.osmotic_potential = -turgor;
  p.shear_modulus = shear_modulus;
  p.wall_thickness = thickness;
  p.contraction_ratio = contraction_ratio;
  p.contraction_rigidity = common_contraction_stiffness() * (p.hexagon_perimeter / 96.0);
  p.validate();
  return p;
}

/// Pectin layer of a cell of fresh diameter d0 [m]: thickness proportional to the cell size
/// (PAPER §2.6) from apple's 2 um, stiffness 0.1 k_w (see apple_material).
[[nodiscard]] inline TissueParameters proportional_pectin(double d0) {
  TissueParameters t;
  t.pectin_thickness = 2.0e-6 * d0 / apple_fresh_diameter;
  t.pectin_stiffness_ratio = 0.1;
  return t;
}

/// T0 [m] from the Laplace relation for a wall of shear modulus g [Pa].
[[nodiscard]] inline double laplace_thickness(double turgor, double d0, double g) {
  const NeoHookeanWall unit(1.0, 1.0, 1.0);
  return turgor * 0.5 * d0 / (unit.strain_function(fresh_stretch) * g);
}
/// G [Pa] from the Laplace relation for a wall of thickness t0 [m].
[[nodiscard]] inline double laplace_modulus(double turgor, double d0, double t0) {
  return laplace_thickness(turgor, d0, 1.0) / t0;
}

}  // namespace detail

/// Apple (Gala): see materials/apple.hpp for every cell value.
[[nodiscard]] inline Material apple_material(int wall_particles = 96) {
  Material m{"apple", apple(wall_particles), detail::proportional_pectin(apple_fresh_diameter), 5.25,
             1590.0};
  // X0 = 5.25 kg/kg FOUND/INFERRED: 16.0 % dry matter (Belitz, Grosch, Schieberle, Food
  //   Chemistry, table of fruit composition), X0 = 84.0 / 16.0.
  // rho_s = 1590 kg/m^3 INFERRED: Choi & Okos (1986) constituent densities at 20 C for solids
  //   that are mostly carbohydrate and fibre (docs/parameters.md §7).
  // Pectin: g = 2 um CHOSEN (real middle lamella 0.1-1 um, §5 of docs/parameters.md; thicker so the
  // contact closes the gaps of a 96-particle wall), "proportional to the cell size" (PAPER
  // §2.6) for the other materials; k_pectin = 0.1 k_w CHOSEN inside the 0.01-1 k_w range
  // (§6 of docs/parameters.md): soft next to the wall, stiff enough to keep the cells in contact.
  return m;
}

/// Potato (tuber parenchyma).
[[nodiscard]] inline Material potato_material(int wall_particles = 96) {
  // D0 = 200 um CHOSEN in the typical 150-250 um (§5 of docs/parameters.md, UNKNOWN); larger than
  //   apple, as the paper's potato tissue is "considerably bigger due to the larger cell size".
  // P_T0 = 200 kPa PAPER: "turgor pressure of grape and potato cells were set equal to apple".
  // T0 = 1.0 um FOUND range 0.8-1.36 um (Am. Potato J., cultivars); G from Laplace (INFERRED).
  // a/b = 0.25 CHOSEN: the paper attributes potato's limited shrinkage to "cell wall
  //   contraction forces [that] are not very significant" - half of apple's 0.5.
  const double d0 = 200e-6, pt = 200e3, t0 = 1.0e-6;
  Material m{"potato",
             detail::sized_cell(wall_particles, d0, pt, detail::laplace_modulus(pt, d0, t0), t0, 0.25),
             detail::proportional_pectin(d0), 3.75, 1578.0};
  // X0 = 3.75 FOUND/INFERRED: 78.96 % water (ASHRAE Handbook, Thermal Properties of Foods);
  // rho_s = 1578 INFERRED from that composition with the Choi & Okos densities.
  return m;
}

/// Carrot (root parenchyma).
[[nodiscard]] inline Material carrot_material(int wall_particles = 96) {
  // D0 = 80 um CHOSEN in the typical 50-120 um (§5 of docs/parameters.md, UNKNOWN); the smallest
  //   cells, as the paper's carrot tissue is the smallest.
  // P_T0 = 500 kPa FOUND for stored roots: Herppich et al. (2001) measured > 0.9 MPa in the
  //   first ~40 days of cold storage and ~0.5 MPa over the following ~100 days; 500 kPa is the
  //   stored root, the value the study uses (the paper's carrot has the highest turgor either
  //   way). A fresh root is `cell.turgor_kpa = 900` (docs/parameters.md §4).
  // G = E/3, E = 100 MPa PAPER (§2.6, grape and carrot); T0 from Laplace (INFERRED): 1.7 um.
  // a/b = 0.7 CHOSEN: the paper's "intense cell wall contraction forces" for carrot.
  const double d0 = 80e-6, pt = 500e3, g = 100e6 / 3.0;
  Material m{"carrot",
             detail::sized_cell(wall_particles, d0, pt, g, detail::laplace_thickness(pt, d0, g), 0.7),
             detail::proportional_pectin(d0), 7.19, 1585.0};
  // X0 = 7.19 FOUND/INFERRED: 87.79 % water (ASHRAE, as potato); rho_s = 1585 INFERRED (Choi & Okos).
  return m;
}

/// Grape (berry mesocarp).
[[nodiscard]] inline Material grape_material(int wall_particles = 96) {
  // D0 = 160 um CHOSEN: the paper says apple and grape "have quite similar fresh cell sizes"
  //   (typical ripe mesocarp 150-400 um, §5 of docs/parameters.md, UNKNOWN).
  // P_T0 = 80 kPa FOUND (not the paper's rule): ripe mesocarp turgor falls below 0.1 MPa
  //   (Thomas et al., Planta 2008; §5 of docs/parameters.md); the paper set grape equal to apple
  //   "in the absence of corresponding literature data", which now exists, so the data win.
  // G = E/3, E = 100 MPa PAPER; T0 from Laplace (INFERRED): 0.54 um, a thin wall, as grape's.
  // a/b = 0.6 CHOSEN: the paper attributes grape's larger shrinkage than apple to "the
  //   difference in the cell wall contraction effects".
  const double d0 = 160e-6, pt = 80e3, g = 100e6 / 3.0;
  Material m{"grape",
             detail::sized_cell(wall_particles, d0, pt, g, detail::laplace_thickness(pt, d0, g), 0.6),
             detail::proportional_pectin(d0), 4.29, 1590.0};
  // X0 = 4.29 FOUND/INFERRED: 18.9 % dry matter (the same food-composition table as apple);
  // rho_s = 1590 INFERRED (Choi & Okos, sugars and fibre).
  return m;
}

/// The material called `name` (apple, potato, carrot, grape).
[[nodiscard]] inline Material material(std::string_view name, int wall_particles = 96) {
  if (name == "apple") return apple_material(wall_particles);
  if (name == "potato") return potato_material(wall_particles);
  if (name == "carrot") return carrot_material(wall_particles);
  if (name == "grape") return grape_material(wall_particles);
  throw Error("turgor: unknown material '" + std::string(name) +
              "'; valid materials: apple, potato, carrot, grape");
}

/// `method` with the material's X0 and solids density in its mass rule, where the rule uses them
/// (ideal_shrinkage, solute_aware); a plain rule, or a method without one, is returned as is.
template <class Method>
[[nodiscard]] Method for_material(Method method, const Material& m) {
  if constexpr (requires { method.mass_rule.solids_density; }) {
    if (method.mass_rule.kind != FluidMassRule::Kind::plain) {
      method.mass_rule.fresh_moisture_dry_basis = m.fresh_moisture_dry_basis;
      method.mass_rule.solids_density = m.solids_density;
    }
  }
  return method;
}

inline constexpr std::array<std::string_view, 4> material_names{"apple", "potato", "carrot", "grape"};

}  // namespace turgor::materials
