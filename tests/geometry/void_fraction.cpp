// Void fraction checked against a brute-force oracle written from the definition in the header,
// against lattice cases with known answers, and against the analytic area of a hole.
#include "turgor/geometry/void_fraction.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"
#include "turgor/geometry/polygon.hpp"

namespace g = turgor::geometry;
using turgor::pi;
using turgor::Vec2;

namespace {

constexpr double s = 1e-6;  // particle spacing [m], the order of an SPH cell's

std::vector<Vec2> square(double side) {
  return {Vec2(0.0, 0.0), Vec2(side, 0.0), Vec2(side, side), Vec2(0.0, side)};
}

/// Regular n-gon of circumradius r about c, counter-clockwise.
std::vector<Vec2> regular_polygon(std::size_t n, double r, Vec2 c = Vec2::Zero()) {
  std::vector<Vec2> v;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = 2.0 * pi * static_cast<double>(k) / static_cast<double>(n);
    v.emplace_back(c.x() + r * std::cos(t), c.y() + r * std::sin(t));
  }
  return v;
}

/// Star with 2n vertices: radius r1 at angles 2 pi k / n, r2 halfway between (concave).
std::vector<Vec2> star(std::size_t n, double r1, double r2, Vec2 c = Vec2::Zero()) {
  std::vector<Vec2> v;
  for (std::size_t k = 0; k < 2 * n; ++k) {
    const double t = pi * static_cast<double>(k) / static_cast<double>(n);
    const double r = k % 2 == 0 ? r1 : r2;
    v.emplace_back(c.x() + r * std::cos(t), c.y() + r * std::sin(t));
  }
  return v;
}

/// n x n square lattice of spacing a filling [0, n a]^2, the first row and column a/2 in.
std::vector<Vec2> lattice(std::size_t n, double a) {
  std::vector<Vec2> v;
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      v.emplace_back((static_cast<double>(i) + 0.5) * a, (static_cast<double>(j) + 0.5) * a);
    }
  }
  return v;
}

/// The definition in the header, literally: every raster point against every particle.
double brute_void_fraction(const std::vector<Vec2>& wall, const std::vector<Vec2>& fluid,
                           double spacing, double ratio) {
  double x0 = wall[0].x(), x1 = wall[0].x(), y0 = wall[0].y(), y1 = wall[0].y();
  for (const Vec2& v : wall) {
    x0 = std::min(x0, v.x());
    x1 = std::max(x1, v.x());
    y0 = std::min(y0, v.y());
    y1 = std::max(y1, v.y());
  }
  const double h = ratio * spacing;
  const auto nx = static_cast<std::size_t>(std::ceil((x1 - x0) / h));
  const auto ny = static_cast<std::size_t>(std::ceil((y1 - y0) / h));
  std::size_t inside = 0;
  std::size_t empty = 0;
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      const Vec2 p = Vec2(x0, y0) +
                     Vec2((static_cast<double>(i) + 0.5) * h, (static_cast<double>(j) + 0.5) * h);
      if (!g::contains(wall, p)) continue;
      ++inside;
      bool near = false;
      for (const Vec2& q : fluid) near = near || (q - p).squaredNorm() <= spacing * spacing;
      if (!near) ++empty;
    }
  }
  return inside == 0 ? 0.0 : static_cast<double>(empty) / static_cast<double>(inside);
}

/// The 64 x 64 lattice of spacing s in its square wall, less the particles closer than R to
/// the centre.
constexpr std::size_t disc_n = 64;
constexpr double disc_r = 16.0 * s;
std::vector<Vec2> holed_lattice() {
  const Vec2 c = Vec2::Constant(0.5 * static_cast<double>(disc_n) * s);
  std::vector<Vec2> kept;
  for (const Vec2& p : lattice(disc_n, s)) {
    if ((p - c).norm() >= disc_r) kept.push_back(p);
  }
  return kept;
}

template <class F>
void check_parameter_error(F&& call, const std::string& name) {
  try {
    (void)call();
    FAIL("no ParameterError for " << name);
  } catch (const turgor::ParameterError& e) {
    CHECK(e.parameter() == name);
    CHECK(std::string(e.what()).find(name) != std::string::npos);
    CHECK(std::string(e.what()).find("valid range") != std::string::npos);
  }
}

}  // namespace

TEST_CASE("a full square lattice leaves no void in its square wall") {
  const auto wall = square(32.0 * s);
  const auto fluid = lattice(32, s);
  CHECK(g::void_fraction(wall, fluid, s) == 0.0);
  CHECK(g::void_fraction(wall, fluid, s, 0.1) == 0.0);
  // mean_spacing recovers the lattice spacing from the area and the count
  CHECK(g::mean_spacing(g::area(wall), fluid.size()) == turgor::test::approx(s));
}

TEST_CASE("a hole cut out of the lattice: brute-force count and the disc's area") {
  const auto wall = square(static_cast<double>(disc_n) * s);
  const auto fluid = holed_lattice();
  const double f = g::void_fraction(wall, fluid, s);
  CHECK(f == brute_void_fraction(wall, fluid, s, 0.25));  // the same count, not just close

  // Every point closer than R - s to the centre is farther than s from all kept particles
  // (they lie at radius >= R), so the void holds the disc of radius R - s. Conversely a point at
  // radius r >= R + (sqrt 2 - 1) s is covered: the point at radius R + s / sqrt 2 on its ray has
  // a lattice point within s / sqrt 2, at radius >= R, hence kept, and within s of the point.
  // So the hole is a near-disc whose radius lies in [R - s, R + 0.414 s] (the kept particles sit
  // up to about half a spacing beyond R, which shifts it to about R - s / 2 here): the estimate
  // pi (R - s)^2 / L^2 must hold to within that bracket. Counting cell centres errs by at most
  // the area of the band of half-width h / sqrt 2 about the boundary, sqrt 2 * 2 pi R * h with
  // h = s / 4, 5 % of pi (R - s)^2 at R = 16 s; it widens the bracket on both sides.
  const double square_area = g::area(wall);
  const double estimate = pi * (disc_r - s) * (disc_r - s) / square_area;
  const double upper = pi * std::pow(disc_r + (std::sqrt(2.0) - 1.0) * s, 2) / square_area;
  const double raster_slack = std::sqrt(2.0) * 2.0 * pi * disc_r * 0.25 * s / square_area;
  MESSAGE("void fraction " << f << ", disc estimate " << estimate << ", bracket top " << upper);
  CHECK(f >= estimate - raster_slack);
  CHECK(f <= upper + raster_slack);
}

TEST_CASE("halving the raster step barely moves the void fraction of the hole") {
  const auto wall = square(static_cast<double>(disc_n) * s);
  const auto fluid = holed_lattice();
  const double coarse = g::void_fraction(wall, fluid, s, 0.25);
  const double fine = g::void_fraction(wall, fluid, s, 0.125);
  const double finer = g::void_fraction(wall, fluid, s, 0.0625);
  MESSAGE("void fraction at h = s/4, s/8, s/16: " << coarse << ", " << fine << ", " << finer);
  // Cell-centre sampling of a smooth region errs by much less than perimeter * step / area
  // (here 0.0061 at h = s/4); the changes stay below a tenth of that.
  CHECK(std::abs(fine - coarse) < 6e-4);
  CHECK(std::abs(finer - fine) < 6e-4);
}

TEST_CASE("a hexagon without fluid is all void; a fluid denser than the raster leaves none") {
  const auto hexagon = regular_polygon(6, 10.0 * s, Vec2(3.0 * s, -2.0 * s));
  CHECK(g::void_fraction(hexagon, std::span<const Vec2>{}, s) == 1.0);

  // Fluid points every h / 2 over the hexagon's box: every raster point has one within
  // h / (2 sqrt 2) < s.
  const double h = 0.25 * s;
  std::vector<Vec2> dense;
  for (double y = -14.0 * s; y <= 10.0 * s; y += 0.5 * h) {
    for (double x = -9.0 * s; x <= 15.0 * s; x += 0.5 * h) dense.emplace_back(x, y);
  }
  CHECK(g::void_fraction(hexagon, dense, s) == 0.0);
  // A wall no raster point falls into gives 0, as documented.
  const std::vector<Vec2> sliver = {Vec2(0.0, 0.0), Vec2(s, 0.0), Vec2(0.0, 1e-3 * s)};
  CHECK(g::void_fraction(sliver, std::span<const Vec2>{}, s) == 0.0);
}

TEST_CASE("buckets agree with the brute-force oracle on random clouds") {
  const unsigned seed = 20261219;
  MESSAGE("seed " << seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::vector<std::vector<Vec2>> walls = {
      regular_polygon(6, 8.0 * s, Vec2(1.0 * s, 2.0 * s)),
      star(5, 9.0 * s, 3.5 * s, Vec2(-4.0 * s, 0.5 * s)),
      {Vec2(0.0, 0.0), Vec2(12.0 * s, 1.0 * s), Vec2(3.0 * s, 7.0 * s)},
      regular_polygon(40, 6.0 * s),
  };
  const std::size_t counts[] = {1, 7, 40, 150, 400};
  std::size_t cases = 0;
  for (const auto& wall : walls) {
    double x0 = wall[0].x(), x1 = x0, y0 = wall[0].y(), y1 = y0;
    for (const Vec2& v : wall) {
      x0 = std::min(x0, v.x());
      x1 = std::max(x1, v.x());
      y0 = std::min(y0, v.y());
      y1 = std::max(y1, v.y());
    }
    for (const std::size_t count : counts) {
      // Particles over the box widened by 3 s, so some sit outside the wall and some beyond
      // the bucket grid.
      std::vector<Vec2> fluid;
      for (std::size_t k = 0; k < count; ++k) {
        fluid.emplace_back(x0 - 3.0 * s + unit(rng) * (x1 - x0 + 6.0 * s),
                           y0 - 3.0 * s + unit(rng) * (y1 - y0 + 6.0 * s));
      }
      const double spacing = s * (0.5 + 1.5 * unit(rng));
      const double ratio = 0.05 + 0.2 * unit(rng);
      CAPTURE(cases);
      CAPTURE(spacing);
      CAPTURE(ratio);
      CHECK(g::void_fraction(wall, fluid, spacing, ratio) ==
            brute_void_fraction(wall, fluid, spacing, ratio));
      ++cases;
    }
  }
  CHECK(cases == 20);
}

TEST_CASE("bad input names the parameter") {
  const auto wall = square(4.0 * s);
  const auto fluid = lattice(4, s);
  const double nan = std::nan("");
  for (const double spacing : {0.0, -s, nan, std::numeric_limits<double>::infinity()}) {
    CAPTURE(spacing);
    check_parameter_error([&] { return g::void_fraction(wall, fluid, spacing); },
                          "void fraction spacing");
  }
  for (const double ratio : {0.0, -0.1, 0.26, 1.0, nan}) {
    CAPTURE(ratio);
    check_parameter_error([&] { return g::void_fraction(wall, fluid, s, ratio); },
                          "void fraction raster step ratio");
  }
  const std::vector<Vec2> segment = {Vec2(0.0, 0.0), Vec2(s, s)};
  check_parameter_error([&] { return g::void_fraction(segment, fluid, s); },
                        "polygon vertex count");
  // 4 m / (0.25 um) = 1.6e7 steps per side: 2.6e14 points
  check_parameter_error([&] { return g::void_fraction(square(4.0), fluid, s); },
                        "void fraction raster points");
  check_parameter_error([&] { return g::mean_spacing(1e-10, 0); }, "fluid particle count");
  for (const double area : {0.0, -1e-10, nan}) {
    CAPTURE(area);
    check_parameter_error([&] { return g::mean_spacing(area, 10); }, "fluid area");
  }
}
