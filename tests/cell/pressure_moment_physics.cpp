// The fresh cell's pressure level against Young-Laplace on its wall line, with and without
// CellParameters::pressure_moment_correction. The symmetric pressure force (A.10) carries a
// uniform pressure across a line of the fluid's square lattice as M times that pressure, M the
// kernel gradient's second moment there (0.9775 for the quartic at h = 1.3 dx,
// tests/kernels/quartic.cpp). A.10 acts on the absolute pressure P + P_amb and the ambient
// load on the wall matches the fluid's ambient push by construction (docs/decisions.md,
// "Ambient pressure"), so the wall line balances at M (P + P_amb) = P_amb + T / (R Z);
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

struct FreshLevel {
  double level;     ///< P R Z / T
  double scale;     ///< the cell's factor on A.10
  double pressure;  ///< P, gauge [Pa]
};

/// A relaxed fresh apple cell at 48 wall particles, R the wall particles' mean distance from
/// their centroid.
FreshLevel young_laplace_level(bool correction) {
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
  return {level, c.pressure_force_scale(), c.mean_pressure()};
}

}  // namespace

TEST_CASE("pressure_moment_correction: the fresh cell's pressure level at Young-Laplace instead of its balance with M") {
  const double m = turgor::square_lattice_gradient_moment<turgor::QuarticKernel>(1.3);
  const double ambient = turgor::materials::apple(48).ambient_pressure;
  const FreshLevel off_run = young_laplace_level(false);
  const FreshLevel on_run = young_laplace_level(true);
  const double off = off_run.level, on = on_run.level;
  CHECK(off_run.scale == 1.0);
  CHECK(on_run.scale == 1.0 / m);
  // Off: P R Z / T = P / (M P - (1 - M) P_amb), 1.0351 at the apple's 200 kPa and 101.3 kPa.
  const double balance_off = off_run.pressure / (m * off_run.pressure - (1.0 - m) * ambient);
  MESSAGE("balance without the option " << balance_off << ", measured " << off << " (" << off / balance_off
                                        << " of it); with it 1, measured " << on);
  // Measured 1.0288 off (0.9939 of its balance) and 0.9941 on. The bounds are 1 %: without the
  // factor on A.10 "on" would read 1.03, and a factor of M instead of 1/M about 1.07.
  CHECK(std::abs(off / balance_off - 1.0) < 0.01);
  CHECK(std::abs(on - 1.0) < 0.01);
}
