// Drying in time, coupled (turgor/protocol/drying_in_time.hpp): one cell in humid air, where it
// stays turgid and every potential difference is small, follows the exponential of the linear
// transport equation whose capacity comes from the round-cell equilibrium written out here
// (A.2, A.3, A.8, A.17 and van 't Hoff), not from the code under test; and it tends to the
// equilibrium with the air.
#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

#include "turgor/cell/relaxation.hpp"
#include "turgor/materials/materials.hpp"
#include "turgor/protocol/drying_in_time.hpp"
#include "turgor/tissue/tissue.hpp"
#include "turgor/transport/water_potential.hpp"

#include "../support/round_cell_oracle.hpp"

namespace {

namespace tt = turgor::transport;

}  // namespace

TEST_CASE("one cell in humid air: the coupled run against the linear transport solution") {
  // A.8's contraction follows each cell's own X/X0; with a/b > 0 a turgid cell's potential
  // rises as it loses water (the wall squeezes it: docs/transport.md §6.1), so the linear check
  // runs with a/b = 0, where A.8 is a spring about the fresh segment length. At the paper's 96
  // wall particles and with the equilibria converged to 1e-4 (confirmed at rest): at the
  // default 1e-3, before the check at rest, their pressure noise (about 200 Pa against a
  // change of 40 kPa) took the split error to 1 %, and 48 wall particles leave the capacity
  // 20 % off the round cell's (docs/transport.md §3).
  turgor::materials::Material m = turgor::materials::apple_material(96);
  m.cell.contraction_ratio = 0.0;
  const turgor::TissueLayout layout = turgor::layout_from_positions(
      {{0, 0}}, turgor::lattice_pitch(m.cell.hexagon_perimeter, m.tissue.pectin_thickness));
  turgor::Tissue tissue(m.cell, layout, m.tissue);
  turgor::RelaxationSettings settings = turgor::quasi_static_settings();
  settings.force_tolerance = settings.pressure_tolerance = 1e-4;
  settings.max_steps = 5'000'000;  // K = 60 MPa: the fresh inflation alone takes more than 400,000
  settings.fire.fresh_steps_before_fallback = 0;  // FIRE alone: at this tolerance it is slow, not stalled
  REQUIRE(turgor::relax(tissue, turgor::fresh_inflation_settings(settings)).status ==
          turgor::RelaxationStatus::converged);
  tissue.set_fresh_reference();
  const auto method = turgor::materials::for_material(turgor::TransportDrying{}, m);
  const turgor::protocol::DryingRunState fresh = turgor::protocol::fresh_drying_state(tissue, method.mass_rule);

  tt::DryingConditions c;
  c.air_temperature_c = 25.0;
  const double psi_air = -40e3;  // RH 0.99971: the cell stays turgid, every difference is small
  c.relative_humidity = tt::water_activity(psi_air, c.air_temperature_k());
  // The split error of (1) below, at 96 wall particles with the equilibria confirmed at rest:
  // 1.1e-3 of the change at a water step of 1e-3 (11 equilibria), 4.8e-5 at 2.5e-4 (30). Before
  // the check at rest it was 0.63 % at 2.5e-4: equilibria that had not come to rest, not the split.
  c.max_water_step = 1e-3;
  turgor::protocol::DryingInTime run(tissue, m, c, settings, fresh);

  // The linear solution: dW/dt = -S e' (psi - psi_air), psi = psi0 + (W - W0) / C, so
  // W = W_inf + (W0 - W_inf) exp(-t / tau), tau = C / (S e'), W_inf = W0 + C (psi_air - psi0).
  const double t_k = c.air_temperature_k();
  const double e_slope = tt::saturation_vapour_density(t_k) * c.relative_humidity *
                         tt::constants::water_molar_volume / (tt::constants::gas_constant * t_k);
  const double surface = c.mass_transfer_coefficient * 6.0 * (m.cell.hexagon_perimeter / 6.0) * m.cell.height;
  const double w0 = fresh.water[0];
  const double psi0 = fresh.law.potential(0, w0).psi;
  const turgor::test::RoundCellOracle oracle(m.cell);
  const double c_oracle = oracle.capacity();
  const double tau_oracle = c_oracle / (surface * e_slope);

  struct Sample { double t, w, psi; };
  std::vector<Sample> samples{{0.0, w0, psi0}};
  for (const double f : {0.5, 1.0, 2.0, 4.0, 8.0}) {
    while (run.state().time < f * tau_oracle * (1.0 - 1e-12)) run.step(f * tau_oracle - run.state().time);
    REQUIRE(run.state().converged);
    const double w = run.state().water[0];
    samples.push_back({run.state().time, w, run.state().law.potential(0, w).psi});
  }
  // The mechanics' own capacity, from the first and last equilibria.
  const Sample& last = samples.back();
  const double c_sim = (last.w - w0) / (last.psi - psi0);
  MESSAGE("capacity dW/dpsi: coupled mechanics " << c_sim << " kg/Pa, round-cell oracle " << c_oracle
          << " (ratio " << c_sim / c_oracle << "); W0 " << w0 << " kg, oracle " << oracle.w0
          << "; fluid fill " << tissue.cell(0).fluid_fill() << "; " << run.state().equilibria << " equilibria");
  // (1) The split: the coupled run follows the linear solution of its own mechanics' capacity
  // (transport between equilibria, each equilibrium correcting the pressure) to 1 % of the change.
  const double tau_sim = c_sim / (surface * e_slope);
  const double w_inf = w0 + c_sim * (psi_air - psi0);
  // The first sample is the start and the last defines c_sim (and is judged by (3)): the
  // check is at the three between.
  for (std::size_t k = 1; k + 1 < samples.size(); ++k) {
    const Sample& s = samples[k];
    const double exact = w_inf + (w0 - w_inf) * std::exp(-s.t / tau_sim);
    const double err = std::abs(s.w - exact) / std::abs(w0 - w_inf);
    MESSAGE("t = " << s.t << " s (" << s.t / tau_sim << " tau): W " << s.w << ", linear " << exact << ", error "
                   << err << " of the change");
    CHECK(err <= 0.01);
  }
  // (2) The mechanics against the round-cell oracle (tests/support/round_cell_oracle.hpp): the
  // coupled run's secant over the oracle's tangent at the fresh state, measured 1.0295 here
  // with the programs' settings of version 0.16 (1.0291 with FIRE on the leapfrog)
  // (capacity_check: 1.0294 at 1e-4, 1.0308 at 1e-5; before the check at rest 1.0215 at 1e-5,
  // its equilibria still moving; the oracle's own secant over this range is 0.4 % below its
  // tangent). The fresh state's own tolerance matters: inflated to 1e-3 only, the same run
  // measures 1.0158 with 0.17 % less fresh water. The 1 % is not met, and
  // docs/transport.md §3 takes the 3 % apart: the fluid gives 8 % more water per wall volume than the wall encloses
  // (its gap to the wall narrows as the pressure rises), and the fluid's pressure follows the
  // wall 3.5 % faster than Young-Laplace on the wall line, which makes the cell stiffer. The
  // bound is the measured error with room for the tolerance's 1 %. It fails for a missing term
  // (without A.8's spring the capacity is 12 times larger) and for a change of either effect by
  // a few percent, a fix included: without the pressure offset (A.10 over the lattice moment,
  // CellParameters::pressure_moment_correction) capacity_check measures 1.0649, the gap's 8 %
  // left. With that option at 192 wall particles the 1 % is met (0.43 %, capacity_check
  // --wall-particles 192 --pressure-moment-correction; about 3 min, so a program, not a test).
  CHECK(c_sim / c_oracle == turgor::test::approx(1.0).epsilon(0.05));
  // (3) It tends to the equilibrium with the air: after 8 oracle tau (7.8 of its own, where
  // the exponential leaves 0.04 %) psi is within 1 % of psi_air.
  CHECK(std::abs(last.psi - psi_air) <= 0.01 * std::abs(psi_air));
  // Conservation: the water lost is the evaporation integral.
  CHECK(std::abs((w0 - last.w) - run.state().evaporated) <= 1e-9 * (w0 - last.w));
}
