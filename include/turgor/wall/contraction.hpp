#pragma once
/// \file
/// Drying contraction of the wall (paper Eq. A.8):
///
///   F^c = k_wc [ L - L0' ( 1 - (a/b)(1 - X/X0) ) ]
///
/// k_wc contraction stiffness [N/m], L the current segment length [m], L0' the segment's
/// length in the relaxed fresh state [m] (so F^c = 0 at X/X0 = 1 in the fresh equilibrium),
/// a/b the empirical contraction ratio, X/X0 the state's normalised moisture content.
/// Positive = tension (pulls the two particles together).
#include "turgor/core/error.hpp"

namespace turgor {

class LinearContraction {
 public:
  /// \param stiffness k_wc [N/m] >= 0; \param ratio a/b in [0, 1].
  LinearContraction(double stiffness, double ratio) : kwc_(stiffness), ratio_(ratio) {
    detail::require_non_negative("wall contraction stiffness k_wc [N/m]", stiffness);
    detail::require_in_closed("wall contraction ratio a/b", ratio, 0.0, 1.0);
  }
  /// Rest length L0'(1 - (a/b)(1 - X/X0)) [m].
  [[nodiscard]] double rest_length(double fresh_length, double x_over_x0) const noexcept {
    return fresh_length * (1.0 - ratio_ * (1.0 - x_over_x0));
  }
  /// Tension [N] of A.8.
  [[nodiscard]] double tension(double length, double fresh_length, double x_over_x0) const noexcept {
    return kwc_ * (length - rest_length(fresh_length, x_over_x0));
  }
  [[nodiscard]] double stiffness() const noexcept { return kwc_; }
  [[nodiscard]] double ratio() const noexcept { return ratio_; }

 private:
  double kwc_;
  double ratio_;
};

}  // namespace turgor
