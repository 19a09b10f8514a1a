#include "turgor/wall/contraction.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

TEST_CASE("A.8: zero at X/X0 = 1 at the fresh length; rest length shortens with drying") {
  const turgor::LinearContraction c(3.2e4, 0.5);
  const double l0p = 5.2e-6;
  CHECK(c.tension(l0p, l0p, 1.0) == 0.0);
  CHECK(c.rest_length(l0p, 0.3) == turgor::test::approx(l0p * (1.0 - 0.5 * 0.7)));
  CHECK(c.tension(l0p, l0p, 0.3) == turgor::test::approx(3.2e4 * l0p * 0.35));
  CHECK(c.tension(c.rest_length(l0p, 0.6), l0p, 0.6) == turgor::test::approx(0.0).scale(1e-12));
  CHECK_THROWS_AS(turgor::LinearContraction(-1.0, 0.5), turgor::ParameterError);
  CHECK_THROWS_AS(turgor::LinearContraction(1.0, 1.5), turgor::ParameterError);
}
