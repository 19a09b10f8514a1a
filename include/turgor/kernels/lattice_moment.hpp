#pragma once
/// \file
/// The second moment of a kernel's gradient over a square particle lattice.
///
///   M = -sum_j A F(r_j) y_j^2,   F = (1/r) dW/dr,   A = dx^2 (area per particle),
///
/// summed over the lattice points j around a particle at the origin (the origin excluded). The
/// symmetric SPH pressure force (paper Eq. A.10) carries a uniform pressure P across any line
/// of such a lattice as M P: in the continuum M = 1 (integration by parts of -F y^2 over the
/// plane gives the integral of W), on the lattice it is not. For the quartic kernel at
/// h = 1.3 dx, M = 0.977502. A cell whose fluid starts on the square lattice balances its wall
/// at M (P + P_amb) = P_amb + T / (R Z), A.10 acting on the absolute pressure: 3.5 % above
/// Young-Laplace at the apple's fresh turgor (measured 2.1-2.9 %: docs/transport.md §3).
/// The cell's optional `pressure_moment_correction` divides A.10 by this M.
///
/// M depends only on h/dx (it is dimensionless: F scales as 1/h^4, A y^2 as dx^4).
#include <cmath>

#include "turgor/core/error.hpp"
#include "turgor/kernels/concepts.hpp"

namespace turgor {

/// M of the file comment for kernel K on a square lattice of spacing dx at h = h_over_dx dx.
/// Throws ParameterError for h_over_dx outside (0, 100] (the sum grows as h_over_dx^2).
template <SmoothingKernel K>
[[nodiscard]] double square_lattice_gradient_moment(double h_over_dx) {
  if (!(h_over_dx > 0.0 && h_over_dx <= 100.0))
    throw ParameterError("h/dx of the lattice moment", h_over_dx, "(0, 100]");
  const K kernel;
  const double h = h_over_dx;  // in units of dx, so A = 1
  const int n = static_cast<int>(std::ceil(K::support_radius * h)) + 1;
  double m = 0.0;
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      if (i == 0 && j == 0) continue;
      const double x = static_cast<double>(i);
      const double y = static_cast<double>(j);
      const double r = std::sqrt(x * x + y * y);
      if (r >= K::support_radius * h) continue;
      m -= kernel.derivative(r, h) / r * y * y;
    }
  }
  return m;
}

}  // namespace turgor
