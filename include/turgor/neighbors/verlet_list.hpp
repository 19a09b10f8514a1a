#pragma once
/// \file
/// Verlet neighbour list with a skin, reused between steps while it is provably complete.
///
/// A rebuild indexes the points in a CellList with the enlarged radius r_list = cutoff (1 + s)
/// (s = skin fraction) and stores, for every point i, the points j > i that were within r_list,
/// in ascending j (compressed rows). Between rebuilds build() only checks validity: a pair's
/// distance changes by at most d_i + d_j <= 2 d_max, where d_max is the largest displacement
/// of any point since the rebuild, so every pair now closer than the current cutoff is stored
/// as long as
///
///     cutoff + 2 d_max <= r_list.
///
/// That covers both triggers of the textbook rule: a particle that moved more than half the
/// skin, and a cutoff (here the smoothing length of a swelling cell) that grew into the skin.
/// When it fails, or the point count changed, build() rebuilds.
///
/// for_each_pair visits the stored candidates in ascending (i, j) and reports those with
/// r2 < cutoff^2 (the cutoff of the latest build() call), x_ij = x_i - x_j computed from the
/// current positions: the same pairs and the same floating-point values as CellList, always in
/// the same order. So the sums a caller accumulates do not depend on the skin, on when the list
/// was last rebuilt, or on whether it was rebuilt after a restart: a run is bitwise the same
/// for any skin (tested). (CellList visits in grid order, so a CellList run and a VerletList
/// run differ by rounding.)
///
/// Memory: the rebuild positions (16 bytes a point) and the rows (4 bytes a candidate pair plus
/// 8 a point), besides the CellList. Nothing is allocated by a build() that does not rebuild, nor by a
/// rebuild once the buffers have grown.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "turgor/config.hpp"
#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"
#include "turgor/neighbors/cell_list.hpp"
#include "turgor/neighbors/concepts.hpp"

namespace turgor {

namespace detail {
/// What decides whether a Verlet list still holds: the positions and the radius of its last
/// rebuild, and the rule cutoff + 2 d_max <= r_list (see the file comment).
class VerletReference {
 public:
  [[nodiscard]] bool still_valid(std::span<const Vec2> points, double cutoff) const {
    if (!built_ || points.size() != positions_.size()) return false;
    const double slack = radius_ - cutoff;  // room for 2 d_max
    if (!(slack >= 0.0)) return false;
    const double limit2 = 0.25 * slack * slack;  // d_max^2 <= (slack / 2)^2
    const Vec2* p = points.data();
    const Vec2* r = positions_.data();
    for (std::size_t i = 0; i < points.size(); ++i) {
      // A NaN fails the comparison and forces a rebuild, whose CellList reports it.
      if (!((p[i] - r[i]).squaredNorm() <= limit2)) return false;
    }
    return true;
  }
  void remember(std::span<const Vec2> points, double radius) {
    positions_.assign(points.begin(), points.end());
    radius_ = radius;
    built_ = true;
  }
  [[nodiscard]] bool built() const noexcept { return built_; }
  [[nodiscard]] double radius() const noexcept { return radius_; }
  [[nodiscard]] std::size_t size() const noexcept { return positions_.size(); }

 private:
  std::vector<Vec2> positions_;
  double radius_ = 0.0;
  bool built_ = false;
};

/// Neighbour rows in compressed form: row i is columns[start[i] .. start[i+1]), ascending.
/// Both Verlet lists fill it in two passes (count into start[i + 1], then write) and read it
/// through visit_row.
struct CompressedRows {
  std::vector<int> start;
  std::vector<int> columns;

  /// Zeroes the counts of `rows` rows; a first pass adds row i's count to start[i + 1].
  void begin_counting(std::size_t rows) { start.assign(rows + 1, 0); }
  /// Turns the counts into row starts and sizes the columns; returns the column array.
  int* end_counting() {
    for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
    columns.resize(static_cast<std::size_t>(start.back()));
    return columns.data();
  }
  void sort_row(std::size_t i) {
    std::sort(columns.begin() + start[i], columns.begin() + start[i + 1]);
  }
  /// f(j, x_ij, r2) for each stored j of row i with r2 = |x_i - x_j|^2 < cutoff2.
  template <class F>
  void visit_row(const Vec2* p, std::size_t i, double cutoff2, F& f) const {
    const Vec2 xi = p[i];
    const int* col = columns.data();
    for (int k = start[i]; k < start[i + 1]; ++k) {
      const int j = col[k];
      const Vec2 x_ij = xi - p[j];
      const double r2 = x_ij.squaredNorm();
      if (r2 < cutoff2) f(j, x_ij, r2);
    }
  }
};

inline void check_skin_fraction(double skin_fraction, double max_skin_fraction) {
  if (!(skin_fraction >= 0.0 && skin_fraction <= max_skin_fraction)) {
    throw ParameterError("skin_fraction", skin_fraction, "[0, " + std::to_string(max_skin_fraction) + "]");
  }
}
}  // namespace detail

/// Verlet list over a CellList; see the file comment. Not thread-safe for concurrent build();
/// the const queries may run concurrently.
class VerletList {
 public:
  /// Default skin as a fraction of the cutoff, chosen by `turgor_bench
  /// --benchmark_filter=cell_step/skin` (docs/performance.md "Verlet skin").
  static constexpr double default_skin_fraction = 0.10;
  /// Largest skin accepted: beyond it the candidate list is mostly dead weight.
  static constexpr double max_skin_fraction = 2.0;

  VerletList() = default;
  /// Throws ParameterError naming "skin_fraction" unless 0 <= skin_fraction <= 2. A zero skin
  /// rebuilds on every build() in which anything moved.
  explicit VerletList(double skin_fraction) : skin_fraction_(skin_fraction) {
    detail::check_skin_fraction(skin_fraction, max_skin_fraction);
  }

  /// Makes the list valid for `points` and `cutoff` (m), rebuilding only when needed (see the
  /// file comment). Throws ParameterError naming "cutoff" unless 0 < cutoff < inf, and
  /// InstabilityError if a point is not finite; on a throw the previous list is left untouched.
  void build(std::span<const Vec2> points, double cutoff);

  /// f(int i, int j, const Vec2& x_ij, double r2) once for every pair with i < j and
  /// r2 = |x_i - x_j|^2 < cutoff^2, in ascending (i, j). `points` must be the span given to
  /// the latest build().
  template <class F>
  void for_each_pair(std::span<const Vec2> points, F&& f) const;

  /// f(int j, const Vec2& x_qj, double r2) for every point j with |q - x_j|^2 < cutoff^2.
  /// Served by the cell list of the last rebuild, which is still complete (see the file
  /// comment: a point found within cutoff now was within r_list of it at the rebuild).
  template <class F>
  void for_each_neighbor(std::span<const Vec2> points, const Vec2& q, F&& f) const;

  [[nodiscard]] double skin_fraction() const noexcept { return skin_fraction_; }
  /// Cutoff of the latest build() call (m); 0 before the first.
  [[nodiscard]] double cutoff() const noexcept { return cutoff_; }
  /// Radius the stored candidates were gathered with (m).
  [[nodiscard]] double list_radius() const noexcept { return reference_.radius(); }
  [[nodiscard]] std::size_t size() const noexcept { return reference_.size(); }
  /// Candidate pairs stored (within list_radius() at the last rebuild).
  [[nodiscard]] std::size_t candidate_pairs() const noexcept { return rows_.columns.size(); }
  /// Rebuilds so far and build() calls so far: their ratio is the reuse the skin buys.
  [[nodiscard]] std::size_t rebuilds() const noexcept { return rebuilds_; }
  [[nodiscard]] std::size_t builds() const noexcept { return builds_; }

 private:
  void rebuild(std::span<const Vec2> points, double cutoff);

  double skin_fraction_ = default_skin_fraction;
  double cutoff_ = 0.0;
  double cutoff2_ = 0.0;
  std::size_t rebuilds_ = 0;
  std::size_t builds_ = 0;
  CellList grid_;
  detail::VerletReference reference_;       // positions and radius of the last rebuild
  detail::CompressedRows rows_;             // row i: the candidates j > i
  std::vector<int> next_;                   // scratch: fill position of each row
};

inline void VerletList::build(std::span<const Vec2> points, double cutoff) {
  detail::check_neighbor_build_input(points.size(), cutoff);
  ++builds_;
  if (reference_.still_valid(points, cutoff)) {
    cutoff_ = cutoff;
    cutoff2_ = cutoff * cutoff;
    return;
  }
  rebuild(points, cutoff);
}

inline void VerletList::rebuild(std::span<const Vec2> points, double cutoff) {
  const double radius = cutoff * (1.0 + skin_fraction_);
  grid_.build(points, radius);  // a throw (non-finite point) leaves grid_ and this list as they were
  const std::size_t n = points.size();
  // Two passes over the grid (count, then fill) instead of a pair buffer: a rebuild is rare
  // (every 70-700 steps in a relaxing cell), memory is not.
  rows_.begin_counting(n);
  int* start = rows_.start.data();
  grid_.for_each_pair(points, [start](int i, int, const Vec2&, double) { ++start[i + 1]; });
  int* col = rows_.end_counting();
  next_.assign(rows_.start.begin(), rows_.start.end() - 1);
  int* next = next_.data();
  grid_.for_each_pair(points, [next, col](int i, int j, const Vec2&, double) { col[next[i]++] = j; });
  for (std::size_t i = 0; i < n; ++i) rows_.sort_row(i);
  reference_.remember(points, radius);
  cutoff_ = cutoff;
  cutoff2_ = cutoff * cutoff;
  ++rebuilds_;
}

template <class F>
void VerletList::for_each_pair(std::span<const Vec2> points, F&& f) const {
  TURGOR_ASSERT(points.size() == reference_.size());
  const std::size_t n = reference_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const int ii = static_cast<int>(i);
    const auto on_pair = [&](int j, const Vec2& x_ij, double r2) { f(ii, j, x_ij, r2); };
    rows_.visit_row(points.data(), i, cutoff2_, on_pair);
  }
}

template <class F>
void VerletList::for_each_neighbor(std::span<const Vec2> points, const Vec2& q, F&& f) const {
  TURGOR_ASSERT(points.size() == reference_.size());
  if (!reference_.built()) return;
  const double c2 = cutoff2_;
  grid_.for_each_neighbor(points, q, [&](int j, const Vec2& x_qj, double r2) {
    if (r2 < c2) f(j, x_qj, r2);
  });
}

static_assert(NeighborSearch<VerletList>);

/// The gather form of the Verlet list, for loops in which each particle sums over its own
/// neighbours (and so can run in parallel with nothing scattered): for each of the first
/// `queries` points, every other point within the list radius at the last rebuild, in
/// ascending index. Validity and rebuild rule as VerletList's. A rebuild runs in parallel over
/// the query points under OpenMP; the rows it produces do not depend on the thread count.
/// Memory: 4 bytes per stored neighbour (each pair twice), 4 per query point, plus the
/// rebuild positions and the CellList.
class GatherVerletList {
 public:
  GatherVerletList() = default;
  /// Throws ParameterError naming "skin_fraction" unless 0 <= skin_fraction <= 2.
  explicit GatherVerletList(double skin_fraction) : skin_fraction_(skin_fraction) {
    detail::check_skin_fraction(skin_fraction, VerletList::max_skin_fraction);
  }

  /// Makes the rows valid for `points`, rows for points [0, queries), and `cutoff` (m),
  /// rebuilding only when needed. Errors as VerletList::build; also ParameterError naming
  /// "queries" unless queries <= points.size().
  void build(std::span<const Vec2> points, std::size_t queries, double cutoff) {
    detail::check_neighbor_build_input(points.size(), cutoff);
    if (queries > points.size())
      throw ParameterError("queries", static_cast<double>(queries),
                           "[0, " + std::to_string(points.size()) + "]");
    ++builds_;
    if (queries == queries_ && reference_.still_valid(points, cutoff)) {
      cutoff2_ = cutoff * cutoff;
      return;
    }
    const double radius = cutoff * (1.0 + skin_fraction_);
    grid_.build(points, radius);  // a throw leaves everything as it was
    const auto nq = static_cast<std::ptrdiff_t>(queries);
    rows_.begin_counting(queries);
    int* start = rows_.start.data();
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
    for (std::ptrdiff_t s = 0; s < nq; ++s) {
      int count = 0;
      grid_.for_each_neighbor(points, points[static_cast<std::size_t>(s)], [&](int j, const Vec2&, double) {
        if (j != static_cast<int>(s)) ++count;
      });
      start[s + 1] = count;
    }
    int* col = rows_.end_counting();
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
    for (std::ptrdiff_t s = 0; s < nq; ++s) {
      int k = start[s];
      grid_.for_each_neighbor(points, points[static_cast<std::size_t>(s)], [&](int j, const Vec2&, double) {
        if (j != static_cast<int>(s)) col[k++] = j;
      });
      rows_.sort_row(static_cast<std::size_t>(s));
    }
    reference_.remember(points, radius);
    queries_ = queries;
    cutoff2_ = cutoff * cutoff;
    ++rebuilds_;
  }

  /// f(int j, const Vec2& x_ij, double r2) for every point j != i with
  /// r2 = |x_i - x_j|^2 < cutoff^2, in ascending j; i < queries of the latest build().
  template <class F>
  void for_each_neighbor_of(std::span<const Vec2> points, std::size_t i, F&& f) const {
    TURGOR_ASSERT(points.size() == reference_.size() && i < queries_);
    rows_.visit_row(points.data(), i, cutoff2_, f);
  }

  /// Row i of the list itself: every point j != i that was within the list radius (cutoff
  /// plus skin) at the last rebuild, in ascending j. A superset of the neighbours within
  /// cutoff, so a caller must test r2 itself; for hand-written inner loops that test against
  /// their own, smaller radius anyway (FluidBlock). i < queries of the latest build().
  [[nodiscard]] std::span<const int> candidates(std::size_t i) const {
    TURGOR_ASSERT(i < queries_);
    const auto b = static_cast<std::size_t>(rows_.start[i]);
    const auto e = static_cast<std::size_t>(rows_.start[i + 1]);
    return std::span<const int>(rows_.columns).subspan(b, e - b);
  }

  [[nodiscard]] double skin_fraction() const noexcept { return skin_fraction_; }
  [[nodiscard]] std::size_t rebuilds() const noexcept { return rebuilds_; }
  [[nodiscard]] std::size_t builds() const noexcept { return builds_; }
  [[nodiscard]] std::size_t stored_neighbors() const noexcept { return rows_.columns.size(); }

 private:
  double skin_fraction_ = VerletList::default_skin_fraction;
  double cutoff2_ = 0.0;
  std::size_t queries_ = 0;
  std::size_t rebuilds_ = 0;
  std::size_t builds_ = 0;
  CellList grid_;
  detail::VerletReference reference_;
  detail::CompressedRows rows_;  // row i: every j != i
};

}  // namespace turgor
