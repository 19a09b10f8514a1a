#pragma once
/// \file
/// The SmoothingKernel concept: what the SPH code needs from a 2-D smoothing kernel W(r, h).
///
/// A kernel is a stateless value type. For a particle pair at separation r = |x_i - x_j| (m)
/// and smoothing length h (m) it supplies
///   - value(r, h)            W(r, h), units 1/m^2 (so that the integral of W over the plane is 1),
///   - derivative(r, h)       dW/dr, units 1/m^3,
///   - gradient(x_ij, r, h)   grad_i W = dW/dr * x_ij / r, units 1/m^3, the zero vector at r = 0,
/// and two compile-time constants:
///   - support_radius         W = 0 for r >= support_radius * h (dimensionless, in units of h),
///   - name                   a short identifier for logs and file headers.
/// A kernel may also supply
///   - scaled_gradient_factor(q)   h^4 (1/r) dW/dr as a function of q = r/h (static, noexcept),
/// the factor the SPH pair loops need (grad_i W = (1/r) dW/dr x_ij) without the division by r;
/// KernelGradientFactor below uses it when present and falls back to derivative(r, h) / r.
/// Every member function is noexcept: kernels sit in the innermost loop, so they never validate
/// their input. h > 0 and r >= 0 are the caller's responsibility (checked only by TURGOR_ASSERT).
#include <concepts>
#include <type_traits>

#include "turgor/config.hpp"
#include "turgor/core/types.hpp"

namespace turgor {

/// W and dW/dr evaluated together (they share q = r/h and the polynomial factors).
struct KernelSample {
  double value = 0.0;       ///< W, 1/m^2
  double derivative = 0.0;  ///< dW/dr, 1/m^3
};

template <class K>
concept SmoothingKernel =
    std::default_initializable<K> && std::copyable<K> &&
    requires(const K& kernel, double r, double h, const Vec2& x_ij) {
      { K::support_radius } -> std::convertible_to<double>;
      { K::name } -> std::convertible_to<const char*>;
      // support_radius must be a positive constant expression.
      typename std::bool_constant<(K::support_radius > 0.0)>;
      requires(K::support_radius > 0.0);
      { kernel.value(r, h) } noexcept -> std::same_as<double>;
      { kernel.derivative(r, h) } noexcept -> std::same_as<double>;
      { kernel.gradient(x_ij, r, h) } noexcept -> std::same_as<Vec2>;
    };

/// A kernel that supplies h^4 (1/r) dW/dr as a polynomial in q = r/h (see the file comment).
template <class K>
concept HasScaledGradientFactor = requires(double q) {
  { K::scaled_gradient_factor(q) } noexcept -> std::same_as<double>;
};

/// (1/r) dW/dr [1/m^4] at a fixed smoothing length h, for the pair loops: grad_i W is this
/// factor times x_ij. The constructor takes the divisions (1/h, 1/h^4) once; a call then costs
/// one multiplication and the kernel's polynomial (the cubic spline's outer shell keeps one
/// division by q). For a kernel without scaled_gradient_factor it is derivative(r, h) / r.
/// At r = 0 it returns the finite limit for kernels with the scaled form and 0 otherwise; the
/// pair loops never ask for it there, since grad W is zero at r = 0 anyway.
/// Agrees with derivative(r, h) / r to a few ulps (tests/kernels/conformance.hpp).
template <SmoothingKernel K>
class KernelGradientFactor {
 public:
  explicit KernelGradientFactor(double h) noexcept
      : h_(h), inv_h_(1.0 / h), inv_h4_(inv_h_ * inv_h_ * inv_h_ * inv_h_) {
    TURGOR_ASSERT(h > 0.0);
  }
  [[nodiscard]] double operator()(double r) const noexcept {
    if constexpr (HasScaledGradientFactor<K>) {
      return inv_h4_ * K::scaled_gradient_factor(r * inv_h_);
    } else {
      return r > 0.0 ? K{}.derivative(r, h_) / r : 0.0;
    }
  }
  [[nodiscard]] double smoothing_length() const noexcept { return h_; }

 private:
  double h_;
  double inv_h_;
  double inv_h4_;
};

}  // namespace turgor
