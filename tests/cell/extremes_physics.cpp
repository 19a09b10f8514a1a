// The extreme cases of docs/extremes.md at coarse resolution (24 wall particles) with step
// caps: each must end in the outcome the table documents, and an equilibrium must have no
// NaN and no fluid particle outside its wall. The cases are the library's
// (turgor/protocol/extreme_cases.hpp); the `extremes` example runs them at the paper's resolution.
#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <cmath>
#include <string>

#include "turgor/protocol/extreme_cases.hpp"

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace {

namespace extremes = turgor::protocol::extremes;
using extremes::Outcome;

extremes::Result run(const std::string& name, std::size_t max_steps, int wall_particles = 24) {
  extremes::Resolution res;
  res.wall_particles = wall_particles;
  res.max_steps = max_steps;
  res.tissue_rows = 20;
  res.tissue_columns = 20;
  res.tissue_max_steps = 20;
  for (const extremes::Case& c : extremes::cases()) {
    if (c.name != name) continue;
    extremes::Result r = c.run(res);
    MESSAGE(name << ": " << extremes::name(r.outcome) << " after " << r.steps << " steps, A/A_hex "
                 << r.area_over_hexagon << ", A/A_fresh " << r.area_over_fresh << ", density error "
                 << r.density_error << ", dt reductions " << r.dt_reductions << ", " << r.seconds
                 << " s" << (r.message.empty() ? "" : ": " + r.message));
    return r;
  }
  FAIL("no case named " << name);
  return {};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

void check_equilibrium(const extremes::Result& r) {
  CHECK(r.outcome == Outcome::equilibrium);
  CHECK(r.finite);
  CHECK(r.escaped == 0);
  CHECK(std::isfinite(r.area_over_hexagon));
  CHECK(r.density_error < 0.05);
}

/// The step cap (outcome "ConvergenceError") leaves a finite state with every fluid particle inside.
void check_capped(const extremes::Result& r, std::size_t cap) {
  CHECK(r.outcome == Outcome::convergence);
  CHECK(contains(r.message, "max_steps = " + std::to_string(cap)));
  CHECK(contains(r.message, "area drift"));
  CHECK(r.finite);
  CHECK(r.escaped == 0);
}

double reference_area() {
  static const double a = run("reference", 200000).area_over_hexagon;
  return a;
}

}  // namespace

TEST_CASE("reference: the fresh apple cell relaxes at the stable dt") {
  const auto r = run("reference", 200000);
  check_equilibrium(r);
  CHECK(r.dt_reductions == 0);
}

TEST_CASE("X/X0 = 0.05, fixed mass: a guard stops the run naming the particle") {
  // With K = 6 MPa the escape guard fired (a fluid particle outside its wall polygon); with the
  // preset's 60 MPa the density guard fires first, at step 6,280 (|rho/rho0 - 1| = 0.304 > 0.3):
  // the crushed cell squeezes its fluid either way (docs/extremes.md).
  const auto r = run("X/X0 = 0.05 fixed_mass", 200000);
  CHECK(r.outcome == Outcome::instability);
  CHECK(contains(r.message, "at step"));
  CHECK(contains(r.message, "fluid particle"));
  CHECK((contains(r.message, "outside its wall polygon") || contains(r.message, "density error")));
}

TEST_CASE("X/X0 = 0.05, osmotic: a round equilibrium") {
  const auto r = run("X/X0 = 0.05 osmotic", 200000);
  check_equilibrium(r);
  CHECK(r.area_over_fresh < 0.5);
  CHECK(r.area_over_fresh > 0.2);
}

TEST_CASE("zero turgor: P_T0 = 0 is refused; a state with P_T = Pi = 0 deflates toward the rest wall") {
  const auto refused = run("zero turgor, fresh P_T0 = 0", 1000);
  CHECK(refused.outcome == Outcome::refused);
  CHECK(contains(refused.message, "turgor P_T0"));
  CHECK(contains(refused.message, "(0, inf)"));
  // Run with P_amb = 0 (extreme_cases.hpp says why: with the ambient pressure a slack cell at
  // P_T = Pi = 0 with open osmosis has no restoring force and drains past the rest wall).
  const auto r = run("zero turgor state", 100000);
  check_capped(r, 100000);
  CHECK(r.area_over_fresh < 1.0);         // it shrinks from the fresh state ...
  CHECK(r.area_over_hexagon > 1.0);       // ... toward the unstretched wall, slowly (osmosis)
}

TEST_CASE("K x 10: the osmosis dt limit sets the step, and the cell relaxes without a rescue") {
  // Its ancestor, K x 100 from 3 MPa, ran at lambda dt ~ 1.6 before the osmosis limit existed
  // (time_step.hpp) and was rescued by one KE-guard halving (docs/extremes.md).
  const auto r = run("K x 10", 200000);
  check_equilibrium(r);
  CHECK(r.dt_reductions == 0);
  CHECK(r.limiting == "osmosis");
  CHECK(r.area_over_hexagon == turgor::test::approx(reference_area()).epsilon(0.02));
}

TEST_CASE("wall stiffness G x 100 relaxes; G x 0.01 inflates until fluid escapes, and the guard says so") {
  const auto stiff = run("G x 100", 200000);
  check_equilibrium(stiff);
  CHECK(stiff.area_over_hexagon < reference_area());
  // Whether the heavy fluid of the 22x-inflated cell settles or keeps sloshing past the cap
  // turns on rounding: with the cell list's pair order it sloshed to the 60,000-step cap, with
  // the Verlet list's it settles at 43,000 steps (docs/extremes.md). Both are documented ends;
  // what must hold is the inflation, a finite state and no fluid outside the wall.
  // It inflated past 10 A_hex and stayed inside its wall with K = 3 MPa and no ambient pressure.
  // With K = 6 MPa fluid escapes between the wall particles of the 20x-stretched wall (after
  // 34,400 steps without P_amb, after 100 with it: the ambient load presses the soft, unloaded
  // initial hexagon onto the lattice before the fluid pushes back). The escape guard stops the
  // run and names the particle (docs/extremes.md).
  const auto soft = run("G x 0.01", 60000);
  CHECK(soft.outcome == Outcome::instability);
  CHECK(contains(soft.message, "outside its wall polygon"));
  CHECK(contains(soft.message, "fluid particle"));
}

TEST_CASE("cells of 20 um and 500 um are the same scene at another size") {
  // The two sizes against each other within 1 %; against the reference within 2 %, since the
  // reference stops early on the area-drift criterion while osmosis still inflates it slowly
  // (K = 60 MPa: 1.2081 and 1.2044 against 1.1931 A_hex; docs/extremes.md).
  const auto small = run("D = 20 um", 200000);
  const auto large = run("D = 500 um", 200000);
  for (const auto* r : {&small, &large}) {
    check_equilibrium(*r);
    CHECK(r->area_over_hexagon == turgor::test::approx(reference_area()).epsilon(0.02));
  }
  CHECK(small.area_over_hexagon == turgor::test::approx(large.area_over_hexagon).epsilon(0.01));
}

TEST_CASE("viscosity x 1000: the viscous limit sets dt and the run reaches its cap") {
  const auto r = run("mu x 1000", 100000);
  check_capped(r, 100000);
  CHECK(r.limiting == "viscous");
}

TEST_CASE("dt at 1.5 x the stable limit still relaxes; 2 x relaxes or is rescued or stops; 3 x is caught") {
  const auto at = run("dt = 1.5 x limit", 200000);
  check_equilibrium(at);
  CHECK(at.dt_reductions == 0);
  // What sets dt at 24 wall particles changed with K. With 6 MPa the dashpot did (15.9 ns,
  // the acoustic limit 30.2 ns just within 2 x it): 2 x sat at the acoustic edge, one halving rescued
  // it with A.2's alpha = 1/lambda below 1 and it diverged within 40 steps with A.3's alpha,
  // and 3 x stopped. With the preset's 60 MPa the osmosis limit (9.34 ns) and the acoustic one
  // (9.55 ns) tie: 2 x (lambda dt = 2, the edge of the osmosis update) relaxed with no halving,
  // and 3 x was rescued by one halving, at 1.189 A_hex against the reference's 1.193
  // (docs/extremes.md). Every end is a documented one; what must hold at 2 x is an equilibrium
  // or a stop that names the step and the particle, and at 3 x that a guard reacted.
  const auto check_stop = [](const auto& r) {
    CHECK(r.outcome == Outcome::instability);
    CHECK(contains(r.message, "at step"));
    CHECK(contains(r.message, "particle"));
    CHECK(contains(r.message, "= "));
  };
  const auto edge = run("dt = 2 x limit", 200000);
  if (edge.outcome == Outcome::equilibrium) {
    check_equilibrium(edge);
    CHECK(edge.dt_reductions <= 1);
    MESSAGE("2 x: A/A_hex " << edge.area_over_hexagon << ", reference " << reference_area() << ", halvings "
                            << edge.dt_reductions);
  } else {
    check_stop(edge);
  }
  const auto lost = run("dt = 3 x limit", 200000);
  if (lost.outcome == Outcome::equilibrium) {
    check_equilibrium(lost);
    CHECK(lost.dt_reductions >= 1);  // rescued, not run through at 3 x the limit
    CHECK(lost.area_over_hexagon == turgor::test::approx(reference_area()).epsilon(0.01));
  } else {
    check_stop(lost);
  }
}

TEST_CASE("tissues: 1 cell relaxes like the cell; 400 cells step without NaN to their cap") {
#if defined(_OPENMP)
  omp_set_num_threads(1);  // one cell per thread team costs more than it saves on a busy machine
#endif
  const auto one = run("tissue of 1 cell", 200000);
  check_equilibrium(one);
  CHECK(one.area_over_hexagon == turgor::test::approx(reference_area()).epsilon(1e-3));
  const auto many = run("tissue of rows x columns cells", 200000);
  check_capped(many, 20);
  CHECK(many.steps == 20);
}
