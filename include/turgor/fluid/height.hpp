#pragma once
/// \file
/// Cell height laws (paper Eqs. A.3 and A.17).
///
/// A.3 gives the out-of-plane stretch alpha of a thin Neo-Hookean wall from its in-plane
/// extension ratio lambda (beta = 0.5 for a closed cylinder):
///
///   alpha = sqrt( (beta + sqrt(beta^2 - 4 (beta - 1) / lambda^6)) / 2 )
///
/// and A.17 the cell height Z = alpha * lambda * Z0 [m]. Note alpha*lambda >= 1 with its
/// minimum 1 at lambda = 1: A.17 makes both a stretched and a compressed wall taller.
///
/// Decision (docs/model.md §5.5): A.17 is applied as written for lambda >= 1, where it was derived
/// (a pressurised cylinder); for lambda < 1 the height is held at Z0, because A.17 would make a
/// drying, compressed cell taller, the opposite of the shrinkage being modelled.
#include <cmath>

#include "turgor/core/error.hpp"

namespace turgor {

/// alpha(lambda) of A.3 (dimensionless). Requires lambda > 0, 0 <= beta <= 1.
[[nodiscard]] inline double out_of_plane_stretch(double lambda, double beta = 0.5) noexcept {
  const double l2 = lambda * lambda;
  const double l6 = l2 * l2 * l2;
  return std::sqrt(0.5 * (beta + std::sqrt(beta * beta - 4.0 * (beta - 1.0) / l6)));
}

/// Z = Z0 always (the height the round-cell balance of docs/model.md §6 assumes).
struct FixedHeight {
  static constexpr const char* name = "fixed";
  [[nodiscard]] double height(double /*lambda*/, double z0) const noexcept { return z0; }
};

/// Z = alpha(lambda) lambda Z0 for lambda >= 1 (A.17), Z0 below (see the decision above).
struct WallIncompressibleHeight {
  static constexpr const char* name = "wall_incompressible";
  double beta = 0.5;  ///< beta of A.3 (0.5 for cylindrical cells, paper §8.1)
  [[nodiscard]] double height(double lambda, double z0) const noexcept {
    if (lambda <= 1.0) return z0;
    return out_of_plane_stretch(lambda, beta) * lambda * z0;
  }
};

/// dZ/dt of the height correction in A.14 (the paper's A.16 term -(rho*/Z^2) dZ/dt), as the
/// backward difference over the last step: (Z - Z_previous) / dt [m/s], and 0 before the
/// first step (dt = 0) or when the height did not change.
[[nodiscard]] inline double height_rate(double z, double z_previous, double dt) noexcept {
  return dt > 0.0 ? (z - z_previous) / dt : 0.0;
}

}  // namespace turgor
