#pragma once
/// \file
/// Lennard-Jones contact forces (paper Eqs. A.5, A.6, A.19, A.20, A.22).
///
/// Repulsion (A.6): for r <= r0
///   f = f0 [ (r0/r)^8 - (r0/r)^4 ] / r^2,   F_i = f x_ij   (x_ij = x_i - x_j)
/// and 0 beyond. f0 the contact strength [N m], r0 the contact length [m]. f >= 0.
///
/// Attraction (docs/model.md §5.6, decided here): the same 8-4 law continued beyond its zero and
/// tapered to zero at the cutoff,
///   f = f0a [ (ra/r)^8 - (ra/r)^4 ] / r^2 * (1 - u^2)^2,   u = (r - ra)/(rc - ra),
/// for ra < r < rc and 0 otherwise. It is negative (pulling i toward j) and zero at ra, so with
/// ra = r0 it joins the repulsion continuously; the taper makes the force vanish smoothly at
/// rc. Without it the 8-4 tail is cut at a finite value (at rc = 2 ra, 23 % of its peak): a
/// force jump that feeds energy into particles crossing rc and makes the leapfrog first order.
/// Both laws are central, so they conserve linear and angular momentum.
#include <cmath>

#include "turgor/core/error.hpp"

namespace turgor {

namespace detail {
/// (s^8 - s^4) / r^2 for s = r0 / r, from r^2.
[[nodiscard]] inline double lj84(double r0, double r2) noexcept {
  const double s2 = r0 * r0 / r2;
  const double s4 = s2 * s2;
  return (s4 * s4 - s4) / r2;
}
}  // namespace detail

class LennardJonesRepulsion {
 public:
  /// \param strength f0 [N m] >= 0; \param length r0 [m] > 0.
  LennardJonesRepulsion(double strength, double length) : f0_(strength), r0_(length) {
    detail::require_non_negative("LJ repulsion strength f0 [N m]", strength);
    detail::require_positive("LJ repulsion length r0 [m]", length);
  }
  /// f such that the force on i is f x_ij; 0 for r > r0.
  [[nodiscard]] double factor(double r2) const noexcept {
    if (r2 >= r0_ * r0_ || r2 <= 0.0) return 0.0;
    return f0_ * detail::lj84(r0_, r2);
  }
  [[nodiscard]] double range() const noexcept { return r0_; }
  [[nodiscard]] double strength() const noexcept { return f0_; }
  /// Radial stiffness |dF/dr| [N/m] at r = fraction * r0 (fraction in (0, 1]).
  [[nodiscard]] double stiffness(double fraction = 0.9) const noexcept {
    const double s = 1.0 / fraction;
    const double s4 = s * s * s * s;
    const double r = fraction * r0_;
    return f0_ * std::abs(-9.0 * s4 * s4 + 5.0 * s4) / (r * r);
  }

 private:
  double f0_, r0_;
};

class LennardJonesAttraction {
 public:
  /// \param strength f0a [N m] >= 0; \param length ra [m] > 0; \param cutoff rc [m] > ra.
  LennardJonesAttraction(double strength, double length, double cutoff)
      : f0_(strength), ra_(length), rc_(cutoff) {
    detail::require_non_negative("LJ attraction strength f0a [N m]", strength);
    detail::require_positive("LJ attraction length ra [m]", length);
    if (!(cutoff > length)) throw ParameterError("LJ attraction cutoff rc [m]", cutoff, "(ra, inf)");
  }
  /// f (<= 0) such that the force on i is f x_ij; 0 outside (ra, rc).
  [[nodiscard]] double factor(double r2) const noexcept {
    if (r2 <= ra_ * ra_ || r2 >= rc_ * rc_) return 0.0;
    const double u = (std::sqrt(r2) - ra_) / (rc_ - ra_);
    const double taper = (1.0 - u * u) * (1.0 - u * u);
    return f0_ * detail::lj84(ra_, r2) * taper;
  }
  [[nodiscard]] double range() const noexcept { return rc_; }
  [[nodiscard]] double strength() const noexcept { return f0_; }

 private:
  double f0_, ra_, rc_;
};

}  // namespace turgor
