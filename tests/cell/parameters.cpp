#include "turgor/cell/parameters.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <functional>
#include <string>

#include "turgor/cell/cell.hpp"
#include "turgor/materials/apple.hpp"

namespace {
/// Returns the message of the ParameterError `f` throws, or "" if it throws nothing.
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const turgor::ParameterError& e) {
    return e.what();
  }
  return {};
}
void expect_refused(void (*set)(turgor::CellParameters&), const std::string& name,
                    const std::string& value, const std::string& range) {
  turgor::CellParameters p = turgor::materials::apple(48);
  set(p);
  const std::string msg = error_of([&] { turgor::Cell cell(p); });
  CAPTURE(name);
  CAPTURE(msg);
  CHECK(msg.find(name) != std::string::npos);
  CHECK(msg.find(value) != std::string::npos);
  CHECK(msg.find(range) != std::string::npos);
}
}  // namespace

TEST_CASE("a cell with an invalid primary parameter is refused with name, value and range") {
  expect_refused([](auto& p) { p.smoothing_ratio = 0.0; }, "smoothing_ratio", "= 0", "[0.5, 3]");
  expect_refused([](auto& p) { p.compression_modulus = -1e6; }, "K [Pa]", "-1000000", "(0, inf)");
  expect_refused([](auto& p) { p.shear_modulus = 0.0; }, "G [Pa]", "= 0", "(0, inf)");
  expect_refused([](auto& p) { p.turgor = 0.0; }, "P_T0", "= 0", "(0, inf)");
  expect_refused([](auto& p) { p.height = -1e-6; }, "Z0", "-1e-06", "(0, inf)");
  expect_refused([](auto& p) { p.fluid_density = 0.0; }, "rho0", "= 0", "(0, inf)");
  expect_refused([](auto& p) { p.wall_density = -5.0; }, "wall_density", "-5", "(0, inf)");
  expect_refused([](auto& p) { p.wall_thickness = 0.0; }, "T0", "= 0", "(0, inf)");
  expect_refused([](auto& p) { p.hexagon_perimeter = 0.0; }, "hexagon_perimeter", "= 0", "(0, inf)");
  expect_refused([](auto& p) { p.wall_particles = 8; }, "wall_particles", "= 8", "[12, inf)");
  expect_refused([](auto& p) { p.osmotic_potential = 1e5; }, "osmotic_potential", "100000", "(-inf, 0]");
  expect_refused([](auto& p) { p.permeability = -1.0; }, "L_p", "-1", "[0, inf)");
  expect_refused([](auto& p) { p.contraction_ratio = 1.5; }, "a/b", "1.5", "[0, 1]");
  expect_refused([](auto& p) { p.viscosity = -0.1; }, "mu [Pa s]", "-0.1", "[0, inf)");
  expect_refused([](auto& p) { p.attraction_cutoff_ratio = 1.0; }, "attraction_cutoff_ratio", "= 1", "(1, inf)");
  expect_refused([](auto& p) { p.fluid_wall_contact_ratio = 0.0; }, "fluid_wall_contact_ratio", "= 0", "(0, 1]");
}

TEST_CASE("every ParameterError is a turgor::Error") {
  turgor::CellParameters p = turgor::materials::apple(48);
  p.compression_modulus = 0.0;
  CHECK_THROWS_AS(turgor::Cell{p}, turgor::Error);
}

TEST_CASE("derived numerics follow the stated formulas") {
  const turgor::CellParameters p = turgor::materials::apple(96);
  const turgor::DerivedNumerics d = turgor::derive_numerics(p);
  CHECK(d.segment_length == turgor::test::approx(p.hexagon_perimeter / 96));
  CHECK(d.segment_length * 1e6 == turgor::test::approx(4.760).epsilon(1e-3));
  CHECK(d.fluid_mass == turgor::test::approx(2.42e-12).epsilon(5e-3));  // trial cell, docs/parameters.md
  CHECK(d.wall_mass == turgor::test::approx(1.0e-12).epsilon(2e-2));
  CHECK(d.smoothing_length == turgor::test::approx(1.3 * d.spacing));
  CHECK(d.bending_stiffness == turgor::test::approx(2e-9).epsilon(0.05));  // trial: 2e-9 N m
  CHECK(d.contact_strength == turgor::test::approx(2.4e-10).epsilon(0.05));  // trial: 2.4e-10 N m
  // k_wc = 10 k_w(lambda0) = 3.2e4 N/m at the paper's resolution (the trial cell, docs/parameters.md)
  CHECK(d.contraction_stiffness == turgor::test::approx(3.2e4).epsilon(0.05));
}

TEST_CASE("masses, X/X0 and imposed states outside their ranges are refused by name") {
  turgor::Cell cell(turgor::materials::apple(24));
  CHECK_THROWS_WITH_AS(cell.set_wall_mass(0.0), doctest::Contains("wall particle mass"), turgor::ParameterError);
  CHECK_THROWS_WITH_AS(cell.set_wall_mass(-1e-12), doctest::Contains("(0, inf)"), turgor::ParameterError);
  CHECK_THROWS_WITH_AS(cell.rescale_fluid_mass(0.0), doctest::Contains("fluid mass factor"), turgor::ParameterError);
  turgor::CellState s = cell.state();
  s.x_over_x0 = 0.0;
  CHECK_THROWS_WITH_AS(cell.set_state(s), doctest::Contains("X/X0' = 0 is invalid; valid range: (0, 1]"), turgor::ParameterError);
  s.x_over_x0 = 1.01;
  CHECK_THROWS_WITH_AS(cell.set_state(s), doctest::Contains("1.01"), turgor::ParameterError);
  s = cell.state();
  s.osmotic_potential = 10.0;
  CHECK_THROWS_WITH_AS(cell.set_state(s), doctest::Contains("osmotic potential"), turgor::ParameterError);
  s = cell.state();
  s.permeability = -1.0;
  CHECK_THROWS_WITH_AS(cell.set_state(s), doctest::Contains("L_p"), turgor::ParameterError);
}
