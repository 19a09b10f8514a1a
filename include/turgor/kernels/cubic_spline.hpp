#pragma once
/// \file
/// Cubic B-spline smoothing kernel of Monaghan & Lattanzio (1985), two-dimensional normalisation.
///
///   W(r, h) = sigma / h^2 * { 1 - 3/2 q^2 + 3/4 q^3   for 0 <= q < 1,
///                             1/4 (2 - q)^3           for 1 <= q < 2,
///                             0                       for q >= 2 },
///   sigma = 10 / (7 pi),   q = r / h.
///
///   dW/dr = sigma / h^3 * { -3 q + 9/4 q^2           for 0 <= q < 1,
///                           -3/4 (2 - q)^2           for 1 <= q < 2,
///                           0                        for q >= 2 }.
///
/// Symbols and units: r = |x_i - x_j| particle separation (m), h smoothing length (m), q = r/h
/// (dimensionless), W in 1/m^2, dW/dr in 1/m^3. The kernel is C^2 (its third derivative jumps at
/// q = 0, 1, 2), non-negative, and non-increasing on [0, 2h].
#include "turgor/config.hpp"
#include "turgor/core/types.hpp"
#include "turgor/kernels/concepts.hpp"

namespace turgor {

/// Monaghan & Lattanzio (1985) cubic spline, 2-D, support 2h. Stateless; every member is noexcept.
struct CubicSplineKernel {
  static constexpr double support_radius = 2.0;
  static constexpr const char* name = "cubic_spline";
  /// sigma = W(0, h) * h^2 = 10 / (7 pi), dimensionless.
  static constexpr double normalisation = 10.0 / (7.0 * pi);

  /// W(r, h), 1/m^2.
  [[nodiscard]] double value(double r, double h) const noexcept {
    TURGOR_ASSERT(h > 0.0 && r >= 0.0);
    const double inv_h = 1.0 / h;
    const double q = r * inv_h;
    if (q >= support_radius) return 0.0;
    const double a = normalisation * inv_h * inv_h;
    if (q < 1.0) return a * (1.0 - q * q * (1.5 - 0.75 * q));
    const double t = 2.0 - q;
    return a * 0.25 * t * t * t;
  }

  /// dW/dr, 1/m^3.
  [[nodiscard]] double derivative(double r, double h) const noexcept {
    TURGOR_ASSERT(h > 0.0 && r >= 0.0);
    const double inv_h = 1.0 / h;
    const double q = r * inv_h;
    if (q >= support_radius) return 0.0;
    const double a = normalisation * inv_h * inv_h * inv_h;
    if (q < 1.0) return a * q * (2.25 * q - 3.0);
    const double t = 2.0 - q;
    return -a * 0.75 * t * t;
  }

  /// h^4 (1/r) dW/dr at q = r/h: sigma (9/4 q - 3) inside q < 1 (finite at q = 0), and
  /// -3/4 sigma (2 - q)^2 / q in the outer shell, the one place it divides
  /// (KernelGradientFactor).
  [[nodiscard]] static constexpr double scaled_gradient_factor(double q) noexcept {
    if (q >= support_radius) return 0.0;
    if (q < 1.0) return normalisation * (2.25 * q - 3.0);
    const double t = 2.0 - q;
    return -normalisation * 0.75 * t * t / q;
  }

  /// W and dW/dr together (bitwise identical to value() and derivative()).
  [[nodiscard]] KernelSample value_and_derivative(double r, double h) const noexcept {
    return {value(r, h), derivative(r, h)};
  }

  /// grad_i W = dW/dr * x_ij / r with x_ij = x_i - x_j and r = |x_ij|; zero at r = 0. 1/m^3.
  [[nodiscard]] Vec2 gradient(const Vec2& x_ij, double r, double h) const noexcept {
    if (!(r > 0.0)) return Vec2::Zero();
    return (derivative(r, h) / r) * x_ij;
  }
};

static_assert(SmoothingKernel<CubicSplineKernel>);

}  // namespace turgor
