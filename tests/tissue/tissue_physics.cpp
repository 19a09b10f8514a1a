// A tissue of a few coarse cells: bonds hold, walls do not interpenetrate, and case hardening
// changes what the interior cell does.
#include <doctest/doctest.h>

#include "../support/approx.hpp"
#include "../support/split_forces.hpp"

#include <algorithm>
#include <cmath>

#include "turgor/materials/apple.hpp"
#include "turgor/tissue/tissue.hpp"

namespace {

turgor::TissueLayout layout_of(std::vector<turgor::LatticePosition> positions,
                               const turgor::CellParameters& p, const turgor::TissueParameters& tp) {
  return turgor::layout_from_positions(std::move(positions),
                                       turgor::lattice_pitch(p.hexagon_perimeter, tp.pectin_thickness));
}

}  // namespace

TEST_CASE("a 3-cell tissue relaxes fresh with its pectin bonds intact and no interpenetration") {
  const turgor::CellParameters p = turgor::materials::apple(48);
  const turgor::TissueParameters tp{};
  turgor::Tissue tissue(p, layout_of({{0, 0}, {0, 1}, {1, 0}}, p, tp), tp);
  REQUIRE(tissue.size() == 3);
  REQUIRE(tissue.bonds().size() == static_cast<std::size_t>(turgor::pectin_bond_count(3, 48)));
  const auto rep = turgor::relax(tissue);
  MESSAGE("3-cell fresh relaxation: " << rep.steps << " steps, dt " << rep.dt * 1e9 << " ns ("
                                      << rep.limits.limiting() << ")");
  const std::vector<double> lengths = tissue.bond_lengths();
  const double longest = *std::max_element(lengths.begin(), lengths.end());
  const double shortest = *std::min_element(lengths.begin(), lengths.end());
  MESSAGE("bond lengths " << shortest * 1e6 << " .. " << longest * 1e6 << " um (rest "
                          << tp.pectin_thickness * 1e6 << " um)");
  CHECK(longest < 3.0 * tp.pectin_thickness);  // intact: stretched, never torn apart
  CHECK(shortest > 0.2 * tp.pectin_thickness);
  CHECK(tissue.interpenetrations() == 0);
  for (std::size_t c = 0; c < tissue.size(); ++c) {
    CHECK(tissue.cell(c).escaped_fluid_count() == 0);
    CHECK(tissue.cell(c).mean_pressure() == turgor::test::approx(p.turgor).epsilon(0.02));
  }
}

// Tissue::set_split_velocity_forces: the pectin dashpots' share joins the cells' own.
TEST_CASE("a moving tissue: the accelerations minus their velocity-dependent share are those at rest") {
  const turgor::CellParameters p = turgor::materials::apple(24);
  const turgor::TissueParameters tp{};
  turgor::Tissue tissue(p, layout_of({{0, 0}, {0, 1}, {1, 0}}, p, tp), tp);
  for (int n = 0; n < 300; ++n) tissue.step(0.5 * tissue.time_step_limits().stable());
  REQUIRE(tissue.kinetic_energy() > 0.0);
  const auto r = turgor::test::compare_split(tissue);
  MESSAGE("tissue split: at rest " << r.at_rest_error << ", total " << r.total_error << ", velocity share "
                                   << r.velocity_share);
  CHECK(r.sizes_match);
  CHECK(r.plain_empty);
  CHECK(r.velocity_share > 1e-6);
  CHECK(r.at_rest_error < 1e-12);  // rounding only, as for one cell (cell/quasi_static_physics.cpp)
  CHECK(r.total_error == 0.0);
  // The tissue's own share alone, with the cells' dashpots and viscosity off: a pectin
  // dashpot's force left out of the split would show here as an error of its size.
  turgor::Tissue no_cell_damping = tissue;
  for (std::size_t c = 0; c < no_cell_damping.size(); ++c) no_cell_damping.cell(c).set_dissipation(0.0);
  const auto rp = turgor::test::compare_split(no_cell_damping);
  CHECK(rp.velocity_share > 1e-6);  // the pectin dashpots alone
  CHECK(rp.at_rest_error < 1e-12);
}

TEST_CASE("7-cell tissue dried to X/X0 = 0.3: the centre cell keeps more area when case hardened") {
  const turgor::CellParameters p = turgor::materials::apple(36);
  const turgor::TissueParameters tp{};
  // a centre cell (1, 1) and its six neighbours (odd rows are shifted right: tissue/layout.hpp)
  const turgor::TissueLayout layout =
      layout_of({{0, 1}, {0, 2}, {1, 0}, {1, 1}, {1, 2}, {2, 1}, {2, 2}}, p, tp);
  int centre = -1;
  for (int i = 0; i < static_cast<int>(layout.layer.size()); ++i)
    if (layout.layer[static_cast<std::size_t>(i)] == 1) centre = i;
  REQUIRE(centre >= 0);
  turgor::Tissue fresh(p, layout, tp);
  (void)turgor::relax(fresh);
  fresh.set_fresh_reference();
  const double a0 = std::abs(fresh.cell(static_cast<std::size_t>(centre)).polygon_area());
  const auto dried_area = [&](const turgor::CaseHardeningProfile& profile) {
    turgor::Tissue t = fresh;  // one fresh state shared by both conditions
    t.prepare_dried_state(0.3, profile, turgor::OsmoticDrying{});
    (void)turgor::relax(t);
    return std::abs(t.cell(static_cast<std::size_t>(centre)).polygon_area()) / a0;
  };
  const double uniform = dried_area(turgor::CaseHardeningProfile{{1.0}});
  const double hardened = dried_area(turgor::CaseHardeningProfile{});
  MESSAGE("centre cell A/A0 at X/X0 = 0.3: uniform " << uniform << ", case hardened " << hardened);
  CHECK(hardened > uniform + 0.02);
}

TEST_CASE("a valve-limited tissue state: the automatic permeability factor reaches the model's equilibrium") {
  // Three coarse cells dried to X/X0 = 0.8 with P_T = P_T0 x^4: every wall contracts and every
  // cell, above its P_T(x), can shrink only as fast as its valve lets water out. Where no cell
  // overshoots in the transient, the valve closes at P = P_T(x) whatever its rate, so the
  // automatic factor (0: each cell's osmosis limit raised to the tissue's smallest other limit)
  // must end where the model's L_p ends. (A one-way valve can keep water it let out early; at
  // factors of 24-37, the coarse apple study at K = 6 MPa lost 0.09 % more: docs/solver.md.)
  const turgor::CellParameters p = turgor::materials::apple(36);
  const turgor::TissueParameters tp{};
  turgor::Tissue fresh(p, layout_of({{0, 0}, {0, 1}, {1, 0}}, p, tp), tp);
  REQUIRE(turgor::relax(fresh, turgor::fresh_inflation_settings(turgor::quasi_static_settings())).converged());
  fresh.set_fresh_reference();
  turgor::WaterContentDrying method{};
  method.turgor_exponent = 4.0;
  const double x = 0.8;
  // On the leapfrog with the model's viscosity: on the programs' predictor leapfrog the first
  // transient lets a little more water out of one cell (the second half of this test).
  const auto dried = [&](double factor, turgor::RelaxationReport& rep, bool programs_step = false) {
    turgor::Tissue t = fresh;
    t.prepare_dried_state(x, turgor::CaseHardeningProfile{{1.0}}, method);
    turgor::RelaxationSettings s = turgor::quasi_static_settings();
    if (!programs_step) {
      s.integrator = turgor::TimeIntegrator::leapfrog;
      s.fire.fluid_damping = 1.0;
    }
    s.force_tolerance = s.pressure_tolerance = 1e-4;  // the comparison, not the tolerance
    s.fire.permeability_factor = factor;
    rep = turgor::relax(t, s);
    return t;
  };
  turgor::RelaxationReport r1{}, ra{}, rp{};
  const turgor::Tissue t1 = dried(1.0, r1);
  const turgor::Tissue ta = dried(0.0, ra);
  REQUIRE(r1.converged());
  REQUIRE(ra.converged());
  MESSAGE("3-cell X/X0 = 0.8 (P_T0 x^4): model's L_p " << r1.steps << " steps, automatic x"
                                                        << ra.permeability_factor << " " << ra.steps << " steps");
  // At 36 wall particles the osmosis limit is 1.9x below the tissue's others (at 96, 5-12x:
  // docs/solver.md); the factor must have acted for the comparison to mean anything.
  CHECK(ra.permeability_factor > 1.5);
  const double p_t = p.turgor * std::pow(x, 4.0);
  for (std::size_t c = 0; c < ta.size(); ++c) {
    const auto& a = ta.cell(c);
    const auto& b = t1.cell(c);
    INFO("cell " << c << ": P " << a.mean_pressure() << " / " << b.mean_pressure() << " Pa (P_T " << p_t
                 << "), M " << a.total_fluid_mass() << " / " << b.total_fluid_mass() << ", A "
                 << std::abs(a.polygon_area()) << " / " << std::abs(b.polygon_area()));
    CHECK(std::abs(a.mean_pressure() - p_t) < 2e-3 * p.turgor);  // the valve closed at P_T(x)
    CHECK(std::abs(a.mean_pressure() - b.mean_pressure()) < 2e-3 * p.turgor);
    // 1e-5 apart when measured; 2e-4 is below the early loss the solver docs report (1e-3).
    CHECK(a.total_fluid_mass() == turgor::test::approx(b.total_fluid_mass()).epsilon(2e-4));
    CHECK(std::abs(a.polygon_area()) == turgor::test::approx(std::abs(b.polygon_area())).epsilon(2e-4));
    CHECK(a.permeability_factor() == 1.0);  // the scope took its factor off every cell
  }
  // The programs' settings (FIRE on the predictor leapfrog, viscosity x 0.1, the automatic
  // factor). A one-way valve keeps what it let out, so a transient that overshoots ends below
  // P_T(x), never above it. Measured: one cell of the three 4.4e-3 P_T0 below with 2e-4 less
  // water than on the leapfrog (3.8e-3 on the predictor with the model's viscosity too: it is
  // the step, not the viscosity), the others within 4e-4. In the coarse apple study the
  // uniform 0.8 tissue's mean pressure then lies between the leapfrog's and the dynamic
  // solver's (docs/solver.md, "The programs' default").
  const turgor::Tissue programs = dried(0.0, rp, true);
  // Converged: the pressure balance, max(0, P - P_T(x)) / P_T0, is below the tolerance of
  // 1e-4 in every cell, so none ends above P_T(x) (where the valve would be open).
  REQUIRE(rp.converged());
  CHECK(rp.integrator == turgor::TimeIntegrator::predictor_leapfrog);
  MESSAGE("the programs' settings: " << rp.steps << " steps");
  for (std::size_t c = 0; c < programs.size(); ++c) {
    const auto& a = programs.cell(c);
    const auto& b = t1.cell(c);
    INFO("cell " << c << ": P " << a.mean_pressure() << " / " << b.mean_pressure() << " Pa (P_T " << p_t
                 << "), M " << a.total_fluid_mass() << " / " << b.total_fluid_mass());
    CHECK(p_t - a.mean_pressure() < 6e-3 * p.turgor);  // what the overshoot let out
    CHECK(a.total_fluid_mass() == turgor::test::approx(b.total_fluid_mass()).epsilon(5e-4));
  }
}
