#include "turgor/fluid/height.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <cmath>

#include "turgor/fluid/concepts.hpp"

static_assert(turgor::HeightLaw<turgor::FixedHeight>);
static_assert(turgor::HeightLaw<turgor::WallIncompressibleHeight>);
struct BadHeight {
  int height(double) const { return 0; }
};
static_assert(!turgor::HeightLaw<BadHeight>);

TEST_CASE("alpha of A.3 solves its defining quadratic y^2 - beta y + (beta - 1)/lambda^6 = 0") {
  for (double beta : {0.0, 0.5, 1.0}) {
    for (double lambda : {0.5, 0.8, 1.0, 1.1, 1.5, 2.0}) {
      const double a = turgor::out_of_plane_stretch(lambda, beta);
      const double y = a * a;
      CHECK(y * y - beta * y + (beta - 1.0) / std::pow(lambda, 6) ==
            turgor::test::approx(0.0).epsilon(1e-12).scale(1.0));
    }
  }
  CHECK(turgor::out_of_plane_stretch(1.0) == turgor::test::approx(1.0));
}

TEST_CASE("alpha*lambda has its minimum 1 at lambda = 1 (why A.17 is not used below 1)") {
  const auto al = [](double l) { return turgor::out_of_plane_stretch(l) * l; };
  CHECK(al(1.0) == turgor::test::approx(1.0));
  for (double l : {0.6, 0.8, 0.95, 1.05, 1.1, 1.3}) CHECK(al(l) > 1.0);
  // closed-form check at lambda = 1.1 (beta = 0.5): alpha^2 = (0.5 + sqrt(0.25 + 2/1.1^6))/2
  const double a2 = 0.5 * (0.5 + std::sqrt(0.25 + 2.0 / std::pow(1.1, 6)));
  CHECK(al(1.1) == turgor::test::approx(std::sqrt(a2) * 1.1));
}

TEST_CASE("height laws") {
  const double z0 = 100e-6;
  CHECK(turgor::FixedHeight{}.height(1.3, z0) == z0);
  const turgor::WallIncompressibleHeight law{};
  CHECK(law.height(0.7, z0) == z0);
  CHECK(law.height(1.0, z0) == turgor::test::approx(z0));
  CHECK(law.height(1.1, z0) == turgor::test::approx(turgor::out_of_plane_stretch(1.1) * 1.1 * z0));
  CHECK(law.height(1.1, z0) > z0);
}

TEST_CASE("A.16's dZ/dt: the backward difference over the last step, zero before the first") {
  CHECK(turgor::height_rate(1.2e-4, 1.0e-4, 2e-9) == doctest::Approx(0.2e-4 / 2e-9).epsilon(1e-12));
  CHECK(turgor::height_rate(1.0e-4, 1.2e-4, 2e-9) < 0.0);
  CHECK(turgor::height_rate(1.2e-4, 1.0e-4, 0.0) == 0.0);
  CHECK(turgor::height_rate(1.0e-4, 1.0e-4, 1e-9) == 0.0);
}
