#include "turgor/wall/lennard_jones.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <cmath>

#include "turgor/wall/concepts.hpp"

static_assert(turgor::PairForce<turgor::LennardJonesRepulsion>);
static_assert(turgor::PairForce<turgor::LennardJonesAttraction>);

TEST_CASE("A.6 repulsion: f0 [(r0/r)^8 - (r0/r)^4] / r^2 inside r0, zero outside") {
  const double f0 = 2.4e-10, r0 = 2.4e-6;
  const turgor::LennardJonesRepulsion lj(f0, r0);
  for (double frac : {0.5, 0.8, 0.95, 0.999}) {
    const double r = frac * r0;
    const double expected = f0 * (std::pow(r0 / r, 8) - std::pow(r0 / r, 4)) / (r * r);
    CHECK(lj.factor(r * r) == turgor::test::approx(expected).epsilon(1e-12));
    CHECK(lj.factor(r * r) > 0.0);
  }
  CHECK(lj.factor(r0 * r0) == 0.0);
  CHECK(lj.factor(1.5 * r0 * 1.5 * r0) == 0.0);
}

TEST_CASE("radial stiffness matches a finite difference of the force magnitude") {
  const double f0 = 2.4e-10, r0 = 2.4e-6;
  const turgor::LennardJonesRepulsion lj(f0, r0);
  const auto force = [&](double r) { return lj.factor(r * r) * r; };
  const double r = 0.9 * r0, d = 1e-6 * r0;
  CHECK(lj.stiffness(0.9) == turgor::test::approx(std::abs(force(r + d) - force(r - d)) / (2 * d)).epsilon(1e-5));
}

TEST_CASE("attraction continues the 8-4 law beyond ra up to rc, joining repulsion continuously") {
  const double f0 = 1e-10, ra = 2e-6, rc = 6e-6;
  const turgor::LennardJonesAttraction a(f0, ra, rc);
  const turgor::LennardJonesRepulsion rep(f0, ra);
  CHECK(a.factor(ra * ra * 0.9) == 0.0);
  CHECK(a.factor(rc * rc * 1.01) == 0.0);
  // the untapered 8-4 tail times (1 - u^2)^2
  for (double r : {1.1 * ra, std::pow(2.0, 0.25) * ra, 2.5 * ra}) {
    const double u = (r - ra) / (rc - ra);
    const double tail = f0 * (std::pow(ra / r, 8) - std::pow(ra / r, 4)) / (r * r);
    CHECK(a.factor(r * r) == turgor::test::approx(tail * (1 - u * u) * (1 - u * u)));
  }
  // the force vanishes continuously at the cutoff (no jump for a particle crossing rc)
  const double below = rc * (1.0 - 1e-6);
  CHECK(std::abs(a.factor(below * below) * below) < 1e-9 * f0 / ra);
  for (double r : {1.2 * ra, 2.0 * ra, 2.9 * ra}) CHECK(a.factor(r * r) < 0.0);
  const double e = 1e-9 * ra;
  CHECK(std::abs(rep.factor((ra - e) * (ra - e)) - a.factor((ra + e) * (ra + e))) < 1e-6 * f0 / (ra * ra));
  CHECK_THROWS_AS(turgor::LennardJonesAttraction(f0, ra, ra), turgor::ParameterError);
  CHECK_THROWS_AS(turgor::LennardJonesRepulsion(-1.0, ra), turgor::ParameterError);
  CHECK_THROWS_AS(turgor::LennardJonesRepulsion(f0, 0.0), turgor::ParameterError);
}
