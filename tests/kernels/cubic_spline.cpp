#include "turgor/kernels/cubic_spline.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <cmath>
#include <limits>

#include "conformance.hpp"

TEST_CASE_TEMPLATE_INVOKE(kernel_conformance, turgor::CubicSplineKernel);

namespace {

using turgor::CubicSplineKernel;

// Monaghan & Lattanzio (1985), 2-D, written piecewise as in the paper, h = 1.
double textbook_value(double q) {
  const double sigma = 10.0 / (7.0 * turgor::pi);
  if (q < 1.0) return sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
  if (q < 2.0) return sigma * 0.25 * std::pow(2.0 - q, 3);
  return 0.0;
}

}  // namespace

TEST_CASE("cubic spline: values at the knots and the textbook form") {
  const CubicSplineKernel k{};
  const double sigma = 10.0 / (7.0 * turgor::pi);
  for (const double h : {1.0e-3, 1.0, 3.0}) {
    const double s = sigma / (h * h);
    CHECK(k.value(0.0, h) == turgor::test::approx(s).epsilon(1e-15));
    CHECK(k.value(h, h) == turgor::test::approx(0.25 * s).epsilon(1e-15));
    CHECK(k.derivative(h, h) == turgor::test::approx(-0.75 * s / h).epsilon(1e-15));
    // Steepest slope at q = 2/3, where dW/dr = -sigma / h^3.
    CHECK(k.derivative(2.0 / 3.0 * h, h) == turgor::test::approx(-s / h).epsilon(1e-14));
    for (int i = 0; i <= 2200; ++i) {
      const double q = i / 1000.0;
      INFO("q = " << q << ", h = " << h);
      CHECK(std::abs(k.value(q * h, h) - textbook_value(q) / (h * h)) < 1e-14 * s);
    }
  }
}

TEST_CASE("cubic spline: value, slope and curvature are continuous at q = 1") {
  const CubicSplineKernel k{};
  const double h = 1.0;
  const double below = std::nextafter(1.0, 0.0);
  const double above = std::nextafter(1.0, 2.0);
  CHECK(k.value(below, h) == turgor::test::approx(k.value(above, h)).epsilon(1e-14));
  CHECK(k.derivative(below, h) == turgor::test::approx(k.derivative(above, h)).epsilon(1e-14));
  // Second derivative from one-sided differences of dW/dr on each side of the knot.
  const double d = 1e-6;
  const double curv_below = (k.derivative(1.0 - d, h) - k.derivative(1.0 - 2.0 * d, h)) / d;
  const double curv_above = (k.derivative(1.0 + 2.0 * d, h) - k.derivative(1.0 + d, h)) / d;
  CHECK(curv_below == turgor::test::approx(curv_above).epsilon(1e-4));
  CHECK(k.value(1.0, h) > 0.0);
}
