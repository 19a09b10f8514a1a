// The water-content drying reading (cell/drying.hpp) on one coarse apple cell, against the
// analytic round-cell balance (cell/round_cell.hpp writes A.2, A.3 and A.8 out itself):
//
//  - wrinkled: the contents' volume (the ideal-shrinkage rule) is below the volume of the
//    zero-tension round wall: the wall folds around the fluid, the water stays;
//  - round and taut: between that and the volume of the round cell at P_T(x): the wall is a
//    circle in Young-Laplace balance with the measured pressure, below P_T(x), the water stays;
//  - expelled: above it: the valve lets water out until the pressure is P_T(x), and the cell
//    is the round cell at P_T(x).
// and the ambient pressure's and the attraction's effect on the states.
#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "turgor/cell/cell.hpp"
#include "turgor/cell/drying.hpp"
#include "turgor/cell/relaxation.hpp"
#include "turgor/cell/round_cell.hpp"
#include "turgor/materials/apple.hpp"
#include "turgor/protocol/diagnostics.hpp"

namespace {

constexpr int wall_particles = 48;

/// The programs' solver (docs/solver.md). The dynamic one is compared with it in the last test.
turgor::RelaxationSettings settings() { return turgor::quasi_static_settings(); }

turgor::Cell relaxed_fresh(const turgor::CellParameters& p) {
  turgor::Cell c(p);
  const auto r = turgor::relax(c, turgor::fresh_inflation_settings(settings()));
  REQUIRE(r.status == turgor::RelaxationStatus::converged);
  c.set_fresh_reference();
  return c;
}

const turgor::Cell& fresh_cell() {
  static const turgor::Cell cell = relaxed_fresh(turgor::materials::apple(wall_particles));
  return cell;
}

/// Relaxes `c` at each X/X0 of `xs` in turn with `method`; returns the last report.
template <class Method>
turgor::RelaxationReport dry(turgor::Cell& c, std::initializer_list<double> xs, const Method& method,
                             const turgor::RelaxationSettings& s = settings()) {
  turgor::RelaxationReport r;
  for (double x : xs) {
    turgor::prepare_dried_state(c, x, method);
    r = turgor::relax(c, s);
    CHECK(r.status == turgor::RelaxationStatus::converged);
  }
  return r;
}

/// Volumes A Z of the round wall at pressure `pressure` in state x (the oracle's radius).
double round_volume(const turgor::Cell& fresh, double x, double pressure) {
  const auto& p = fresh.parameters();
  const auto& lengths = fresh.fresh().segment_lengths;
  const double l0_fresh = std::accumulate(lengths.begin(), lengths.end(), 0.0) / static_cast<double>(lengths.size());
  const turgor::WallIncompressibleHeight law{};
  const auto height = [&](double l) { return law.height(l, p.height); };
  const double r = turgor::solve_round_cell(p, {pressure, x, l0_fresh}, height);
  const double lambda = 2.0 * r * std::sin(turgor::pi / p.wall_particles) / (p.hexagon_perimeter / p.wall_particles);
  return turgor::regular_polygon_area(p.wall_particles, r) * height(lambda);
}

double volume(const turgor::Cell& c) { return std::abs(c.polygon_area()) * c.height(); }

}  // namespace

TEST_CASE("water content, round and taut branch: Young-Laplace at the measured pressure, below P_T(x), water kept") {
  // With the apple's stiff contraction (k_wc = 10 k_w) this branch is only ~1 % of V0 wide
  // (at X/X0 = 0.8: zero-tension wall 0.809, rule 0.821, round at P_T(x) 0.820), so it is
  // tested on a wall with k_wc = k_w, where the oracle finds a state well inside it.
  auto params = turgor::materials::apple(wall_particles);
  params.contraction_rigidity *= 0.1;
  const turgor::Cell fresh = relaxed_fresh(params);
  const turgor::WaterContentDrying method{};
  double x = 0.0, margin = -1.0;
  for (double candidate : {0.95, 0.9, 0.85, 0.8, 0.75, 0.7, 0.65, 0.6}) {
    const double v_rule = method.mass_rule.ratio(candidate) * volume(fresh);
    const double v_zero = round_volume(fresh, candidate, 1.0);  // 1 Pa: the zero-tension wall
    const double v_turgor = round_volume(fresh, candidate, params.turgor * candidate);
    const double m = std::min(v_rule - v_zero, v_turgor - v_rule) / volume(fresh);
    if (m > margin) {
      margin = m;
      x = candidate;
    }
  }
  MESSAGE("X/X0 = " << x << " lies " << margin << " V0 inside the round and taut branch");
  REQUIRE(margin > 0.01);
  const double p_t = params.turgor * x;
  turgor::Cell c = fresh;
  // Half the stable step: with k_wc = k_w the wall's step grows to 6.9 ns in this state, and at
  // that step the fluid's density runs away after ~110,000 steps (0.9, 48 wall particles) with
  // or without density diffusion; a coupling the step limits do not cover (open, docs/extremes.md).
  turgor::RelaxationSettings s = settings();
  s.dt_factor = 0.5;
  (void)dry(c, {x}, method, s);
  const auto d = turgor::protocol::measure_fluid(c, method.mass_rule);
  const double p = c.mean_pressure();
  MESSAGE("P " << p * 1e-3 << " kPa (P_T " << p_t * 1e-3 << "), water " << d.water_mass_ratio << ", solidity "
               << c.shape().solidity << ", V/V_round(P) " << volume(c) / round_volume(fresh, x, p));
  CHECK(c.shape().solidity > 0.995);
  CHECK(p < p_t);
  CHECK(p > 0.0);
  CHECK(d.water_mass_ratio == turgor::test::approx(x).epsilon(0.01));
  CHECK(volume(c) == turgor::test::approx(round_volume(fresh, x, p)).epsilon(0.02));
  CHECK(d.void_fraction <= 0.02);
}

TEST_CASE("water content, expelled branch (X/X0 = 0.8, P_T = P_T0 x^4): the valve lets water out to P = P_T(x)") {
  const turgor::Cell& fresh = fresh_cell();
  turgor::WaterContentDrying method{};
  method.turgor_exponent = 4.0;
  const double x = 0.8;
  const double p_t = fresh.parameters().turgor * std::pow(x, 4.0);
  const double v_rule = method.mass_rule.ratio(x) * volume(fresh);
  const double v_turgor = round_volume(fresh, x, p_t);
  MESSAGE("V/V0: rule " << v_rule / volume(fresh) << ", round at P_T(x) " << v_turgor / volume(fresh));
  REQUIRE(v_turgor < v_rule);
  turgor::Cell c = fresh;
  (void)dry(c, {x}, method);
  const auto d = turgor::protocol::measure_fluid(c, method.mass_rule);
  const double p = c.mean_pressure();
  MESSAGE("P " << p * 1e-3 << " kPa (P_T " << p_t * 1e-3 << "), water " << d.water_mass_ratio
               << ", V/V_round(P_T) " << volume(c) / v_turgor);
  // The contents shrink to the round cell at P_T(x): the water that is left is the rule's
  // inverse at that volume (the oracle says 0.7924).
  const double expected_water = method.mass_rule.water_ratio(v_turgor / volume(fresh));
  CHECK(expected_water < x - 0.005);
  CHECK(d.water_mass_ratio == turgor::test::approx(expected_water).epsilon(0.003));
  CHECK(p == turgor::test::approx(p_t).epsilon(0.05));
  CHECK(volume(c) == turgor::test::approx(v_turgor).epsilon(0.02));
  CHECK(c.shape().solidity > 0.995);
  // The valve shares the outflow by mass: every particle keeps the same fraction of its fresh
  // mass (the rule's scaling times what the valve let out), though the fresh inflation left the
  // masses unequal. Shared equally, the light particles would keep less.
  const auto& m0 = fresh.fluid().mass;
  const auto& m1 = c.fluid().mass;
  REQUIRE(m0.size() == m1.size());
  REQUIRE(*std::max_element(m0.begin(), m0.end()) > 1.2 * *std::min_element(m0.begin(), m0.end()));
  const double kept = c.total_fluid_mass() / fresh.total_fluid_mass();
  CHECK(kept < 0.999 * method.mass_rule.ratio(x));  // the valve did let water out
  double spread = 0.0;
  for (std::size_t i = 0; i < m0.size(); ++i) spread = std::max(spread, std::abs(m1[i] / m0[i] / kept - 1.0));
  MESSAGE("fluid kept " << kept << ", largest particle deviation from it " << spread);
  CHECK(spread < 1e-9);
}

TEST_CASE("water content, wrinkled branch (X/X0 = 0.3): the wall folds around the fluid, the water stays, no voids") {
  const turgor::Cell& fresh = fresh_cell();
  const turgor::WaterContentDrying method{};
  const double x = 0.3;
  const double v_rule = method.mass_rule.ratio(x) * volume(fresh);
  const double v_zero = round_volume(fresh, x, 1.0);
  MESSAGE("V/V0: rule " << v_rule / volume(fresh) << ", zero-tension wall " << v_zero / volume(fresh));
  REQUIRE(v_rule < v_zero);
  turgor::Cell c = fresh;
  (void)dry(c, {0.8, 0.6, 0.4, x}, method);
  const auto d = turgor::protocol::measure_fluid(c, method.mass_rule);
  MESSAGE("P " << c.mean_pressure() * 1e-3 << " kPa, water " << d.water_mass_ratio << ", solidity "
               << c.shape().solidity << ", void " << d.void_fraction << ", density error " << d.density_error
               << ", min absolute pressure " << d.min_absolute_pressure * 1e-3 << " kPa");
  CHECK(d.water_mass_ratio == turgor::test::approx(x).epsilon(0.01));
  CHECK(c.shape().solidity < 0.98);
  CHECK(c.mean_pressure() < 0.5 * fresh.parameters().turgor * x);  // slack: the valve stays shut
  CHECK(d.void_fraction <= 0.02);
  CHECK(d.density_error <= 0.05);
  CHECK(c.escaped_fluid_count() == 0);
  // The area follows the contents: A Z / (A0 Z0) within 5 % of the rule's V/V0 (the fluid's
  // layer at the wall and its slight expansion below P_T make up the rest).
  CHECK(volume(c) / volume(fresh) == turgor::test::approx(v_rule / volume(fresh)).epsilon(0.05));
}

TEST_CASE("the ambient pressure leaves the fresh cell alone: 0 against 101.325 kPa moves its area by < 0.3 %") {
  auto p = turgor::materials::apple(wall_particles);
  p.ambient_pressure = 0.0;
  const turgor::Cell without = relaxed_fresh(p);
  const turgor::Cell& with = fresh_cell();
  const double a0 = std::abs(without.polygon_area()), a1 = std::abs(with.polygon_area());
  MESSAGE("fresh area " << a0 * 1e12 << " um^2 without, " << a1 * 1e12 << " um^2 with; gauge pressure "
                        << without.mean_pressure() * 1e-3 << " / " << with.mean_pressure() * 1e-3 << " kPa");
  CHECK(std::abs(a1 / a0 - 1.0) < 0.003);
  CHECK(with.mean_pressure() == turgor::test::approx(without.mean_pressure()).epsilon(0.01));
  CHECK(with.min_absolute_pressure() > with.parameters().ambient_pressure);
}

// x10 is measured at 96 wall particles in docs/drying_methods.md (A/A0 0.373 against 0.376); at
// 48 it moves A/A0 by 0.029, the coarse wall's thick contact layer pulled in.
TEST_CASE("the fluid-wall attraction x0.1 moves A/A0 and P/P0 at X/X0 = 0.3 by < 0.01") {
  const turgor::Cell& fresh = fresh_cell();
  const turgor::WaterContentDrying method{};
  const auto ratios = [&](double attraction) {
    turgor::Cell c = fresh;
    for (double x : {0.8, 0.6, 0.4, 0.3}) {
      turgor::prepare_dried_state(c, x, method);
      auto s = c.state();
      s.attraction_strength_ratio *= attraction;
      c.set_state(s);
      CHECK(turgor::relax(c, settings()).status == turgor::RelaxationStatus::converged);
    }
    const auto m = c.shape(), m0 = fresh.shape();
    return std::pair{m.area / m0.area, m.perimeter / m0.perimeter};
  };
  const auto [a1, p1] = ratios(1.0);
  for (double k : {0.1}) {
    const auto [a, p] = ratios(k);
    MESSAGE("attraction x" << k << ": A/A0 " << a << " (x1: " << a1 << "), P/P0 " << p << " (x1: " << p1 << ")");
    CHECK(std::abs(a - a1) < 0.01);
    CHECK(std::abs(p - p1) < 0.01);
  }
}

// The dynamic solver at the preset's K = 60 MPa. The leapfrog half-kicks the continuity
// density with the rate the last evaluation took at the half-kicked velocity: for the density
// and the velocity of an acoustic mode that is forward Euler, which grows at any step
// (tests/integrators/leapfrog.cpp), and in a dried cell the viscosity and the density
// diffusion no longer hold it. The predictor leapfrog, which the dynamic solver takes (the
// programs' settings name it; RelaxationSettings{}'s `automatic` resolves to it, as
// tests/cell/quasi_static_physics.cpp checks), settles the taut X/X0 = 0.8 state at FIRE's
// equilibrium (docs/solver.md, "The leapfrog's density"), FIRE here on the programs' predictor.
TEST_CASE("the dynamic solver settles a dried cell at K = 60 MPa with the predictor leapfrog, not with the leapfrog") {
  const turgor::WaterContentDrying method{};
  turgor::Cell fire = fresh_cell(), predicted = fresh_cell(), plain = fresh_cell();
  for (turgor::Cell* c : {&fire, &predicted, &plain}) turgor::prepare_dried_state(*c, 0.8, method);
  turgor::RelaxationSettings dynamic = settings();
  dynamic.solver = turgor::RelaxationSolver::dynamic;
  const auto rf = turgor::relax(fire, settings());
  const auto rp = turgor::relax(predicted, dynamic);
  REQUIRE(rf.converged());
  REQUIRE(rp.converged());
  CHECK(rp.integrator == turgor::TimeIntegrator::predictor_leapfrog);
  CHECK(rf.integrator == turgor::TimeIntegrator::predictor_leapfrog);  // the programs' FIRE
  const double a0 = fire.fresh().area;
  const double af = fire.shape().area / a0, ap = predicted.shape().area / a0;
  const double p0 = fresh_cell().shape().perimeter;
  const double pf = fire.shape().perimeter / p0, pp = predicted.shape().perimeter / p0;
  MESSAGE("X/X0 = 0.8: A/A0 " << ap << " (dynamic, " << rp.steps << " steps) against " << af << " (FIRE, " << rf.steps
                               << "); P/P0 " << pp << " against " << pf);
  CHECK(std::abs(ap - af) < 1e-3);
  CHECK(std::abs(pp - pf) < 1e-3);

  MESSAGE("with the predictor leapfrog: peak KE/E_ref " << rp.peak_kinetic_energy);
  CHECK(rp.peak_kinetic_energy < 1e-2);
  // The leapfrog gets twice the predictor's steps; its kinetic energy passes 1e-2 within 1,000.
  dynamic.integrator = turgor::TimeIntegrator::leapfrog;
  dynamic.max_steps = 2 * rp.steps;
  bool settled = false;
  double peak = 0.0;
  try {
    const auto rl = turgor::relax(plain, dynamic);
    settled = rl.converged();
    peak = rl.peak_kinetic_energy;
  } catch (const turgor::InstabilityError& e) {
    MESSAGE("with the leapfrog: " << e.what());
    peak = INFINITY;  // a guard stopped it
  }
  MESSAGE("with the leapfrog: peak KE/E_ref " << peak << " within " << dynamic.max_steps << " steps");
  CHECK_FALSE(settled);
  CHECK(peak > 1e-2);
}
