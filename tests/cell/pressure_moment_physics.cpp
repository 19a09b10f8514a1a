// The fresh cell's pressure level against Young-Laplace on its wall line, with and without
// CellParameters::pressure_moment_correction. The symmetric pressure force (A.10) carries a
// uniform pressure across a line of the fluid's square lattice as M times that pressure, M the
// kernel gradient's second moment there (0.9775 for the quartic at h = 1.3 dx,
// tests/kernels/quartic.cpp). A.10 acts on the absolute pressure P + P_amb and the ambient
// load on the wall is exact, so the wall line balances at M (P + P_amb) = P_amb + T / (R Z);
// the option divides A.10 by M, which leaves Young-Laplace, P R Z = T. The oracles are these two
// balances (R the wall's mean radius, Z its height, T its tension, P the gauge pressure) and
// the lattice sum written out in the kernel test.
#include <doctest/doctest.h>

#include <cmath>

#include "turgor/cell/cell.hpp"
#include "turgor/cell/relaxation.hpp"
#include "turgor/kernels/lattice_moment.hpp"
#include "turgor/materials/apple.hpp"

namespace {

/// P R Z / T of a relaxed fresh apple cell at 48 wall particles, R the wall particles' mean
/// distance from their centroid.
double young_laplace_level(bool correction, double* scale, double* pressure, double* ambient) {
  turgor::CellParameters p = turgor::materials::apple(48);
  p.pressure_moment_correction = correction;
  turgor::Cell c(p);
  turgor::RelaxationSettings s = turgor::quasi_static_settings();
  s.force_tolerance = s.pressure_tolerance = 1e-4;
  s.max_steps = 2'000'000;
  s.fire.fresh_steps_before_fallback = 0;  // FIRE alone: at this tolerance it is slow, not stalled
  const auto r = turgor::relax(c, turgor::fresh_inflation_settings(s));
  REQUIRE(r.status == turgor::RelaxationStatus::converged);
  turgor::Vec2 centre = turgor::Vec2::Zero();
  for (const turgor::Vec2& x : c.wall().position) centre += x;
  centre /= static_cast<double>(c.wall().size());
  double radius = 0.0;
  for (const turgor::Vec2& x : c.wall().position) radius += (x - centre).norm();
  radius /= static_cast<double>(c.wall().size());
  const double level = c.mean_pressure() * radius * c.height() / c.mean_wall_tension();
  MESSAGE("correction " << correction << ": P R Z / T = " << level << " after " << r.steps << " steps, P "
                        << c.mean_pressure() * 1e-3 << " kPa");
  *scale = c.pressure_force_scale();
  *pressure = c.mean_pressure();
  *ambient = p.ambient_pressure;
  return level;
}

}  // namespace

TEST_CASE("pressure_moment_correction: the fresh cell's pressure level at Young-Laplace instead of its balance with M") {
  const double m = turgor::square_lattice_gradient_moment<turgor::QuarticKernel>(1.3);
  double scale_off = 0.0, scale_on = 0.0, p_off = 0.0, p_on = 0.0, ambient = 0.0;
  const double off = young_laplace_level(false, &scale_off, &p_off, &ambient);
  const double on = young_laplace_level(true, &scale_on, &p_on, &ambient);
  CHECK(scale_off == 1.0);
  CHECK(scale_on == 1.0 / m);
  // Off: P R Z / T = P / (M P - (1 - M) P_amb), 1.0351 at the apple's 200 kPa and 101.3 kPa.
  const double balance_off = p_off / (m * p_off - (1.0 - m) * ambient);
  MESSAGE("balance without the option " << balance_off << ", measured " << off << " (" << off / balance_off
                                        << " of it); with it 1, measured " << on);
  // Measured 1.0288 off (0.9939 of its balance) and 0.9941 on. The bounds are 1 %: without the
  // factor on A.10 "on" would read 1.03, and a factor of M instead of 1/M about 1.07.
  CHECK(std::abs(off / balance_off - 1.0) < 0.01);
  CHECK(std::abs(on - 1.0) < 0.01);
}
