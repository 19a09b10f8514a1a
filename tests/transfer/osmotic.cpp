#include "turgor/transfer/osmotic.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include "turgor/transfer/concepts.hpp"

static_assert(turgor::MassTransfer<turgor::OsmoticMassTransfer>);
struct BadTransfer {
  double mass_rate(double) const { return 0; }
};
static_assert(!turgor::MassTransfer<BadTransfer>);

TEST_CASE("A.18: flow stops at P = -Pi, enters below it, leaves above it") {
  const turgor::OsmoticMassTransfer t(4e-6);
  const double ac = 1e-7, rho = 1000.0, pi_ = -2e5;
  CHECK(t.mass_rate(ac, rho, 2e5, pi_, 656) == 0.0);
  CHECK(t.mass_rate(ac, rho, 1e5, pi_, 656) > 0.0);  // under-pressured: water enters
  CHECK(t.mass_rate(ac, rho, 3e5, pi_, 656) < 0.0);
  CHECK(t.mass_rate(ac, rho, 1e5, pi_, 656) == turgor::test::approx(ac * 4e-6 * rho / 656.0 * 1e5));
  CHECK(turgor::OsmoticMassTransfer(8e-6).mass_rate(ac, rho, 1e5, pi_, 656) ==
        turgor::test::approx(2.0 * t.mass_rate(ac, rho, 1e5, pi_, 656)));
}

TEST_CASE("A_c is the total surface of the cylinder, P Z + 2A") {
  const double r = 80e-6, z = 100e-6;
  CHECK(turgor::cylinder_surface_area(2 * 3.141592653589793 * r, z, 3.141592653589793 * r * r) ==
        turgor::test::approx(2 * 3.141592653589793 * r * z + 2 * 3.141592653589793 * r * r));
}

TEST_CASE("permeability must be non-negative") {
  CHECK_THROWS_AS(turgor::OsmoticMassTransfer(-1e-6), turgor::ParameterError);
  CHECK_NOTHROW(turgor::OsmoticMassTransfer(0.0));
}
