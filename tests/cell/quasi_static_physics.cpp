// The quasi-static solver of relax() (cell/quasi_static.hpp) on one coarse apple cell: it
// reaches the equilibria the time-accurate dynamics reach, judged by the same residual
// criterion, and leaves the cell as the model has it (wall mass, dissipation, at rest).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "turgor/cell/cell.hpp"
#include "turgor/cell/drying.hpp"
#include "turgor/cell/quasi_static.hpp"
#include "turgor/cell/relaxation.hpp"
#include "turgor/cell/round_cell.hpp"
#include "turgor/materials/apple.hpp"

#include "../support/split_forces.hpp"

namespace {

constexpr int wall_particles = 48;

turgor::RelaxationSettings settings(turgor::RelaxationSolver solver) {
  turgor::RelaxationSettings s;
  s.solver = solver;
  s.force_tolerance = 1e-3;
  s.check_interval = 50;
  return s;
}

const turgor::Cell& fresh_cell() {
  static const turgor::Cell cell = [] {
    turgor::Cell c(turgor::materials::apple(wall_particles));
    const auto r = turgor::relax(c, settings(turgor::RelaxationSolver::dynamic));
    REQUIRE(r.converged());
    c.set_fresh_reference();
    return c;
  }();
  return cell;
}

double area_ratio(const turgor::Cell& c) { return std::abs(c.polygon_area()) / c.fresh().area; }

}  // namespace

// The yardstick of "the same equilibrium": continuity-density SPH keeps some memory of the
// path (the fluid's volume sum m/rho drifts from the wall's area along it), so the dynamics
// themselves land in slightly different places for different steps. Measured on this cell at
// the residual criterion below: halving dt moves the fresh area by 2.3e-3 (relative) and A/A0
// at X/X0 = 0.6 by 3.7e-4; the quasi-static fresh area is 6.9e-3 above the dynamic one
// (docs/solver.md). Fresh states are therefore held to the analytic round cell, dried ones
// (each measured against its own fresh state) to the dynamics.
TEST_CASE("the fresh inflation: quasi-static reaches the round cell at P = P_T0 the dynamics reach") {
  const turgor::Cell& dynamic = fresh_cell();
  turgor::Cell qs(turgor::materials::apple(wall_particles));
  const double mass0 = qs.wall().mass;
  const auto r = turgor::relax(qs, turgor::fresh_inflation_settings(settings(turgor::RelaxationSolver::quasi_static)));
  REQUIRE(r.converged());
  CHECK(r.solver == turgor::RelaxationSolver::quasi_static);
  CHECK(r.residuals.force < 1e-3);
  CHECK(r.residuals.pressure_balance < 1e-3);
  const double p_t0 = qs.parameters().turgor;
  CHECK(std::abs(qs.mean_pressure() - p_t0) < 2e-3 * p_t0);
  // The analytic round cell at P_T0 (cell/round_cell.hpp), as the dynamic fresh cell is held
  // to it in cell_physics (within 1 %; the dynamics' own come out 0.5 % below).
  const auto& p = qs.parameters();
  const turgor::WallIncompressibleHeight law{};
  const double radius = turgor::solve_round_cell(p, {p.turgor, 1.0, 0.0}, [&](double l) { return law.height(l, p.height); });
  const double analytic = turgor::regular_polygon_area(p.wall_particles, radius);
  MESSAGE("fresh area: quasi-static " << std::abs(qs.polygon_area()) / analytic << ", dynamic "
                                      << dynamic.fresh().area / analytic << " of the analytic round cell");
  // At 48 wall particles and K = 60 MPa both solvers land about 1 % below the analytic cell
  // (dynamic 0.9900, quasi-static 0.9886); over K = 6, 20, 60 MPa and P_amb = 0, 101 kPa the
  // quasi-static fresh area spans 0.9886-0.9935 of it, the path spread of per-particle
  // osmosis. At 96 wall particles it is 0.9932 (K = 60 MPa, either P_amb). So the coarse cell
  // is held to 1.5 % of the analytic one, and to its own dynamics within 0.5 %.
  CHECK(std::abs(std::abs(qs.polygon_area()) / analytic - 1.0) < 0.015);
  CHECK(std::abs(std::abs(qs.polygon_area()) / dynamic.fresh().area - 1.0) < 0.005);
  CHECK(qs.shape().solidity > 0.999);
  // What the solver changed while it ran is back as the model has it, and the cell is at rest.
  CHECK(qs.wall().mass == mass0);
  CHECK(qs.dissipation() == 1.0);
  CHECK(qs.kinetic_energy() == 0.0);
}

TEST_CASE("a taut dried state (X/X0 = 0.6): the dynamics' equilibrium, the water kept") {
  // On a 6 MPa fluid, as since version 0.5: with the preset's 60 MPa the leapfrog's dynamics
  // did not settle in this state (a wall-layer particle compressed past the 30 % guard at step
  // 1,480; at half the step a pressure oscillation for 1,000,000 steps). That was the leapfrog's
  // forward Euler in the density (docs/solver.md, "The leapfrog's density"); the dynamic solver
  // now steps with the predictor leapfrog, and water_content_physics.cpp compares it with FIRE
  // at 60 MPa. This test keeps the leapfrog's dynamics it was written for: with the predictor
  // (fresh and dried) the dynamic cell here lands at A/A0 0.64917 against FIRE's 0.64804,
  // 1.14e-3 apart, another path of the kind the file comment measures.
  const turgor::WaterContentDrying method{};
  turgor::CellParameters p = turgor::materials::apple(wall_particles);
  p.compression_modulus = 6.0e6;
  turgor::RelaxationSettings leapfrog = settings(turgor::RelaxationSolver::dynamic);
  leapfrog.integrator = turgor::TimeIntegrator::leapfrog;
  turgor::Cell d(p);
  REQUIRE(turgor::relax(d, leapfrog).converged());
  d.set_fresh_reference();
  turgor::Cell q = d;
  turgor::prepare_dried_state(d, 0.6, method);
  turgor::prepare_dried_state(q, 0.6, method);
  const auto rd = turgor::relax(d, leapfrog);
  const auto rq = turgor::relax(q, settings(turgor::RelaxationSolver::quasi_static));
  REQUIRE(rd.converged());
  REQUIRE(rq.converged());
  INFO("dynamic: A/A0 " << area_ratio(d) << " P " << d.mean_pressure() << " steps " << rd.steps
                         << "; quasi-static: A/A0 " << area_ratio(q) << " P " << q.mean_pressure() << " steps " << rq.steps);
  CHECK(std::abs(area_ratio(q) - area_ratio(d)) < 1e-3);
  // Near the zero-tension wall the pressure is steep in the area: the dynamics at dt and dt/2
  // differ by 1 kPa for 3.7e-4 in A/A0, so the 1e-3 allowed above allows about 3 kPa here.
  CHECK(std::abs(q.mean_pressure() - d.mean_pressure()) < 1.5e-2 * d.parameters().turgor);
  // Below P_T(x) the valve is shut but for the transient's peaks: the water is the rule's.
  CHECK(q.total_fluid_mass() / q.fresh().fluid_mass == doctest::Approx(method.mass_rule.ratio(0.6)).epsilon(1e-4));
}

TEST_CASE("an expelling state (X/X0 = 0.8, P_T = P_T0 x^4): the valve closes at P = P_T(x)") {
  turgor::WaterContentDrying method{};
  method.turgor_exponent = 4.0;
  turgor::Cell q = fresh_cell();
  turgor::prepare_dried_state(q, 0.8, method);
  const auto rq = turgor::relax(q, settings(turgor::RelaxationSolver::quasi_static));
  REQUIRE(rq.converged());
  const double p_t0 = q.parameters().turgor;
  CHECK(q.total_fluid_mass() < 0.999 * method.mass_rule.ratio(0.8) * q.fresh().fluid_mass);
  CHECK(std::abs(q.mean_pressure() - p_t0 * std::pow(0.8, 4.0)) < 2e-3 * p_t0);
}

TEST_CASE("the mass projection brings each particle's pressure (or the mean) to -Pi at frozen positions") {
  for (bool per_particle : {true, false}) {
    CAPTURE(per_particle);
    turgor::CellParameters p = turgor::materials::apple(wall_particles);
    p.osmosis_per_particle = per_particle;
    turgor::Cell c(p);
    turgor::CellState s = c.state();
    s.osmotic_potential = -0.95 * p.turgor;  // every particle starts 0.05 P_T0 above it
    c.set_state(s);
    const double before = c.mean_pressure() + s.osmotic_potential;
    REQUIRE(before > 0.04 * p.turgor);
    const double volume = c.fluid_fill();
    // 0.05 P_T0 is about 0.003 % of the mass at K = 60 MPa: one projection, below the 1 % cap. The
    // Tait law is linearised, so a second takes the rest.
    for (int i = 0; i < 2; ++i) {
      turgor::detail::project_mass(c);
      c.compute_rates();
    }
    const double after = c.mean_pressure() + s.osmotic_potential;
    CHECK(std::abs(after) < 1e-6 * std::abs(before));
    CHECK(c.fluid_fill() == doctest::Approx(volume).epsilon(1e-12));  // volumes m/rho kept
    if (per_particle) {
      for (double pi : c.fluid().pressure) CHECK(std::abs(pi - p.ambient_pressure + s.osmotic_potential) < 1e-6 * before);
    }
  }
  // The one-way valve is left to A.18: the projection does nothing to it.
  turgor::Cell c = fresh_cell();
  turgor::CellState s = c.state();
  s.osmotic_potential = -0.5 * c.parameters().turgor;
  s.outflow_only = true;
  c.set_state(s);
  const double m = c.total_fluid_mass();
  turgor::detail::project_mass(c);
  CHECK(c.total_fluid_mass() == m);
}

TEST_CASE("the residuals: the pressure balance is the drive of A.18 over P_T0, the valve's positive part; the force's wall and fluid shares; the pressure spread") {
  turgor::Cell c = fresh_cell();
  const double p_t0 = c.parameters().turgor;
  turgor::CellState s = c.state();
  s.osmotic_potential = -0.25 * p_t0;
  c.set_state(s);
  const double drive = c.mean_pressure() + s.osmotic_potential;
  CHECK(turgor::equilibrium_residuals(c).pressure_balance == doctest::Approx(std::abs(drive) / p_t0));
  s.osmotic_potential = -2.0 * p_t0;
  s.outflow_only = true;
  c.set_state(s);
  CHECK(turgor::equilibrium_residuals(c).pressure_balance == 0.0);
  s.permeability = 0.0;  // a closed wall: nothing to balance
  s.outflow_only = false;
  s.osmotic_potential = -0.25 * p_t0;
  c.set_state(s);
  CHECK(turgor::equilibrium_residuals(c).pressure_balance == 0.0);
  // The force residual: rms and max of |m a| over F_ref = P_T0 Z0 L0, and its wall and fluid
  // shares (each over all particles).
  double sum_fluid = 0.0, sum_wall = 0.0, mx = 0.0;
  const double f_ref = p_t0 * c.parameters().height * c.numerics().segment_length;
  for (std::size_t i = 0; i < c.fluid().size(); ++i) {
    const double q = c.fluid().mass[i] * c.fluid().acceleration[i].norm() / f_ref;
    sum_fluid += q * q;
    mx = std::max(mx, q);
  }
  for (const auto& a : c.wall().acceleration) {
    const double q = c.wall().mass * a.norm() / f_ref;
    sum_wall += q * q;
    mx = std::max(mx, q);
  }
  const double n = static_cast<double>(c.fluid().size() + c.wall().size());
  const turgor::EquilibriumResiduals r = turgor::equilibrium_residuals(c);
  CHECK(r.force == doctest::Approx(std::sqrt((sum_fluid + sum_wall) / n)));
  CHECK(r.max_force == doctest::Approx(mx));
  CHECK(r.wall_force == doctest::Approx(std::sqrt(sum_wall / n)));
  CHECK(r.fluid_force == doctest::Approx(std::sqrt(sum_fluid / n)));
  CHECK(r.wall_force > 0.0);
  CHECK(r.fluid_force > 0.0);
  // The pressure spread: the rms deviation of the particles' pressures from their mean, / P_T0.
  const auto& p = c.fluid().pressure;
  double mean = 0.0, dev2 = 0.0;
  for (const double v : p) mean += v / static_cast<double>(p.size());
  for (const double v : p) dev2 += (v - mean) * (v - mean);
  const double spread = std::sqrt(dev2 / static_cast<double>(p.size())) / p_t0;
  CHECK(spread > 0.0);
  CHECK(r.pressure_spread == doctest::Approx(spread));
  // One particle's pressure raised by 10 % of P_T0: the spread grows as the formula says.
  c.fluid().pressure[0] += 0.1 * p_t0;
  mean += 0.1 * p_t0 / static_cast<double>(p.size());
  dev2 = 0.0;
  for (const double v : p) dev2 += (v - mean) * (v - mean);
  CHECK(turgor::equilibrium_residuals(c).pressure_spread ==
        doctest::Approx(std::sqrt(dev2 / static_cast<double>(p.size())) / p_t0));
}

TEST_CASE("quasi-static settings are refused by name") {
  turgor::Cell c = fresh_cell();
  turgor::RelaxationSettings s = settings(turgor::RelaxationSolver::quasi_static);
  s.force_tolerance = 0.0;
  CHECK_THROWS_WITH_AS((void)turgor::relax(c, s), doctest::Contains("force_tolerance"), turgor::ParameterError);
  s = settings(turgor::RelaxationSolver::quasi_static);
  s.fire.dt_max = 20.0;
  CHECK_THROWS_WITH_AS((void)turgor::relax(c, s), doctest::Contains("fire.dt_max"), turgor::ParameterError);
  s = settings(turgor::RelaxationSolver::quasi_static);
  s.fire.dissipation = 2.0;
  CHECK_THROWS_WITH_AS((void)turgor::relax(c, s), doctest::Contains("fire.dissipation"), turgor::ParameterError);
  for (const double bad : {0.005, 2000.0}) {
    s = settings(turgor::RelaxationSolver::quasi_static);
    s.fire.fluid_damping = bad;
    CHECK_THROWS_WITH_AS((void)turgor::relax(c, s), doctest::Contains("fire.fluid_damping"), turgor::ParameterError);
  }
  s = settings(turgor::RelaxationSolver::quasi_static);
  s.max_wall_inertia = 0.5;
  CHECK_THROWS_WITH_AS((void)turgor::relax(c, s), doctest::Contains("max_wall_inertia"), turgor::ParameterError);
  s = settings(turgor::RelaxationSolver::quasi_static);
  s.wall_inertia = 0.5;  // a lighter wall than the model's
  CHECK_THROWS_WITH_AS((void)turgor::relax(c, s), doctest::Contains("wall_inertia"), turgor::ParameterError);
  s = settings(turgor::RelaxationSolver::quasi_static);
  s.fixed_dt = 1e-9;
  CHECK_THROWS_WITH_AS((void)turgor::relax(c, s), doctest::Contains("fixed_dt"), turgor::ParameterError);
}

/// The taut dried state at X/X0 = 0.6 relaxed twice with `s`: with the model's viscosity and
/// with it x `factor` while relaxing (FireSettings::fluid_damping). Checks what must not depend
/// on the factor: both converge (at rest), the area to 1e-3 in A/A0, the pressure to the bound
/// the x 5 test below explains, the water, and that the factor is undone afterwards.
struct TautPair {
  turgor::Cell model, factor;
  turgor::RelaxationReport model_report, factor_report;
};
TautPair relax_taut_pair(turgor::RelaxationSettings s, double factor) {
  const turgor::WaterContentDrying method{};
  TautPair p{fresh_cell(), fresh_cell(), {}, {}};
  turgor::prepare_dried_state(p.model, 0.6, method);
  turgor::prepare_dried_state(p.factor, 0.6, method);
  p.model_report = turgor::relax(p.model, s);
  s.fire.fluid_damping = factor;
  p.factor_report = turgor::relax(p.factor, s);
  REQUIRE(p.model_report.converged());
  REQUIRE(p.factor_report.converged());
  INFO("x1: A/A0 " << area_ratio(p.model) << " P " << p.model.mean_pressure() << " steps " << p.model_report.steps
                   << "; x" << factor << ": A/A0 " << area_ratio(p.factor) << " P " << p.factor.mean_pressure()
                   << " steps " << p.factor_report.steps);
  CHECK(std::abs(area_ratio(p.factor) - area_ratio(p.model)) < 1e-3);
  CHECK(std::abs(p.factor.mean_pressure() - p.model.mean_pressure()) < 1e-2 * p.model.parameters().turgor);
  CHECK(p.factor_report.static_residuals.force < s.force_tolerance);  // judged at rest
  CHECK(p.factor.fluid_damping() == 1.0);
  CHECK(p.factor.total_fluid_mass() == doctest::Approx(p.model.total_fluid_mass()).epsilon(1e-4));
  return p;
}

TEST_CASE("fluid damping: the viscous step follows the factor, the equilibrium does not; the scope is undone") {
  turgor::Cell c = fresh_cell();
  const double viscous = c.time_step_limits().viscous;
  c.set_fluid_damping(20.0);
  CHECK(c.time_step_limits().viscous == doctest::Approx(viscous / 20.0).epsilon(1e-12));
  c.set_fluid_damping(1.0);
  CHECK(c.time_step_limits().viscous == viscous);
  CHECK_THROWS_WITH_AS(c.set_fluid_damping(0.005), doctest::Contains("fluid damping factor"), turgor::ParameterError);
  c.set_fluid_damping(turgor::min_fluid_damping);  // the lower end of the range is allowed
  CHECK(c.time_step_limits().viscous == doctest::Approx(viscous / turgor::min_fluid_damping).epsilon(1e-12));
  c.set_fluid_damping(1.0);

  // A taut dried state, where the equilibrium is unique: the same area with the viscosity x 5
  // while relaxing as with the model's, to the yardstick of the solver tests above (the
  // dynamics at dt and dt/2 differ by 3.7e-4 in A/A0). The pressure of this nearly slack cell
  // is set by the fluid's density, which continuity SPH carries along the path: measured on
  // this cell with both judged at rest, the model's viscosity gives 2.74 kPa and x 5 1.45 kPa,
  // A/A0 7e-6 apart (before the check at rest x 5 stopped at -0.78 kPa, in a flow). So the
  // factor is not free in the pressure of a slack cell; the bound below is that measured
  // offset's, 6.5e-3 P_T0, rounded up (docs/solver.md).
  const TautPair p = relax_taut_pair(settings(turgor::RelaxationSolver::quasi_static), 5.0);
  // Judged at rest (RelaxationSettings::confirm_at_rest), the more viscous fluid creeps to
  // its equilibrium more slowly: measured 171,800 steps against 44,300 (164,800 against
  // 44,250 before version 0.14 relaxed the fresh cell on the predictor leapfrog). Before the
  // check at rest, x 5 stopped earlier with the flow unfinished. A cost, not a property, so
  // it is reported, not checked.
  MESSAGE("steps: x 1 " << p.model_report.steps << ", x 5 " << p.factor_report.steps);
}

TEST_CASE("fluid damping below 1 on the predictor leapfrog: the same taut equilibrium; the scope is undone") {
  // The viscosity x 0.1 while FIRE relaxes on the predictor leapfrog (the setting that cut the
  // coarse apple study's dried-state steps, docs/solver.md "The residual at rest, and the
  // fluid's creep"). The viscosity vanishes at rest, so the taut state's area and pressure
  // must be those of the model's viscosity on the same integrator, to the bounds of the x 5
  // test above. On the leapfrog a lower viscosity is allowed too, but there it holds the
  // density's growth (docs/solver.md, "The leapfrog's density"), so it is not tested here.
  turgor::RelaxationSettings s = settings(turgor::RelaxationSolver::quasi_static);
  s.integrator = turgor::TimeIntegrator::predictor_leapfrog;
  const TautPair p = relax_taut_pair(s, 0.1);
  MESSAGE("steps on the predictor leapfrog: viscosity x 1 " << p.model_report.steps << ", x 0.1 "
                                                            << p.factor_report.steps);
}

TEST_CASE("fluid inertia: the forces and residuals as they were, the accelerations and the fluid's step limits follow it") {
  turgor::Cell c = fresh_cell();
  c.stop_motion();  // the acoustic limit's |v| term out of the way
  c.compute_rates();
  const std::vector<turgor::Vec2> a1 = c.fluid().acceleration;
  const std::vector<turgor::Vec2> w1 = c.wall().acceleration;
  const turgor::EquilibriumResiduals r1 = turgor::equilibrium_residuals(c);
  const turgor::TimeStepLimits t1 = c.time_step_limits();
  c.set_fluid_inertia(4.0);
  c.compute_rates();
  for (std::size_t i = 0; i < a1.size(); ++i) REQUIRE(c.fluid().acceleration[i] == turgor::Vec2(a1[i] / 4.0));
  CHECK(c.wall().acceleration == w1);  // the forces on the wall: unchanged, bit for bit
  const turgor::EquilibriumResiduals r4 = turgor::equilibrium_residuals(c);
  CHECK(r4.force == doctest::Approx(r1.force).epsilon(1e-14));  // the residual counts the force
  CHECK(r4.fluid_force == doctest::Approx(r1.fluid_force).epsilon(1e-14));
  CHECK(r4.max_force == doctest::Approx(r1.max_force).epsilon(1e-14));
  const turgor::TimeStepLimits t4 = c.time_step_limits();
  CHECK(t4.acoustic == doctest::Approx(2.0 * t1.acoustic).epsilon(1e-12));  // c / sqrt(4)
  CHECK(t4.viscous == doctest::Approx(4.0 * t1.viscous).epsilon(1e-12));
  // The contact limit takes the lighter of a fluid particle (now 4 m) and a wall particle. In
  // this cell the wall particle is the lighter, so the limit stays; with a wall made 20 times
  // heavier than the lightest fluid particle, the fluid's side binds and the limit doubles.
  const double m_f = *std::min_element(c.fluid().mass.begin(), c.fluid().mass.end());
  REQUIRE(c.wall().mass < m_f);
  CHECK(t4.contact == t1.contact);
  turgor::Cell heavy_wall = fresh_cell();
  heavy_wall.stop_motion();
  heavy_wall.set_wall_mass(20.0 * m_f);
  heavy_wall.compute_rates();
  const double contact1 = heavy_wall.time_step_limits().contact;
  heavy_wall.set_fluid_inertia(4.0);
  heavy_wall.compute_rates();
  CHECK(heavy_wall.time_step_limits().contact == doctest::Approx(2.0 * contact1).epsilon(1e-12));
  CHECK(t4.force == doctest::Approx(2.0 * t1.force).epsilon(1e-12));  // sqrt(h / |a|), a / 4
  CHECK(t4.wall_spring == t1.wall_spring);
  REQUIRE(std::isfinite(t1.osmosis));
  CHECK(t4.osmosis == t1.osmosis);  // the mass transfer's limit is not the inertia's
  // The velocity-dependent share, kept apart for FIRE's power at rest, is divided too.
  c.set_split_velocity_forces(true);
  turgor::Cell moving = c;
  for (std::size_t i = 0; i < moving.fluid().size(); ++i)  // a shear, so the viscosity acts
    moving.fluid().velocity[i] = turgor::Vec2(1e-4 * std::sin(0.7 * static_cast<double>(i)), -2e-4);
  moving.set_fluid_inertia(1.0);
  moving.compute_rates();
  const std::vector<turgor::Vec2> av1 = moving.fluid().velocity_acceleration;
  moving.set_fluid_inertia(4.0);
  moving.compute_rates();
  for (std::size_t i = 0; i < av1.size(); ++i)
    REQUIRE(moving.fluid().velocity_acceleration[i] == turgor::Vec2(av1[i] / 4.0));
  CHECK(std::any_of(av1.begin(), av1.end(), [](const turgor::Vec2& a) { return a.squaredNorm() > 0.0; }));
  c.set_split_velocity_forces(false);
  c.set_fluid_inertia(1.0);
  c.compute_rates();
  CHECK(c.fluid().acceleration == a1);
  CHECK_THROWS_WITH_AS(c.set_fluid_inertia(0.5), doctest::Contains("fluid inertia factor"), turgor::ParameterError);
  CHECK_THROWS_WITH_AS(c.set_fluid_inertia(20.0), doctest::Contains("fluid inertia factor"), turgor::ParameterError);
  for (const double bad : {0.5, 20.0}) {
    turgor::RelaxationSettings s = settings(turgor::RelaxationSolver::quasi_static);
    s.fire.fluid_inertia = bad;
    turgor::Cell d = fresh_cell();
    CHECK_THROWS_WITH_AS((void)turgor::relax(d, s), doctest::Contains("fire.fluid_inertia"), turgor::ParameterError);
  }
  // An option: off in the library's and the programs' settings, and a fresh inflation turns it
  // off where a caller set it.
  CHECK(turgor::FireSettings{}.fluid_inertia == 1.0);
  CHECK(turgor::quasi_static_settings().fire.fluid_inertia == 1.0);
  turgor::RelaxationSettings on = turgor::quasi_static_settings();
  on.fire.fluid_inertia = 3.0;
  CHECK(turgor::fresh_inflation_settings(on).fire.fluid_inertia == 1.0);
}

TEST_CASE("the permeability factor: the osmosis step follows it, a valve-limited state its drive; the scope is undone") {
  turgor::Cell c = fresh_cell();
  const double osmosis = c.time_step_limits().osmosis;
  c.set_permeability_factor(8.0);
  CHECK(c.time_step_limits().osmosis == doctest::Approx(osmosis / 8.0).epsilon(1e-12));
  c.set_permeability_factor(1.0);
  CHECK(c.time_step_limits().osmosis == osmosis);
  CHECK_THROWS_WITH_AS(c.set_permeability_factor(0.5), doctest::Contains("permeability factor"), turgor::ParameterError);
  CHECK_THROWS_WITH_AS(c.set_permeability_factor(2000.0), doctest::Contains("permeability factor"),
                       turgor::ParameterError);
  for (const double bad : {0.5, 2000.0, -1.0}) {
    turgor::RelaxationSettings s = settings(turgor::RelaxationSolver::quasi_static);
    s.fire.permeability_factor = bad;
    CHECK_THROWS_WITH_AS((void)turgor::relax(c, s), doctest::Contains("fire.permeability_factor"),
                         turgor::ParameterError);
  }

  // An expelling state: the wall contracts as X/X0 = 0.8 asks, and the cell, above
  // P_T = P_T0 x^4, can shrink only as fast as the valve lets its water out. The valve closes
  // where its drive vanishes, P = P_T(x), whatever its rate: a faster one reaches that pressure
  // and the same water (the fluid's density is fixed by the pressure, the wall's shape by the
  // pressure and the water). Automatic (0): each cell's osmosis limit is brought to the
  // smallest other limit.
  turgor::WaterContentDrying method{};
  method.turgor_exponent = 4.0;
  turgor::Cell q1 = fresh_cell();
  turgor::Cell qa = fresh_cell();
  const double x = 0.8;
  turgor::prepare_dried_state(q1, x, method);
  turgor::prepare_dried_state(qa, x, method);
  turgor::RelaxationSettings s = settings(turgor::RelaxationSolver::quasi_static);
  const auto r1 = turgor::relax(q1, s);
  const turgor::TimeStepLimits t = qa.time_step_limits();
  turgor::TimeStepLimits others = t;
  others.osmosis = INFINITY;
  s.fire.permeability_factor = 0.0;
  const auto ra = turgor::relax(qa, s);
  REQUIRE(r1.converged());
  REQUIRE(ra.converged());
  const double p_t0 = qa.parameters().turgor;
  const double p_t = p_t0 * std::pow(x, 4.0);
  INFO("x1: P " << q1.mean_pressure() << " M/M0 " << q1.total_fluid_mass() / q1.fresh().fluid_mass << " A/A0 "
                << area_ratio(q1) << " steps " << r1.steps << "; auto x" << ra.permeability_factor << ": P "
                << qa.mean_pressure() << " M/M0 " << qa.total_fluid_mass() / qa.fresh().fluid_mass << " A/A0 "
                << area_ratio(qa) << " steps " << ra.steps);
  CHECK(ra.permeability_factor == doctest::Approx(t.osmosis / others.stable()).epsilon(1e-12));
  CHECK(ra.permeability_factor > 2.0);
  CHECK(std::abs(qa.mean_pressure() - p_t) < 2e-3 * p_t0);
  CHECK(std::abs(area_ratio(qa) - area_ratio(q1)) < 1e-3);
  CHECK(qa.total_fluid_mass() == doctest::Approx(q1.total_fluid_mass()).epsilon(1e-3));
  // No step count is compared: this free cell is not limited by its valve (3,500 steps at the
  // model's L_p, 3,950 at x 2.5); the tissue states that are, are measured in docs/solver.md.
  CHECK(qa.permeability_factor() == 1.0);
  CHECK(qa.state().permeability == q1.state().permeability);
}

TEST_CASE("the automatic permeability factor is chosen from the limits of the scope's own accelerations") {
  // The force limit reads the fluid's accelerations, which a heavier fluid divides. The factor
  // must be chosen from the rates evaluated with the scope's factors in place, at rest, as the
  // solver steps them, not from the rates the state came with.
  turgor::WaterContentDrying method{};
  method.turgor_exponent = 4.0;
  turgor::Cell prepared = fresh_cell();
  turgor::prepare_dried_state(prepared, 0.8, method);
  // A state far from rest, so that the force limit binds: the fluid particle nearest wall
  // particle 0 moved to 0.4 of its distance from it, into the steep part of the fluid-wall repulsion.
  {
    auto& x = prepared.fluid().position;
    const turgor::Vec2 w0 = prepared.wall().position[0];
    std::size_t nearest = 0;
    for (std::size_t j = 1; j < x.size(); ++j)
      if ((x[j] - w0).squaredNorm() < (x[nearest] - w0).squaredNorm()) nearest = j;
    x[nearest] = w0 + 0.4 * (x[nearest] - w0);
    prepared.compute_rates();
  }
  const double inertia = 4.0;
  const auto factor_of = [](const turgor::Cell& c) {
    turgor::TimeStepLimits others = c.time_step_limits();
    const double own = others.osmosis;
    others.osmosis = INFINITY;
    return std::clamp(own / others.stable(), 1.0, turgor::max_permeability_factor);
  };
  turgor::Cell expected = prepared;  // the rates as the scope's cell has them before its first step
  expected.set_fluid_inertia(inertia);
  expected.stop_motion();
  expected.compute_rates();
  const double want = factor_of(expected);
  turgor::Cell before = prepared;  // the factor set, the rates those the state came with
  before.set_fluid_inertia(inertia);
  const double stale = factor_of(before);
  turgor::RelaxationSettings s = settings(turgor::RelaxationSolver::quasi_static);
  s.fire.permeability_factor = 0.0;
  s.fire.fluid_inertia = inertia;
  s.max_steps = 50;  // the choice is made before the first step; only the report is read
  turgor::Cell q = prepared;
  const auto r = turgor::relax(q, s);
  const turgor::TimeStepLimits t = expected.time_step_limits();
  INFO("factor " << r.permeability_factor << ", expected " << want << ", from the rates before the scope " << stale
                 << "; limits with the heavier fluid: force " << t.force << " acoustic " << t.acoustic << " wall "
                 << t.wall_spring << " contact " << t.contact << " osmosis " << t.osmosis);
  CHECK(r.permeability_factor == doctest::Approx(want).epsilon(1e-12));
  // The undivided accelerations give a force limit sqrt(4) = 2 times shorter (1.7 ns), below
  // the wall's 2.8 ns, and the osmosis limit would be brought down to it (a factor of 4.3
  // against 2.5): this case tells the two apart (version 0.12 chose from those rates).
  CHECK(std::abs(want - stale) > 1e-3 * want);
  CHECK(q.permeability_factor() == 1.0);
  CHECK(q.fluid_inertia() == 1.0);
  // Chosen twice, the same factor: the second choice starts again from the model's L_p.
  turgor::Cell twice = prepared;
  {
    turgor::detail::QuasiStaticScope<turgor::Cell> scope(twice, 1.0, 1.0, 1.0, 0.0, false, inertia);
    twice.stop_motion();
    twice.compute_rates();
    REQUIRE(scope.choose_permeability_factor());
    const double first = twice.permeability_factor();
    REQUIRE(scope.choose_permeability_factor());
    CHECK(twice.permeability_factor() == first);
    CHECK(first == doctest::Approx(want).epsilon(1e-12));
  }
  CHECK(twice.permeability_factor() == 1.0);
}

TEST_CASE("the automatic wall inertia: the wall's step brought to the fluid's, never below the model's") {
  // wall_inertia = 0 scales the wall mass by (t_acoustic / t_wall)^2, at least 1. With the
  // preset's 60 MPa the acoustic limit (4.8 ns at 48 wall particles) is below the wall's
  // (8.0 ns): the factor is 1. With a 6 MPa fluid (acoustic 15.1 ns) it is (15.1 / 8.0)^2.
  const auto factor = [](double k) {
    turgor::CellParameters p = turgor::materials::apple(wall_particles);
    p.compression_modulus = k;
    turgor::Cell c(p);
    turgor::RelaxationSettings s = settings(turgor::RelaxationSolver::quasi_static);
    s.wall_inertia = 0.0;
    s.max_steps = 50;
    const turgor::TimeStepLimits t = c.time_step_limits();
    const double wall = std::min(t.wall_spring, t.dashpot);
    return std::pair{turgor::relax(c, s).wall_inertia, (t.acoustic / wall) * (t.acoustic / wall)};
  };
  const auto [stiff, stiff_expected] = factor(60.0e6);
  CHECK(stiff_expected < 1.0);
  CHECK(stiff == 1.0);
  const auto [soft, soft_expected] = factor(6.0e6);
  CHECK(soft_expected > 3.0);
  CHECK(soft == doctest::Approx(soft_expected).epsilon(1e-12));
}

TEST_CASE("a step cap under the residual criterion names the residuals that failed; the scope is undone") {
  turgor::Cell c(turgor::materials::apple(wall_particles));  // the hexagon, far from equilibrium
  const double mass0 = c.wall().mass;
  turgor::RelaxationSettings s = settings(turgor::RelaxationSolver::quasi_static);
  // A wall 4x heavier while it runs, so there is a scope to undo. (The automatic factor,
  // wall_inertia = 0, is 1 here: with K = 60 MPa the fluid's acoustic limit, 4.8 ns, is below
  // the wall's, 8.0 ns, and a heavier wall would gain nothing.)
  s.wall_inertia = 4.0;
  s.max_steps = 200;
  s.fire.fluid_damping = 20.0;       // the programs' factors, undone with the rest
  s.fire.permeability_factor = 0.0;
  const auto r = turgor::relax(c, s);
  CHECK(r.status == turgor::RelaxationStatus::step_cap);
  CHECK(r.wall_inertia == 4.0);
  const std::string msg = turgor::outcome_message(r, s);
  CHECK(msg.find("force residual") != std::string::npos);
  CHECK(msg.find("pressure balance") != std::string::npos);
  CHECK(msg.find("area drift") == std::string::npos);
  CHECK(c.wall().mass == mass0);
  CHECK(c.dissipation() == 1.0);
  CHECK(c.fluid_damping() == 1.0);
  CHECK(c.permeability_factor() == 1.0);
  CHECK(r.permeability_factor > 1.0);
  CHECK(c.kinetic_energy() == 0.0);
}

// The residual criterion judges the net force as the solver stepped it, viscous drag
// included. A fluid that still flows, with its drag balancing its pressure forces, has a small
// net force and a large force at rest; a passing check is therefore confirmed at rest
// (RelaxationSettings::confirm_at_rest). The factor x 5 on the viscosity makes that flow
// slow enough to show here; in the coarse apple study x 20 ended every dried state with forces
// at rest 4-22 times the tolerance (docs/solver.md).
namespace {
// The creeping relaxation of the two tests below: the taut state X/X0 = 0.6 of the fresh cell,
// relaxed quasi-statically with the viscosity x 5.
turgor::RelaxationSettings creeping_settings(std::size_t max_steps) {
  turgor::RelaxationSettings s = settings(turgor::RelaxationSolver::quasi_static);
  s.fire.fluid_damping = 5.0;
  s.max_steps = max_steps;
  return s;
}
turgor::Cell taut_cell() {
  turgor::Cell c = fresh_cell();
  turgor::prepare_dried_state(c, 0.6, turgor::WaterContentDrying{});
  return c;
}
}  // namespace

TEST_CASE("fluid inertia: the same taut dried state; the scope is undone") {
  // The taut state at X/X0 = 0.6 of the fluid-damping test, relaxed with the fluid 3
  // times heavier: every force is the same, so only the path differs, and the yardsticks are
  // those of the tests above (A/A0 within 1e-3; the pressure of this nearly slack cell, which
  // continuity SPH carries along the path, within 1e-2 P_T0).
  turgor::Cell q1 = taut_cell();
  turgor::Cell q3 = taut_cell();
  turgor::RelaxationSettings s = settings(turgor::RelaxationSolver::quasi_static);
  const auto r1 = turgor::relax(q1, s);
  s.fire.fluid_inertia = 3.0;
  std::size_t checks = 0, heavy = 0;  // the factor is in place while FIRE relaxes
  s.observer = [&](const turgor::RelaxationProgress&) {
    ++checks;
    if (q3.fluid_inertia() == 3.0) ++heavy;
  };
  const auto r3 = turgor::relax(q3, s);
  REQUIRE(r1.converged());
  REQUIRE(r3.converged());
  CHECK(checks > 0);
  CHECK(heavy == checks);
  MESSAGE("taut cell: " << r1.steps << " steps, " << r3.steps << " with the fluid x 3; A/A0 " << area_ratio(q1)
                        << " / " << area_ratio(q3) << ", P " << q1.mean_pressure() << " / " << q3.mean_pressure()
                        << " Pa");
  CHECK(std::abs(area_ratio(q3) - area_ratio(q1)) < 1e-3);
  CHECK(std::abs(q3.mean_pressure() - q1.mean_pressure()) < 1e-2 * q1.parameters().turgor);
  CHECK(r3.static_residuals.force < s.force_tolerance);
  CHECK(q3.fluid_inertia() == 1.0);
  CHECK(q3.total_fluid_mass() == doctest::Approx(q1.total_fluid_mass()).epsilon(1e-4));
  // Undone at a step cap too, and the residuals at rest are those of the model's own inertia.
  turgor::Cell capped = taut_cell();
  s.observer = {};
  s.max_steps = 500;
  const auto rc = turgor::relax(capped, s);
  CHECK(rc.status == turgor::RelaxationStatus::step_cap);
  CHECK(capped.fluid_inertia() == 1.0);
  CHECK(rc.static_residuals.force == doctest::Approx(turgor::equilibrium_residuals(capped).force).epsilon(1e-12));
}

TEST_CASE("a passing check is confirmed at rest: a viscous creeping flow does not count as an equilibrium") {
  turgor::RelaxationSettings s = creeping_settings(400000);
  turgor::Cell unconfirmed = taut_cell();
  turgor::Cell confirmed = taut_cell();
  s.confirm_at_rest = false;
  const auto ru = turgor::relax(unconfirmed, s);
  s.confirm_at_rest = true;
  const auto rc = turgor::relax(confirmed, s);
  INFO("unconfirmed: " << ru.steps << " steps, force " << ru.residuals.force << ", at rest "
                       << ru.static_residuals.force << "; confirmed: " << rc.steps << " steps, force "
                       << rc.residuals.force << ", at rest " << rc.static_residuals.force << " after "
                       << rc.rest_checks << " checks at rest");
  REQUIRE(ru.converged());
  REQUIRE(rc.converged());
  CHECK(ru.residuals.force < s.force_tolerance);
  CHECK(ru.rest_checks == 0);
  // What the net force hid: forces at rest well past the tolerance.
  CHECK(ru.static_residuals.force > 2.0 * s.force_tolerance);
  CHECK(rc.static_residuals.force < s.force_tolerance);
  CHECK(rc.rest_checks >= 1);
  CHECK(rc.steps > ru.steps);
  CHECK(turgor::quasi_static_settings().confirm_at_rest);  // the programs' default
}

TEST_CASE("a check at rest that fails leaves the path as it was") {
  // Confirmed or not, the first 20,000 steps of the creeping relaxation above are the same
  // steps: with confirm_at_rest the checks that pass as stepped are tested at rest (and fail,
  // the flow is unfinished); without it, and with a kinetic-energy tolerance no check can meet,
  // none is. Positions and densities must agree bit for bit.
  turgor::RelaxationSettings s = creeping_settings(20000);
  turgor::Cell tested = taut_cell();
  turgor::Cell untested = taut_cell();
  const auto rt = turgor::relax(tested, s);
  s.confirm_at_rest = false;
  s.kinetic_energy_tolerance = 1e-300;
  const auto ru = turgor::relax(untested, s);
  INFO("tested: " << rt.rest_checks << " checks at rest, " << rt.steps << " steps; untested: " << ru.steps << " steps");
  REQUIRE(rt.status == turgor::RelaxationStatus::step_cap);
  REQUIRE(ru.status == turgor::RelaxationStatus::step_cap);
  CHECK(rt.rest_checks > 0);
  CHECK(ru.rest_checks == 0);
  CHECK(tested.fluid().position == untested.fluid().position);
  CHECK(tested.fluid().density == untested.fluid().density);
  CHECK(tested.fluid().mass == untested.fluid().mass);
  CHECK(tested.wall().position == untested.wall().position);
  // The step cap names the check at rest that kept failing.
  const std::string msg = turgor::outcome_message(rt, settings(turgor::RelaxationSolver::quasi_static));
  CHECK(msg.find("force residual at rest") != std::string::npos);
  CHECK(rt.static_residuals.force > s.force_tolerance);
}

TEST_CASE("the check at rest measures a moving state at rest") {
  // The dynamic solver keeps a state's velocities: the measurement at rest is that of the
  // state stopped, and the state keeps its own.
  turgor::Cell c = fresh_cell();
  turgor::prepare_dried_state(c, 0.8, turgor::WaterContentDrying{});
  for (int n = 0; n < 200; ++n) c.step(0.5 * c.time_step_limits().stable());
  REQUIRE(c.kinetic_energy() > 0.0);
  const turgor::Cell before = c;
  const auto moving = turgor::equilibrium_residuals(c);
  const auto rest = turgor::detail::residuals_at_rest(c);
  CHECK(c.fluid().velocity == before.fluid().velocity);
  CHECK(c.fluid().acceleration == before.fluid().acceleration);
  CHECK(c.fluid().density_rate == before.fluid().density_rate);
  CHECK(c.wall().acceleration == before.wall().acceleration);
  CHECK(turgor::equilibrium_residuals(c).force == moving.force);
  CHECK(rest.force != moving.force);  // the viscosity and the dashpots gave something
  // The same as stopping the state itself.
  turgor::Cell stopped = before;
  stopped.stop_motion();
  stopped.compute_rates();
  CHECK(turgor::equilibrium_residuals(stopped).force == rest.force);
}

// BasicCell::set_split_velocity_forces: the viscosity's and the dashpots' share of the
// accelerations, kept apart in the same rate evaluation, is what stopping the cell removes.
TEST_CASE("the velocity-dependent share of the accelerations: a minus it is the acceleration at rest") {
  turgor::Cell c = fresh_cell();
  turgor::prepare_dried_state(c, 0.8, turgor::WaterContentDrying{});
  for (int n = 0; n < 200; ++n) c.step(0.5 * c.time_step_limits().stable());
  REQUIRE(c.kinetic_energy() > 0.0);
  const auto r = turgor::test::compare_split(c);
  MESSAGE("split: at rest " << r.at_rest_error << ", total " << r.total_error << ", velocity share "
                            << r.velocity_share << " of the largest acceleration at rest");
  CHECK(r.sizes_match);
  CHECK(r.plain_empty);
  CHECK(r.velocity_share > 1e-6);  // the moving cell has a viscous and a dashpot share
  // a minus its share differs from the stopped cell's a by rounding only (measured 4e-15 of
  // the largest; both subtract nearly equal sums). The split groups the pair sum as static
  // terms + velocity terms, which for the default list (the viscosity is its last momentum
  // term) is the order without it, so a itself comes out bit for bit.
  CHECK(r.at_rest_error < 1e-12);
  CHECK(r.total_error == 0.0);
  // FIRE's sums (FireSettings::power_at_rest) from the split: P and sum m a^2 of the stopped
  // cell's accelerations with the moving cell's velocities, and P as stepped below it by the
  // dissipated power (the viscosity and the dashpots only take energy out).
  turgor::Cell split = c;
  split.set_split_velocity_forces(true);
  split.compute_rates();
  turgor::Cell stopped = c;
  stopped.stop_motion();
  stopped.compute_rates();
  double power = 0.0, aa = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < c.fluid().size(); ++i) {
    const double m = c.fluid().mass[i];
    power += m * split.fluid().velocity[i].dot(stopped.fluid().acceleration[i]);
    aa += m * stopped.fluid().acceleration[i].squaredNorm();
    scale += m * split.fluid().velocity[i].norm() * stopped.fluid().acceleration[i].norm();
  }
  for (std::size_t k = 0; k < c.wall().size(); ++k) {
    const double m = c.wall().mass;
    power += m * split.wall().velocity[k].dot(stopped.wall().acceleration[k]);
    aa += m * stopped.wall().acceleration[k].squaredNorm();
    scale += m * split.wall().velocity[k].norm() * stopped.wall().acceleration[k].norm();
  }
  const auto at_rest = turgor::detail::motion_sums(split, true);
  const auto as_stepped = turgor::detail::motion_sums(split, false);
  CHECK(std::abs(at_rest.power - power) <= 1e-12 * scale);
  CHECK(at_rest.aa == doctest::Approx(aa).epsilon(1e-12));
  CHECK(as_stepped.power < at_rest.power - 1e-3 * scale);
  CHECK(turgor::detail::motion_sums(c, true).power == turgor::detail::motion_sums(c, false).power);  // no split kept
  // Off again, the arrays go.
  c.set_split_velocity_forces(true);
  c.compute_rates();
  CHECK(c.fluid().velocity_acceleration.size() == c.fluid().size());
  c.set_split_velocity_forces(false);
  CHECK(c.fluid().velocity_acceleration.empty());
  CHECK(c.wall().velocity_acceleration.empty());
}

// FireSettings::power_at_rest: FIRE steers by the forces at rest; the equilibrium is the same
// (the dynamics' yardstick of the taut state above, 1e-3 in A/A0), and the scope leaves the cell
// without the split.
TEST_CASE("FIRE's power from the forces at rest: the same equilibrium; the split is undone") {
  turgor::RelaxationSettings s = settings(turgor::RelaxationSolver::quasi_static);
  turgor::Cell as_stepped = taut_cell();
  const auto ra = turgor::relax(as_stepped, s);
  s.fire.power_at_rest = true;
  turgor::Cell at_rest = taut_cell();
  std::size_t checks = 0, kept = 0;  // the split is kept while FIRE relaxes with its power at rest
  s.observer = [&](const turgor::RelaxationProgress&) {
    ++checks;
    if (at_rest.fluid().velocity_acceleration.size() == at_rest.fluid().size() &&
        at_rest.wall().velocity_acceleration.size() == at_rest.wall().size())
      ++kept;
  };
  const auto rb = turgor::relax(at_rest, s);
  CHECK(checks > 0);
  CHECK(kept == checks);
  REQUIRE(ra.converged());
  REQUIRE(rb.converged());
  MESSAGE("taut cell: " << ra.steps << " steps as stepped, " << rb.steps << " from the forces at rest; A/A0 "
                        << area_ratio(as_stepped) << " / " << area_ratio(at_rest));
  CHECK(std::abs(area_ratio(at_rest) - area_ratio(as_stepped)) < 1e-3);
  CHECK(std::abs(at_rest.mean_pressure() - as_stepped.mean_pressure()) < 1.5e-2 * at_rest.parameters().turgor);
  CHECK(rb.static_residuals.force < s.force_tolerance);
  CHECK_FALSE(at_rest.split_velocity_forces());
  CHECK(at_rest.fluid().velocity_acceleration.empty());
  // An option: off in the library's and the programs' settings, and a fresh inflation turns it
  // off where a caller set it.
  CHECK_FALSE(turgor::FireSettings{}.power_at_rest);
  CHECK_FALSE(turgor::quasi_static_settings().fire.power_at_rest);
  turgor::RelaxationSettings on = turgor::quasi_static_settings();
  on.fire.power_at_rest = true;
  CHECK_FALSE(turgor::fresh_inflation_settings(on).fire.power_at_rest);
}

// FireSettings::steps_before_fallback: a state FIRE has not settled within that many steps goes
// on, at rest, with the dynamic solver. The programs' fresh inflations use 200,000 because FIRE
// can stall where the fluid creeps (grape's coarse fresh tissue, docs/solver.md): too large a
// case for this suite, so what is checked here is that the fallback is exactly FIRE for its
// steps followed by the dynamic solver for the rest, and that it is reported.
TEST_CASE("FIRE's step budget: the dynamic solver goes on from where FIRE stopped") {
  turgor::RelaxationSettings s = creeping_settings(4000);
  s.kinetic_energy_tolerance = 1e-300;  // no check can pass: both phases run to their caps
  s.kinetic_damping_interval = 10;      // used by the dynamic phase only
  s.fire.steps_before_fallback = 2500;
  s.wall_inertia = 4.0;  // FIRE's scope makes the wall heavier; the dynamic part must not see it
  turgor::Cell shared = taut_cell();
  const auto r = turgor::relax(shared, s);
  REQUIRE(r.status == turgor::RelaxationStatus::step_cap);
  CHECK(r.steps == 4000);
  CHECK(r.fire_steps_before_fallback == 2500);
  CHECK(r.solver == turgor::RelaxationSolver::quasi_static);
  CHECK(r.kinetic_damping_resets > 0);
  // By hand: FIRE alone for 2,500 steps, then the dynamic solver for 1,500.
  turgor::Cell by_hand = taut_cell();
  turgor::RelaxationSettings first = s;
  first.fire.steps_before_fallback = 0;
  first.max_steps = 2500;
  const auto a = turgor::relax(by_hand, first);
  turgor::RelaxationSettings rest = s;
  rest.solver = turgor::RelaxationSolver::dynamic;
  rest.integrator = turgor::TimeIntegrator::leapfrog;  // the fallback keeps the quasi-static solver's step
  rest.max_steps = 1500;
  const auto b = turgor::relax(by_hand, rest);
  CHECK(shared.fluid().position == by_hand.fluid().position);
  CHECK(shared.fluid().density == by_hand.fluid().density);
  CHECK(shared.fluid().mass == by_hand.fluid().mass);
  CHECK(shared.wall().position == by_hand.wall().position);
  CHECK(shared.wall().mass == by_hand.wall().mass);  // FIRE's scope was undone before the dynamics
  CHECK(r.time == doctest::Approx(a.time + b.time).epsilon(1e-14));
  CHECK(r.fire_resets == a.fire_resets);
  CHECK(r.static_residuals.force == b.static_residuals.force);
  CHECK(shared.kinetic_energy() == 0.0);  // a quasi-static state ends at rest
  CHECK(r.wall_inertia == 4.0);
  const std::string msg = turgor::outcome_message(r, s);
  CHECK(msg.find("FIRE for 2500 steps") != std::string::npos);
  CHECK(msg.find("then the dynamic solver") != std::string::npos);
  // 0, or a budget that reaches the cap, is FIRE alone.
  for (const std::size_t budget : {std::size_t{0}, std::size_t{4000}}) {
    s.fire.steps_before_fallback = budget;
    turgor::Cell all_fire = taut_cell();
    const auto f = turgor::relax(all_fire, s);
    CHECK(f.fire_steps_before_fallback == 0);
    CHECK(f.kinetic_damping_resets == 0);
    CHECK(f.steps == 4000);
  }
  // A state FIRE settles within its budget is the state of FIRE alone, bit for bit.
  turgor::RelaxationSettings settle = settings(turgor::RelaxationSolver::quasi_static);
  turgor::Cell alone = taut_cell();
  const auto ra = turgor::relax(alone, settle);
  REQUIRE(ra.converged());
  settle.fire.steps_before_fallback = ra.steps + 50;
  turgor::Cell budgeted = taut_cell();
  const auto rb = turgor::relax(budgeted, settle);
  CHECK(rb.converged());
  CHECK(rb.steps == ra.steps);
  CHECK(rb.fire_steps_before_fallback == 0);
  CHECK(budgeted.fluid().position == alone.fluid().position);
  CHECK(budgeted.wall().position == alone.wall().position);
  // Handed over before it converged, the same state converges under the dynamic solver and
  // ends at rest; the observer counts the steps of the whole state.
  settle.fire.steps_before_fallback = ra.steps / 2 / settle.check_interval * settle.check_interval;
  settle.kinetic_damping_interval = 10;  // a dried state: the dynamic solver's own setting (study.hpp)
  std::size_t last_seen = 0, cap_seen = 0;
  settle.observer = [&](const turgor::RelaxationProgress& p) {
    CHECK(p.steps > last_seen);
    last_seen = p.steps;
    cap_seen = p.max_steps;
  };
  turgor::Cell handed = taut_cell();
  const auto rh = turgor::relax(handed, settle);
  INFO("FIRE alone " << ra.steps << " steps; handed over after " << rh.fire_steps_before_fallback << ", "
                     << rh.steps << " in all");
  CHECK(rh.converged());
  CHECK(rh.fire_steps_before_fallback == settle.fire.steps_before_fallback);
  CHECK(rh.static_residuals.force < settle.force_tolerance);
  CHECK(handed.kinetic_energy() == 0.0);
  CHECK(last_seen == rh.steps);
  CHECK(cap_seen == settle.max_steps);
  // The programs: FIRE alone in dried states, 200,000 FIRE steps in the fresh inflation.
  CHECK(turgor::quasi_static_settings().fire.steps_before_fallback == 0);
  CHECK(turgor::fresh_inflation_settings(turgor::quasi_static_settings()).fire.steps_before_fallback == 200000);
  CHECK(turgor::fresh_inflation_settings(turgor::RelaxationSettings{}).fire.steps_before_fallback == 0);  // FIRE alone
  // The fresh inflation takes FIRE on the leapfrog whatever the dried states' integrator; the
  // dynamic solver keeps the one it was given.
  turgor::RelaxationSettings pred = turgor::quasi_static_settings();
  pred.integrator = turgor::TimeIntegrator::predictor_leapfrog;
  CHECK(turgor::resolved_integrator(turgor::fresh_inflation_settings(pred)) == turgor::TimeIntegrator::leapfrog);
  pred.solver = turgor::RelaxationSolver::dynamic;
  pred.integrator = turgor::TimeIntegrator::leapfrog;
  CHECK(turgor::resolved_integrator(turgor::fresh_inflation_settings(pred)) == turgor::TimeIntegrator::leapfrog);
}
