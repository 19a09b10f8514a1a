#pragma once
/// \file
/// The loop layer, part 3: the terms between the cells of a tissue (internal).
///
/// Tissue bonds (A.21): the bond evaluation of wall_loops.hpp on each pectin bond, with
/// d = x_b - x_a, the force on a and its opposite on b, applied as accelerations (and their
/// velocity-dependent share to the cells' velocity_acceleration, where the cells keep it).
/// Cell contact (A.22): one search over every cell's wall particles with cutoff g max(scale) +
/// the longest segment finds each particle within reach of a segment through the pair
/// (particle, segment start); the term's force acts on the particle and its reaction at the
/// segment's nearest point, split over the segment's ends by the lever rule.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "turgor/config.hpp"
#include "turgor/core/types.hpp"
#include "turgor/detail/wall_loops.hpp"
#include "turgor/tissue/layout.hpp"

namespace turgor::detail {

/// Adds the tissue-bond terms' accelerations to the cells' wall particles.
template <class Cell, class BondTerms>
void tissue_bond_pass(std::vector<Cell>& cells, std::span<const PectinBond> bonds, const BondTerms& terms) {
  if constexpr (std::tuple_size_v<BondTerms> > 0) {
    for (std::size_t k = 0; k < bonds.size(); ++k) {
      const PectinBond& b = bonds[k];
      auto& wa = cells[static_cast<std::size_t>(b.cell_a)].wall();
      auto& wb = cells[static_cast<std::size_t>(b.cell_b)].wall();
      const auto pa = static_cast<std::size_t>(b.particle_a), pb = static_cast<std::size_t>(b.particle_b);
      const Vec2 d = wb.position[pb] - wa.position[pa];
      const double len = d.norm();
      if (!(len > 0.0)) continue;
      const Vec2 f = bond_force(terms, k, d, len, wa.velocity[pa] - wb.velocity[pb]);  // on a
      wa.acceleration[pa] += f / wa.mass;
      wb.acceleration[pb] -= f / wb.mass;
      if constexpr (any_term<IsVelocityBondTerm, BondTerms>) {
        // The cells keep the velocity-dependent share apart (BasicCell::set_split_velocity_forces).
        if (!wa.velocity_acceleration.empty() && !wb.velocity_acceleration.empty()) {
          const Vec2 fv = bond_velocity_force(terms, k, wa.velocity[pa] - wb.velocity[pb]);
          wa.velocity_acceleration[pa] += fv / wa.mass;
          wb.velocity_acceleration[pb] -= fv / wb.mass;
        }
      }
    }
  }
}

/// One contact the cell-contact pass found: particle p of cell cp against segment (s, s+1) of
/// cell cs, its force on the particle and the segment parameter t of the nearest point.
struct ContactRecord {
  std::size_t cp, p, cs, s;
  Vec2 force;
  double t;
};

/// One grid row's contacts, on a cache line of its own: rows filled by different threads
/// side by side would otherwise share the lines of their vectors' headers (measured: the rows
/// of a 100-cell tissue then took as long on two threads as on one).
struct alignas(64) ContactRow {
  std::vector<ContactRecord> records;
};

/// The contact pass's search: every cell's wall particles copied into `points` and `search`
/// built over them with cutoff g max(scale) + the longest segment; returns the points searched.
template <class Cell, class ContactTerm, class Search>
std::span<const Vec2> build_contact_search(const std::vector<Cell>& cells, const ContactTerm& term, double max_scale,
                                           Search& search, std::vector<Vec2>& points) {
  const std::size_t nc = cells.size();
  const std::size_t nw = cells.front().wall().size();
  double longest = 0.0;
  for (std::size_t i = 0; i < nc; ++i) {
    const auto& w = cells[i].wall();
    std::copy(w.position.begin(), w.position.end(), points.begin() + static_cast<std::ptrdiff_t>(i * nw));
    for (std::size_t k = 0; k < nw; ++k)
      longest = std::max(longest, (w.position[(k + 1) % nw] - w.position[k]).squaredNorm());
  }
  const std::span<const Vec2> pts(points.data(), nc * nw);
  search.build(pts, term.thickness * max_scale + std::sqrt(longest));
  return pts;
}

/// The contacts of the pair (i, j) of searched points, emit(record) for each, in the order
/// the pass applies them: particle i against j's segment, then j against i's. Reads positions
/// only.
template <class Cell, class ContactTerm, class Emit>
TURGOR_ALWAYS_INLINE inline void contacts_of_pair(const std::vector<Cell>& cells, const ContactTerm& term, int i, int j,
                                                  Emit&& emit) {
  const std::size_t nw = cells.front().wall().size();
  const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
  const std::size_t ci = ui / nw, cj = uj / nw;
  if (ci == cj) return;  // same cell: its own non-bonded repulsion handles it
  // Particle p of cell cp against segment (s, s+1) of cell cs.
  const auto contact = [&](std::size_t cp, std::size_t p, std::size_t cs, std::size_t s) TURGOR_ALWAYS_INLINE {
    const Vec2& x = cells[cp].wall().position[p];
    const auto& b = cells[cs].wall();
    const Vec2& s0 = b.position[s];
    const Vec2& s1 = b.position[(s + 1) % nw];
    const Vec2 e = s1 - s0;
    const double t = std::clamp((x - s0).dot(e) / e.squaredNorm(), 0.0, 1.0);
    if (t <= 0.0) return;  // nearest point is the segment start: the previous segment's end
    const Vec2 d = x - (s0 + t * e);
    const double r0 = term.contact_length(cp, cs);
    const double r2 = d.squaredNorm();
    if (r2 >= r0 * r0 || r2 <= 0.0) return;
    // The force on the particle; the reaction acts at the nearest point.
    emit(ContactRecord{cp, p, cs, s, term.factor(r2, r0) * d, t});
  };
  contact(ci, ui % nw, cj, uj % nw);
  contact(cj, uj % nw, ci, ui % nw);
}

/// A contact's accelerations: the force on the particle, its reaction on the segment's ends
/// by the lever rule.
template <class Cell>
TURGOR_ALWAYS_INLINE inline void apply_contact(std::vector<Cell>& cells, const ContactRecord& c) {
  auto& a = cells[c.cp].wall();
  auto& b = cells[c.cs].wall();
  const std::size_t nw = b.size();
  a.acceleration[c.p] += c.force / a.mass;
  b.acceleration[c.s] -= ((1.0 - c.t) / b.mass) * c.force;
  b.acceleration[(c.s + 1) % nw] -= (c.t / b.mass) * c.force;
}

/// The contacts found from grid row `row` of a CellList (for_each_pair_in_rows), into `out` (cleared first).
/// Rows may be evaluated concurrently; applying the rows' records in row order is exactly the
/// serial pass.
template <class Cell, class ContactTerm, class Search>
void evaluate_contact_row(const std::vector<Cell>& cells, const ContactTerm& term, const Search& search,
                          std::span<const Vec2> pts, int row, std::vector<ContactRecord>& out) {
  out.clear();
  search.for_each_pair_in_rows(pts, row, row + 1, [&](int i, int j, const Vec2&, double) {
    contacts_of_pair(cells, term, i, j, [&](const ContactRecord& c) { out.push_back(c); });
  });
}

/// Adds the cell-contact term's accelerations (one term: CellContactRepulsion's interface),
/// serially. `points` is scratch for every cell's wall positions; `search` a NeighborSearch.
/// (BasicTissue evaluates the rows of a CellList in parallel with its cells' own rates and
/// applies them in this pass's order: evaluate_contact_row.)
template <class Cell, class ContactTerm, class Search>
void cell_contact_pass(std::vector<Cell>& cells, const ContactTerm& term, double max_scale, Search& search,
                       std::vector<Vec2>& points) {
  const std::span<const Vec2> pts = build_contact_search(cells, term, max_scale, search, points);
  search.for_each_pair(pts, [&](int i, int j, const Vec2&, double) {
    contacts_of_pair(cells, term, i, j, [&](const ContactRecord& c) { apply_contact(cells, c); });
  });
}

}  // namespace turgor::detail
