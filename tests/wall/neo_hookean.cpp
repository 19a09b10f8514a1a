#include "turgor/wall/neo_hookean.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <cmath>
#include <string>

#include "turgor/wall/concepts.hpp"

static_assert(turgor::WallForce<turgor::NeoHookeanWall>);
struct BadWall {
  double tension() const { return 0; }
};
static_assert(!turgor::WallForce<BadWall>);

TEST_CASE("A.2: no force at lambda = 1, tension when stretched, compression when shortened") {
  const turgor::NeoHookeanWall w(22.3e6, 106.7e-6, 2e-6);
  CHECK(w.tension(1.0) == turgor::test::approx(0.0).scale(1.0));
  CHECK(w.tension(1.1) > 0.0);
  CHECK(w.tension(0.9) < 0.0);
}

TEST_CASE("f(1.10) = 0.358 with alpha from A.3 (0.479 with alpha = 1)") {
  const turgor::NeoHookeanWall w(1.0, 1.0, 1.0);
  CHECK(w.strain_function(1.1) == turgor::test::approx(0.358).epsilon(2e-3));
  // beta = 1 makes alpha = 1 in A.3, and the law must then give the plain 1.1 - 1.1^-5
  const turgor::NeoHookeanWall plain(1.0, 1.0, 1.0, 1.0);
  CHECK(plain.strain_function(1.1) == turgor::test::approx(0.479).epsilon(2e-3));
  CHECK(w.tension(1.1) == turgor::test::approx(w.strain_function(1.1)));
}

TEST_CASE("below lambda = 1 A.2 uses the alpha of the height law (Z = Z0, alpha = 1/lambda)") {
  // The height law's own alpha, Z / (lambda Z0), put into A.2's f = lambda - 1/(alpha^2 lambda^5):
  // the spring and the height then describe one wall on both sides of lambda = 1.
  const turgor::NeoHookeanWall w(1.0, 1.0, 1.0);
  const turgor::WallIncompressibleHeight height{};
  for (double lambda : {0.5, 0.76, 0.9, 0.999, 1.0, 1.05, 1.3}) {
    const double alpha = height.height(lambda, 1.0) / lambda;
    CHECK(w.strain_function(lambda) ==
          turgor::test::approx(lambda - 1.0 / (alpha * alpha * std::pow(lambda, 5))).epsilon(1e-12).scale(1.0));
  }
  CHECK(w.strain_function(0.76) == turgor::test::approx(0.76 - 1.0 / std::pow(0.76, 3)));
}

TEST_CASE("analytic stiffness equals a finite difference of the tension") {
  const turgor::NeoHookeanWall w(22.3e6, 106.7e-6, 2e-6);
  const double l0 = 4.76e-6;
  for (double lambda : {0.6, 0.8, 1.0, 1.1, 1.4}) {
    const double d = 1e-6;
    const double fd = (w.tension(lambda + d) - w.tension(lambda - d)) / (2 * d) / l0;
    CHECK(w.stiffness(lambda, l0) == turgor::test::approx(fd).epsilon(1e-6));
  }
  CHECK(w.strain_function_derivative(1.0) == turgor::test::approx(4.0));
}

TEST_CASE("invalid G, Z0, T0 throw naming the parameter") {
  const auto msg = [](auto f) {
    try {
      f();
    } catch (const turgor::ParameterError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(msg([] { turgor::NeoHookeanWall(0.0, 1e-4, 2e-6); }).find("G [Pa]") != std::string::npos);
  CHECK(msg([] { turgor::NeoHookeanWall(1e6, -1e-4, 2e-6); }).find("Z0") != std::string::npos);
  CHECK(msg([] { turgor::NeoHookeanWall(1e6, 1e-4, 0.0); }).find("T0") != std::string::npos);
  CHECK(msg([] { turgor::NeoHookeanWall(1e6, 1e-4, 1e-6, 2.0); }).find("[0, 1]") !=
        std::string::npos);
}
