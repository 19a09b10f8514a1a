// The osmosis and force time-step limits (time_step.hpp). The osmosis rate lambda is checked against the
// explicit update's stability bound lambda dt < 2 — stable at the limit (lambda dt = 1),
// unstable at 3x it — in a cell whose permeability is raised until osmosis sets dt.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "turgor/turgor.hpp"

namespace {

/// A fresh apple cell at 24 wall particles with L_p scaled by `lp_scale`, a few steps in.
turgor::Cell permeable_cell(double lp_scale) {
  turgor::CellParameters p = turgor::materials::apple(24);
  p.permeability *= lp_scale;
  turgor::Cell cell(p);
  return cell;
}

}  // namespace

TEST_CASE("osmosis limit: not binding in the apple preset at the paper's resolution") {
  // The limit goes as 1 / (L_p c^2), the acoustic one as h / c. With K = 60 MPa, measured:
  // at 96 wall particles osmosis 12.0 ns against the acoustic 2.39 ns (5.0x); at 48, 11.7
  // against 4.77 ns (2.4x); at 24 the two tie (9.34 and 9.55 ns) and osmosis sets dt. With
  // K = 6 MPa it was 5.9x at 24 wall particles.
  turgor::CellParameters p = turgor::materials::apple(96);
  const turgor::Cell cell(p);
  const turgor::TimeStepLimits t = cell.time_step_limits();
  CHECK(std::isfinite(t.osmosis));
  CHECK(t.osmosis > 4.0 * t.stable());
  CHECK(t.limiting() != std::string("osmosis"));
}

TEST_CASE("osmosis limit: scales as 1 / L_p, and a closed wall has none") {
  const double base = permeable_cell(1.0).time_step_limits().osmosis;
  CHECK(permeable_cell(10.0).time_step_limits().osmosis == doctest::Approx(base / 10.0).epsilon(1e-12));
  CHECK(std::isinf(permeable_cell(0.0).time_step_limits().osmosis));
  // A model without mass transfer has no osmosis limit whatever L_p.
  struct Closed : turgor::DefaultCellPolicies {
    using particle_terms = turgor::TermList<>;  // no mass transfer
  };
  turgor::CellParameters p = turgor::materials::apple(24);
  p.permeability *= 1e4;
  CHECK(std::isinf(turgor::BasicCell<Closed>(p).time_step_limits().osmosis));
}

TEST_CASE("osmosis limit: stable at the limit, unstable at 3x it (lambda dt = 3 > 2)") {
  // L_p x 1e4: osmosis now sets dt by a wide margin over every mechanical limit.
  const double scale = 1e4;
  {
    turgor::Cell cell = permeable_cell(scale);
    const turgor::TimeStepLimits t = cell.time_step_limits();
    REQUIRE(t.limiting() == std::string("osmosis"));
    turgor::RelaxationSettings s;
    s.max_steps = 4000;
    s.max_dt_reductions = 0;  // any runaway is a failure, not a rescue
    s.dt_update_interval = 10;
    (void)turgor::relax(cell, s);  // the cap is fine: the point is that nothing blew up
    for (double rho : cell.fluid().density) REQUIRE(std::isfinite(rho));
    CHECK(cell.density_error() < 0.05);
  }
  {
    turgor::Cell cell = permeable_cell(scale);
    const double dt = 3.0 * cell.time_step_limits().osmosis;
    turgor::RelaxationSettings s;
    // The runaway grows from round-off and saturates before it stops the run: the guard fired
    // after 3,840-5,850 steps (K 3 or 6 MPa, P_amb 0 or 101 kPa); 20,000 leaves room.
    s.max_steps = 20000;
    s.fixed_dt = dt;
    s.max_dt_reductions = 0;
    CHECK_THROWS_AS(turgor::relax(cell, s), turgor::InstabilityError);
  }
}

TEST_CASE("osmosis limit: the derived rate is sharp — the pressure mode turns unstable at lambda dt = 2") {
  // Measured once by hand at L_p x 1e4: 4,000 steps at 1.95 / lambda leave a density error of
  // 9e-7, at 2.05 / lambda 4e-3. Bracketing the bound between 1.9 and 2.2 pins the derived
  // lambda to within about 10 %: a wrong factor in it (rho, n_f, the surface) fails here.
  // On the leapfrog; the predictor leapfrog's bound is lambda dt = 1 (below).
  const auto density_error_at = [](double lambda_dt, turgor::TimeIntegrator integrator = turgor::TimeIntegrator::leapfrog) {
    turgor::Cell cell = permeable_cell(1e4);
    turgor::RelaxationSettings s;
    s.integrator = integrator;
    s.max_steps = 4000;
    s.fixed_dt = lambda_dt * cell.time_step_limits().osmosis;
    s.max_dt_reductions = 0;
    (void)turgor::relax(cell, s);  // ends at the cap
    return cell.density_error();
  };
  CHECK(density_error_at(1.9) < 1e-5);
  CHECK(density_error_at(2.2) > 1e-3);
  // The predictor leapfrog kicks with the rates of the predicted values: stable below
  // lambda dt = 1 (tests/integrators/leapfrog.cpp), which stable_for_predictor() halves the
  // osmosis limit for.
  CHECK(density_error_at(0.9, turgor::TimeIntegrator::predictor_leapfrog) < 1e-5);
  bool unstable = false;
  try {
    unstable = density_error_at(1.2, turgor::TimeIntegrator::predictor_leapfrog) > 1e-3;
  } catch (const turgor::InstabilityError&) {
    unstable = true;  // a guard stopped it
  }
  CHECK(unstable);
}

TEST_CASE("force limit: 0.25 sqrt(h / |a|max) of the fluid, finite from the first step") {
  const turgor::Cell cell = permeable_cell(1.0);
  double a_max = 0.0;
  for (const turgor::Vec2& a : cell.fluid().acceleration) a_max = std::max(a_max, a.norm());
  REQUIRE(a_max > 0.0);  // the lattice start is not in balance
  CHECK(cell.time_step_limits().force ==
        doctest::Approx(0.25 * std::sqrt(cell.smoothing_length() / a_max)).epsilon(1e-12));
}

TEST_CASE("force limit: the 192-particle apple cell starts at the stable dt (it blew up without it)") {
  // The lattice rule leaves a fluid particle 0.21 dx from the wall at 192 wall particles, deep
  // in the LJ range (r0 = 0.5 dx): without the force limit the first 10 steps at the stable dt
  // compressed it to |rho/rho0 - 1| = 0.41 and the density guard stopped the run.
  turgor::Cell cell(turgor::materials::apple(192));
  CHECK(cell.time_step_limits().limiting() == std::string("force"));
  turgor::RelaxationSettings s;
  s.max_steps = 300;
  s.max_dt_reductions = 0;
  // The start is still a violent transient (density error about 0.11 at step 300, settling
  // later: the same cell relaxes through X/X0 = 0.3); what must hold is that no guard fires.
  CHECK(turgor::relax(cell, s).status == turgor::RelaxationStatus::step_cap);
  CHECK(cell.density_error() < s.max_density_error);
}

TEST_CASE("the predictor's stable step halves the damping and decay limits, and names the one that binds") {
  turgor::TimeStepLimits t;
  t.acoustic = 1.0e-9;
  t.viscous = 1.5e-9;  // binds only once halved
  t.wall_spring = 1.2e-9;
  CHECK(t.stable() == 1.0e-9);
  CHECK(t.limiting() == std::string("acoustic"));
  CHECK(t.stable_for_predictor() == 0.75e-9);
  CHECK(t.limiting_for_predictor() == std::string("viscous"));
  t.dashpot = 0.9e-9;  // binds in both
  CHECK(t.limiting() == std::string("dashpot"));
  CHECK(t.stable_for_predictor() == 0.45e-9);
  CHECK(t.limiting_for_predictor() == std::string("dashpot"));
  t.dashpot = t.viscous = INFINITY;
  t.osmosis = 1.8e-9;
  CHECK(t.limiting() == std::string("acoustic"));
  CHECK(t.limiting_for_predictor() == std::string("osmosis"));
}
