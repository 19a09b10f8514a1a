#include "turgor/materials/apple.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <cmath>

#include "turgor/wall/neo_hookean.hpp"

TEST_CASE("apple preset: the documented derivations hold") {
  const turgor::CellParameters p = turgor::materials::apple();
  // Z0 = 4R/3 (paper §2.6), R = 80 um
  CHECK(p.height == turgor::test::approx(4.0 / 3.0 * 80e-6));
  // hexagon perimeter = 2 pi R / 1.10 = 457.0 um
  CHECK(p.hexagon_perimeter * 1e6 == turgor::test::approx(457.0).epsilon(1e-3));
  // Laplace relation (§2 of docs/parameters.md): G T0 f(1.10) = P_T0 R, giving G = 22.3 MPa
  const turgor::NeoHookeanWall w(p.shear_modulus, p.height, p.wall_thickness, p.beta);
  CHECK(p.shear_modulus * p.wall_thickness * w.strain_function(1.10) == turgor::test::approx(p.turgor * 80e-6));
  CHECK(p.shear_modulus * 1e-6 == turgor::test::approx(22.3).epsilon(2e-3));
  // |Pi| = P_T0 (paper §2.6)
  CHECK(p.osmotic_potential == -p.turgor);
  CHECK_NOTHROW(p.validate());
}
