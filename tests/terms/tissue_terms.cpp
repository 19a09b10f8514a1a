// The tissue terms A.21 (pectin spring and dashpot) and A.22 (cell contact) against their
// formulas written out here, and momentum conservation of a small tissue.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "turgor/materials/apple.hpp"
#include "turgor/terms/cell_contact.hpp"
#include "turgor/terms/pectin.hpp"
#include "turgor/tissue/tissue.hpp"

TEST_CASE("A.21: the pectin tension is k (L - g s), g the initial gap and s the two cells' mean scale") {
  const std::vector<turgor::PectinBond> bonds{{0, 3, 1, 5, 2.0e-6}};
  const std::vector<double> scale{0.8, 0.6};
  const std::vector<double> wall_mass{1e-12, 3e-12};
  const turgor::TissueTermContext ctx{bonds, scale, wall_mass, 50.0, 0.5, 1e-9, 2.0e-6};
  const auto spring = turgor::PectinSpring::make(ctx);
  const double rest = 2.0e-6 * 0.7;
  CHECK(spring.rest_length(0) == doctest::Approx(rest).epsilon(1e-15));
  CHECK(spring.tension(rest, 0) == doctest::Approx(0.0).epsilon(1e-20));
  CHECK(spring.tension(rest + 1e-7, 0) == doctest::Approx(50.0 * 1e-7).epsilon(1e-9));
  CHECK(spring.tension(rest - 1e-7, 0) == doctest::Approx(-50.0 * 1e-7).epsilon(1e-9));  // pushes apart
  // Dashpot: -gamma v, gamma = ratio 2 sqrt(k min(m_a, m_b)).
  const auto dashpot = turgor::PectinDashpot::make(ctx);
  const turgor::Vec2 v(0.3, -0.2);
  const double gamma = 0.5 * 2.0 * std::sqrt(50.0 * 1e-12);
  CHECK((dashpot.force(v, 0) + gamma * v).norm() < 1e-12 * gamma * v.norm());
}

TEST_CASE("A.22: the contact factor is the LJ 8-4 law with r0 = g times the mean scale") {
  const std::vector<turgor::PectinBond> bonds;
  const std::vector<double> scale{1.0, 0.5};
  const std::vector<double> wall_mass{1.0, 1.0};
  const double f0 = 2e-9, g = 2e-6;
  const turgor::TissueTermContext ctx{bonds, scale, wall_mass, 0.0, 0.0, f0, g};
  const auto contact = turgor::CellContactRepulsion::make(ctx);
  const double r0 = contact.contact_length(0, 1);
  CHECK(r0 == doctest::Approx(0.75 * g).epsilon(1e-15));
  for (const double frac : {0.5, 0.8, 0.95}) {
    const double r = frac * r0;
    const double expected = f0 * (std::pow(r0 / r, 8) - std::pow(r0 / r, 4)) / (r * r);
    CHECK(contact.factor(r * r, r0) == doctest::Approx(expected).epsilon(1e-12));
    CHECK(contact.factor(r * r, r0) > 0.0);
  }
  CHECK(contact.factor(1.01 * r0 * 1.01 * r0, r0) == 0.0);
  CHECK(contact.factor(0.0, r0) == 0.0);
}

TEST_CASE("a 3-cell tissue with every term on conserves linear momentum (L_p = 0)") {
  turgor::CellParameters p = turgor::materials::apple(24);
  p.permeability = 0.0;  // osmosis adds mass at rest in the lab frame
  const turgor::TissueParameters tp{};
  const turgor::TissueLayout layout = turgor::layout_from_positions(
      {{0, 0}, {0, 1}, {1, 0}}, turgor::lattice_pitch(p.hexagon_perimeter, tp.pectin_thickness));
  turgor::Tissue t(p, layout, tp);
  turgor::TissueParameters no_contact = tp;
  no_contact.contact_strength_ratio = 0.0;
  turgor::Tissue t_off(p, layout, no_contact);
  // Squeeze the cells together so that A.22 acts too (checked against a tissue without it)...
  const turgor::Vec2 c0 = layout.centres[0];
  for (std::size_t c = 0; c < t.size(); ++c) {
    const turgor::Vec2 shift = 0.002 * (c0 - layout.centres[c]);
    t.cell(c).translate(shift);
    t_off.cell(c).translate(shift);
  }
  t.compute_rates();
  t_off.compute_rates();
  bool contact_acts = false;
  for (std::size_t c = 0; c < t.size(); ++c)
    for (std::size_t k = 0; k < t.cell(c).wall().size(); ++k)
      contact_acts = contact_acts || t.cell(c).wall().acceleration[k] != t_off.cell(c).wall().acceleration[k];
  REQUIRE(contact_acts);
  // ... and stir every particle.
  std::mt19937 rng(20261217);
  std::normal_distribution<double> n(0.0, 0.02);
  for (std::size_t c = 0; c < t.size(); ++c) {
    for (auto& v : t.cell(c).fluid().velocity) v = turgor::Vec2(n(rng), n(rng));
    for (auto& v : t.cell(c).wall().velocity) v = turgor::Vec2(n(rng), n(rng));
  }
  t.compute_rates();
  const auto momentum = [&] {
    turgor::Vec2 m = turgor::Vec2::Zero();
    for (const auto& c : t.cells()) m += c.momentum();
    return m;
  };
  double scale = 0.0;
  for (const auto& c : t.cells())
    scale += (c.total_fluid_mass() + c.wall().mass * static_cast<double>(c.wall().size())) * 0.02;
  const turgor::Vec2 m0 = momentum();
  const double dt = t.time_step_limits().stable();
  for (int i = 0; i < 400; ++i) t.step(dt);
  MESSAGE("momentum drift " << (momentum() - m0).norm() / scale << " of the momentum scale");
  CHECK((momentum() - m0).norm() < 1e-12 * scale);
}
