#pragma once
/// \file
/// Parameters of the middle lamella that glues the cells of a tissue (A.21, A.22).
#include "turgor/core/error.hpp"

namespace turgor {

/// Parameters of the middle lamella between cells.
struct TissueParameters {
  /// g [m]: gap between the walls of neighbouring cells, the pectin springs' rest length and
  /// the A.22 contact length. Chosen: 2 um, thicker than a real middle lamella (0.1-1 um) so
  /// that, with the segment midpoints, the contact closes the gaps of a 96-particle wall.
  double pectin_thickness = 2.0e-6;
  double pectin_stiffness_ratio = 0.1;  ///< k_pectin / k_w, k_w the wall's axial stiffness at lambda = 1
  double contact_strength_ratio = 1.0;  ///< f0 of A.22 / f0 of the cell's fluid-wall contact
  /// Relaxation device, not in the paper: a dashpot beside each pectin spring, gamma_p =
  /// ratio 2 sqrt(k_pectin m_w) acting on the pair's relative velocity. It vanishes at rest, so
  /// it leaves every equilibrium unchanged; without it nothing damps the motion of whole cells
  /// against each other (the wall dashpot acts only within a cell) and tissue relaxations
  /// stalled with KE/E_ref near 1e-5.
  double pectin_damping_ratio = 0.5;

  void validate() const {
    detail::require_positive("pectin_thickness g [m]", pectin_thickness);
    detail::require_non_negative("pectin_stiffness_ratio (k_pectin/k_w)", pectin_stiffness_ratio);
    detail::require_non_negative("contact_strength_ratio (A.22)", contact_strength_ratio);
    detail::require_non_negative("pectin_damping_ratio", pectin_damping_ratio);
  }
};

}  // namespace turgor
