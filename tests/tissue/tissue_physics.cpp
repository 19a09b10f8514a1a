// A tissue of a few coarse cells: bonds hold, walls do not interpenetrate, and case hardening
// changes what the interior cell does.
#include <doctest/doctest.h>

#include "../support/approx.hpp"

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
