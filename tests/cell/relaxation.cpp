#include "turgor/cell/relaxation.hpp"

#include <doctest/doctest.h>

#include <stop_token>
#include <string>

#include "turgor/cell/cell.hpp"
#include "turgor/materials/apple.hpp"

TEST_CASE("a relaxation that hits its step cap reports step_cap with the residuals, no exception") {
  turgor::Cell cell(turgor::materials::apple(24));
  turgor::RelaxationSettings s;
  s.max_steps = 1000;
  s.check_interval = 100;
  s.window_steps = 500;
  const turgor::RelaxationReport r = turgor::relax(cell, s);
  CHECK(r.status == turgor::RelaxationStatus::step_cap);
  CHECK_FALSE(r.converged());
  CHECK(r.steps == 1000);
  CHECK(r.area_drift > s.area_drift_tolerance);  // the hexagon is still inflating
  const std::string msg = turgor::outcome_message(r, s);
  CHECK(msg.find("max_steps = 1000") != std::string::npos);
  CHECK(msg.find("area drift") != std::string::npos);
  CHECK(turgor::name(r.status) == "step_cap");
}

TEST_CASE("a relaxation that converges says so in its status") {
  turgor::Cell cell(turgor::materials::apple(24));
  const turgor::RelaxationReport r = turgor::relax(cell);
  CHECK(r.status == turgor::RelaxationStatus::converged);
  CHECK(r.converged());
  CHECK(r.area_drift < turgor::RelaxationSettings{}.area_drift_tolerance);
  CHECK(turgor::outcome_message(r, {}).find("converged after") != std::string::npos);
}

TEST_CASE("the observer sees every check and a stop request ends the run between steps") {
  turgor::Cell cell(turgor::materials::apple(24));
  turgor::RelaxationSettings s;
  s.max_steps = 100000;
  s.check_interval = 50;
  s.window_steps = 100;
  std::stop_source source;
  int calls = 0;
  s.observer = [&](const turgor::RelaxationProgress& p) {
    ++calls;
    CHECK(p.steps == static_cast<std::size_t>(calls) * 50);
    CHECK(p.dt > 0.0);
    if (calls == 4) source.request_stop();
  };
  const auto r = turgor::relax(cell, s, source.get_token());
  CHECK(r.status == turgor::RelaxationStatus::stopped);
  CHECK_FALSE(r.converged());
  CHECK(r.steps == 200);
  CHECK(calls == 4);
}

TEST_CASE("invalid relaxation settings are refused by name") {
  turgor::Cell cell(turgor::materials::apple(24));
  turgor::RelaxationSettings s;
  s.window_steps = 10;
  s.check_interval = 100;
  CHECK_THROWS_WITH_AS((void)turgor::relax(cell, s), doctest::Contains("window_steps"), turgor::ParameterError);
  s = {};
  s.dt_factor = 0.0;
  CHECK_THROWS_WITH_AS((void)turgor::relax(cell, s), doctest::Contains("dt_factor"), turgor::ParameterError);
}

TEST_CASE("a blow-up is reported as InstabilityError naming the step") {
  turgor::Cell cell(turgor::materials::apple(24));
  turgor::RelaxationSettings s;
  s.fixed_dt = 50.0 * cell.time_step_limits().stable();
  s.check_interval = 10;
  s.window_steps = 10;
  s.max_steps = 20000;
  CHECK_THROWS_WITH_AS((void)turgor::relax(cell, s), doctest::Contains("at step"), turgor::InstabilityError);
}
