#pragma once
/// \file
/// The NeighborSearch concept: fixed-radius neighbour search over a 2-D point set.
///
/// A search structure is built once per step from the particle positions and a cutoff radius
/// (m), then queried with the SAME positions:
///   - build(points, cutoff)               (re)index the points; throws ParameterError naming
///                                         "cutoff" unless 0 < cutoff < inf,
///   - for_each_pair(points, f)            f(int i, int j, const Vec2& x_ij, double r2) once for
///                                         every unordered pair with i < j and
///                                         r2 = |x_ij|^2 < cutoff^2, where x_ij = x_i - x_j (m),
///                                         r2 in m^2,
///   - for_each_neighbor(points, q, f)     f(int j, const Vec2& x_qj, double r2) for every point
///                                         j with |q - x_j|^2 < cutoff^2, x_qj = q - x_j.
/// The order in which pairs or neighbours are visited is unspecified.
#include <concepts>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <string_view>

#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"

namespace turgor {

namespace detail {
/// Callback archetypes: the exact argument lists a NeighborSearch must accept.
struct PairVisitorArchetype {
  void operator()(int, int, const Vec2&, double) const noexcept {}
};
struct NeighborVisitorArchetype {
  void operator()(int, const Vec2&, double) const noexcept {}
};

/// Largest point count a neighbour search accepts: point indices are int, and a cell list may
/// use up to 4 cells per point, also indexed by int.
inline constexpr std::size_t max_neighbor_points =
    static_cast<std::size_t>(std::numeric_limits<int>::max() / 4);

/// The checks every build() shares: 0 < cutoff < inf (ParameterError naming "cutoff") and a
/// point count that fits the index type (ParameterError naming "points.size()").
inline void check_neighbor_build_input(std::size_t point_count, double cutoff) {
  require_positive("cutoff", cutoff);
  if (point_count > max_neighbor_points) {
    throw ParameterError("points.size()", static_cast<double>(point_count),
                         "[0, " + std::to_string(max_neighbor_points) + "]");
  }
}

/// A NaN or infinite position cannot be placed in space: the state has blown up.
[[noreturn]] inline void throw_non_finite_point(std::string_view who, std::size_t index) {
  throw InstabilityError("turgor: " + std::string(who) + "::build: point " +
                         std::to_string(index) + " has a non-finite position");
}
}  // namespace detail

template <class S>
concept NeighborSearch =
    std::default_initializable<S> &&
    requires(S& search, const S& built, std::span<const Vec2> points, double cutoff,
             const Vec2& q, detail::PairVisitorArchetype on_pair,
             detail::NeighborVisitorArchetype on_neighbor) {
      search.build(points, cutoff);
      built.for_each_pair(points, on_pair);
      built.for_each_neighbor(points, q, on_neighbor);
    };

}  // namespace turgor
