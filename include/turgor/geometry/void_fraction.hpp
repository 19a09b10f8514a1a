#pragma once
/// \file
/// Void fraction of a cell: the share of the wall's interior that no fluid particle reaches.
///
/// A drying cell can lose fluid faster than its wall shrinks; the particles then no longer fill
/// the wall and holes open between them. `void_fraction` measures that: it samples the interior
/// of the wall polygon on a fine square raster and counts the samples farther than one particle
/// spacing from every fluid particle. `mean_spacing` gives the spacing to pass in.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"
#include "turgor/geometry/polygon.hpp"

namespace turgor::geometry {

/// Current particle spacing [m]: the side of the square lattice cell that `fluid_count`
/// particles would each own if they tiled `fluid_area` [m^2] evenly, sqrt(area / count).
/// Throws `ParameterError` for a non-positive (or non-finite) area or a count of 0.
[[nodiscard]] inline double mean_spacing(double fluid_area, std::size_t fluid_count) {
  turgor::detail::require_positive("fluid area", fluid_area);
  if (fluid_count == 0) throw ParameterError("fluid particle count", 0.0, "[1, inf)");
  return std::sqrt(fluid_area / static_cast<double>(fluid_count));
}

/// Void fraction in [0, 1] of the region enclosed by `wall`, given the fluid particle positions.
///
/// Definition. Let h = raster_step_ratio * spacing and let [lo, hi] be the bounding box of the
/// wall vertices. The raster is the set of cell centres
///   x_ij = lo + ((i + 1/2) h, (j + 1/2) h),  0 <= i < ceil((hi.x - lo.x) / h),
///                                            0 <= j < ceil((hi.y - lo.y) / h),
/// and only the points with `contains(wall, x_ij)` take part. A point is void when every fluid
/// particle q has |q - x_ij| > spacing (a particle at distance exactly `spacing` covers it). The
/// void fraction is (void points) / (inside points); it is 0 when no raster point falls inside
/// the wall, and 1 when `fluid` is empty. It approximates the area share of the interior lying
/// more than one spacing from all particles; the raster error shrinks with h, so h must be at
/// most a quarter of the current spacing: raster_step_ratio in (0, 0.25].
///
/// Particles are sorted into square buckets of side `spacing`, so each raster point checks only
/// the 3 x 3 buckets around it: the cost is O(raster points + particles) plus one point-in-polygon
/// test per raster point. Particles with non-finite coordinates cover nothing.
///
/// Throws `ParameterError` for a spacing that is not positive and finite ("void fraction
/// spacing"), a ratio outside (0, 0.25] ("void fraction raster step ratio"), a wall with fewer
/// than 3 vertices ("polygon vertex count"), or a raster of more than 4e7 points, or one whose
/// size is not finite ("void fraction raster points").
[[nodiscard]] inline double void_fraction(PolygonView wall, std::span<const Vec2> fluid,
                                          double spacing, double raster_step_ratio = 0.25) {
  turgor::detail::require_positive("void fraction spacing", spacing);
  turgor::detail::require_in_half_open("void fraction raster step ratio", raster_step_ratio, 0.0,
                                       0.25);
  detail::require_vertex_count(wall);

  Vec2 lo = wall[0];
  Vec2 hi = wall[0];
  for (const Vec2& v : wall) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double step = raster_step_ratio * spacing;
  const double nx_real = std::ceil((hi.x() - lo.x()) / step);
  const double ny_real = std::ceil((hi.y() - lo.y()) / step);
  const double raster_points = nx_real * ny_real;
  if (!(raster_points <= 4e7)) {
    throw ParameterError("void fraction raster points", raster_points, "[0, 4e7]");
  }
  const auto nx = static_cast<std::size_t>(nx_real);
  const auto ny = static_cast<std::size_t>(ny_real);

  // Bucket grid covering the raster points widened by one spacing on every side: a particle
  // outside it is farther than `spacing` from every raster point and is dropped.
  const Vec2 origin = lo - Vec2::Constant(spacing);
  const double width = static_cast<double>(nx) * step + 2.0 * spacing;
  const double height = static_cast<double>(ny) * step + 2.0 * spacing;
  const auto bx = static_cast<std::size_t>(std::floor(width / spacing)) + 1;
  const auto by = static_cast<std::size_t>(std::floor(height / spacing)) + 1;

  // Counting sort of the particles into buckets: bucket b holds order[start[b] .. start[b + 1]).
  std::vector<std::size_t> bucket_of(fluid.size(), bx * by);  // bx * by = dropped
  std::vector<std::size_t> start(bx * by + 1, 0);
  for (std::size_t k = 0; k < fluid.size(); ++k) {
    const double fx = std::floor((fluid[k].x() - origin.x()) / spacing);
    const double fy = std::floor((fluid[k].y() - origin.y()) / spacing);
    if (!(fx >= 0.0 && fx < static_cast<double>(bx) && fy >= 0.0 && fy < static_cast<double>(by))) {
      continue;
    }
    bucket_of[k] = static_cast<std::size_t>(fy) * bx + static_cast<std::size_t>(fx);
    ++start[bucket_of[k] + 1];
  }
  for (std::size_t b = 0; b < bx * by; ++b) start[b + 1] += start[b];
  std::vector<Vec2> sorted(start[bx * by]);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < fluid.size(); ++k) {
      if (bucket_of[k] < bx * by) sorted[fill[bucket_of[k]]++] = fluid[k];
    }
  }

  const double reach2 = spacing * spacing;
  const auto covered = [&](const Vec2& p) {
    // Raster points lie at least one spacing inside the grid, so the 3 x 3 block exists; the
    // clamps only guard against rounding at the edges.
    const auto cx = static_cast<std::size_t>(std::floor((p.x() - origin.x()) / spacing));
    const auto cy = static_cast<std::size_t>(std::floor((p.y() - origin.y()) / spacing));
    for (std::size_t y = std::max<std::size_t>(cy, 1) - 1; y <= std::min(cy + 1, by - 1); ++y) {
      for (std::size_t x = std::max<std::size_t>(cx, 1) - 1; x <= std::min(cx + 1, bx - 1); ++x) {
        const std::size_t b = y * bx + x;
        for (std::size_t k = start[b]; k < start[b + 1]; ++k) {
          if ((sorted[k] - p).squaredNorm() <= reach2) return true;
        }
      }
    }
    return false;
  };

  std::size_t inside = 0;
  std::size_t empty = 0;
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      const Vec2 p =
          lo + Vec2((static_cast<double>(i) + 0.5) * step, (static_cast<double>(j) + 0.5) * step);
      if (!contains(wall, p)) continue;
      ++inside;
      if (!covered(p)) ++empty;
    }
  }
  return inside == 0 ? 0.0 : static_cast<double>(empty) / static_cast<double>(inside);
}

}  // namespace turgor::geometry
