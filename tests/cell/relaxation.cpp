#include "turgor/cell/relaxation.hpp"

#include <doctest/doctest.h>

#include <stop_token>

#include "turgor/cell/cell.hpp"
#include "turgor/materials/apple.hpp"

TEST_CASE("a relaxation that hits its step cap throws ConvergenceError with the residuals") {
  turgor::Cell cell(turgor::materials::apple(24));
  turgor::RelaxationSettings s;
  s.max_steps = 1000;
  s.check_interval = 100;
  s.window_steps = 500;
  try {
    (void)turgor::relax(cell, s);
    FAIL("expected ConvergenceError");
  } catch (const turgor::ConvergenceError& e) {
    CHECK(e.steps() == 1000);
    CHECK(e.area_drift() > s.area_drift_tolerance);  // the hexagon is still inflating
    CHECK(std::string(e.what()).find("max_steps = 1000") != std::string::npos);
  }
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
  CHECK(r.stopped);
  CHECK_FALSE(r.converged);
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
