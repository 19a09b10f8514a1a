#include "turgor/fluid/smoothing_length.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

TEST_CASE("A.12: h scales with the cell diameter") {
  CHECK(turgor::smoothing_length(160e-6, 145e-6, 6e-6) == turgor::test::approx(6e-6 * 160.0 / 145.0));
  CHECK(turgor::smoothing_length(145e-6, 145e-6, 6e-6) == turgor::test::approx(6e-6));
  CHECK(turgor::length_scale(80e-6, 160e-6) == turgor::test::approx(0.5));
  CHECK_THROWS_AS((void)turgor::length_scale(1e-6, 0.0), turgor::ParameterError);
  CHECK_THROWS_AS((void)turgor::length_scale(-1e-6, 1e-6), turgor::ParameterError);
}
