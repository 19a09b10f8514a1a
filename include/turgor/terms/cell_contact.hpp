#pragma once
/// \file
/// Contact between cells (paper Eq. A.22) as a cell-contact term: LJ 8-4 repulsion (the A.6
/// law) between a wall particle and the nearest point of a wall segment of another cell,
/// evaluated by turgor/detail/tissue_loops.hpp. The contact length is the pectin thickness g
/// times the mean length scale of the two cells, so the fresh tissue (walls g apart) is not
/// pre-stressed. Point-to-segment rather than particle-to-particle, so that a wall cannot slip
/// between the particles of another (with point pairs the shared walls of a 48-particle tissue
/// passed through each other).
#include <cstddef>

#include "turgor/terms/pectin.hpp"
#include "turgor/terms/term_list.hpp"
#include "turgor/wall/lennard_jones.hpp"

namespace turgor {

struct CellContactRepulsion {
  using acts_on = acts_on::CellContact;
  const double* scale;
  double strength;   ///< f0 [N m]
  double thickness;  ///< g [m]

  [[nodiscard]] static CellContactRepulsion make(const TissueTermContext& c) noexcept {
    return {c.scale.data(), c.contact_strength, c.pectin_thickness};
  }
  /// r0 between cells a and b [m].
  [[nodiscard]] double contact_length(std::size_t a, std::size_t b) const noexcept {
    return thickness * 0.5 * (scale[a] + scale[b]);
  }
  /// f such that the force on the particle is f d (d from the segment's nearest point), for
  /// |d|^2 = r2 and contact length r0; 0 beyond r0.
  [[nodiscard]] TURGOR_ALWAYS_INLINE double factor(double r2, double r0) const noexcept {
    if (r2 >= r0 * r0 || r2 <= 0.0) return 0.0;
    return strength * detail::lj84(r0, r2);
  }
};

}  // namespace turgor
