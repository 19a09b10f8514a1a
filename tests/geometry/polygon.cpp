// Shape descriptors checked against closed forms of the sampled shapes.
#include "turgor/geometry/polygon.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"

namespace g = turgor::geometry;
using turgor::pi;
using turgor::Vec2;

namespace {

/// Ellipse with semi-axes a (along the rotated x axis) and b, rotated by theta about c,
/// sampled at n equal steps of the parametric angle, counter-clockwise.
std::vector<Vec2> ellipse(std::size_t n, double a, double b, double theta = 0.0,
                          Vec2 c = Vec2::Zero()) {
  std::vector<Vec2> v;
  const double ct = std::cos(theta);
  const double st = std::sin(theta);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2.0 * pi * static_cast<double>(i) / static_cast<double>(n);
    const double x = a * std::cos(t);
    const double y = b * std::sin(t);
    v.emplace_back(c.x() + ct * x - st * y, c.y() + st * x + ct * y);
  }
  return v;
}

/// Star with 2n vertices: radius r1 at angles 2 pi k / n, r2 halfway between.
std::vector<Vec2> star(std::size_t n, double r1, double r2) {
  std::vector<Vec2> v;
  for (std::size_t k = 0; k < 2 * n; ++k) {
    const double t = pi * static_cast<double>(k) / static_cast<double>(n);
    const double r = k % 2 == 0 ? r1 : r2;
    v.emplace_back(r * std::cos(t), r * std::sin(t));
  }
  return v;
}

std::vector<Vec2> rectangle(double w, double h) {
  return {Vec2(0.0, 0.0), Vec2(w, 0.0), Vec2(w, h), Vec2(0.0, h)};
}

std::vector<Vec2> transformed(const std::vector<Vec2>& p, double theta, const Vec2& shift) {
  const double ct = std::cos(theta);
  const double st = std::sin(theta);
  std::vector<Vec2> out;
  for (const Vec2& q : p) out.emplace_back(ct * q.x() - st * q.y() + shift.x(),
                                           st * q.x() + ct * q.y() + shift.y());
  return out;
}

/// Angles of an axis are defined modulo pi.
double axis_angle_difference(double a, double b) {
  double d = std::fmod(a - b, pi);
  if (d > 0.5 * pi) d -= pi;
  if (d < -0.5 * pi) d += pi;
  return std::abs(d);
}

void check_same_metrics(const g::ShapeMetrics& m, const g::ShapeMetrics& r, double tol) {
  CHECK(r.area == turgor::test::approx(m.area).epsilon(tol));
  CHECK(r.perimeter == turgor::test::approx(m.perimeter).epsilon(tol));
  CHECK(r.feret_diameter == turgor::test::approx(m.feret_diameter).epsilon(tol));
  CHECK(r.roundness == turgor::test::approx(m.roundness).epsilon(tol));
  CHECK(r.major_axis == turgor::test::approx(m.major_axis).epsilon(tol));
  CHECK(r.minor_axis == turgor::test::approx(m.minor_axis).epsilon(tol));
  CHECK(r.elongation == turgor::test::approx(m.elongation).epsilon(tol));
  CHECK(r.compactness == turgor::test::approx(m.compactness).epsilon(tol));
  CHECK(r.solidity == turgor::test::approx(m.solidity).epsilon(tol));
  CHECK(r.concave_vertices == m.concave_vertices);
}

}  // namespace

TEST_CASE("sampled circle: exact polygon closed forms and circle limits") {
  const double r = 3.0e-5;  // 30 um, a cell-sized radius
  for (std::size_t n : {64u, 1024u, 8192u}) {
    CAPTURE(n);
    const auto c = ellipse(n, r, r, 0.0, Vec2(1e-4, -2e-4));
    const double nd = static_cast<double>(n);
    const double a_exact = 0.5 * nd * r * r * std::sin(2.0 * pi / nd);
    const double p_exact = 2.0 * nd * r * std::sin(pi / nd);
    CHECK(g::signed_area(c) == turgor::test::approx(a_exact).epsilon(1e-12));
    CHECK(g::area(c) == turgor::test::approx(a_exact).epsilon(1e-12));
    CHECK(g::perimeter(c) == turgor::test::approx(p_exact).epsilon(1e-12));
    CHECK(g::equivalent_diameter(c) == turgor::test::approx(std::sqrt(4.0 * a_exact / pi)).epsilon(1e-12));
    CHECK(g::roundness(c) ==
          turgor::test::approx(4.0 * pi * a_exact / (p_exact * p_exact)).epsilon(1e-12));
    const Vec2 cen = g::centroid(c);
    CHECK(std::abs(cen.x() - 1e-4) < 1e-12 * r);
    CHECK(std::abs(cen.y() + 2e-4) < 1e-12 * r);

    const g::EllipseFit e = g::fit_ellipse(c);
    CHECK(e.major == turgor::test::approx(e.minor).epsilon(1e-10));
    CHECK(0.25 * pi * e.major * e.minor == turgor::test::approx(a_exact).epsilon(1e-12));
    CHECK(g::elongation(c) == turgor::test::approx(1.0).epsilon(1e-10));
    CHECK(g::compactness(c) == turgor::test::approx(1.0).epsilon(1e-10));
    CHECK(g::solidity(c) == turgor::test::approx(1.0).epsilon(1e-12));
    CHECK(g::concave_vertex_count(c) == 0);
    CHECK(g::convex_hull(c).size() == n);
  }
  // The limits themselves.
  const auto c = ellipse(8192, r, r);
  CHECK(g::area(c) == turgor::test::approx(pi * r * r).epsilon(1e-6));
  CHECK(g::perimeter(c) == turgor::test::approx(2.0 * pi * r).epsilon(1e-6));
  CHECK(g::roundness(c) == turgor::test::approx(1.0).epsilon(1e-6));
  CHECK(g::fit_ellipse(c).major == turgor::test::approx(2.0 * r).epsilon(1e-6));
}

TEST_CASE("rotated ellipse: fit recovers axes and angle") {
  const double a = 2.0;
  const double b = 1.0;
  const std::size_t n = 4096;
  const double nd = static_cast<double>(n);
  for (double theta : {0.0, 0.3, -1.2, 1.5, 2.0, pi / 2.0}) {
    CAPTURE(theta);
    const auto p = ellipse(n, a, b, theta, Vec2(5.0, 7.0));
    // The sampled ellipse is an affine image of a regular n-gon, whose second moments are
    // isotropic, so its axis ratio is exactly a/b and its area n a b sin(2 pi / n) / 2.
    const double area_exact = 0.5 * nd * a * b * std::sin(2.0 * pi / nd);
    const double major_exact = std::sqrt(4.0 * area_exact / pi * a / b);
    const g::EllipseFit e = g::fit_ellipse(p);
    CHECK(e.major == turgor::test::approx(major_exact).epsilon(1e-10));
    CHECK(e.minor == turgor::test::approx(major_exact * b / a).epsilon(1e-10));
    CHECK(e.major == turgor::test::approx(2.0 * a).epsilon(1e-5));
    CHECK(e.minor == turgor::test::approx(2.0 * b).epsilon(1e-5));
    CHECK(e.angle > -0.5 * pi);
    CHECK(e.angle <= 0.5 * pi);
    CHECK(axis_angle_difference(e.angle, theta) < 1e-10);
    CHECK(g::elongation(p) == turgor::test::approx(a / b).epsilon(1e-10));
    CHECK(g::compactness(p) == turgor::test::approx(std::sqrt(b / a)).epsilon(1e-10));

    // Ramanujan's second approximation of the ellipse perimeter (error ~1e-12 here).
    const double h = (a - b) * (a - b) / ((a + b) * (a + b));
    const double perim = pi * (a + b) * (1.0 + 3.0 * h / (10.0 + std::sqrt(4.0 - 3.0 * h)));
    CHECK(g::perimeter(p) == turgor::test::approx(perim).epsilon(1e-6));
    CHECK(g::roundness(p) == turgor::test::approx(4.0 * pi * pi * a * b / (perim * perim)).epsilon(1e-6));
    CHECK(g::solidity(p) == turgor::test::approx(1.0).epsilon(1e-12));
    CHECK(g::concave_vertex_count(p) == 0);
  }
  // Angles reported in (-pi/2, pi/2].
  CHECK(g::fit_ellipse(ellipse(n, a, b, 2.0)).angle == turgor::test::approx(2.0 - pi).epsilon(1e-10));
  CHECK(g::fit_ellipse(ellipse(n, a, b, pi / 2.0)).angle ==
        turgor::test::approx(pi / 2.0).epsilon(1e-10));
}

TEST_CASE("square and rectangle: exact moments") {
  const double s = 2.5;
  const auto sq = rectangle(s, s);
  CHECK(g::area(sq) == turgor::test::approx(s * s).epsilon(1e-15));
  CHECK(g::perimeter(sq) == turgor::test::approx(4.0 * s).epsilon(1e-15));
  CHECK(g::roundness(sq) == turgor::test::approx(pi / 4.0).epsilon(1e-15));
  const Vec2 c = g::centroid(sq);
  CHECK(c.x() == turgor::test::approx(0.5 * s).epsilon(1e-15));
  CHECK(c.y() == turgor::test::approx(0.5 * s).epsilon(1e-15));
  const g::EllipseFit es = g::fit_ellipse(sq);
  CHECK(es.major == turgor::test::approx(2.0 * s / std::sqrt(pi)).epsilon(1e-14));
  CHECK(es.minor == turgor::test::approx(2.0 * s / std::sqrt(pi)).epsilon(1e-14));
  CHECK(g::compactness(sq) == turgor::test::approx(1.0).epsilon(1e-14));
  CHECK(g::solidity(sq) == 1.0);
  CHECK(g::concave_vertex_count(sq) == 0);

  const double w = 3.0;
  const double h = 0.75;
  for (double theta : {0.0, 0.4, -0.9}) {
    CAPTURE(theta);
    const auto r = transformed(rectangle(w, h), theta, Vec2(-1.0, 4.0));
    const g::EllipseFit e = g::fit_ellipse(r);
    // Area-normalised moments w^2/12 and h^2/12: ratio w/h, product 4 w h / pi.
    CHECK(e.major / e.minor == turgor::test::approx(w / h).epsilon(1e-13));
    CHECK(e.major == turgor::test::approx(2.0 * w / std::sqrt(pi)).epsilon(1e-13));
    CHECK(e.minor == turgor::test::approx(2.0 * h / std::sqrt(pi)).epsilon(1e-13));
    CHECK(axis_angle_difference(e.angle, theta) < 1e-13);
    CHECK(g::elongation(r) == turgor::test::approx(w / h).epsilon(1e-13));
    CHECK(g::compactness(r) == turgor::test::approx(std::sqrt(h / w)).epsilon(1e-13));
    CHECK(g::roundness(r) == turgor::test::approx(4.0 * pi * w * h / (4.0 * (w + h) * (w + h))));
  }
}

TEST_CASE("regular hexagon") {
  const double s = 1.7;
  const auto hex = ellipse(6, s, s, 0.1);  // circumradius equals the side
  CHECK(g::area(hex) == turgor::test::approx(1.5 * std::sqrt(3.0) * s * s).epsilon(1e-14));
  CHECK(g::perimeter(hex) == turgor::test::approx(6.0 * s).epsilon(1e-14));
  CHECK(g::roundness(hex) == turgor::test::approx(pi / (2.0 * std::sqrt(3.0))).epsilon(1e-14));
  CHECK(g::equivalent_diameter(hex) ==
        turgor::test::approx(std::sqrt(6.0 * std::sqrt(3.0) / pi) * s).epsilon(1e-14));
  CHECK(g::elongation(hex) == turgor::test::approx(1.0).epsilon(1e-12));
  CHECK(g::fit_ellipse(hex).angle == 0.0);  // isotropic: direction undefined, reported as 0
  CHECK(g::solidity(hex) == turgor::test::approx(1.0).epsilon(1e-14));
  CHECK(g::concave_vertex_count(hex) == 0);
}

TEST_CASE("star polygon: area, hull, solidity, reflex vertices") {
  const double r1 = 2.0;
  for (std::size_t n : {3u, 5u, 12u}) {
    const double nd = static_cast<double>(n);
    const double r2 = 0.5 * r1 * std::cos(pi / nd);  // well inside the hull
    CAPTURE(n);
    const auto st = star(n, r1, r2);
    const double a_exact = nd * r1 * r2 * std::sin(pi / nd);
    const double hull_area = 0.5 * nd * r1 * r1 * std::sin(2.0 * pi / nd);
    CHECK(g::area(st) == turgor::test::approx(a_exact).epsilon(1e-14));
    const auto hull = g::convex_hull(st);
    CHECK(hull.size() == n);
    for (const Vec2& v : hull) CHECK(v.norm() == turgor::test::approx(r1).epsilon(1e-14));
    CHECK(g::signed_area(hull) == turgor::test::approx(hull_area).epsilon(1e-14));  // counter-clockwise
    CHECK(g::solidity(st) == turgor::test::approx(r2 / (r1 * std::cos(pi / nd))).epsilon(1e-13));
    CHECK(g::concave_vertex_count(st) == static_cast<int>(n));
    CHECK(g::elongation(st) == turgor::test::approx(1.0).epsilon(1e-12));
    const Vec2 c = g::centroid(st);
    CHECK(c.norm() < 1e-14);
  }
}

TEST_CASE("orientation independence") {
  const std::vector<std::vector<Vec2>> shapes = {ellipse(300, 2.0, 0.7, 0.6), star(7, 1.0, 0.4),
                                                 rectangle(1.0, 3.0), ellipse(6, 1.0, 1.0)};
  for (const auto& p : shapes) {
    std::vector<Vec2> rev(p.rbegin(), p.rend());
    CHECK(g::signed_area(rev) == turgor::test::approx(-g::signed_area(p)).epsilon(1e-13));
    check_same_metrics(g::measure(p), g::measure(rev), 1e-12);
    CHECK(axis_angle_difference(g::fit_ellipse(p).angle, g::fit_ellipse(rev).angle) < 1e-10);
  }
}

TEST_CASE("translation and rotation invariance") {
  const std::vector<std::vector<Vec2>> shapes = {ellipse(300, 2e-5, 0.7e-5, 0.6), star(7, 1.0, 0.4),
                                                 rectangle(1.0, 3.0)};
  for (const auto& p : shapes) {
    const g::ShapeMetrics m = g::measure(p);
    const double scale = std::sqrt(m.area);
    for (double theta : {0.7, -2.1}) {
      const auto q = transformed(p, theta, Vec2(123.0 * scale, -45.0 * scale));
      check_same_metrics(m, g::measure(q), 1e-9);
      if (m.elongation > 1.01) {  // the axis direction of an isotropic shape is undefined
        CHECK(axis_angle_difference(g::fit_ellipse(q).angle, g::fit_ellipse(p).angle + theta) <
              1e-9);
      }
      const Vec2 c = g::centroid(p);
      const Vec2 cq = g::centroid(q);
      const Vec2 expect(std::cos(theta) * c.x() - std::sin(theta) * c.y() + 123.0 * scale,
                        std::sin(theta) * c.x() + std::cos(theta) * c.y() - 45.0 * scale);
      CHECK((cq - expect).norm() < 1e-10 * scale);
    }
  }
}

TEST_CASE("measure agrees with the single-quantity functions") {
  const auto p = star(5, 1.0, 0.6);
  const g::ShapeMetrics m = g::measure(p);
  CHECK(m.area == g::area(p));
  CHECK(m.perimeter == g::perimeter(p));
  CHECK(m.feret_diameter == turgor::test::approx(g::equivalent_diameter(p)));
  CHECK(m.roundness == turgor::test::approx(g::roundness(p)));
  CHECK(m.major_axis == g::fit_ellipse(p).major);
  CHECK(m.minor_axis == g::fit_ellipse(p).minor);
  CHECK(m.elongation == turgor::test::approx(g::elongation(p)));
  CHECK(m.compactness == turgor::test::approx(g::compactness(p)));
  CHECK(m.solidity == g::solidity(p));
  CHECK(m.concave_vertices == g::concave_vertex_count(p));
}

TEST_CASE("repeated and collinear vertices") {
  // Closing vertex repeated, a duplicated vertex and a midpoint on an edge of a square.
  const std::vector<Vec2> sq = {Vec2(0, 0), Vec2(0.5, 0), Vec2(1, 0), Vec2(1, 0),
                                Vec2(1, 1), Vec2(0, 1),   Vec2(0, 0)};
  CHECK(g::area(sq) == 1.0);
  CHECK(g::perimeter(sq) == 4.0);
  CHECK(g::concave_vertex_count(sq) == 0);
  CHECK(g::solidity(sq) == 1.0);
  CHECK(g::convex_hull(sq).size() == 4);
  CHECK(g::fit_ellipse(sq).major == turgor::test::approx(2.0 / std::sqrt(pi)));

  // An L shape with one reflex corner, the reflex corner duplicated.
  const std::vector<Vec2> ell = {Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(1, 1),
                                 Vec2(1, 1), Vec2(1, 2), Vec2(0, 2)};
  CHECK(g::area(ell) == 3.0);
  CHECK(g::concave_vertex_count(ell) == 1);
  CHECK(g::solidity(ell) == turgor::test::approx(3.0 / 3.5));
  // Centroid of the L: (1/3) * [(1, 0.5) * 2 + (0.5, 1.5) * 1].
  const Vec2 c = g::centroid(ell);
  CHECK(c.x() == turgor::test::approx(2.5 / 3.0));
  CHECK(c.y() == turgor::test::approx(2.5 / 3.0));
  // The L is symmetric about y = x, so its major axis is at -45 or +45 degrees: with
  // moments Mxx = Myy = 11/36 and Mxy = -1/9 (about the centroid), the major axis is at -pi/4.
  const g::EllipseFit e = g::fit_ellipse(ell);
  CHECK(e.angle == turgor::test::approx(-pi / 4.0));
  CHECK(e.major / e.minor ==
        turgor::test::approx(std::sqrt((11.0 / 36.0 + 1.0 / 9.0) / (11.0 / 36.0 - 1.0 / 9.0))));

  // Convex hull of collinear / duplicate point sets.
  const std::vector<Vec2> line = {Vec2(0, 0), Vec2(1, 1), Vec2(2, 2), Vec2(1, 1)};
  const auto hl = g::convex_hull(line);
  REQUIRE(hl.size() == 2);
  CHECK(hl[0] == Vec2(0, 0));
  CHECK(hl[1] == Vec2(2, 2));
  CHECK(g::convex_hull(std::vector<Vec2>{Vec2(1, 1), Vec2(1, 1)}).size() == 1);
  CHECK(g::convex_hull(std::vector<Vec2>{}).empty());
}

TEST_CASE("concave tolerance") {
  // A nearly straight edge bent inward by a tiny angle.
  const std::vector<Vec2> p = {Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(2, 2), Vec2(1, 1e-12),
                               Vec2(0, 2)};
  CHECK(g::concave_vertex_count(p) == 1);  // the notch tip at (1, 1e-12); (1, 0) is straight
  const std::vector<Vec2> q = {Vec2(0, 0), Vec2(1, 1e-12), Vec2(2, 0), Vec2(2, 1), Vec2(0, 1)};
  CHECK(g::concave_vertex_count(q) == 1);          // reflex by ~2e-12 rad
  CHECK(g::concave_vertex_count(q, 1e-9) == 0);    // ignored with a tolerance
  CHECK_THROWS_AS((void)g::concave_vertex_count(q, -1.0), turgor::ParameterError);
}

TEST_CASE("contains on convex and star polygons") {
  const auto sq = rectangle(2.0, 1.0);
  CHECK(g::contains(sq, Vec2(1.0, 0.5)));
  CHECK(g::contains(sq, Vec2(1.999, 0.001)));
  CHECK_FALSE(g::contains(sq, Vec2(2.001, 0.5)));
  CHECK_FALSE(g::contains(sq, Vec2(1.0, -0.001)));
  CHECK_FALSE(g::contains(sq, Vec2(-5.0, 0.5)));
  const std::vector<Vec2> rev(sq.rbegin(), sq.rend());
  CHECK(g::contains(rev, Vec2(1.0, 0.5)));
  CHECK_FALSE(g::contains(rev, Vec2(3.0, 0.5)));

  const std::size_t n = 6;
  const double r1 = 2.0;
  const double r2 = 0.8;
  const auto st = star(n, r1, r2);
  CHECK(g::contains(st, Vec2(0.0, 0.0)));
  for (std::size_t k = 0; k < n; ++k) {
    const double t_out = 2.0 * pi * static_cast<double>(k) / static_cast<double>(n);
    const double t_in = t_out + pi / static_cast<double>(n);
    const Vec2 u_out(std::cos(t_out), std::sin(t_out));
    const Vec2 u_in(std::cos(t_in), std::sin(t_in));
    CHECK(g::contains(st, 0.95 * r1 * u_out));       // inside an arm
    CHECK_FALSE(g::contains(st, 1.05 * r1 * u_out));  // beyond a tip
    CHECK(g::contains(st, 0.95 * r2 * u_in));         // inside, below a notch
    CHECK_FALSE(g::contains(st, 1.2 * r2 * u_in));    // in a notch: inside the hull only
    CHECK(g::contains(g::convex_hull(st), 1.2 * r2 * u_in));
  }
}

TEST_CASE("degenerate input throws") {
  const std::vector<Vec2> two = {Vec2(0, 0), Vec2(1, 0)};
  const std::vector<Vec2> line = {Vec2(0, 0), Vec2(1, 0), Vec2(2, 0)};
  const std::vector<Vec2> point = {Vec2(1, 1), Vec2(1, 1), Vec2(1, 1)};
  const std::vector<Vec2> empty;

  const auto param_name = [](auto&& f) -> std::string {
    try {
      f();
    } catch (const turgor::ParameterError& e) {
      return e.parameter();
    }
    return "no throw";
  };
  for (const auto* p : {&two, &empty}) {
    CHECK(param_name([&] { (void)g::signed_area(*p); }) == "polygon vertex count");
    CHECK(param_name([&] { (void)g::area(*p); }) == "polygon vertex count");
    CHECK(param_name([&] { (void)g::perimeter(*p); }) == "polygon vertex count");
    CHECK(param_name([&] { (void)g::centroid(*p); }) == "polygon vertex count");
    CHECK(param_name([&] { (void)g::fit_ellipse(*p); }) == "polygon vertex count");
    CHECK(param_name([&] { (void)g::measure(*p); }) == "polygon vertex count");
    CHECK(param_name([&] { (void)g::contains(*p, Vec2(0, 0)); }) == "polygon vertex count");
  }
  for (const auto* p : {&line, &point}) {
    CHECK(g::area(*p) == 0.0);
    CHECK(param_name([&] { (void)g::centroid(*p); }) == "polygon area");
    CHECK(param_name([&] { (void)g::roundness(*p); }) == "polygon area");
    CHECK(param_name([&] { (void)g::fit_ellipse(*p); }) == "polygon area");
    CHECK(param_name([&] { (void)g::elongation(*p); }) == "polygon area");
    CHECK(param_name([&] { (void)g::compactness(*p); }) == "polygon area");
    CHECK(param_name([&] { (void)g::solidity(*p); }) == "polygon area");
    CHECK(param_name([&] { (void)g::concave_vertex_count(*p); }) == "polygon area");
    CHECK(param_name([&] { (void)g::measure(*p); }) == "polygon area");
  }
  // Collinear up to rounding is still zero area.
  const std::vector<Vec2> nearly = {Vec2(0.1, 0.2), Vec2(0.4, 0.5), Vec2(0.7, 0.8)};
  CHECK_THROWS_AS((void)g::measure(nearly), turgor::ParameterError);
}

TEST_CASE("fold_count: 0 for convex outlines, k for k lobes pressed in, grid roughness ignored") {
  using turgor::geometry::fold_count;
  const auto outline = [](int n, auto radius) {
    std::vector<Vec2> p;
    for (int i = 0; i < n; ++i) {
      const double t = 2.0 * turgor::pi * i / n;
      const double r = radius(t);
      p.emplace_back(r * std::cos(t), r * std::sin(t));
    }
    return p;
  };
  CHECK(fold_count(outline(96, [](double) { return 1.0; })) == 0);
  for (int k : {3, 4, 5, 7}) {
    // r = 1 - 0.6 cos^2(k t / 2): k dents at r = 0.4, inside the chord between neighbouring lobe
    // tips (at distance cos(pi/k) >= 0.5 from the centre), so each is one pocket of the hull.
    const auto p = outline(192, [k](double t) { return 1.0 - 0.6 * std::pow(std::cos(0.5 * k * t), 2); });
    CHECK(fold_count(p) == k);
    // Reversed orientation: the same folds.
    std::vector<Vec2> q(p.rbegin(), p.rend());
    CHECK(fold_count(q) == k);
  }
  // Alternate vertices 0.5 % of the radius in: 48 reflex vertices, no fold deeper than 2 %.
  const auto rough = outline(96, [](double t) {
    const int i = static_cast<int>(std::lround(t / (2.0 * turgor::pi) * 96));
    return i % 2 ? 0.995 : 1.0;
  });
  CHECK(turgor::geometry::concave_vertex_count(rough) > 0);
  CHECK(fold_count(rough) == 0);
  // A single dent of 5 % of the diameter counts at the default depth, not at 6 %.
  const auto dent = outline(96, [](double t) { return 1.0 - 0.1 * std::exp(-std::pow((t - 1.0) / 0.15, 2)); });
  CHECK(fold_count(dent) == 1);
  CHECK(fold_count(dent, 0.06) == 0);
  CHECK(turgor::geometry::measure(dent).folds == 1);
  CHECK_THROWS_AS((void)fold_count(dent, 0.0), turgor::ParameterError);
  CHECK_THROWS_AS((void)fold_count(dent, 1.0), turgor::ParameterError);
}
