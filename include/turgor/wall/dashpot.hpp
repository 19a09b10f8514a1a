#pragma once
/// \file
/// Linear dashpot between bonded wall particles (paper Eq. A.4): F_kj^d = -gamma v_kj.
///
/// gamma [N s m^-1], v_kj = v_k - v_j [m s^-1]. Applied as written, to the full relative
/// velocity (not only its component along the segment), so it also damps rigid rotation of
/// a segment; it conserves linear momentum (equal and opposite on k and j).
#include <cmath>

#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"

namespace turgor {

class LinearDashpot {
 public:
  /// \param damping gamma [N s/m], >= 0.
  explicit LinearDashpot(double damping) : gamma_(damping) {
    detail::require_non_negative("wall damping gamma [N s/m]", damping);
  }
  /// Force on k from the dashpot of bond (k, j).
  [[nodiscard]] Vec2 force(const Vec2& v_kj) const noexcept { return -gamma_ * v_kj; }
  [[nodiscard]] double damping() const noexcept { return gamma_; }

  /// gamma = ratio * 2 sqrt(k m): a fraction of the critical damping of a wall particle of mass
  /// m [kg] on a spring of stiffness k [N/m].
  [[nodiscard]] static double from_critical_ratio(double ratio, double stiffness, double mass) {
    detail::require_non_negative("wall damping ratio", ratio);
    return ratio * 2.0 * std::sqrt(stiffness * mass);
  }

 private:
  double gamma_;
};

}  // namespace turgor
