// Relaxation levers: each may change how fast an equilibrium is reached, never which one.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "turgor/cell/cell.hpp"
#include "turgor/cell/drying.hpp"
#include "turgor/cell/relaxation.hpp"
#include "turgor/materials/apple.hpp"

namespace {
struct Outcome {
  double area_ratio;
  std::size_t steps;
  double dt;
};
/// Both runs converge 10x tighter than the default, so their own error is below the default
/// tolerance that the lever is judged against. On the leapfrog, the dynamic solver's step when
/// these levers were measured: its dt paths differ by their first-order error and so span the
/// path dependence. With the predictor leapfrog (the dynamic solver's step since version 0.14)
/// the three dt paths agree to 2.5e-5 in A/A0, so they no longer span it, and the 4x wall
/// inertia lands 3.6e-4 from them and kinetic damping 7e-5, inside the 1e-3 below (the last
/// test).
turgor::RelaxationSettings tight(turgor::TimeIntegrator integrator = turgor::TimeIntegrator::leapfrog) {
  turgor::RelaxationSettings s;
  s.integrator = integrator;
  s.area_drift_tolerance = 0.1 * turgor::RelaxationSettings{}.area_drift_tolerance;
  s.kinetic_energy_tolerance = 0.1 * turgor::RelaxationSettings{}.kinetic_energy_tolerance;
  return s;
}
/// The levers belong to the dynamic solver and to a step set by the wall. With the preset's
/// fluid (K = 60 MPa) the acoustic limit binds at 48 wall particles (4.8 ns against the wall's
/// 9.4 ns), so more wall inertia has little to gain; measured so, the 4x-inertia state lands at
/// A/A0 0.67064 against plain paths 0.67101-0.67133, 5e-5 outside the envelope below, the
/// path spread itself. These tests keep the fluid at 6 MPa, where the wall sets dt.
Outcome osmotic_state(double inertia_scale, double dt_factor = 1.0, std::size_t kinetic_damping = 0,
                      turgor::TimeIntegrator integrator = turgor::TimeIntegrator::leapfrog) {
  turgor::CellParameters p = turgor::materials::apple(48);
  p.compression_modulus = 6.0e6;
  p.wall_inertia_scale = inertia_scale;
  turgor::Cell c(p);
  turgor::RelaxationSettings s = tight(integrator);
  s.dt_factor = dt_factor;
  (void)turgor::relax(c, s);
  c.set_fresh_reference();
  const double a0 = c.shape().area;
  turgor::prepare_dried_state(c, 0.6, turgor::OsmoticDrying{});
  s.kinetic_damping_interval = kinetic_damping;
  const auto r = turgor::relax(c, s);
  return {c.shape().area / a0, r.steps, r.dt};
}
/// The reference runs, shared by the test cases (computed once): the same physics reached by
/// three paths (dt x 1, 0.85, 0.7), no lever.
const Outcome& plain_run() {
  static const Outcome o = osmotic_state(1.0);
  return o;
}
struct PathSpread {
  double low, high;  ///< A/A0 extremes over the plain paths
  [[nodiscard]] double range() const { return high - low; }
  /// Whether a lever's A/A0 is as close to the plain paths as they are to each other: inside
  /// their envelope widened by their own range on each side (see the comment below).
  [[nodiscard]] bool holds(double a) const { return a >= low - range() && a <= high + range(); }
};
const PathSpread& plain_paths() {
  static const PathSpread s = [] {
    const double a1 = plain_run().area_ratio;
    const double a2 = osmotic_state(1.0, 0.85).area_ratio;
    const double a3 = osmotic_state(1.0, 0.7).area_ratio;
    return PathSpread{std::min({a1, a2, a3}), std::max({a1, a2, a3})};
  }();
  return s;
}
}  // namespace

// Per-particle osmosis leaves a path-dependent mass distribution, so the coarse cell's
// equilibrium area is reproducible only to a few 1e-4, and a tighter tolerance does not remove
// it (dt x 1 and x 0.85 at a 10x tighter tolerance still differ by 2.8e-4). Measured over six
// paths (dt x 0.5, 0.7, 0.85, 1; wall inertia x 2, x 4) A/A0 spans 0.66956-0.67012. A lever
// therefore cannot be held closer than that spread. An earlier form of this test compared the
// lever's shift with the distance between two paths only; it passed by 10 % and failed after
// a change of rounding (the division-free pair terms), i.e. it measured rounding luck. With
// three plain paths, a fourth draw from the same spread lands outside their [min, max] half
// the time, hence the envelope widened by one range. A lever that moved the equilibrium by
// more than about 1e-3 fails.
TEST_CASE("wall mass scaling: a round osmotic state moves no more than another path does") {
  const Outcome& plain = plain_run();
  const PathSpread& paths = plain_paths();
  const Outcome scaled = osmotic_state(4.0);
  MESSAGE("X/X0 = 0.6 osmotic, 48 wall particles: A/A0 " << plain.area_ratio << " in " << plain.steps
          << " steps of " << plain.dt * 1e9 << " ns; with 4x wall inertia " << scaled.area_ratio
          << " in " << scaled.steps << " steps of " << scaled.dt * 1e9 << " ns");
  MESSAGE("the plain paths (dt x 1, 0.85, 0.7) span A/A0 " << paths.low << " - " << paths.high);
  CHECK(paths.holds(scaled.area_ratio));
  CHECK(scaled.dt > 1.5 * plain.dt);  // the wall set dt; its limit grew by sqrt(4)
}

TEST_CASE("kinetic damping: a round osmotic state moves no more than another path does") {
  const Outcome& plain = plain_run();
  const PathSpread& paths = plain_paths();
  const Outcome damped = osmotic_state(1.0, 1.0, 10);
  MESSAGE("X/X0 = 0.6 osmotic, 48 wall particles: A/A0 " << plain.area_ratio << " in " << plain.steps
          << " steps; with kinetic damping every 10 steps " << damped.area_ratio << " in " << damped.steps
          << " steps; the plain paths span " << paths.low << " - " << paths.high);
  CHECK(paths.holds(damped.area_ratio));
}

// The same levers on the predictor leapfrog, the dynamic solver's step since version 0.14. Its
// dt paths agree to a few 1e-5, so they do not span the path dependence that the levers'
// change of path brings; they are held to the 1e-3 the comment above names.
TEST_CASE("with the predictor leapfrog, wall inertia x 4 and kinetic damping move the round osmotic state by < 1e-3") {
  constexpr auto predictor = turgor::TimeIntegrator::predictor_leapfrog;
  const Outcome plain = osmotic_state(1.0, 1.0, 0, predictor);
  const Outcome scaled = osmotic_state(4.0, 1.0, 0, predictor);
  const Outcome damped = osmotic_state(1.0, 1.0, 10, predictor);
  MESSAGE("predictor leapfrog: A/A0 " << plain.area_ratio << " (" << plain.steps << " steps); 4x wall inertia "
                                      << scaled.area_ratio << " (" << scaled.steps << "); kinetic damping "
                                      << damped.area_ratio << " (" << damped.steps << ")");
  CHECK(std::abs(scaled.area_ratio - plain.area_ratio) < 1e-3);
  CHECK(std::abs(damped.area_ratio - plain.area_ratio) < 1e-3);
}
