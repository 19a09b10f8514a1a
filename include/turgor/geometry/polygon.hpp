#pragma once
/// \file
/// Shape descriptors of a cell outline.
///
/// A cell wall is handed in as a closed polygon: a `std::span<const Vec2>` of vertices in
/// order, the last vertex joined back to the first. Counter-clockwise and clockwise order are
/// both accepted and give the same (unsigned) descriptors; only `signed_area` sees the
/// orientation. Repeating the first vertex at the end, or repeating a vertex consecutively, is
/// harmless: such zero-length edges add nothing to any descriptor. The polygon is assumed to be
/// simple (not self-intersecting); for a self-intersecting outline the area-based quantities
/// are the signed-area sums of its loops and carry no particular meaning.
///
/// Lengths come out in the unit of the coordinates (m in turgor), areas in that unit squared;
/// nothing here depends on the unit. Descriptors that divide by the area (centroid, ellipse fit,
/// ratios) throw `ParameterError` for a polygon with fewer than 3 vertices ("polygon vertex
/// count") or with zero area ("polygon area"). Zero area means |A| <= 1e-12 P^2, P the
/// perimeter, so the test is scale-free and also catches collinear outlines whose shoelace sum is
/// only rounding noise.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"

namespace turgor::geometry {

/// Polygon span type used throughout this header.
using PolygonView = std::span<const Vec2>;

namespace detail {

/// Relative threshold below which |A| / P^2 counts as zero area.
inline constexpr double zero_area_tolerance = 1e-12;

inline void require_vertex_count(PolygonView poly) {
  if (poly.size() < 3) {
    throw ParameterError("polygon vertex count", static_cast<double>(poly.size()), "[3, inf)");
  }
}

[[nodiscard]] inline const Vec2& next_vertex(PolygonView poly, std::size_t i) noexcept {
  return poly[i + 1 == poly.size() ? 0 : i + 1];
}

/// Shoelace sum 2A (signed, positive for counter-clockwise), with coordinates taken relative to
/// the first vertex so that a cell far from the origin loses no precision.
[[nodiscard]] inline double twice_signed_area(PolygonView poly) noexcept {
  const Vec2& o = poly[0];
  double s = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i] - o;
    const Vec2 b = next_vertex(poly, i) - o;
    s += cross(a, b);
  }
  return s;
}

[[nodiscard]] inline double perimeter_unchecked(PolygonView poly) noexcept {
  double p = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) p += (next_vertex(poly, i) - poly[i]).norm();
  return p;
}

/// Signed area of a polygon after checking that it has >= 3 vertices and non-zero area.
[[nodiscard]] inline double checked_signed_area(PolygonView poly) {
  require_vertex_count(poly);
  const double a = 0.5 * twice_signed_area(poly);
  const double p = perimeter_unchecked(poly);
  if (!(std::abs(a) > zero_area_tolerance * p * p)) {
    throw ParameterError("polygon area", a, "|A| > 1e-12 * perimeter^2");
  }
  return a;
}

/// Area, centroid and area-normalised central second moments of the polygon region.
struct AreaMoments {
  double signed_area;  ///< A (positive for counter-clockwise order)
  Vec2 centroid;       ///< (1/A) integral of x dA
  double xx;           ///< (1/A) integral of (x - cx)^2 dA
  double yy;           ///< (1/A) integral of (y - cy)^2 dA
  double xy;           ///< (1/A) integral of (x - cx)(y - cy) dA
};

/// Exact moments of the polygon region via Green's theorem (edge sums), not vertex averages.
/// Two passes: area and centroid relative to the first vertex, then the second moments relative
/// to the centroid, so the central moments carry no cancellation.
[[nodiscard]] inline AreaMoments area_moments(PolygonView poly) {
  const double a = checked_signed_area(poly);
  const Vec2& o = poly[0];
  double sx = 0.0;
  double sy = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 p = poly[i] - o;
    const Vec2 q = next_vertex(poly, i) - o;
    const double c = cross(p, q);
    sx += (p.x() + q.x()) * c;
    sy += (p.y() + q.y()) * c;
  }
  const Vec2 centroid = o + Vec2(sx, sy) / (6.0 * a);

  double sxx = 0.0;
  double syy = 0.0;
  double sxy = 0.0;
  double s = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 p = poly[i] - centroid;
    const Vec2 q = next_vertex(poly, i) - centroid;
    const double c = cross(p, q);
    s += c;
    sxx += (p.x() * p.x() + p.x() * q.x() + q.x() * q.x()) * c;
    syy += (p.y() * p.y() + p.y() * q.y() + q.y() * q.y()) * c;
    sxy += (p.x() * q.y() + 2.0 * p.x() * p.y() + 2.0 * q.x() * q.y() + q.x() * p.y()) * c;
  }
  // integral x^2 dA = sxx / 12, integral xy dA = sxy / 24, A = s / 2 (all signed alike, so the
  // ratios are orientation-free). Residual first moments about the centroid are rounding noise.
  return AreaMoments{a, centroid, sxx / (6.0 * s), syy / (6.0 * s), sxy / (12.0 * s)};
}

}  // namespace detail

/// Signed area [m^2] by the shoelace formula: positive when the vertices run counter-clockwise,
/// negative when clockwise. Requires >= 3 vertices; a degenerate polygon returns ~0.
[[nodiscard]] inline double signed_area(PolygonView poly) {
  detail::require_vertex_count(poly);
  return 0.5 * detail::twice_signed_area(poly);
}

/// Enclosed area A = |signed_area| [m^2]. Requires >= 3 vertices.
[[nodiscard]] inline double area(PolygonView poly) { return std::abs(signed_area(poly)); }

/// Perimeter P [m]: sum of the edge lengths including the closing edge. Requires >= 3 vertices.
[[nodiscard]] inline double perimeter(PolygonView poly) {
  detail::require_vertex_count(poly);
  return detail::perimeter_unchecked(poly);
}

/// Area centroid (1/A) integral of x dA [m] of the enclosed region (not the vertex mean).
/// Throws for fewer than 3 vertices or zero area.
[[nodiscard]] inline Vec2 centroid(PolygonView poly) {
  const double a = detail::checked_signed_area(poly);
  const Vec2& o = poly[0];
  double sx = 0.0;
  double sy = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 p = poly[i] - o;
    const Vec2 q = detail::next_vertex(poly, i) - o;
    const double c = cross(p, q);
    sx += (p.x() + q.x()) * c;
    sy += (p.y() + q.y()) * c;
  }
  return o + Vec2(sx, sy) / (6.0 * a);
}

/// Equivalent diameter D = sqrt(4 A / pi) [m]: the diameter of the circle with the polygon's
/// area. The paper calls this the "Feret diameter"; it is an area-equivalent diameter, not a
/// caliper (maximum projected) width. Requires >= 3 vertices; zero area gives 0.
[[nodiscard]] inline double equivalent_diameter(PolygonView poly) {
  return std::sqrt(4.0 * area(poly) / pi);
}

/// Roundness R = 4 pi A / P^2 (dimensionless): 1 for a circle, pi/4 for a square, smaller for
/// elongated or wrinkled outlines. Throws for fewer than 3 vertices or zero area.
[[nodiscard]] inline double roundness(PolygonView poly) {
  const double a = std::abs(detail::checked_signed_area(poly));
  const double p = detail::perimeter_unchecked(poly);
  return 4.0 * pi * a / (p * p);
}

/// Best-fit ellipse in the convention of ImageJ's "Fit Ellipse" measurement.
struct EllipseFit {
  double major;  ///< full major axis length 2a [m] (a diameter, not a semi-axis)
  double minor;  ///< full minor axis length 2b [m]
  /// Direction of the major axis [rad] in (-pi/2, pi/2], counter-clockwise from +x in the
  /// polygon's own (y-up) frame. ImageJ reports degrees in [0, 180) in image coordinates
  /// (y down), so its angle is the negative of this one modulo 180 degrees. For a region with
  /// isotropic moments (circle, square, regular polygon) the direction is undefined: when
  /// (l1 - l2) <= 1e-12 (l1 + l2) the angle is set to 0 instead of reporting rounding noise.
  double angle;
};

/// Ellipse with the polygon's area A whose orientation and axis ratio are those of the region's
/// second central area moments. With l1 >= l2 the eigenvalues of the area-normalised central
/// second-moment matrix [[Mxx, Mxy], [Mxy, Myy]] (computed exactly from the polygon edges):
///
///   major / minor = sqrt(l1 / l2),   pi * major * minor / 4 = A,
///
/// and the angle is the direction of the eigenvector of l1. For an exact ellipse with
/// semi-axes a >= b this returns major = 2a, minor = 2b; for a w x h rectangle, major/minor =
/// w/h. Throws for fewer than 3 vertices or zero area.
[[nodiscard]] inline EllipseFit fit_ellipse(PolygonView poly) {
  constexpr double isotropy_tolerance = 1e-12;
  const detail::AreaMoments m = detail::area_moments(poly);
  const double mean = 0.5 * (m.xx + m.yy);
  const double radius = std::hypot(0.5 * (m.xx - m.yy), m.xy);
  const double l1 = mean + radius;
  const double l2 = mean - radius;
  if (!(l2 > 0.0)) {
    // Only reachable for a self-intersecting outline whose loops cancel.
    throw ParameterError("polygon second moment", l2, "(0, inf)");
  }
  const double a = std::abs(m.signed_area);
  const double d = std::sqrt(4.0 * a / pi);  // major * minor = d^2
  const double q = std::sqrt(std::sqrt(l1 / l2));  // sqrt(major / minor)
  double angle = 0.5 * std::atan2(2.0 * m.xy, m.xx - m.yy);
  if (angle <= -0.5 * pi) angle += pi;  // atan2 may return -pi for a signed zero
  if (radius <= isotropy_tolerance * mean) angle = 0.0;
  return EllipseFit{d * q, d / q, angle};
}

/// Elongation EL = major / minor of the fitted ellipse (dimensionless, >= 1).
///
/// Naming note: the paper's footnotes 5 and 6 define "elongation" and "compactness" with their
/// names swapped. The convention here (EL = major/minor, C = D/major) is the one its data
/// follow: fresh apple tissue has EL0 = 1.45 and C0 = 0.84.
[[nodiscard]] inline double elongation(PolygonView poly) {
  const EllipseFit e = fit_ellipse(poly);
  return e.major / e.minor;
}

/// Compactness C = sqrt(4 A / pi) / major = D / major (dimensionless, in (0, 1]; 1 for a
/// region with isotropic second moments). Equivalently C = sqrt(minor / major) = 1/sqrt(EL).
/// See `elongation` for the naming swap in the paper.
[[nodiscard]] inline double compactness(PolygonView poly) {
  const EllipseFit e = fit_ellipse(poly);
  return std::sqrt(4.0 * area(poly) / pi) / e.major;
}

/// Convex hull of a point set by Andrew's monotone chain: the hull vertices in
/// counter-clockwise order, starting from the lexicographically smallest (x, then y) point,
/// without repeating the first. Duplicate points are merged and points on a hull edge
/// (collinear, exactly) are dropped. Any number of points is accepted: 0, 1 or 2 distinct
/// points (or all collinear) give a hull of at most 2 points.
[[nodiscard]] inline std::vector<Vec2> convex_hull(PolygonView points) {
  std::vector<Vec2> p(points.begin(), points.end());
  const auto less = [](const Vec2& u, const Vec2& v) {
    return u.x() < v.x() || (u.x() == v.x() && u.y() < v.y());
  };
  std::sort(p.begin(), p.end(), less);
  p.erase(std::unique(p.begin(), p.end(), [](const Vec2& u, const Vec2& v) { return u == v; }),
          p.end());
  const std::size_t n = p.size();
  if (n < 3) return p;

  // Turn o -> a -> b: > 0 for a left (counter-clockwise) turn.
  const auto turn = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    const Vec2 oa = a - o;
    const Vec2 ob = b - o;
    return cross(oa, ob);
  };
  std::vector<Vec2> h(2 * n);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {  // lower chain
    while (k >= 2 && turn(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = n - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && turn(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);  // the last point equals the first
  return h;
}

/// Solidity S = A / A_hull (dimensionless, in (0, 1]; 1 for a convex polygon), A_hull the area of
/// the convex hull of the vertices. Clamped to 1 against rounding. Throws for fewer than 3
/// vertices or zero area.
[[nodiscard]] inline double solidity(PolygonView poly) {
  const double a = std::abs(detail::checked_signed_area(poly));
  const std::vector<Vec2> hull = convex_hull(poly);
  const double hull_area = std::abs(0.5 * detail::twice_signed_area(hull));
  return std::min(1.0, a / hull_area);
}

/// Number of reflex vertices: vertices where the outline turns against its own orientation
/// (interior angle > 180 degrees). With e1 the edge into the vertex and e2 the edge out of it,
/// a vertex counts when s * cross(e1, e2) < -eps |e1| |e2|, s = sign of the signed area, i.e.
/// when the turn is clockwise in a counter-clockwise outline by more than asin(eps). The default
/// eps = 0 counts every strictly reflex vertex, including ones that are reflex only by rounding
/// on a straight run of the outline; pass e.g. eps = 1e-9 to ignore those. Consecutive repeated
/// vertices are merged first, so a repeated closing vertex does not hide a turn. Throws for
/// fewer than 3 vertices, zero area or eps < 0.
[[nodiscard]] inline int concave_vertex_count(PolygonView poly, double eps = 0.0) {
  turgor::detail::require_non_negative("concave vertex tolerance eps", eps);
  const double s = detail::checked_signed_area(poly) > 0.0 ? 1.0 : -1.0;
  std::vector<Vec2> v;
  v.reserve(poly.size());
  for (const Vec2& p : poly) {
    if (v.empty() || p != v.back()) v.push_back(p);
  }
  while (v.size() > 1 && v.back() == v.front()) v.pop_back();
  const std::size_t n = v.size();
  int count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& prev = v[i == 0 ? n - 1 : i - 1];
    const Vec2& next = v[i + 1 == n ? 0 : i + 1];
    const Vec2 e1 = v[i] - prev;
    const Vec2 e2 = next - v[i];
    if (s * cross(e1, e2) < -eps * e1.norm() * e2.norm()) ++count;
  }
  return count;
}

/// Number of folds (wrinkles) of an outline: the pockets between it and its convex hull that
/// are deeper than `depth_fraction` times the equivalent diameter sqrt(4A/pi). Each hull edge
/// spans a run of outline vertices; a run whose farthest vertex lies more than that depth
/// inside the edge's line is one fold. A convex outline has 0; an outline with k lobes pressed
/// in has k. The depth threshold keeps grid-scale roughness (a vertex a fraction of a spacing
/// off the hull) from counting: the default 2 % is, at 96 wall particles, about a third of a
/// particle spacing of a fresh cell. It counts pockets, not dents: two dents under one hull
/// edge, with a ridge between them that does not reach the hull, are one fold, and outline
/// points exactly on a hull edge do not split it. Throws for fewer than 3 vertices, zero area
/// or a depth_fraction outside (0, 1).
[[nodiscard]] inline int fold_count(PolygonView poly, double depth_fraction = 0.02) {
  const double a = std::abs(detail::checked_signed_area(poly));
  if (!(depth_fraction > 0.0 && depth_fraction < 1.0))
    throw ParameterError("fold depth fraction", depth_fraction, "(0, 1)");
  const double depth = depth_fraction * std::sqrt(4.0 * a / pi);
  const std::vector<Vec2> hull = convex_hull(poly);
  if (hull.size() < 3) return 0;
  // Outline vertices that are hull vertices, in outline order.
  const std::size_t n = poly.size();
  std::vector<std::size_t> on_hull;
  for (std::size_t i = 0; i < n; ++i)
    if (std::find(hull.begin(), hull.end(), poly[i]) != hull.end()) on_hull.push_back(i);
  if (on_hull.size() < 2) return 0;
  int folds = 0;
  for (std::size_t h = 0; h < on_hull.size(); ++h) {
    const std::size_t i0 = on_hull[h];
    const std::size_t i1 = on_hull[(h + 1) % on_hull.size()];
    const Vec2 e = poly[i1] - poly[i0];
    const double len = e.norm();
    if (!(len > 0.0)) continue;
    double deepest = 0.0;
    for (std::size_t i = (i0 + 1) % n; i != i1; i = (i + 1) % n)
      deepest = std::max(deepest, std::abs(cross(e, poly[i] - poly[i0])) / len);
    if (deepest > depth) ++folds;
  }
  return folds;
}

/// Point-in-polygon test by the even-odd (crossing-number) rule with half-open edges: a
/// horizontal ray from `point` towards +x is intersected with every edge, counting an edge
/// only when exactly one of its end points lies strictly above the point. For a simple polygon
/// this equals the non-zero winding rule; for a self-intersecting one, regions covered twice
/// count as outside. Points exactly on the boundary (to rounding) may be reported either way;
/// callers that need a definite answer there must measure the distance to the wall
/// themselves. Requires >= 3 vertices; a zero-area polygon contains (essentially) nothing.
[[nodiscard]] inline bool contains(PolygonView poly, const Vec2& point) {
  detail::require_vertex_count(poly);
  bool inside = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > point.y()) != (b.y() > point.y())) {
      const double x_cross = a.x() + (b.x() - a.x()) * (point.y() - a.y()) / (b.y() - a.y());
      if (point.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

/// All shape descriptors of one outline (the quantities the paper tracks during drying).
struct ShapeMetrics {
  double area;            ///< A [m^2]
  double perimeter;       ///< P [m]
  double feret_diameter;  ///< equivalent diameter sqrt(4A/pi) [m] (the paper's "Feret diameter")
  double roundness;       ///< 4 pi A / P^2
  double major_axis;      ///< fitted-ellipse major axis [m] (full length)
  double minor_axis;      ///< fitted-ellipse minor axis [m] (full length)
  double elongation;      ///< major / minor
  double compactness;     ///< feret_diameter / major
  double solidity;        ///< A / A_convex_hull
  int concave_vertices;   ///< reflex vertex count, eps = 0
  int folds;              ///< fold_count with its default depth (2 % of the equivalent diameter)
};

/// Computes every `ShapeMetrics` field, each as defined by the function of the same meaning
/// above. Throws for fewer than 3 vertices or zero area.
[[nodiscard]] inline ShapeMetrics measure(PolygonView poly) {
  const EllipseFit e = fit_ellipse(poly);  // checks the input
  const double a = area(poly);
  const double p = perimeter(poly);
  const double d = std::sqrt(4.0 * a / pi);
  const std::vector<Vec2> hull = convex_hull(poly);
  const double hull_area = std::abs(0.5 * detail::twice_signed_area(hull));
  return ShapeMetrics{a,
                      p,
                      d,
                      4.0 * pi * a / (p * p),
                      e.major,
                      e.minor,
                      e.major / e.minor,
                      d / e.major,
                      std::min(1.0, a / hull_area),
                      concave_vertex_count(poly),
                      fold_count(poly)};
}

}  // namespace turgor::geometry
