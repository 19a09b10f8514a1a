#pragma once
/// \file
/// O(N^2) fixed-radius neighbour search: the reference oracle for CellList and the baseline of
/// the neighbour-search benchmarks. Same interface and same conventions as CellList (see
/// turgor/neighbors/concepts.hpp): pairs i < j with r2 = |x_i - x_j|^2 < cutoff^2, positions in
/// m, r2 in m^2.
#include <cmath>
#include <cstddef>
#include <span>

#include "turgor/config.hpp"
#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"
#include "turgor/neighbors/concepts.hpp"

namespace turgor {

/// Tests every pair: O(N^2) per for_each_pair, O(N) per for_each_neighbor.
class BruteForceNeighbors {
 public:
  /// Records the point count and the cutoff (m). Throws ParameterError naming "cutoff" unless
  /// 0 < cutoff < inf, InstabilityError if a point is not finite.
  void build(std::span<const Vec2> points, double cutoff) {
    detail::check_neighbor_build_input(points.size(), cutoff);
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!std::isfinite(points[i].x()) || !std::isfinite(points[i].y())) {
        detail::throw_non_finite_point("BruteForceNeighbors", i);
      }
    }
    cutoff_ = cutoff;
    cutoff2_ = cutoff * cutoff;
    size_ = points.size();
  }

  /// f(i, j, x_ij, r2) for every pair i < j with r2 < cutoff^2, in lexicographic (i, j) order.
  template <class F>
  void for_each_pair(std::span<const Vec2> points, F&& f) const {
    TURGOR_ASSERT(points.size() == size_);
    const int n = static_cast<int>(points.size());
    for (int i = 0; i < n; ++i) {
      const Vec2 xi = points[i];
      for (int j = i + 1; j < n; ++j) {
        const Vec2 x_ij = xi - points[j];
        const double r2 = x_ij.squaredNorm();
        if (r2 < cutoff2_) f(i, j, x_ij, r2);
      }
    }
  }

  /// f(j, x_qj, r2) for every point j with r2 = |q - x_j|^2 < cutoff^2, in increasing j.
  template <class F>
  void for_each_neighbor(std::span<const Vec2> points, const Vec2& q, F&& f) const {
    TURGOR_ASSERT(points.size() == size_);
    const int n = static_cast<int>(points.size());
    for (int j = 0; j < n; ++j) {
      const Vec2 x_qj = q - points[j];
      const double r2 = x_qj.squaredNorm();
      if (r2 < cutoff2_) f(j, x_qj, r2);
    }
  }

  [[nodiscard]] double cutoff() const noexcept { return cutoff_; }
  /// Number of points given to the last build().
  [[nodiscard]] std::size_t size() const noexcept { return size_; }

 private:
  double cutoff_ = 0.0;
  double cutoff2_ = 0.0;
  std::size_t size_ = 0;
};

static_assert(NeighborSearch<BruteForceNeighbors>);

}  // namespace turgor
