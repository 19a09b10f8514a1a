#include "turgor/wall/dashpot.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

TEST_CASE("A.4: dashpot opposes the relative velocity and is antisymmetric") {
  const turgor::LinearDashpot d(5e-5);
  const turgor::Vec2 v_kj(1.0, -2.0);
  const turgor::Vec2 f = d.force(v_kj);
  CHECK(f.x() == turgor::test::approx(-5e-5));
  CHECK(f.y() == turgor::test::approx(1e-4));
  CHECK((d.force(-v_kj) + f).norm() == 0.0);
  CHECK(turgor::LinearDashpot::from_critical_ratio(0.5, 3.2e3, 1e-12) ==
        turgor::test::approx(0.5 * 2.0 * std::sqrt(3.2e3 * 1e-12)));
  CHECK_THROWS_AS(turgor::LinearDashpot(-1.0), turgor::ParameterError);
}
