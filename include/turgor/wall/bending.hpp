#pragma once
/// \file
/// Wall bending (paper Eq. A.7): F^b = (k_b / L) tan(dtheta / 2).
///
/// k_b bending stiffness [N m], L segment length [m], theta the external (turning) angle at a
/// wall vertex, dtheta = theta - theta_ref. The paper gives the magnitude only; turgor applies
/// it as the generalised force of the bending moment M = k_b tan(dtheta/2) through the angle's
/// gradient: F_p = -M d(theta)/d(x_p) for the three particles of the vertex. This is the
/// gradient of the energy U = -2 k_b ln cos(dtheta/2), so it is conservative, sums to zero and
/// exerts no net torque (theta is rotation invariant); each outer particle receives exactly the
/// A.7 magnitude k_b tan(dtheta/2) / L, perpendicular to its segment.
///
/// Decision (docs/model.md §5.4): theta_ref = 2 pi / n_w, the turning angle of the circle the
/// turgid cell tends to, not the hexagon's (0 at edge vertices, pi/3 at corners, which would
/// keep six corners). A regular n_w-gon carries no bending force.
/// |dtheta/2| is clamped at 1.5 rad so a wall folded back on itself gets a large but finite
/// moment (tan 1.5 = 14.1).
#include <algorithm>
#include <cmath>

#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"

namespace turgor {

/// Forces on the previous, middle and next particle of one wall vertex.
struct VertexForces {
  Vec2 previous;
  Vec2 middle;
  Vec2 next;
};

/// Signed turning angle at x1 of the path x0 -> x1 -> x2, in (-pi, pi]; positive for a left turn.
[[nodiscard]] inline double turning_angle(const Vec2& x0, const Vec2& x1, const Vec2& x2) noexcept {
  const Vec2 e1 = x1 - x0;
  const Vec2 e2 = x2 - x1;
  return std::atan2(cross(e1, e2), e1.dot(e2));
}

class TangentBending {
 public:
  static constexpr double max_half_angle = 1.5;  ///< clamp of |dtheta/2| [rad]

  /// \param stiffness k_b [N m] >= 0; \param reference_angle theta_ref [rad].
  TangentBending(double stiffness, double reference_angle)
      : kb_(stiffness), theta_ref_(reference_angle) {
    detail::require_non_negative("wall bending stiffness k_b [N m]", stiffness);
  }

  /// Bending moment M = k_b tan(dtheta/2) [N m].
  [[nodiscard]] double moment(double theta) const noexcept {
    const double half = std::clamp(0.5 * (theta - theta_ref_), -max_half_angle, max_half_angle);
    return kb_ * std::tan(half);
  }

  /// Energy U = -2 k_b ln cos(dtheta/2) [J] (unclamped range).
  [[nodiscard]] double energy(double theta) const noexcept {
    return -2.0 * kb_ * std::log(std::cos(0.5 * (theta - theta_ref_)));
  }

  /// Forces on the three particles of the vertex at x1 (path x0 -> x1 -> x2, counter-clockwise
  /// wall so the reference angle is positive).
  [[nodiscard]] VertexForces forces(const Vec2& x0, const Vec2& x1, const Vec2& x2) const noexcept {
    const Vec2 e1 = x1 - x0;
    const Vec2 e2 = x2 - x1;
    const double theta = std::atan2(cross(e1, e2), e1.dot(e2));
    const double m = moment(theta);
    // theta = phi(e2) - phi(e1), d phi(e)/d e = perp(e) / |e|^2.
    const Vec2 g1 = perp(e1) / e1.squaredNorm();
    const Vec2 g2 = perp(e2) / e2.squaredNorm();
    // d theta/d x0 = +g1, d theta/d x2 = +g2, d theta/d x1 = -(g1 + g2).
    return VertexForces{-m * g1, m * (g1 + g2), -m * g2};
  }

  [[nodiscard]] double stiffness() const noexcept { return kb_; }
  [[nodiscard]] double reference_angle() const noexcept { return theta_ref_; }

 private:
  double kb_;
  double theta_ref_;
};

}  // namespace turgor
