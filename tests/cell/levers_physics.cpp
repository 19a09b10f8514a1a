// Relaxation levers: each may change how fast an equilibrium is reached, never which one.
#include <doctest/doctest.h>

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
/// tolerance that the lever is judged against.
turgor::RelaxationSettings tight() {
  turgor::RelaxationSettings s;
  s.area_drift_tolerance = 0.1 * turgor::RelaxationSettings{}.area_drift_tolerance;
  s.kinetic_energy_tolerance = 0.1 * turgor::RelaxationSettings{}.kinetic_energy_tolerance;
  return s;
}
Outcome osmotic_state(double inertia_scale, double dt_factor = 1.0, std::size_t kinetic_damping = 0) {
  turgor::CellParameters p = turgor::materials::apple(48);
  p.wall_inertia_scale = inertia_scale;
  turgor::Cell c(p);
  turgor::RelaxationSettings s = tight();
  s.dt_factor = dt_factor;
  (void)turgor::relax(c, s);
  c.set_fresh_reference();
  const double a0 = c.shape().area;
  turgor::prepare_dried_state(c, 0.6, turgor::OsmoticDrying{});
  s.kinetic_damping_interval = kinetic_damping;
  const auto r = turgor::relax(c, s);
  return {c.shape().area / a0, r.steps, r.dt};
}
/// The reference runs, shared by the test cases (computed once).
const Outcome& plain_run() {
  static const Outcome o = osmotic_state(1.0);
  return o;
}
const Outcome& other_path_run() {  // same physics, smaller steps
  static const Outcome o = osmotic_state(1.0, 0.7);
  return o;
}
}  // namespace

TEST_CASE("wall mass scaling: a round osmotic state moves no more than another path does") {
  const Outcome &plain = plain_run(), &other_path = other_path_run();
  const Outcome scaled = osmotic_state(4.0);
  MESSAGE("X/X0 = 0.6 osmotic, 48 wall particles: A/A0 " << plain.area_ratio << " in " << plain.steps
          << " steps of " << plain.dt * 1e9 << " ns; with 4x wall inertia " << scaled.area_ratio
          << " in " << scaled.steps << " steps of " << scaled.dt * 1e9 << " ns");
  MESSAGE("the same state reached with dt x 0.7 instead: A/A0 " << other_path.area_ratio);
  // Per-particle osmosis leaves a path-dependent mass distribution, so the coarse cell's
  // equilibrium area is reproducible only to ~1e-4; the lever must stay within that spread.
  const double spread = std::abs(other_path.area_ratio - plain.area_ratio) / plain.area_ratio;
  const double moved = std::abs(scaled.area_ratio - plain.area_ratio) / plain.area_ratio;
  MESSAGE("lever moved A/A0 by " << moved << "; path-to-path spread " << spread
          << "; default area tolerance " << turgor::RelaxationSettings{}.area_drift_tolerance);
  CHECK(moved < std::max(spread, turgor::RelaxationSettings{}.area_drift_tolerance));
  CHECK(scaled.dt > 1.5 * plain.dt);  // the wall set dt; its limit grew by sqrt(4)
}

TEST_CASE("kinetic damping: a round osmotic state moves no more than another path does") {
  const Outcome &plain = plain_run(), &other_path = other_path_run();
  const Outcome damped = osmotic_state(1.0, 1.0, 10);
  const double spread = std::abs(other_path.area_ratio - plain.area_ratio) / plain.area_ratio;
  const double moved = std::abs(damped.area_ratio - plain.area_ratio) / plain.area_ratio;
  MESSAGE("X/X0 = 0.6 osmotic, 48 wall particles: A/A0 " << plain.area_ratio << " in " << plain.steps
          << " steps; with kinetic damping every 10 steps " << damped.area_ratio << " in " << damped.steps
          << " steps; moved " << moved << ", path-to-path spread " << spread);
  CHECK(moved < std::max(spread, turgor::RelaxationSettings{}.area_drift_tolerance));
}
