#include "turgor/materials/materials.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <cmath>

#include "turgor/wall/neo_hookean.hpp"

TEST_CASE("every material obeys the shared rules its provenance states") {
  const double k_wc_apple = turgor::derive_numerics(turgor::materials::apple(96)).contraction_stiffness;
  for (auto name : turgor::materials::material_names) {
    CAPTURE(name);
    const auto m = turgor::materials::material(name, 96);
    const auto& p = m.cell;
    const double d0 = p.hexagon_perimeter * 1.10 / turgor::pi;  // hexagon sized for lambda0 = 1.10
    // Z0 = 4R/3 (paper §2.6) and |Pi| = P_T0
    CHECK(p.height == turgor::test::approx(2.0 * d0 / 3.0));
    CHECK(p.osmotic_potential == -p.turgor);
    // Laplace relation G T0 f(1.10) = P_T0 R (§2 of docs/parameters.md)
    const turgor::NeoHookeanWall w(p.shear_modulus, p.height, p.wall_thickness, p.beta);
    CHECK(p.shear_modulus * p.wall_thickness * w.strain_function(1.10) == turgor::test::approx(p.turgor * d0 / 2.0));
    // one k_wc for all materials (paper §8.1), at the paper's resolution
    CHECK(turgor::derive_numerics(p).contraction_stiffness == turgor::test::approx(k_wc_apple));
    // pectin thickness proportional to the cell size (paper §2.6)
    CHECK(m.tissue.pectin_thickness / d0 == turgor::test::approx(2.0e-6 / 160e-6).epsilon(1e-3));
    CHECK_NOTHROW(p.validate());
    CHECK_NOTHROW(m.tissue.validate());
  }
  // E = 100 MPa for grape and carrot (paper §2.6): G = E/3
  CHECK(turgor::materials::material("grape").cell.shear_modulus == turgor::test::approx(100e6 / 3.0));
  CHECK(turgor::materials::material("carrot").cell.shear_modulus == turgor::test::approx(100e6 / 3.0));
  // the paper's size ordering: potato largest, carrot smallest
  CHECK(turgor::materials::material("potato").cell.hexagon_perimeter >
        turgor::materials::material("apple").cell.hexagon_perimeter);
  CHECK(turgor::materials::material("carrot").cell.hexagon_perimeter <
        turgor::materials::material("grape").cell.hexagon_perimeter);
  CHECK_THROWS_WITH_AS((void)turgor::materials::material("pear"), doctest::Contains("apple, potato, carrot, grape"), turgor::Error);
}
