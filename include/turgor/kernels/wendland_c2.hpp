#pragma once
/// \file
/// Wendland C2 smoothing kernel in two dimensions, written with support 2h.
///
///   W(r, h) = 7 / (4 pi h^2) * (1 - q/2)^4 * (2 q + 1)   for 0 <= q = r/h < 2,
///   W(r, h) = 0                                          for q >= 2,
///   dW/dr   = 7 / (4 pi h^3) * (-5 q) * (1 - q/2)^3      for 0 <= q < 2, 0 beyond.
///
/// Symbols and units: r = |x_i - x_j| particle separation (m), h smoothing length (m), q = r/h
/// (dimensionless), W in 1/m^2, dW/dr in 1/m^3. The kernel is positive inside its support,
/// strictly decreasing on (0, 2h), and C^2 everywhere (W ~ (2 - q)^4 at the edge); its Fourier
/// transform is non-negative, which is why it resists the pairing instability.
#include "turgor/config.hpp"
#include "turgor/core/types.hpp"
#include "turgor/kernels/concepts.hpp"

namespace turgor {

/// Wendland C2 kernel, 2-D, support 2h. Stateless; every member is noexcept.
struct WendlandC2Kernel {
  static constexpr double support_radius = 2.0;
  static constexpr const char* name = "wendland_c2";
  /// W(0, h) * h^2 = 7 / (4 pi), dimensionless.
  static constexpr double normalisation = 7.0 / (4.0 * pi);

  /// W(r, h), 1/m^2.
  [[nodiscard]] double value(double r, double h) const noexcept {
    TURGOR_ASSERT(h > 0.0 && r >= 0.0);
    const double inv_h = 1.0 / h;
    const double q = r * inv_h;
    if (q >= support_radius) return 0.0;
    const double t = 1.0 - 0.5 * q;
    const double t2 = t * t;
    return normalisation * inv_h * inv_h * t2 * t2 * (2.0 * q + 1.0);
  }

  /// dW/dr, 1/m^3.
  [[nodiscard]] double derivative(double r, double h) const noexcept {
    TURGOR_ASSERT(h > 0.0 && r >= 0.0);
    const double inv_h = 1.0 / h;
    const double q = r * inv_h;
    if (q >= support_radius) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -5.0 * normalisation * inv_h * inv_h * inv_h * q * t * t * t;
  }

  /// h^4 (1/r) dW/dr at q = r/h: -5 sigma (1 - q/2)^3, the derivative divided by r = q h
  /// (KernelGradientFactor). Finite at q = 0.
  [[nodiscard]] static constexpr double scaled_gradient_factor(double q) noexcept {
    if (q >= support_radius) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -5.0 * normalisation * t * t * t;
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

static_assert(SmoothingKernel<WendlandC2Kernel>);

}  // namespace turgor
