#pragma once
/// \file
/// Quartic smoothing kernel of Liu & Liu (2003), two-dimensional normalisation.
///
///   W(r, h) = alpha_d * (2/3 - 9/8 R^2 + 19/24 R^3 - 5/32 R^4)   for 0 <= R = r/h < 2,
///   W(r, h) = 0                                                   for R >= 2,
///   alpha_d = 15 / (7 pi h^2).
///
/// Symbols and units: r = |x_i - x_j| particle separation (m), h smoothing length (m),
/// R = r/h (dimensionless), W in 1/m^2, dW/dr in 1/m^3.
///
/// The polynomial factors exactly as
///   f(R) = (2 - R)^2 * (1/6 + R/6 - 5/32 R^2),
///   f'(R) = 5/8 * R * (R - 9/5) * (2 - R),
/// and the code evaluates these factored forms: they keep full relative accuracy near the edge,
/// where the expanded polynomial loses digits to cancellation. W and dW/dr both vanish at R = 2
/// (a double root), so the kernel is C^1 across the support boundary; d2W/dr2 jumps there.
///
/// Edge behaviour, which callers must know about:
///   - W is slightly NEGATIVE for R0 < R < 2, with R0 = (8 + 4 sqrt(19)) / 15 = 1.6957064...
///     (the positive root of 15 R^2 - 16 R - 16 = 0).
///   - dW/dr is POSITIVE for 9/5 < R < 2 (roots of f' at R = 0, 9/5 and 2), so W has its minimum
///     at R = 9/5: W_min = -19/12000 * alpha_d = -(19/8000) * W(0) = -2.375e-3 * W(0).
/// A pair in the outer shell 1.8 h < r < 2 h therefore feels a (weak) attractive pressure-gradient
/// term and contributes a (tiny) negative density; the other kernels in this module do not.
#include "turgor/config.hpp"
#include "turgor/core/types.hpp"
#include "turgor/kernels/concepts.hpp"

namespace turgor {

/// Liu & Liu (2003) quartic kernel, 2-D, support 2h. Stateless; every member is noexcept.
struct QuarticKernel {
  static constexpr double support_radius = 2.0;
  static constexpr const char* name = "quartic";
  /// alpha_d * h^2 = 15 / (7 pi), dimensionless.
  static constexpr double normalisation = 15.0 / (7.0 * pi);
  /// R0: W < 0 for R0 < r/h < 2.
  static constexpr double negative_tail_start = 1.6957063849441798;
  /// W is increasing (dW/dr > 0) for 9/5 < r/h < 2.
  static constexpr double rising_tail_start = 1.8;

  /// W(r, h), 1/m^2.
  [[nodiscard]] double value(double r, double h) const noexcept {
    TURGOR_ASSERT(h > 0.0 && r >= 0.0);
    const double inv_h = 1.0 / h;
    const double q = r * inv_h;
    if (q >= support_radius) return 0.0;
    const double t = 2.0 - q;
    return normalisation * inv_h * inv_h * t * t * (1.0 / 6.0 + q * (1.0 / 6.0 - (5.0 / 32.0) * q));
  }

  /// dW/dr, 1/m^3.
  [[nodiscard]] double derivative(double r, double h) const noexcept {
    TURGOR_ASSERT(h > 0.0 && r >= 0.0);
    const double inv_h = 1.0 / h;
    const double q = r * inv_h;
    if (q >= support_radius) return 0.0;
    const double t = 2.0 - q;
    return normalisation * inv_h * inv_h * inv_h * (5.0 / 8.0) * q * (q - 1.8) * t;
  }

  /// h^4 (1/r) dW/dr at q = r/h: alpha_d h^2 (5/8) (q - 9/5) (2 - q), the derivative's
  /// factored form divided by r = q h (KernelGradientFactor). Finite at q = 0.
  [[nodiscard]] static constexpr double scaled_gradient_factor(double q) noexcept {
    if (q >= support_radius) return 0.0;
    return normalisation * (5.0 / 8.0) * (q - 1.8) * (2.0 - q);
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

static_assert(SmoothingKernel<QuarticKernel>);

}  // namespace turgor
