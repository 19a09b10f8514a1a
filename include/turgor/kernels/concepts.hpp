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
/// Every member function is noexcept: kernels sit in the innermost loop, so they never validate
/// their input. h > 0 and r >= 0 are the caller's responsibility (checked only by TURGOR_ASSERT).
#include <concepts>
#include <type_traits>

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

}  // namespace turgor
