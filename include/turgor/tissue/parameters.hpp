#pragma once
/// \file
/// Parameters of the middle lamella that glues the cells of a tissue (A.21, A.22).
#include <array>

#include "turgor/core/error.hpp"
#include "turgor/core/field.hpp"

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

  /// Throws ParameterError naming the first invalid parameter, its value and valid range.
  void validate() const;
  friend bool operator==(const TissueParameters&, const TissueParameters&) = default;
};

/// Every parameter of the middle lamella, as `cell_fields` (cell/parameters.hpp) for a cell.
inline constexpr std::array<Field<TissueParameters>, 4> tissue_fields{{
    {.name = "pectin_thickness", .member = &TissueParameters::pectin_thickness, .symbol = "g",
     .unit = "m", .range = range::positive(),
     .meaning = "gap between neighbouring walls (pectin rest length, A.22 contact length)",
     .scene = {"pectin_thickness_um", "um", -6}},
    {.name = "pectin_stiffness_ratio", .member = &TissueParameters::pectin_stiffness_ratio,
     .symbol = "k_pectin/k_w", .range = range::non_negative(),
     .meaning = "pectin spring per the wall's axial stiffness at lambda = 1",
     .scene = {"pectin_stiffness_ratio"}},
    {.name = "contact_strength_ratio", .member = &TissueParameters::contact_strength_ratio,
     .symbol = "(A.22)", .range = range::non_negative(),
     .meaning = "f0 of the A.22 cell-cell contact per f0 of the cell's fluid-wall contact",
     .scene = {"contact_strength_ratio"}},
    {.name = "pectin_damping_ratio", .member = &TissueParameters::pectin_damping_ratio,
     .range = range::non_negative(),
     .meaning = "dashpot beside each pectin spring, as a fraction of critical damping",
     .scene = {"pectin_damping_ratio"}},
}};

inline void TissueParameters::validate() const { validate_fields(tissue_fields, *this); }

/// Passes every tissue parameter to `ar(name, field)` as "tissue.<name>".
template <class Archive>
void visit_fields(Archive& ar, TissueParameters& p) {
  visit_field_table(ar, tissue_fields, p, "tissue.");
}

}  // namespace turgor
