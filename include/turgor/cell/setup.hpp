#pragma once
/// \file
/// Initial particle layout of one cell (paper §2.2): n_w wall particles equally spaced on a
/// regular pointy-top hexagon, fluid particles on a square lattice inside whose spacing equals
/// the wall spacing.
///
/// Lattice rule: points (i + 1/2, j + 1/2) dx about the hexagon's centre that lie inside the
/// hexagon at least 0.2 dx from its edges. For n_w = 96 this gives the paper's 656 fluid
/// particles (tested); n_f follows from n_w for any resolution.
#include <algorithm>
#include <cmath>
#include <vector>

#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"

namespace turgor {

/// Distance clearance of lattice points from the hexagon edges, in units of dx.
inline constexpr double lattice_clearance = 0.2;

/// Vertices of a regular pointy-top hexagon (a vertex straight up), counter-clockwise.
[[nodiscard]] inline std::vector<Vec2> hexagon_vertices(const Vec2& centre, double side) {
  std::vector<Vec2> v;
  v.reserve(6);
  for (int k = 0; k < 6; ++k) {
    const double a = pi / 2.0 + k * pi / 3.0;
    v.emplace_back(centre + side * Vec2(std::cos(a), std::sin(a)));
  }
  return v;
}

/// n points equally spaced by arc length along the closed hexagon, starting at its top vertex.
[[nodiscard]] inline std::vector<Vec2> hexagon_wall(const Vec2& centre, double perimeter, int n) {
  if (n < 6) throw ParameterError("wall_particles (n_w)", n, "[6, inf)");
  detail::require_positive("hexagon perimeter [m]", perimeter);
  const double side = perimeter / 6.0;
  const std::vector<Vec2> corners = hexagon_vertices(centre, side);
  std::vector<Vec2> wall;
  wall.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double s = perimeter * k / n;  // arc length from the top vertex
    const int edge = std::min(5, static_cast<int>(s / side));
    const double t = (s - edge * side) / side;
    const Vec2& a = corners[static_cast<std::size_t>(edge)];
    const Vec2& b = corners[static_cast<std::size_t>((edge + 1) % 6)];
    wall.emplace_back(a + t * (b - a));
  }
  return wall;
}

/// Signed distance of p inside a convex counter-clockwise polygon (positive inside).
[[nodiscard]] inline double inside_distance(const std::vector<Vec2>& convex_ccw, const Vec2& p) {
  double d = INFINITY;
  const std::size_t n = convex_ccw.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = convex_ccw[k];
    const Vec2& b = convex_ccw[(k + 1) % n];
    const Vec2 e = b - a;
    d = std::min(d, cross(e, p - a) / e.norm());
  }
  return d;
}

/// Square-lattice fluid positions inside the hexagon (see the lattice rule above).
[[nodiscard]] inline std::vector<Vec2> hexagon_fluid_lattice(const Vec2& centre, double perimeter,
                                                             double spacing) {
  detail::require_positive("hexagon perimeter [m]", perimeter);
  detail::require_positive("fluid spacing dx [m]", spacing);
  const std::vector<Vec2> corners = hexagon_vertices(centre, perimeter / 6.0);
  const double side = perimeter / 6.0;
  const int m = static_cast<int>(std::ceil(side / spacing)) + 1;
  std::vector<Vec2> fluid;
  for (int j = -m; j < m; ++j) {
    for (int i = -m; i < m; ++i) {
      const Vec2 p = centre + spacing * Vec2(i + 0.5, j + 0.5);
      if (inside_distance(corners, p) >= lattice_clearance * spacing) fluid.push_back(p);
    }
  }
  return fluid;
}

}  // namespace turgor
