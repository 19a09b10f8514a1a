#pragma once
/// \file
/// Neo-Hookean wall spring (paper Eqs. A.2, A.3):
///
///   F^e = G Z0 T0 ( lambda - 1 / (alpha^2 lambda^5) ),   lambda = L / L0
///
/// G shear modulus of the wall [Pa], Z0 initial cell height [m], T0 initial wall thickness [m],
/// L current and L0 undeformed segment length [m], alpha the out-of-plane stretch of A.3
/// (beta = 0.5). The force acts along the segment; positive = tension. f(1) = 0, and with
/// alpha from A.3 f(1.10) = 0.358 (with alpha = 1 it would be 0.479).
///
/// For lambda < 1 the height law holds Z = Z0 (A.17 with docs/model.md §5.5), that is
/// alpha lambda = 1, and A.2 takes the same alpha = 1/lambda: f = lambda - 1/lambda^3. With A.3's
/// alpha below 1 the wall's height and its spring would describe two different walls (12 % less
/// compressive force at lambda = 0.76). Both branches meet at lambda = 1 with f = 0 and
/// f' = 4.
#include <cmath>

#include "turgor/core/error.hpp"
#include "turgor/fluid/height.hpp"

namespace turgor {

class NeoHookeanWall {
 public:
  /// \param shear_modulus G [Pa] > 0; \param height Z0 [m] > 0; \param thickness T0 [m] > 0;
  /// \param beta beta of A.3 in [0, 1] (0.5 for cylindrical cells).
  NeoHookeanWall(double shear_modulus, double height, double thickness, double beta = 0.5)
      : g_(shear_modulus), z0_(height), t0_(thickness), beta_(beta) {
    detail::require_positive("wall shear modulus G [Pa]", shear_modulus);
    detail::require_positive("initial cell height Z0 [m]", height);
    detail::require_positive("initial wall thickness T0 [m]", thickness);
    detail::require_in_closed("beta (A.3)", beta, 0.0, 1.0);
  }

  /// f(lambda) = lambda - 1/(alpha^2 lambda^5) (dimensionless); alpha = 1/lambda below 1.
  [[nodiscard]] double strain_function(double lambda) const noexcept {
    if (lambda < 1.0) return lambda - 1.0 / (lambda * lambda * lambda);
    const double a = out_of_plane_stretch(lambda, beta_);
    const double l2 = lambda * lambda;
    return lambda - 1.0 / (a * a * l2 * l2 * lambda);
  }

  /// df/dlambda (analytic).
  [[nodiscard]] double strain_function_derivative(double lambda) const noexcept {
    const double l2 = lambda * lambda;
    if (lambda < 1.0) return 1.0 + 3.0 / (l2 * l2);
    const double l6 = l2 * l2 * l2;
    const double s = std::sqrt(beta_ * beta_ - 4.0 * (beta_ - 1.0) / l6);
    const double a2 = 0.5 * (beta_ + s);
    const double da2 = 0.5 * (12.0 * (beta_ - 1.0) / (l6 * lambda) / s);
    const double l5 = l2 * l2 * lambda;
    return 1.0 + 5.0 / (a2 * l6) + da2 / (a2 * a2 * l5);
  }

  /// Axial tension F^e [N] (A.2).
  [[nodiscard]] double tension(double lambda) const noexcept {
    return g_ * z0_ * t0_ * strain_function(lambda);
  }

  /// Tangent axial stiffness dF/dL = G Z0 T0 f'(lambda) / L0 [N/m].
  [[nodiscard]] double stiffness(double lambda, double l0) const noexcept {
    return g_ * z0_ * t0_ * strain_function_derivative(lambda) / l0;
  }

  [[nodiscard]] double shear_modulus() const noexcept { return g_; }
  [[nodiscard]] double height() const noexcept { return z0_; }
  [[nodiscard]] double thickness() const noexcept { return t0_; }

 private:
  double g_, z0_, t0_, beta_;
};

}  // namespace turgor
