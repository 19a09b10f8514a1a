#include "turgor/fluid/tait.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <cmath>
#include <string>

#include "turgor/fluid/concepts.hpp"

using turgor::TaitEquationOfState;

static_assert(turgor::EquationOfState<TaitEquationOfState>);
struct NotAnEos {
  double pressure(double) const { return 0.0; }
};
static_assert(!turgor::EquationOfState<NotAnEos>);

TEST_CASE("Tait EOS (A.13): P = P_T at rho0 and the 7th-power law away from it") {
  const TaitEquationOfState eos(1000.0, 3.0e6);
  CHECK(eos.pressure(1000.0, 2.0e5) == turgor::test::approx(2.0e5).epsilon(1e-15));
  CHECK(eos.pressure(1000.0, 0.0) == turgor::test::approx(0.0).scale(1.0));  // exact 0 up to 1 Pa
  const double rho = 1010.0;
  CHECK(eos.pressure(rho, 2.0e5) == turgor::test::approx(2.0e5 + 3.0e6 * (std::pow(1.01, 7) - 1.0)));
  // below rho0 the fluid goes into tension relative to P_T
  CHECK(eos.pressure(990.0, 0.0) < 0.0);
}

TEST_CASE("Tait EOS sound speed is sqrt(dP/drho)") {
  const TaitEquationOfState eos(1000.0, 3.0e6);
  CHECK(eos.sound_speed(1000.0) == turgor::test::approx(std::sqrt(7.0 * 3.0e6 / 1000.0)));
  const double rho = 1003.0, d = 1e-4;
  const double dpdrho = (eos.pressure(rho + d, 0.0) - eos.pressure(rho - d, 0.0)) / (2 * d);
  CHECK(eos.sound_speed(rho) == turgor::test::approx(std::sqrt(dpdrho)).epsilon(1e-7));
}

TEST_CASE("Tait EOS rejects non-positive rho0 and K, naming them") {
  for (double bad : {0.0, -1.0, static_cast<double>(NAN)}) {
    try {
      TaitEquationOfState eos(bad, 3e6);
      FAIL("no throw");
    } catch (const turgor::ParameterError& e) {
      CHECK(std::string(e.what()).find("rho0") != std::string::npos);
      CHECK(std::string(e.what()).find("(0, inf)") != std::string::npos);
    }
    CHECK_THROWS_AS(TaitEquationOfState(1000.0, bad), turgor::ParameterError);
  }
  try {
    TaitEquationOfState eos(1000.0, -5.0);
  } catch (const turgor::Error& e) {
    CHECK(std::string(e.what()).find("K [Pa]") != std::string::npos);
    CHECK(std::string(e.what()).find("-5") != std::string::npos);
  }
}
