#pragma once
// Conformance suite shared by every smoothing kernel. Written once as a doctest template test
// case; each tests/kernels/<kernel>.cpp instantiates it with
//   TEST_CASE_TEMPLATE_INVOKE(kernel_conformance, turgor::SomeKernel);
// A kernel whose shape differs from the defaults (negative or rising tail) specialises
// turgor::test::KernelConformanceTraits before the invocation.
#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <type_traits>

#include "turgor/core/types.hpp"
#include "turgor/kernels/concepts.hpp"

namespace turgor::test {

/// Shape properties the suite checks, per kernel.
template <class K>
struct KernelConformanceTraits {
  /// dW/dr <= 0 must hold for 0 <= r/h <= monotone_until.
  static constexpr double monotone_until = K::support_radius;
  /// W >= 0 must hold everywhere.
  static constexpr bool non_negative = true;
};

/// Integral of g over [a, b] by composite 5-point Gauss-Legendre with `panels` equal panels.
template <class G>
double gauss_legendre(G&& g, double a, double b, int panels) {
  static constexpr std::array<double, 5> nodes = {
      -0.9061798459386639927976269, -0.5384693101056830910363144, 0.0,
      0.5384693101056830910363144, 0.9061798459386639927976269};
  static constexpr std::array<double, 5> weights = {
      0.2369268850561890875142640, 0.4786286704993664680412915, 0.5688888888888888888888889,
      0.4786286704993664680412915, 0.2369268850561890875142640};
  const double width = (b - a) / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double mid = a + (p + 0.5) * width;
    for (std::size_t k = 0; k < nodes.size(); ++k) sum += weights[k] * g(mid + 0.5 * width * nodes[k]);
  }
  return 0.5 * width * sum;
}

}  // namespace turgor::test

TEST_CASE_TEMPLATE_DEFINE("smoothing kernel conformance", K, kernel_conformance) {
  using Traits = turgor::test::KernelConformanceTraits<K>;
  static_assert(turgor::SmoothingKernel<K>);
  static_assert(std::is_empty_v<K> && std::is_trivially_copyable_v<K>);

  const K kernel{};
  // Kernels are hot-path functions: they never throw, whatever h is (h <= 0 is the caller's bug,
  // caught only by TURGOR_ASSERT in checked builds).
  const turgor::Vec2 unit_x(1.0, 0.0);
  static_assert(noexcept(kernel.value(1.0, -1.0)) && noexcept(kernel.derivative(1.0, 0.0)) &&
                noexcept(kernel.gradient(unit_x, 1.0, -1.0)) &&
                noexcept(kernel.value_and_derivative(1.0, 0.0)));
  const double support = K::support_radius;
  MESSAGE("kernel: " << K::name);

  SUBCASE("2-D normalisation: integral of W over the plane is 1") {
    for (const double h : {1.0e-3, 0.37, 2.5}) {
      // Panels are aligned with q = 1 (the cubic spline's knot), so each piece is integrated
      // as a polynomial; 64 panels of 5-point Gauss-Legendre leave only rounding error.
      const double integral = turgor::test::gauss_legendre(
          [&](double r) { return 2.0 * turgor::pi * r * kernel.value(r, h); }, 0.0, support * h,
          64);
      INFO("h = " << h << ", integral = " << integral);
      CHECK(std::abs(integral - 1.0) < 1e-6);
      CHECK(std::abs(integral - 1.0) < 1e-12);
      // Cross-check the derivative against the value: int_0^{2h} dW/dr dr = W(2h) - W(0).
      const double drop = turgor::test::gauss_legendre(
          [&](double r) { return kernel.derivative(r, h); }, 0.0, support * h, 64);
      CHECK(drop == turgor::test::approx(-kernel.value(0.0, h)).epsilon(1e-12));
    }
  }

  SUBCASE("compact support: W, dW/dr and grad W are exactly zero at and beyond support_radius*h") {
    for (const double h : {1.0e-4, 1.0e-3, 0.3, 1.0, 7.0}) {
      const double edge = support * h;
      INFO("h = " << h);
      for (int k = 0; k <= 2000; ++k) {
        const double r = edge * (1.0 + 0.005 * k);
        CHECK(kernel.value(r, h) == 0.0);
        CHECK(kernel.derivative(r, h) == 0.0);
        const turgor::Vec2 g = kernel.gradient(turgor::Vec2(0.6 * r, 0.8 * r), r, h);
        CHECK(g.x() == 0.0);
        CHECK(g.y() == 0.0);
      }
      const double just_out = std::nextafter(edge, std::numeric_limits<double>::infinity());
      CHECK(kernel.value(just_out, h) == 0.0);
      CHECK(kernel.derivative(just_out, h) == 0.0);
      CHECK(kernel.value(1.0e300, h) == 0.0);
      CHECK(kernel.value(std::numeric_limits<double>::infinity(), h) == 0.0);
      // Continuous at the edge: just inside, W and dW/dr are tiny compared with their scale.
      const double just_in = edge * (1.0 - 1.0e-6);
      CHECK(std::abs(kernel.value(just_in, h)) < 1e-10 * kernel.value(0.0, h));
      CHECK(std::abs(kernel.derivative(just_in, h)) * h < 1e-5 * kernel.value(0.0, h));
    }
  }

  SUBCASE("gradient equals a central finite difference of W") {
    const std::uint64_t seed = 0x5eed'2003'0001ULL;
    MESSAGE("gradient finite-difference seed = " << seed);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const double h : {1.0e-3, 0.7}) {
      const double scale = kernel.value(0.0, h) / h;  // typical |grad W|
      const double step = 1.0e-5 * h;
      auto w_at = [&](const turgor::Vec2& x) { return kernel.value(x.norm(), h); };
      for (int n = 0; n < 400; ++n) {
        const double r = h * (0.01 + 1.98 * unit(rng));  // stay clear of r = 0 and r = 2h
        const double angle = 2.0 * turgor::pi * unit(rng);
        const turgor::Vec2 x(r * std::cos(angle), r * std::sin(angle));
        const turgor::Vec2 g = kernel.gradient(x, x.norm(), h);
        const turgor::Vec2 ex(step, 0.0);
        const turgor::Vec2 ey(0.0, step);
        const turgor::Vec2 fd((w_at(x + ex) - w_at(x - ex)) / (2.0 * step),
                              (w_at(x + ey) - w_at(x - ey)) / (2.0 * step));
        const double error = (fd - g).norm();
        INFO("h = " << h << ", x = (" << x.x() << ", " << x.y() << "), r/h = " << r / h
                    << ", grad = (" << g.x() << ", " << g.y() << "), fd = (" << fd.x() << ", "
                    << fd.y() << ")");
        CHECK(error <= 1.0e-6 * g.norm() + 1.0e-9 * scale);
        // Antisymmetry (momentum conservation): grad_j W = -grad_i W, exactly.
        const turgor::Vec2 minus_x = -x;
        const turgor::Vec2 g_ji = kernel.gradient(minus_x, x.norm(), h);
        CHECK(g_ji.x() == -g.x());
        CHECK(g_ji.y() == -g.y());
      }
    }
  }

  SUBCASE("gradient is zero at r = 0 and derivative agrees with value_and_derivative") {
    for (const double h : {1.0e-3, 1.0}) {
      const turgor::Vec2 g = kernel.gradient(turgor::Vec2::Zero(), 0.0, h);
      CHECK(g.x() == 0.0);
      CHECK(g.y() == 0.0);
      CHECK(std::isfinite(kernel.derivative(0.0, h)));
      for (int k = 0; k <= 500; ++k) {
        const double r = support * h * k / 400.0;
        const turgor::KernelSample s = kernel.value_and_derivative(r, h);
        CHECK(s.value == kernel.value(r, h));
        CHECK(s.derivative == kernel.derivative(r, h));
      }
    }
  }

  SUBCASE("KernelGradientFactor equals derivative / r and is finite at r = 0") {
    for (const double h : {2.5e-6, 1.0e-3, 1.0, 4.0}) {
      INFO("h = " << h);
      const turgor::KernelGradientFactor<K> factor(h);
      // The scale of (1/r) dW/dr is W(0)/h^2; where it crosses zero a relative test is
      // meaningless, so the comparison carries an absolute floor of 1e-13 of that scale.
      const double scale = kernel.value(0.0, h) / (h * h);
      CHECK(std::isfinite(factor(0.0)));
      for (int k = 1; k <= 2400; ++k) {
        const double r = support * h * k / 2000.0;  // through and past the support radius
        INFO("r/h = " << r / h);
        const double reference = kernel.derivative(r, h) / r;
        CHECK(factor(r) == turgor::test::approx(reference).epsilon(1e-13).scale(1e-13 * scale));
        // (Past the support by a hair: at r = 2h exactly, rounding of r/h decides the side.)
        if (r > support * h * (1.0 + 1e-12)) CHECK(factor(r) == 0.0);
      }
      // The limit at r = 0 is the limit of derivative / r (for kernels with the scaled form).
      if constexpr (turgor::HasScaledGradientFactor<K>) {
        const double tiny = 1e-9 * h;
        CHECK(factor(0.0) == turgor::test::approx(kernel.derivative(tiny, h) / tiny).epsilon(1e-7));
      }
    }
  }

  SUBCASE("shape: W(0) > 0, dW/dr <= 0 where required, W >= 0 where required, h-scaling") {
    for (const double h : {1.0e-3, 1.0, 4.0}) {
      INFO("h = " << h);
      const double w0 = kernel.value(0.0, h);
      CHECK(w0 > 0.0);
      CHECK(kernel.derivative(0.0, h) == 0.0);
      const int samples = 20000;
      for (int k = 0; k <= samples; ++k) {
        const double q = support * k / samples;
        const double r = q * h;
        INFO("q = " << q);
        // (A hair inside monotone_until: where dW/dr has a root, rounding of r/h decides its sign.)
        if (q <= Traits::monotone_until * (1.0 - 1e-12)) CHECK(kernel.derivative(r, h) <= 0.0);
        if (Traits::non_negative) CHECK(kernel.value(r, h) >= 0.0);
        // Dimensional scaling: W(r, h) = W(r/h, 1) / h^2 and dW/dr(r, h) = dW/dr(r/h, 1) / h^3,
        // up to the rounding of q = r/h (relative 1e-10, or absolute 1e-12 of the kernel's scale
        // where W or dW/dr crosses zero).
        CHECK(kernel.value(r, h) == turgor::test::approx(kernel.value(q, 1.0) / (h * h))
                                        .epsilon(1e-10)
                                        .scale(1e-2 * w0));
        CHECK(kernel.derivative(r, h) == turgor::test::approx(kernel.derivative(q, 1.0) / (h * h * h))
                                             .epsilon(1e-10)
                                             .scale(1e-2 * w0 / h));
      }
    }
  }
}
