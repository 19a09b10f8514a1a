#include "turgor/tissue/case_hardening.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "turgor/tissue/layout.hpp"

TEST_CASE("the paper's profile on the 23-cell tissue at boundary X/X0 = 0.3") {
  const turgor::TissueLayout t = turgor::paper_tissue_layout(1.0);
  const turgor::CaseHardeningProfile profile;  // {1.0, 0.875, 0.75}
  const auto x = turgor::cell_moistures(profile, t.layer, 0.3);
  REQUIRE(x.size() == 23);
  CHECK(x[11] == turgor::test::approx(0.475));  // the centre: 1 - 0.75 * 0.7
  for (std::size_t i = 0; i < 23; ++i) {
    if (t.layer[i] == 0) CHECK(x[i] == turgor::test::approx(0.3));
    if (t.layer[i] == 1) CHECK(x[i] == turgor::test::approx(0.3875));  // 1 - 0.875 * 0.7
  }
  const double expected = (16 * 0.3 + 6 * 0.3875 + 0.475) / 23.0;
  CHECK(turgor::tissue_average_moisture(profile, t.layer, 0.3) == turgor::test::approx(expected).epsilon(1e-14));
  CHECK(turgor::tissue_average_moisture(x) == turgor::test::approx(expected).epsilon(1e-14));
  CHECK(turgor::cell_moisture(profile, 2, 0.3) == turgor::test::approx(0.475));
  CHECK(turgor::cell_moisture(turgor::CaseHardeningProfile::paper(), 1, 0.3) == turgor::test::approx(0.3875));
}

TEST_CASE("any profile, any tissue: 1 - f (1 - x), deeper layers take the last fraction") {
  const turgor::TissueLayout b9 = turgor::block_layout(9, 9, 1.0);
  REQUIRE(*std::max_element(b9.layer.begin(), b9.layer.end()) == 4);
  const turgor::CaseHardeningProfile profile{{0.9, 0.6, 0.5}};
  for (double bx : {0.2, 0.55, 0.8}) {
    const auto x = turgor::cell_moistures(profile, b9.layer, bx);
    double sum = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const int l = b9.layer[i];
      const double f = l == 0 ? 0.9 : l == 1 ? 0.6 : 0.5;  // layers 2, 3, 4 take the last value
      CHECK(x[i] == turgor::test::approx(1.0 - f * (1.0 - bx)).epsilon(1e-14));
      sum += 1.0 - f * (1.0 - bx);
    }
    CHECK(turgor::tissue_average_moisture(profile, b9.layer, bx) ==
          turgor::test::approx(sum / 81.0).epsilon(1e-14));
  }
  CHECK(turgor::cell_moisture(profile, 3, 0.2) == turgor::test::approx(1.0 - 0.5 * 0.8));
  CHECK(turgor::cell_moisture(profile, 4, 0.2) == turgor::test::approx(1.0 - 0.5 * 0.8));
  CHECK(turgor::layer_fraction(profile, 1000) == 0.5);

  // uniform drying: every cell at the boundary state
  const auto u = turgor::cell_moistures(turgor::CaseHardeningProfile::uniform(), b9.layer, 0.4);
  for (double v : u) CHECK(v == turgor::test::approx(0.4));
  CHECK(turgor::tissue_average_moisture(turgor::CaseHardeningProfile::uniform(), b9.layer, 0.4) ==
        turgor::test::approx(0.4));

  // fresh state: X/X0 = 1 everywhere, whatever the profile
  for (const auto& p : {turgor::CaseHardeningProfile{}, profile, turgor::CaseHardeningProfile{{0.0}}}) {
    for (double v : turgor::cell_moistures(p, b9.layer, 1.0)) CHECK(v == 1.0);
  }
}

TEST_CASE("the boundary state for a tissue-average X/X0 inverts the average") {
  const turgor::TissueLayout t = turgor::paper_tissue_layout(1.0);
  const turgor::CaseHardeningProfile profile;
  for (double bx : {0.3, 0.6, 1.0}) {
    const double avg = turgor::tissue_average_moisture(profile, t.layer, bx);
    CHECK(turgor::boundary_moisture_for_average(profile, t.layer, avg) == turgor::test::approx(bx).epsilon(1e-12));
  }
  // the mean fraction of the 23-cell tissue is (16 + 6 * 0.875 + 0.75) / 23: lower averages are
  // out of reach
  const double lowest = 1.0 - (16.0 + 6.0 * 0.875 + 0.75) / 23.0;
  CHECK_THROWS_AS(static_cast<void>(turgor::boundary_moisture_for_average(profile, t.layer, lowest * 0.5)),
                  turgor::ParameterError);
  CHECK_THROWS_AS(static_cast<void>(turgor::boundary_moisture_for_average(
                      turgor::CaseHardeningProfile{{0.0}}, t.layer, 0.5)),
                  turgor::ParameterError);
  CHECK(turgor::boundary_moisture_for_average(turgor::CaseHardeningProfile{{0.0}}, t.layer, 1.0) == 1.0);
}

TEST_CASE("invalid profiles, layers and moisture contents are refused, naming the parameter") {
  const std::vector<int> layers{0, 1, 2};
  auto parameter_of = [](auto&& call) -> std::string {
    try {
      call();
    } catch (const turgor::ParameterError& e) {
      return e.parameter();
    }
    return "(nothing thrown)";
  };
  const turgor::CaseHardeningProfile ok;
  CHECK(parameter_of([&] { static_cast<void>(turgor::cell_moisture(turgor::CaseHardeningProfile{{}}, 0, 0.5)); }) ==
        "case-hardening fractions (count)");
  CHECK(parameter_of([&] {
          static_cast<void>(turgor::cell_moisture(turgor::CaseHardeningProfile{{1.0, 1.2}}, 0, 0.5));
        }) == "case-hardening fractions[1]");
  CHECK(parameter_of([&] {
          static_cast<void>(turgor::cell_moistures(turgor::CaseHardeningProfile{{1.0, 0.9, -0.1}}, layers, 0.5));
        }) == "case-hardening fractions[2]");
  try {
    turgor::validate(turgor::CaseHardeningProfile{{1.0, 1.2}});
    FAIL("expected ParameterError");
  } catch (const turgor::ParameterError& e) {
    CHECK(e.value() == 1.2);
    CHECK(std::string(e.what()).find("fractions[1]") != std::string::npos);
  }
  CHECK(parameter_of([&] { static_cast<void>(turgor::cell_moisture(ok, 0, 0.0)); }) == "boundary X/X0");
  CHECK(parameter_of([&] { static_cast<void>(turgor::cell_moisture(ok, 0, 1.1)); }) == "boundary X/X0");
  CHECK(parameter_of([&] { static_cast<void>(turgor::cell_moistures(ok, layers, -0.2)); }) == "boundary X/X0");
  CHECK(parameter_of([&] { static_cast<void>(turgor::cell_moisture(ok, -1, 0.5)); }) == "layer");
  CHECK(parameter_of([&] { static_cast<void>(turgor::tissue_average_moisture(ok, std::vector<int>{}, 0.5)); }) ==
        "cell count (layers)");
  CHECK(parameter_of([&] { static_cast<void>(turgor::tissue_average_moisture(std::vector<double>{})); }) ==
        "cell count");
  CHECK(parameter_of([&] { static_cast<void>(turgor::boundary_moisture_for_average(ok, layers, 0.0)); }) ==
        "tissue-average X/X0");
  CHECK_NOTHROW(turgor::validate(turgor::CaseHardeningProfile{{0.0, 1.0}}));
}
