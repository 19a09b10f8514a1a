// Tissue steps and relaxations give bitwise the same state for 1 and 2 threads, and the
// tissue's parallel contact pass is the serial one.
#include <doctest/doctest.h>

#include <cmath>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "turgor/cell/relaxation.hpp"
#include "turgor/materials/apple.hpp"
#include "turgor/terms/cell_contact.hpp"
#include "turgor/tissue/tissue.hpp"

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace {
turgor::Tissue stepped(int threads) {
#if defined(_OPENMP)
  omp_set_num_threads(threads);
#else
  (void)threads;
#endif
  const turgor::CellParameters p = turgor::materials::apple(24);
  const turgor::TissueParameters tp{};
  turgor::Tissue t(p, turgor::block_layout(2, 2, turgor::lattice_pitch(p.hexagon_perimeter, tp.pectin_thickness)), tp);
  const double dt = t.time_step_limits().stable();
  for (int i = 0; i < 300; ++i) t.step(dt);
  return t;
}
}  // namespace

// On two threads the tissue finds its cell contacts row by row beside the cells' own rates
// and applies them afterwards; on one it takes the serial contact pass. The 2 x 2 tissue has
// contacts from about step 150 (20 at step 300), so this compares the two passes too.
TEST_CASE("a tissue step is bitwise identical for 1 and 2 threads") {
#if !defined(_OPENMP)
  MESSAGE("built without OpenMP: both runs are serial");
#endif
  const turgor::Tissue a = stepped(1), b = stepped(2);
  for (std::size_t c = 0; c < a.size(); ++c) {
    const auto& fa = a.cell(c).fluid();
    const auto& fb = b.cell(c).fluid();
    for (std::size_t i = 0; i < fa.size(); ++i) {
      REQUIRE(fa.position[i] == fb.position[i]);
      REQUIRE(fa.density[i] == fb.density[i]);
    }
    for (std::size_t k = 0; k < a.cell(c).wall().size(); ++k)
      REQUIRE(a.cell(c).wall().position[k] == b.cell(c).wall().position[k]);
  }
}

TEST_CASE("the cell-contact rows evaluated in any order and applied in row order are the serial pass, bit for bit") {
  // BasicTissue::compute_rates evaluates the contact rows concurrently with the cells' own
  // rates (detail::evaluate_contact_row) and applies them after; this is the serial pass it
  // must reproduce. A contact length of 3 g reaches across the gaps, so there are contacts.
  const turgor::Tissue t = stepped(1);
  std::vector<double> scale(t.size(), 1.0), wall_mass(t.size());
  for (std::size_t c = 0; c < t.size(); ++c) wall_mass[c] = t.cell(c).wall().mass;
  const double g = t.tissue_parameters().pectin_thickness;
  const turgor::TissueTermContext ctx{t.bonds(), scale, wall_mass, 0.0, 0.0, 1e-12, 3.0 * g};
  const auto term = turgor::CellContactRepulsion::make(ctx);
  const auto zeroed = [&] {
    std::vector<turgor::Cell> cells = t.cells();
    for (auto& c : cells)
      for (auto& a : c.wall().acceleration) a.setZero();
    return cells;
  };
  std::vector<turgor::Cell> serial = zeroed(), rows = zeroed();
  std::vector<turgor::Vec2> points(t.size() * t.cell(0).wall().size());
  turgor::CellList search_a, search_b;
  turgor::detail::cell_contact_pass(serial, term, 1.0, search_a, points);
  const std::span<const turgor::Vec2> pts = turgor::detail::build_contact_search(rows, term, 1.0, search_b, points);
  std::vector<std::vector<turgor::detail::ContactRecord>> buffers(static_cast<std::size_t>(search_b.rows()));
  for (int row = search_b.rows() - 1; row >= 0; --row)  // back to front: the order of evaluation is free
    turgor::detail::evaluate_contact_row(rows, term, search_b, pts, row, buffers[static_cast<std::size_t>(row)]);
  std::size_t contacts = 0;
  for (const auto& b : buffers) {
    contacts += b.size();
    for (const auto& c : b) turgor::detail::apply_contact(rows, c);
  }
  MESSAGE(contacts << " contacts in " << buffers.size() << " rows");
  CHECK(contacts > 10);
  std::size_t nonzero = 0;
  for (std::size_t c = 0; c < t.size(); ++c)
    for (std::size_t k = 0; k < serial[c].wall().size(); ++k) {
      REQUIRE(serial[c].wall().acceleration[k] == rows[c].wall().acceleration[k]);
      nonzero += serial[c].wall().acceleration[k].squaredNorm() > 0.0 ? 1 : 0;
    }
  CHECK(nonzero > 10);
}

TEST_CASE("a quasi-static relaxation of a tissue is bitwise identical for 1 and 2 threads") {
  // FIRE on top of the tissue step: on two threads the contacts go through the row buffers
  // at every step (and at every check at rest), on one through the serial pass.
  const auto relaxed = [](int threads) {
    turgor::Tissue t = stepped(threads);
    turgor::RelaxationSettings s = turgor::quasi_static_settings();
    s.force_tolerance = 1e-12;  // not reached: a fixed number of FIRE steps
    s.max_steps = 400;
    s.fire.fresh_steps_before_fallback = 0;
    const turgor::RelaxationReport r = turgor::relax(t, s);
    CHECK(r.steps == 400);
    return std::pair{t, r};
  };
  const auto [a, ra] = relaxed(1);
  const auto [b, rb] = relaxed(2);
  CHECK(ra.fire_resets == rb.fire_resets);
  CHECK(ra.residuals.force == rb.residuals.force);
  for (std::size_t c = 0; c < a.size(); ++c) {
    const auto& fa = a.cell(c).fluid();
    const auto& fb = b.cell(c).fluid();
    for (std::size_t i = 0; i < fa.size(); ++i) REQUIRE(fa.position[i] == fb.position[i]);
    for (std::size_t k = 0; k < a.cell(c).wall().size(); ++k)
      REQUIRE(a.cell(c).wall().position[k] == b.cell(c).wall().position[k]);
  }
}

TEST_CASE("a wall that is not finite is reported the same way on 1 and 2 threads") {
  // With a fresh reference the cell's length scale is NaN too; the row path must not let the
  // contact search report it first (a ParameterError for its cutoff), because the programs
  // catch InstabilityError to give up a condition.
  const turgor::Tissue base = stepped(1);
  const auto error_of = [&](int threads, std::size_t cell) {
#if defined(_OPENMP)
    omp_set_num_threads(threads);
#else
    (void)threads;
#endif
    turgor::Tissue t = base;
    t.set_fresh_reference();
    t.cell(cell).wall().position[3] = turgor::Vec2(std::nan(""), 0.0);
    std::string what = "no error";
    try {
      t.compute_rates();
    } catch (const turgor::InstabilityError& e) {
      what = std::string("InstabilityError: ") + e.what();
    } catch (const std::exception& e) {
      what = std::string("other: ") + e.what();
    }
    return what;
  };
  for (const std::size_t cell : {std::size_t{0}, std::size_t{2}}) {
    const std::string one = error_of(1, cell), two = error_of(2, cell);
    CAPTURE(one);
    CHECK(one.rfind("InstabilityError: ", 0) == 0);
    CHECK(two == one);
  }
}
