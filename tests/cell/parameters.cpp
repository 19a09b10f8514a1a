#include "turgor/cell/parameters.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "turgor/cell/cell.hpp"
#include "turgor/materials/apple.hpp"
#include "turgor/cell/state.hpp"
#include "turgor/tissue/parameters.hpp"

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
  // trial: 2.4e-10 N m at P_amb = 0; f0 carries the absolute load (P_T0 + P_amb) dx Z0 r0
  CHECK(d.contact_strength == turgor::test::approx(2.4e-10 * (p.turgor + p.ambient_pressure) / p.turgor).epsilon(0.05));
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
  CHECK_THROWS_WITH_AS(cell.set_state(s), doctest::Contains("Pi [Pa]"), turgor::ParameterError);
  s = cell.state();
  s.permeability = -1.0;
  CHECK_THROWS_WITH_AS(cell.set_state(s), doctest::Contains("L_p"), turgor::ParameterError);
}

TEST_CASE("the field tables name every parameter once, and validate() checks each one's range") {
  std::vector<std::string_view> names, keys;
  for (const auto& f : turgor::cell_fields) {
    names.push_back(f.name);
    keys.push_back(f.scene.key);
  }
  std::sort(names.begin(), names.end());
  std::sort(keys.begin(), keys.end());
  CHECK(std::adjacent_find(names.begin(), names.end()) == names.end());
  CHECK(std::adjacent_find(keys.begin(), keys.end()) == keys.end());
  // One field per member: the fields' sizes account for the struct up to its padding (one int
  // and one bool padded to 8 bytes each); a member missing from the table leaves 8 more.
  std::size_t bytes = 0;
  for (const auto& f : turgor::cell_fields)
    bytes += f.is_bool() ? sizeof(bool) : f.is_integer() ? sizeof(int) : sizeof(double);
  CHECK(bytes <= sizeof(turgor::CellParameters));
  CHECK(sizeof(turgor::CellParameters) - bytes < sizeof(double) * 2);

  for (const auto& f : turgor::cell_fields) {
    if (f.is_bool()) continue;
    CAPTURE(f.name);
    turgor::CellParameters p = turgor::materials::apple(48);
    CHECK_NOTHROW(f.check(f.get(p)));
    std::visit(
        [&](auto member) {
          using T = std::remove_reference_t<decltype(p.*member)>;
          if constexpr (std::is_same_v<T, int>) p.*member = static_cast<int>(f.range.lo) - 1;
          else if constexpr (std::is_same_v<T, double>) p.*member = std::nan("");
        },
        f.member);
    const std::string msg = error_of([&] { p.validate(); });
    CAPTURE(msg);
    CHECK(msg.find(std::string("'").append(f.label()).append("'")) != std::string::npos);
    CHECK(msg.find(f.range.text()) != std::string::npos);
  }
}

namespace {
/// Records the names and types an archive is given.
struct NameRecorder {
  std::vector<std::string> names;
  template <class T>
  void operator()(std::string_view name, T&) {
    names.emplace_back(name);
  }
};
}  // namespace

TEST_CASE("visit_fields passes every field as cell.<name>, in table order") {
  turgor::CellParameters p;
  NameRecorder r;
  turgor::visit_fields(r, p);
  REQUIRE(r.names.size() == turgor::cell_fields.size());
  for (std::size_t i = 0; i < r.names.size(); ++i)
    CHECK(r.names[i] == std::string("cell.").append(turgor::cell_fields[i].name));
  CHECK(r.names.front() == "cell.wall_particles");
  CHECK(r.names.back() == "cell.attraction_cutoff_ratio");
  turgor::TissueParameters t;
  NameRecorder rt;
  turgor::visit_fields(rt, t);
  CHECK(rt.names == std::vector<std::string>{"tissue.pectin_thickness", "tissue.pectin_stiffness_ratio",
                                             "tissue.contact_strength_ratio", "tissue.pectin_damping_ratio"});
}

TEST_CASE("ranges print as the messages have always read") {
  CHECK(turgor::range::positive().text() == "(0, inf)");
  CHECK(turgor::range::non_negative().text() == "[0, inf)");
  CHECK(turgor::range::non_positive().text() == "(-inf, 0]");
  CHECK(turgor::range::closed(1e-3, 1e6).text() == "[0.001, 1e+06]");
  CHECK(turgor::range::half_open(0.0, 1.0).text() == "(0, 1]");
  CHECK(turgor::range::at_least(12, "why").text() == "[12, inf): why");
  CHECK_FALSE(turgor::range::non_negative().contains(std::numeric_limits<double>::infinity()));
  CHECK(turgor::range::closed(0.0, 1.0).contains(1.0));
  CHECK_FALSE(turgor::range::above(1.0).contains(1.0));
}

TEST_CASE("CellState: its field table checks each value and names it as the checkpoint does") {
  turgor::CellState s;
  CHECK_NOTHROW(s.validate());
  s.x_over_x0 = 0.0;
  CHECK_THROWS_WITH_AS(s.validate(), doctest::Contains("X/X0' = 0 is invalid; valid range: (0, 1]"),
                       turgor::ParameterError);
  s = {};
  s.turgor = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(s.validate(), turgor::ParameterError);
  s = {};
  s.attraction_cutoff_ratio = 1.0;
  CHECK_THROWS_WITH_AS(s.validate(), doctest::Contains("(1, inf)"), turgor::ParameterError);
  NameRecorder r;
  turgor::visit_fields(r, s);
  CHECK(r.names == std::vector<std::string>{"state.x_over_x0", "state.turgor", "state.osmotic_potential",
                                            "state.permeability", "state.attraction_strength_ratio",
                                            "state.attraction_cutoff_ratio", "state.outflow_only"});
}
