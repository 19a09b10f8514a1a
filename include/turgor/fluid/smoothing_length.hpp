#pragma once
/// \file
/// Smoothing-length update (paper Eq. A.12): h = (D / D0) h0.
///
/// Decision (docs/model.md §5.8): D is the cell's own current equivalent diameter sqrt(4A/pi) and
/// D0 the equivalent diameter of the initial hexagon, the configuration in which h0 was set
/// relative to the lattice spacing. With a fixed number of fluid particles the mean particle
/// spacing scales with D, so h stays the same multiple of it (about 20 neighbours) in the
/// inflated fresh cell and in every dried cell. The Lennard-Jones lengths scale by the same
/// factor (docs/model.md §5.6).
#include "turgor/core/error.hpp"

namespace turgor {

/// Ratio D / D0 by which h and every interaction length scale.
[[nodiscard]] inline double length_scale(double diameter, double initial_diameter) {
  detail::require_positive("initial cell diameter D0 [m]", initial_diameter);
  detail::require_positive("cell diameter D [m]", diameter);
  return diameter / initial_diameter;
}

/// h = (D / D0) h0 [m] (A.12).
[[nodiscard]] inline double smoothing_length(double diameter, double initial_diameter,
                                             double initial_smoothing_length) {
  return length_scale(diameter, initial_diameter) * initial_smoothing_length;
}

}  // namespace turgor
