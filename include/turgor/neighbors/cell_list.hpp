#pragma once
/// \file
/// Uniform-grid cell list for fixed-radius neighbour search in 2-D.
///
/// build() lays a grid of square cells, each at least `cutoff` wide, over the bounding box of
/// the points and counting-sorts the point indices by cell (stable, so indices stay ascending
/// inside a cell). Any two points closer than `cutoff` then lie in the same or in adjacent
/// cells, so for_each_pair visits each cell together with its four "forward" neighbours (east,
/// north-west, north, north-east; a half stencil): every unordered pair of cells is examined
/// once, and every unordered point pair within the cutoff is reported once, as i < j, with
/// x_ij = x_i - x_j (m) and r2 = |x_ij|^2 (m^2). There is no cap on neighbours per point.
///
/// Cost: build is O(N + cells); for_each_pair is O(N * points per stencil). Memory is three
/// int arrays (N, N and cells + 1 entries) that are kept between builds, so rebuilding every
/// step allocates nothing once their capacity has grown to fit.
///
/// The number of cells is capped at 4 N (at least 1): when the bounding box is huge compared
/// with the cutoff (an outlier, a long thin line), the cells are enlarged until the grid fits
/// the cap, so memory stays O(N) whatever the geometry. The price is more candidate pairs per
/// cell when most points cluster in a small part of such a box.
///
/// The cell width is the cutoff enlarged by a relative 1e-6, so that rounding in the
/// coordinate-to-cell mapping can never push two points closer than the cutoff more than one
/// cell apart.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "turgor/config.hpp"
#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"
#include "turgor/neighbors/concepts.hpp"

namespace turgor {

/// Uniform-grid cell list; see the file comment. Not thread-safe for concurrent build(); the
/// const queries may run concurrently.
class CellList {
 public:
  /// Indexes `points` for neighbour queries within `cutoff` (m). Throws ParameterError naming
  /// "cutoff" unless 0 < cutoff < inf, and InstabilityError if a point is not finite; on a throw
  /// the previous index is left untouched. Empty input is valid.
  void build(std::span<const Vec2> points, double cutoff);

  /// Calls f(int i, int j, const Vec2& x_ij, double r2) exactly once for every unordered pair
  /// with i < j and r2 = |x_i - x_j|^2 < cutoff^2. `points` must be the span given to build().
  /// Order of visits: by cell, unspecified otherwise.
  template <class F>
  void for_each_pair(std::span<const Vec2> points, F&& f) const;

  /// The part of for_each_pair that starts in grid rows [row_begin, row_end) (0 <= row_begin
  /// <= row_end <= rows()): for_each_pair is the rows in ascending order, each row's visits in
  /// the same order, so a caller may evaluate the rows concurrently (each into its own
  /// buffer) and apply them in row order for exactly for_each_pair's sequence.
  template <class F>
  void for_each_pair_in_rows(std::span<const Vec2> points, int row_begin, int row_end, F&& f) const;
  /// Grid rows of the last build (cells_y()); 0 before the first.
  [[nodiscard]] int rows() const noexcept { return size_ == 0 ? 0 : ny_; }

  /// Calls f(int j, const Vec2& x_qj, double r2) for every point j with
  /// r2 = |q - x_j|^2 < cutoff^2, x_qj = q - x_j. q may lie anywhere, inside the bounding box or
  /// not. `points` must be the span given to build().
  template <class F>
  void for_each_neighbor(std::span<const Vec2> points, const Vec2& q, F&& f) const;

  /// Cutoff radius of the last build (m); 0 before the first.
  [[nodiscard]] double cutoff() const noexcept { return cutoff_; }
  /// Number of points given to the last build().
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  /// Width of a grid cell (m): >= cutoff, larger when the cell cap was reached.
  [[nodiscard]] double cell_size() const noexcept { return cell_size_; }
  /// Grid dimensions of the last build.
  [[nodiscard]] int cells_x() const noexcept { return nx_; }
  [[nodiscard]] int cells_y() const noexcept { return ny_; }
  [[nodiscard]] std::size_t cell_count() const noexcept {
    return static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  }

 private:
  /// Relative enlargement of the cell width over the cutoff (see the file comment).
  static constexpr double cell_margin = 1e-6;

  /// Floored cell coordinate -> valid index in [0, n - 1]; NaN maps to 0.
  [[nodiscard]] static int clamp_cell(double c, int n) noexcept {
    if (c >= static_cast<double>(n - 1)) return n - 1;
    if (c > 0.0) return static_cast<int>(c);
    return 0;
  }
  [[nodiscard]] int cell_of(const Vec2& x) const noexcept {
    const int cx = clamp_cell(std::floor((x.x() - x0_) * inv_cell_size_), nx_);
    const int cy = clamp_cell(std::floor((x.y() - y0_) * inv_cell_size_), ny_);
    return cy * nx_ + cx;
  }

  /// Pairs inside one cell's range of sorted_ [a0, a1): indices ascend, so i < j already.
  template <class F>
  void visit_within(const Vec2* p, int a0, int a1, F& f) const;
  /// Pairs between the disjoint sorted_ ranges [a0, a1) and [b0, b1).
  template <class F>
  void visit_between(const Vec2* p, int a0, int a1, int b0, int b1, F& f) const;

  double cutoff_ = 0.0;
  double cutoff2_ = 0.0;
  double cell_size_ = 0.0;
  double inv_cell_size_ = 0.0;
  double x0_ = 0.0;  // lower-left corner of the grid (m)
  double y0_ = 0.0;
  int nx_ = 0;
  int ny_ = 0;
  std::size_t size_ = 0;
  std::vector<int> cell_start_;  // cell c holds sorted_[cell_start_[c] .. cell_start_[c + 1])
  std::vector<int> sorted_;      // point indices ordered by cell, ascending within a cell
  std::vector<int> cell_of_;     // scratch: cell of each point, reused between builds
};

inline void CellList::build(std::span<const Vec2> points, double cutoff) {
  detail::check_neighbor_build_input(points.size(), cutoff);
  const std::size_t n = points.size();

  // Bounding box, rejecting non-finite positions before any state changes.
  double xmin = 0.0;
  double xmax = 0.0;
  double ymin = 0.0;
  double ymax = 0.0;
  if (n > 0) {
    xmin = xmax = points[0].x();
    ymin = ymax = points[0].y();
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double x = points[i].x();
    const double y = points[i].y();
    if (!std::isfinite(x) || !std::isfinite(y)) detail::throw_non_finite_point("CellList", i);
    xmin = std::min(xmin, x);
    xmax = std::max(xmax, x);
    ymin = std::min(ymin, y);
    ymax = std::max(ymax, y);
  }
  const double wx = xmax - xmin;
  const double wy = ymax - ymin;

  // Cell width: the (slightly enlarged) cutoff, or larger if that would exceed the cell cap.
  const double max_cells = static_cast<double>(std::max<std::size_t>(4 * n, 1));
  auto cells_for = [&](double size) {
    return (std::floor(wx / size) + 1.0) * (std::floor(wy / size) + 1.0);
  };
  double size = cutoff * (1.0 + cell_margin);
  if (!std::isfinite(wx) || !std::isfinite(wy)) {
    // Coordinates near the double range: their differences overflow. One cell, all pairs.
    size = std::numeric_limits<double>::infinity();
  } else if (!(cells_for(size) <= max_cells)) {
    // Solve (wx/s + 1)(wy/s + 1) = max_cells for s, in units of b = wx + wy to avoid overflow:
    // with v = b/s and a = wx*wy/b^2 <= 1/4, a v^2 + v + 1 - max_cells = 0.
    const double b = wx + wy;
    const double a = (wx / b) * (wy / b);
    const double m1 = max_cells - 1.0;
    const double v = 2.0 * m1 / (1.0 + std::sqrt(1.0 + 4.0 * a * m1));
    size = std::max(size, b / v);
    while (!(cells_for(size) <= max_cells)) size *= 1.0 + 1e-9;  // absorb rounding
  }
  const double inv_size = 1.0 / size;
  // Same expressions as cells_for(), so nx * ny <= max_cells holds exactly.
  int nx = 1;
  int ny = 1;
  if (std::isfinite(size)) {
    nx = static_cast<int>(std::floor(wx / size)) + 1;
    ny = static_cast<int>(std::floor(wy / size)) + 1;
  }
  const std::size_t ncells = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  TURGOR_ASSERT(nx >= 1 && ny >= 1 && static_cast<double>(ncells) <= max_cells);

  // Grow buffers (with headroom for the cell array, whose length follows the bounding box)
  // before touching any member, so a bad_alloc leaves the old index intact.
  if (cell_start_.capacity() < ncells + 1) cell_start_.reserve(ncells + ncells / 4 + 16);
  if (sorted_.capacity() < n) sorted_.reserve(std::max(n, sorted_.capacity() * 3 / 2));
  if (cell_of_.capacity() < n) cell_of_.reserve(std::max(n, cell_of_.capacity() * 3 / 2));

  cutoff_ = cutoff;
  cutoff2_ = cutoff * cutoff;
  cell_size_ = size;
  inv_cell_size_ = inv_size;
  x0_ = xmin;
  y0_ = ymin;
  nx_ = nx;
  ny_ = ny;
  size_ = n;

  // Counting sort of the point indices by cell.
  cell_start_.assign(ncells + 1, 0);
  sorted_.resize(n);
  cell_of_.resize(n);
  int* start = cell_start_.data();
  for (std::size_t i = 0; i < n; ++i) {
    const int c = cell_of(points[i]);
    cell_of_[i] = c;
    ++start[c + 1];
  }
  for (std::size_t c = 1; c <= ncells; ++c) start[c] += start[c - 1];  // start[c] = first slot
  for (std::size_t i = 0; i < n; ++i) sorted_[start[cell_of_[i]]++] = static_cast<int>(i);
  // Each start[c] now points one past its cell, i.e. at the next cell's first slot: shift back.
  for (std::size_t c = ncells; c > 0; --c) start[c] = start[c - 1];
  start[0] = 0;
}

template <class F>
void CellList::visit_within(const Vec2* p, int a0, int a1, F& f) const {
  const int* idx = sorted_.data();
  for (int a = a0; a < a1; ++a) {
    const int i = idx[a];
    const Vec2 xi = p[i];
    for (int b = a + 1; b < a1; ++b) {
      const int j = idx[b];
      const Vec2 x_ij = xi - p[j];
      const double r2 = x_ij.squaredNorm();
      if (r2 < cutoff2_) f(i, j, x_ij, r2);
    }
  }
}

template <class F>
void CellList::visit_between(const Vec2* p, int a0, int a1, int b0, int b1, F& f) const {
  const int* idx = sorted_.data();
  for (int a = a0; a < a1; ++a) {
    const int i = idx[a];
    const Vec2 xi = p[i];
    for (int b = b0; b < b1; ++b) {
      const int j = idx[b];
      const Vec2 x_ij = xi - p[j];
      const double r2 = x_ij.squaredNorm();
      if (r2 < cutoff2_) {
        if (i < j) {
          f(i, j, x_ij, r2);
        } else {
          const Vec2 x_ji = -x_ij;  // exactly x_j - x_i: negation commutes with rounding
          f(j, i, x_ji, r2);
        }
      }
    }
  }
}

template <class F>
void CellList::for_each_pair(std::span<const Vec2> points, F&& f) const {
  for_each_pair_in_rows(points, 0, ny_, f);
}

template <class F>
void CellList::for_each_pair_in_rows(std::span<const Vec2> points, int row_begin, int row_end, F&& f) const {
  TURGOR_ASSERT(points.size() == size_);
  TURGOR_ASSERT(0 <= row_begin && row_begin <= row_end && row_end <= ny_);
  if (size_ == 0) return;
  const Vec2* p = points.data();
  const int* start = cell_start_.data();
  for (int cy = row_begin; cy < row_end; ++cy) {
    const bool row_above = cy + 1 < ny_;
    for (int cx = 0; cx < nx_; ++cx) {
      const int c = cy * nx_ + cx;
      const int a0 = start[c];
      const int a1 = start[c + 1];
      if (a0 == a1) continue;
      visit_within(p, a0, a1, f);
      const bool east = cx + 1 < nx_;
      if (east) visit_between(p, a0, a1, start[c + 1], start[c + 2], f);
      if (row_above) {
        // North-west, north and north-east are consecutive cells: one contiguous range.
        const int lo = c + nx_ - (cx > 0 ? 1 : 0);
        const int hi = c + nx_ + (east ? 1 : 0);
        visit_between(p, a0, a1, start[lo], start[hi + 1], f);
      }
    }
  }
}

template <class F>
void CellList::for_each_neighbor(std::span<const Vec2> points, const Vec2& q, F&& f) const {
  TURGOR_ASSERT(points.size() == size_);
  if (size_ == 0) return;
  // q's (unclamped) cell; neighbours lie in the 3 x 3 block around it, clipped to the grid.
  // (inv_cell_size_ == 0 only for the single infinite cell of an overflowing bounding box.)
  const bool single = inv_cell_size_ == 0.0;
  const double fx = single ? 0.0 : std::floor((q.x() - x0_) * inv_cell_size_);
  const double fy = single ? 0.0 : std::floor((q.y() - y0_) * inv_cell_size_);
  if (!(fx >= -1.0 && fx <= static_cast<double>(nx_))) return;  // also rejects NaN
  if (!(fy >= -1.0 && fy <= static_cast<double>(ny_))) return;
  const int x_lo = std::max(static_cast<int>(fx) - 1, 0);
  const int x_hi = std::min(static_cast<int>(fx) + 1, nx_ - 1);
  const int y_lo = std::max(static_cast<int>(fy) - 1, 0);
  const int y_hi = std::min(static_cast<int>(fy) + 1, ny_ - 1);
  const Vec2* p = points.data();
  const int* idx = sorted_.data();
  const int* start = cell_start_.data();
  for (int cy = y_lo; cy <= y_hi; ++cy) {
    // The cells x_lo..x_hi of a row are consecutive, so their points form one range.
    const int b0 = start[cy * nx_ + x_lo];
    const int b1 = start[cy * nx_ + x_hi + 1];
    for (int b = b0; b < b1; ++b) {
      const int j = idx[b];
      const Vec2 x_qj = q - p[j];
      const double r2 = x_qj.squaredNorm();
      if (r2 < cutoff2_) f(j, x_qj, r2);
    }
  }
}

static_assert(NeighborSearch<CellList>);

}  // namespace turgor
