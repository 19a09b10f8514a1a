#pragma once
/// \file
/// Basic value types shared by every turgor component.
#include <Eigen/Core>

namespace turgor {

/// A 2-D vector in SI units (positions in m, velocities in m/s, forces in N).
using Vec2 = Eigen::Vector2d;

/// pi as a constexpr double (no M_PI: it is not standard C++).
inline constexpr double pi = 3.141592653589793238462643383279502884;

/// z-component of the 2-D cross product a x b.
[[nodiscard]] inline double cross(const Vec2& a, const Vec2& b) noexcept {
  return a.x() * b.y() - a.y() * b.x();
}

/// a rotated by +90 degrees.
[[nodiscard]] inline Vec2 perp(const Vec2& a) noexcept { return Vec2(-a.y(), a.x()); }

}  // namespace turgor
