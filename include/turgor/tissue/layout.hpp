#pragma once
/// \file
/// Geometry and topology of a tissue of pointy-top hexagonal cells (paper §2.1, Fig. 4, and
/// appendix §8.3): where each cell sits, which cells share an edge, how deep each cell lies below
/// the tissue boundary, where its wall particles start, and which wall particles of neighbouring
/// cells are joined by a pectin bond (A.21). No physics and no cell type live here.
///
/// Lattice convention ("odd rows shifted right"). A cell is named by an integer lattice
/// position (row r, column c). With pitch p [m] the centre-to-centre distance of two cells that
/// share an edge, the centre of (r, c) is
///
///     x = p (c + (r mod 2) / 2),    y = p (sqrt(3) / 2) r,
///
/// so rows are horizontal, row r + 1 lies p sqrt(3)/2 above row r, and every odd row (r mod 2 =
/// 1, negative rows included: -1 is odd) is shifted right by p/2 relative to the even rows. In
/// this convention the paper's 23-cell tissue is rows 0..4 with columns 0..4, 0..3, 0..4, 0..3,
/// 0..4: each row of 4 sits in the gaps of the rows of 5 beneath and above it.
///
/// Edge numbering. `hexagon_wall` (cell/setup.hpp) starts at the top vertex and runs
/// counter-clockwise through the vertices V_k at angles 90 + 60 k degrees. Edge k joins V_k to
/// V_{k+1}; its outward normal points at 120 + 60 k degrees: 0 upper-left, 1 left, 2 lower-left,
/// 3 lower-right, 4 right, 5 upper-right. The neighbour across edge k of a cell lies at distance p
/// along that normal, and its own facing edge is (k + 3) mod 6. With n_w = 6 m wall particles,
/// edge k carries the m + 1 particles k m, k m + 1, ..., k m + m (indices mod n_w; both end
/// particles are hexagon vertices shared with the adjacent edges).
///
/// Cell ids. A layout is stored with its positions sorted by (row, column): cell id i is the
/// index into every vector of `TissueLayout`, counted from the lowest row upwards and, within a
/// row, from left to right. The order depends only on the set of positions, never on the order
/// in which they were given, so ids are the same in every run.
///
/// Pitch. For walls of perimeter P (side s = P/6, apothem a = s sqrt(3)/2 = P/(4 sqrt(3))) and a
/// pectin layer of thickness g, pass p = 2 a + g = P/(2 sqrt(3)) + g (`lattice_pitch`): then two
/// facing edges of neighbouring cells are parallel and exactly g apart.
#include <algorithm>
#include <array>
#include <cmath>
#include <compare>
#include <cstddef>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "turgor/cell/setup.hpp"
#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"

namespace turgor {

/// Integer position of a cell in the offset-row hexagonal lattice (see the file comment).
/// Ordered by row, then column: the order of cell ids.
struct LatticePosition {
  int row = 0;     ///< r: row index, row r + 1 lies above row r
  int column = 0;  ///< c: column index within the row, increasing to the right

  friend constexpr auto operator<=>(const LatticePosition&, const LatticePosition&) = default;
};

/// Positions, neighbours and layers of the cells of a tissue. Every vector is indexed by cell id.
struct TissueLayout {
  double pitch = 0.0;                       ///< p [m], centre distance of edge-sharing cells
  std::vector<LatticePosition> positions;   ///< lattice position of each cell, sorted
  std::vector<Vec2> centres;                ///< hexagon centre of each cell [m]
  std::vector<std::vector<int>> neighbours; ///< ids of the edge-sharing cells, ascending
  std::vector<int> layer;                   ///< cell hops to the tissue boundary (boundary = 0)

  /// Number of cells.
  [[nodiscard]] int cell_count() const noexcept { return static_cast<int>(positions.size()); }
};

/// Pectin-layer bond (A.21): a linear spring between wall particle `particle_a` of cell `cell_a`
/// and wall particle `particle_b` of cell `cell_b` (cell_a < cell_b, the two cells share an
/// edge), with rest length equal to the initial distance of the two particles [m].
struct PectinBond {
  int cell_a = 0;
  int particle_a = 0;
  int cell_b = 0;
  int particle_b = 0;
  double rest_length = 0.0;  ///< initial particle distance [m]; equals g up to rounding
};

namespace detail {

/// r mod 2 in {0, 1}, also for negative r.
[[nodiscard]] constexpr int row_parity(int row) noexcept { return row & 1; }

/// Lattice offset (delta row, delta column) of the neighbour across edge k, for an even row
/// ([0]) and an odd row ([1]). Edge order: 0 upper-left, 1 left, 2 lower-left, 3 lower-right,
/// 4 right, 5 upper-right.
inline constexpr std::array<std::array<std::array<int, 2>, 6>, 2> neighbour_offsets{{
    {{{1, -1}, {0, -1}, {-1, -1}, {-1, 0}, {0, 1}, {1, 0}}},  // even row
    {{{1, 0}, {0, -1}, {-1, 0}, {-1, 1}, {0, 1}, {1, 1}}},    // odd row
}};

inline void require_wall_particles(int n_w) {
  if (n_w < 6 || n_w % 6 != 0) {
    throw ParameterError("wall_particles", n_w,
                         "positive multiples of 6 (6, 12, 18, ...), so that a particle sits on "
                         "every hexagon vertex");
  }
}

inline void require_cell_id(const TissueLayout& layout, std::string_view name, int id) {
  if (id < 0 || id >= layout.cell_count()) {
    std::ostringstream range;
    range << "[0, " << layout.cell_count() - 1 << "] (cell ids of this layout)";
    throw ParameterError(name, id, range.str());
  }
}

/// Perimeter P must be positive and small enough that neighbouring hexagons (apothem
/// P/(4 sqrt 3)) do not overlap at this pitch: P < 2 sqrt(3) p.
inline void require_perimeter_fits(double perimeter, double pitch) {
  require_positive("perimeter [m]", perimeter);
  const double limit = 2.0 * std::sqrt(3.0) * pitch;
  if (!(perimeter < limit)) {
    std::ostringstream range;
    range.precision(10);
    range << "(0, 2 sqrt(3) pitch) = (0, " << limit << ") m, so neighbouring walls do not overlap";
    throw ParameterError("perimeter [m]", perimeter, range.str());
  }
}

/// Builds a layout from positions already checked to be non-empty, sorted and unique.
[[nodiscard]] inline TissueLayout build_layout(std::vector<LatticePosition> sorted, double pitch);

}  // namespace detail

/// Pitch p = 2 a + g [m] for hexagons of perimeter P [m] (apothem a = P/(4 sqrt 3)) with a
/// pectin gap g [m] between facing walls.
[[nodiscard]] inline double lattice_pitch(double perimeter, double pectin_thickness) {
  detail::require_positive("perimeter [m]", perimeter);
  detail::require_positive("pectin thickness g [m]", pectin_thickness);
  return perimeter / (2.0 * std::sqrt(3.0)) + pectin_thickness;
}

/// Centre [m] of the cell at lattice position `position` for pitch p [m].
[[nodiscard]] inline Vec2 lattice_centre(const LatticePosition& position, double pitch) noexcept {
  return Vec2(pitch * (position.column + 0.5 * detail::row_parity(position.row)),
              pitch * (0.5 * std::sqrt(3.0)) * position.row);
}

/// Lattice position of the neighbour across edge k (0..5, see the file comment) of `position`.
[[nodiscard]] inline LatticePosition lattice_neighbour(const LatticePosition& position, int edge) {
  if (edge < 0 || edge > 5) throw ParameterError("edge", edge, "[0, 5]");
  const auto& offset = detail::neighbour_offsets[static_cast<std::size_t>(
      detail::row_parity(position.row))][static_cast<std::size_t>(edge)];
  return {position.row + offset[0], position.column + offset[1]};
}

/// Layout of an arbitrary set of cells. Refused (`ParameterError`): an empty set, a position
/// given twice, and a set that is not edge-connected (a tissue is one piece held together by its
/// pectin layer; separate pieces are separate tissues). Ids follow the sorted order.
[[nodiscard]] inline TissueLayout layout_from_positions(std::vector<LatticePosition> positions,
                                                        double pitch) {
  detail::require_positive("pitch [m]", pitch);
  if (positions.empty()) throw ParameterError("positions (cell count)", 0.0, "[1, inf)");
  std::sort(positions.begin(), positions.end());
  const auto dup = std::adjacent_find(positions.begin(), positions.end());
  if (dup != positions.end()) {
    std::ostringstream name;
    name << "positions (duplicate lattice position row " << dup->row << ", column " << dup->column
         << ", times given)";
    const auto times = std::count(positions.begin(), positions.end(), *dup);
    throw ParameterError(name.str(), static_cast<double>(times), "[1, 1]: each position once");
  }
  return detail::build_layout(std::move(positions), pitch);
}

/// A rows x columns block: rows 0..rows-1, each with columns 0..columns-1. Every row has the same
/// length; odd rows are shifted right by p/2 (the file's convention), so the block is a roughly
/// rectangular patch with a staggered left and right side.
[[nodiscard]] inline TissueLayout block_layout(int rows, int columns, double pitch) {
  if (rows < 1) throw ParameterError("rows", rows, "[1, inf)");
  if (columns < 1) throw ParameterError("columns", columns, "[1, inf)");
  detail::require_positive("pitch [m]", pitch);
  std::vector<LatticePosition> positions;
  positions.reserve(static_cast<std::size_t>(rows) * static_cast<std::size_t>(columns));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) positions.push_back({r, c});
  }
  return detail::build_layout(std::move(positions), pitch);
}

/// The paper's 23-cell "square" tissue: five rows of 5, 4, 5, 4, 5 cells (rows 0, 2, 4: columns
/// 0..4; rows 1, 3: columns 0..3, sitting in the gaps). Layers: 16 boundary cells (0), 6 cells in
/// layer 1 and the centre cell, id 11 at (row 2, column 2), in layer 2.
[[nodiscard]] inline TissueLayout paper_tissue_layout(double pitch) {
  detail::require_positive("pitch [m]", pitch);
  std::vector<LatticePosition> positions;
  positions.reserve(23);
  for (int r = 0; r < 5; ++r) {
    const int length = (r % 2 == 0) ? 5 : 4;
    for (int c = 0; c < length; ++c) positions.push_back({r, c});
  }
  return detail::build_layout(std::move(positions), pitch);
}

/// Number of shared edges (unordered pairs of edge-sharing cells) of the layout.
[[nodiscard]] inline int shared_edge_count(const TissueLayout& layout) noexcept {
  std::size_t twice = 0;
  for (const auto& list : layout.neighbours) twice += list.size();
  return static_cast<int>(twice / 2);
}

/// Edge index k (0..5) of cell `cell_a`'s hexagon that faces its neighbour `cell_b`; the facing
/// edge of `cell_b` is (k + 3) mod 6. Throws `ParameterError` if the two do not share an edge.
[[nodiscard]] inline int facing_edge(const TissueLayout& layout, int cell_a, int cell_b) {
  detail::require_cell_id(layout, "cell_a", cell_a);
  detail::require_cell_id(layout, "cell_b", cell_b);
  const LatticePosition& a = layout.positions[static_cast<std::size_t>(cell_a)];
  const LatticePosition& b = layout.positions[static_cast<std::size_t>(cell_b)];
  for (int k = 0; k < 6; ++k) {
    if (lattice_neighbour(a, k) == b) return k;
  }
  throw ParameterError("cell_b (not an edge-sharing neighbour of cell_a)", cell_b,
                       "the neighbours of cell_a");
}

/// Initial wall particle positions [m] of cell `cell_id`: `hexagon_wall(centre, perimeter, n_w)`,
/// n_w particles equally spaced by arc length, counter-clockwise from the top vertex. n_w must
/// be a positive multiple of 6 so that a particle sits on every vertex ("wall_particles"); the
/// perimeter P [m] must satisfy 0 < P < 2 sqrt(3) p so neighbouring walls do not overlap.
[[nodiscard]] inline std::vector<Vec2> wall_positions(const TissueLayout& layout, int cell_id,
                                                      double perimeter, int n_w) {
  detail::require_cell_id(layout, "cell_id", cell_id);
  detail::require_wall_particles(n_w);
  detail::require_perimeter_fits(perimeter, layout.pitch);
  return hexagon_wall(layout.centres[static_cast<std::size_t>(cell_id)], perimeter, n_w);
}

/// Number of pectin bonds `pectin_bonds` makes: E (n_w/6 + 1) for E shared edges, one bond per
/// particle of a shared edge, both corner particles included.
[[nodiscard]] inline int pectin_bond_count(int shared_edges, int n_w) {
  if (shared_edges < 0) throw ParameterError("shared_edges", shared_edges, "[0, inf)");
  detail::require_wall_particles(n_w);
  return shared_edges * (n_w / 6 + 1);
}

/// Pectin-layer bonds of the fresh tissue (A.21): springs between the initially adjacent wall
/// particles of every two edge-sharing cells.
///
/// Pairing rule. For neighbours A < B, with A's edge k facing B's edge k + 3 (mod 6) and
/// m = n_w/6, the particle k m + j of A (j = 0..m, index mod n_w) is bonded to the particle
/// (k + 4) m - j (mod n_w) of B: its mirror image across the mid-line of the gap. This pairs the
/// facing edges particle by particle, corners included: A's vertex V_k faces B's vertex V_{k+4}
/// and A's V_{k+1} faces B's V_{k+3}. Because both cells start at their top vertex and space
/// their particles equally by arc length on congruent, parallel edges, the mirror image of a
/// particle of A is exactly a particle of B, so every bonded pair is exactly g = p - 2 a apart
/// (to rounding), interior and corner particles alike, and every other pair of particles of two
/// different cells is at least sqrt(g^2 + (P/n_w)^2) apart. At a triple junction the three
/// corner particles form an equilateral triangle of side g and get three bonds, one per cell
/// pair, so each of them has two bonds; a corner on the tissue boundary shared by only two cells
/// has one. Each unordered pair of neighbours shares exactly one edge, so no pair of particles
/// appears twice; the count is E (n_w/6 + 1) (`pectin_bond_count`).
///
/// Rest length: the initial distance of the pair (the paper's "initial gap"), which equals g to
/// rounding, so the fresh tissue is not pre-stressed.
///
/// Order: by cell_a, then cell_b, then j, so the list is the same in every run.
///
/// Parameters: perimeter P [m] and n_w as in `wall_positions`; pectin thickness g [m] with
/// 0 < g < P/12 (thinner than half a hexagon side: a thin layer between cells, and a bound that
/// does not depend on n_w, so refining the wall never invalidates a physical g; the pairing
/// itself is well defined for any g > 0, the mirror partner being the nearest particle of the
/// other cell), and g = p - 2 a, the gap the layout's pitch leaves between facing walls
/// (relative tolerance 1e-6; build the layout with `lattice_pitch(P, g)`).
[[nodiscard]] inline std::vector<PectinBond> pectin_bonds(const TissueLayout& layout,
                                                          double perimeter, int n_w,
                                                          double pectin_thickness) {
  detail::require_wall_particles(n_w);
  detail::require_perimeter_fits(perimeter, layout.pitch);
  const double g = pectin_thickness;
  const double limit = perimeter / 12.0;  // half a hexagon side
  if (!(g > 0.0 && g < limit)) {
    std::ostringstream range;
    range.precision(10);
    range << "(0, perimeter / 12) = (0, " << limit << ") m, a gap thinner than half a hexagon side";
    throw ParameterError("pectin thickness g [m]", g, range.str());
  }
  const double gap = layout.pitch - perimeter / (2.0 * std::sqrt(3.0));
  if (!(std::abs(gap - g) <= 1e-6 * g)) {
    std::ostringstream range;
    range.precision(12);
    range << "the gap the layout leaves, pitch - perimeter/(2 sqrt 3) = " << gap
          << " m (relative tolerance 1e-6); build the layout with lattice_pitch(perimeter, g)";
    throw ParameterError("pectin thickness g [m]", g, range.str());
  }

  const int m = n_w / 6;
  std::vector<std::vector<Vec2>> walls;
  walls.reserve(layout.centres.size());
  for (const Vec2& centre : layout.centres) walls.push_back(hexagon_wall(centre, perimeter, n_w));

  std::vector<PectinBond> bonds;
  bonds.reserve(static_cast<std::size_t>(pectin_bond_count(shared_edge_count(layout), n_w)));
  for (int a = 0; a < layout.cell_count(); ++a) {
    for (int b : layout.neighbours[static_cast<std::size_t>(a)]) {
      if (b <= a) continue;
      const int k = facing_edge(layout, a, b);
      for (int j = 0; j <= m; ++j) {
        const int pa = (k * m + j) % n_w;
        const int pb = ((k + 4) * m - j) % n_w;
        const double d = (walls[static_cast<std::size_t>(a)][static_cast<std::size_t>(pa)] -
                          walls[static_cast<std::size_t>(b)][static_cast<std::size_t>(pb)])
                             .norm();
        bonds.push_back({a, pa, b, pb, d});
      }
    }
  }
  return bonds;
}

namespace detail {

inline TissueLayout build_layout(std::vector<LatticePosition> sorted, double pitch) {
  TissueLayout layout;
  layout.pitch = pitch;
  layout.positions = std::move(sorted);
  const std::size_t n = layout.positions.size();
  const auto id_of = [&layout](const LatticePosition& p) -> int {
    const auto it = std::lower_bound(layout.positions.begin(), layout.positions.end(), p);
    if (it == layout.positions.end() || *it != p) return -1;
    return static_cast<int>(it - layout.positions.begin());
  };

  layout.centres.reserve(n);
  layout.neighbours.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    layout.centres.push_back(lattice_centre(layout.positions[i], pitch));
    for (int k = 0; k < 6; ++k) {
      const int j = id_of(lattice_neighbour(layout.positions[i], k));
      if (j >= 0) layout.neighbours[i].push_back(j);
    }
    std::sort(layout.neighbours[i].begin(), layout.neighbours[i].end());
  }

  // Connectedness: a flood fill from cell 0 must reach every cell.
  {
    std::vector<char> seen(n, 0);
    std::vector<int> stack{0};
    seen[0] = 1;
    std::size_t reached = 1;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      for (int j : layout.neighbours[static_cast<std::size_t>(i)]) {
        if (!seen[static_cast<std::size_t>(j)]) {
          seen[static_cast<std::size_t>(j)] = 1;
          ++reached;
          stack.push_back(j);
        }
      }
    }
    if (reached != n) {
      std::ostringstream name;
      name << "positions (cells edge-connected to row " << layout.positions[0].row << ", column "
           << layout.positions[0].column << ", of " << n << ")";
      throw ParameterError(name.str(), static_cast<double>(reached),
                           "all cells: the tissue must be one edge-connected piece");
    }
  }

  // Layers: multi-source breadth-first search from the boundary cells (fewer than 6 neighbours).
  layout.layer.assign(n, -1);
  std::vector<int> queue;
  queue.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (layout.neighbours[i].size() < 6) {
      layout.layer[i] = 0;
      queue.push_back(static_cast<int>(i));
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int i = queue[head];
    for (int j : layout.neighbours[static_cast<std::size_t>(i)]) {
      if (layout.layer[static_cast<std::size_t>(j)] < 0) {
        layout.layer[static_cast<std::size_t>(j)] = layout.layer[static_cast<std::size_t>(i)] + 1;
        queue.push_back(j);
      }
    }
  }
  return layout;
}

}  // namespace detail
}  // namespace turgor
