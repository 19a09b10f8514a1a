// Physics of one relaxed cell against analytic answers: Young-Laplace, osmotic equilibrium,
// the round-cell balance of the osmotic dried states, conservation laws, and the
// integrator's observed order on the real system.
#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <cmath>
#include <cstdio>
#include <random>

#include "turgor/cell/cell.hpp"
#include "turgor/cell/drying.hpp"
#include "turgor/cell/relaxation.hpp"
#include "turgor/cell/round_cell.hpp"
#include "turgor/materials/apple.hpp"

namespace {

/// The fresh apple cell at the paper's resolution, relaxed once for all test cases here.
const turgor::Cell& fresh_cell() {
  static const turgor::Cell cell = [] {
    turgor::Cell c(turgor::materials::apple(96));
    const auto r = turgor::relax(c);
    MESSAGE("fresh relaxation (96 wall particles): " << r.steps << " steps, dt " << r.dt * 1e9
                                                      << " ns set by " << r.limits.limiting());
    c.set_fresh_reference();
    return c;
  }();
  return cell;
}

double laplace_ratio(const turgor::Cell& c) {
  const double radius = 0.5 * c.shape().feret_diameter;
  return c.mean_wall_tension() / (c.mean_pressure() * radius * c.height());
}

}  // namespace

TEST_CASE("relaxed fresh cell: Young-Laplace, turgor = |Pi|, density, containment, size") {
  const turgor::Cell& c = fresh_cell();
  const double lr = laplace_ratio(c);
  MESSAGE("Young-Laplace ratio (mean wall tension / P R Z) = " << lr);
  CHECK(lr == turgor::test::approx(1.0).epsilon(0.03));
  CHECK(c.mean_pressure() == turgor::test::approx(-c.parameters().osmotic_potential).epsilon(0.02));
  CHECK(c.density_error() < 0.01);
  CHECK(c.escaped_fluid_count() == 0);
  // the hexagon was sized so the relaxed apple cell has the measured Feret diameter
  const double d_um = c.shape().feret_diameter * 1e6;
  MESSAGE("fresh Feret diameter " << d_um << " um, area " << c.shape().area * 1e12 << " um^2");
  CHECK(d_um > 150.0);
  CHECK(d_um < 170.0);
}

TEST_CASE("fresh cell matches the analytic round-cell radius (Neo-Hookean wall, A.17 height)") {
  const turgor::Cell& c = fresh_cell();
  const auto& p = c.parameters();
  const turgor::WallIncompressibleHeight law{};
  const double r = turgor::solve_round_cell(p, {p.turgor, 1.0, 0.0},
                                            [&](double l) { return law.height(l, p.height); });
  const double a = turgor::regular_polygon_area(p.wall_particles, r);
  MESSAGE("fresh area: simulated " << c.shape().area * 1e12 << " um^2, analytic " << a * 1e12);
  // the fluid's pressure boundary sits a fraction of dx inside the wall (see the Laplace
  // ratio), so the simulated cell is slightly smaller than the analytic one (0.5 % measured).
  CHECK(c.shape().area == turgor::test::approx(a).epsilon(0.01));
}

TEST_CASE("osmotic dried states follow the analytic round-cell balance within 0.01 in A/A0") {
  turgor::Cell c = fresh_cell();
  const auto& p = c.parameters();
  const double a0 = c.shape().area;
  const turgor::WallIncompressibleHeight law{};
  const auto height = [&](double l) { return law.height(l, p.height); };
  const double r0 = turgor::solve_round_cell(p, {p.turgor, 1.0, 0.0}, height);
  const double a0_analytic = turgor::regular_polygon_area(p.wall_particles, r0);
  const double l0_analytic = 2.0 * r0 * std::sin(turgor::pi / p.wall_particles);
  double previous = 1.0;
  for (double x : {0.6, 0.3}) {
    turgor::prepare_dried_state(c, x, turgor::OsmoticDrying{});
    const auto rep = turgor::relax(c);
    const double ratio = c.shape().area / a0;
    CHECK(ratio < previous);  // the area falls at every drying state
    previous = ratio;
    const double r = turgor::solve_round_cell(p, {p.turgor * x, x, l0_analytic}, height);
    const double ratio_analytic = turgor::regular_polygon_area(p.wall_particles, r) / a0_analytic;
    MESSAGE("X/X0 = " << x << ": A/A0 simulated " << ratio << ", analytic " << ratio_analytic
                      << " (" << rep.steps << " steps, height " << c.height() * 1e6 << " um)");
    CHECK(ratio == turgor::test::approx(ratio_analytic).epsilon(0.01 / ratio_analytic));
    CHECK(c.shape().solidity > 0.999);  // round and taut: no wrinkles in this reading
    CHECK(c.mean_pressure() == turgor::test::approx(p.turgor * x).epsilon(0.02));
  }
}
