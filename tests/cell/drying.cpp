#include "turgor/cell/drying.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <cmath>

#include "turgor/cell/cell.hpp"
#include "turgor/materials/apple.hpp"

static_assert(turgor::DryingMethod<turgor::OsmoticDrying>);
static_assert(turgor::DryingMethod<turgor::FixedMassDrying>);
static_assert(turgor::DryingMethod<turgor::WaterContentDrying>);
struct NotAMethod {};
static_assert(!turgor::DryingMethod<NotAMethod>);

TEST_CASE("fluid mass rules: plain X/X0 and solute-aware (X/X0 X0 + 1)/(X0 + 1)") {
  const turgor::FluidMassRule plain{};
  CHECK(plain.ratio(0.3) == turgor::test::approx(0.3));
  const turgor::FluidMassRule solute{turgor::FluidMassRule::Kind::solute_aware, 5.7};
  CHECK(solute.ratio(0.3) == turgor::test::approx((0.3 * 5.7 + 1.0) / 6.7));
  CHECK(solute.ratio(0.3) == turgor::test::approx(0.40).epsilon(0.02));  // docs/model.md §5.1
  CHECK(solute.ratio(1.0) == turgor::test::approx(1.0));
  CHECK_THROWS_AS((void)plain.ratio(0.0), turgor::ParameterError);
  CHECK_THROWS_AS((void)plain.ratio(1.2), turgor::ParameterError);
}

TEST_CASE("ideal-shrinkage rule: the contents lose the water's volume; water_ratio inverts every rule") {
  // apple, X0 = 5.25 kg/kg, rho_s = 1590 kg/m^3: at X/X0 = 0.3 the contents hold
  // 0.3 * 5.25 kg water per kg solids: (1.575/1000 + 1/1590) / (5.25/1000 + 1/1590) m^3 per m^3.
  const turgor::FluidMassRule ideal{turgor::FluidMassRule::Kind::ideal_shrinkage, 5.25, 1590.0};
  CHECK(ideal.ratio(0.3) == turgor::test::approx((1.575e-3 + 1.0 / 1590.0) / (5.25e-3 + 1.0 / 1590.0)));
  CHECK(ideal.ratio(0.3) == turgor::test::approx(0.375).epsilon(0.003));
  CHECK(ideal.ratio(1.0) == turgor::test::approx(1.0));
  // X -> 0 leaves the solids' volume: 1/rho_s over the fresh volume per kg solids
  CHECK(ideal.ratio(1e-12) == turgor::test::approx((1.0 / 1590.0) / (5.25e-3 + 1.0 / 1590.0)).epsilon(1e-9));
  for (const auto kind : {turgor::FluidMassRule::Kind::plain, turgor::FluidMassRule::Kind::solute_aware,
                          turgor::FluidMassRule::Kind::ideal_shrinkage}) {
    const turgor::FluidMassRule rule{kind, 5.25, 1590.0};
    for (double x : {0.05, 0.3, 0.62, 1.0}) CHECK(rule.water_ratio(rule.ratio(x)) == turgor::test::approx(x).epsilon(1e-12));
  }
  CHECK(ideal.water_ratio(0.05) == 0.0);  // less than the solids' volume: no water left
  const turgor::FluidMassRule bad{turgor::FluidMassRule::Kind::ideal_shrinkage, 5.25, -1.0};
  CHECK_THROWS_AS((void)bad.ratio(0.5), turgor::ParameterError);
}

TEST_CASE("water-content reading: the rule's mass, P_T(x) = P_T0 x^n, Pi = -P_T(x), the valve, fresh attraction") {
  const turgor::WaterContentDrying w{};
  const auto d = w.dried_state(0.3, 2e5, 4e-6, 1.0, 2.0);
  CHECK(*d.fluid_mass_ratio == turgor::test::approx(w.mass_rule.ratio(0.3)));
  CHECK(d.state.turgor == turgor::test::approx(6e4));
  CHECK(d.state.osmotic_potential == turgor::test::approx(-6e4));
  CHECK(d.state.permeability == 4e-6);
  CHECK(d.state.outflow_only);
  CHECK(d.state.attraction_strength_ratio == 1.0);
  CHECK(d.state.attraction_cutoff_ratio == 2.0);
  CHECK_FALSE(turgor::OsmoticDrying{}.dried_state(0.3, 2e5, 4e-6, 1.0, 2.0).state.outflow_only);
}

TEST_CASE("osmotic and fixed-mass readings impose what they say") {
  const turgor::OsmoticDrying osmotic{};
  const auto d = osmotic.dried_state(0.6, 2e5, 4e-6, 1.0, 2.0);
  CHECK(d.state.turgor == turgor::test::approx(1.2e5));
  CHECK(d.state.osmotic_potential == turgor::test::approx(-1.2e5));
  CHECK(d.state.permeability == 4e-6);
  CHECK_FALSE(d.fluid_mass_ratio.has_value());  // starts from the previous equilibrium
  turgor::OsmoticDrying from_moisture{};
  from_moisture.start_from_moisture_mass = true;
  CHECK(*from_moisture.dried_state(0.6, 2e5, 4e-6, 1, 2).fluid_mass_ratio == turgor::test::approx(0.6));
  const turgor::OsmoticDrying squared{2.0, {}};
  CHECK(squared.dried_state(0.5, 2e5, 4e-6, 1, 2).state.turgor == turgor::test::approx(5e4));
  const auto f = turgor::FixedMassDrying{}.dried_state(0.3, 2e5, 4e-6, 1.0, 2.0);
  CHECK(f.state.turgor == 0.0);
  CHECK(f.state.permeability == 0.0);
  CHECK(f.state.attraction_strength_ratio == 10.0);
  CHECK(*f.fluid_mass_ratio == turgor::test::approx(0.3));
}

TEST_CASE("prepare_dried_state sets fluid and wall mass, keeps density, needs the fresh state") {
  turgor::Cell cell(turgor::materials::apple(48));
  CHECK_THROWS_AS(turgor::prepare_dried_state(cell, 0.6, turgor::OsmoticDrying{}), turgor::Error);
  cell.set_fresh_reference();
  const double m0 = cell.total_fluid_mass();
  const double mw0 = cell.wall().mass;
  const double a0 = cell.polygon_area();
  turgor::prepare_dried_state(cell, 0.6, turgor::FixedMassDrying{});
  CHECK(cell.total_fluid_mass() == turgor::test::approx(0.6 * m0));
  CHECK(cell.wall().mass == turgor::test::approx(0.6 * mw0));
  CHECK(cell.polygon_area() == turgor::test::approx(0.6 * a0));  // affine rescale by sqrt(0.6)
  CHECK(cell.density_error() < 1e-12);
  CHECK(cell.damping() == turgor::test::approx(std::sqrt(0.6) * cell.numerics().damping));
  CHECK(cell.state().x_over_x0 == 0.6);
  CHECK_THROWS_AS(turgor::prepare_dried_state(cell, 0.0, turgor::OsmoticDrying{}), turgor::ParameterError);
  CHECK_THROWS_AS(turgor::prepare_dried_state(cell, 1.5, turgor::OsmoticDrying{}), turgor::ParameterError);
}

TEST_CASE("A.12 and docs/model.md §5.6/5.8: h and the LJ lengths follow the cell's own D over the hexagon's D0") {
  turgor::Cell cell(turgor::materials::apple(48));
  CHECK(cell.length_scale() == turgor::test::approx(1.0));
  CHECK(cell.smoothing_length() == turgor::test::approx(cell.numerics().smoothing_length));
  cell.set_fresh_reference();
  turgor::prepare_dried_state(cell, 0.5, turgor::FixedMassDrying{});
  // fluid mass halved, all positions scaled by sqrt(0.5) about the centroid: D/D0 = sqrt(0.5)
  CHECK(cell.length_scale() == turgor::test::approx(std::sqrt(0.5)).epsilon(1e-9));
  CHECK(cell.smoothing_length() == turgor::test::approx(std::sqrt(0.5) * cell.numerics().smoothing_length).epsilon(1e-9));
}
