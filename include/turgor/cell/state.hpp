#pragma once
/// \file
/// The drying state a cell is relaxed in, and the fresh reference it is measured against.
#include <array>
#include <vector>

#include "turgor/core/field.hpp"

namespace turgor {

/// What a state imposes (docs/model.md §6). Set by a drying method (cell/drying.hpp).
struct CellState {
  double x_over_x0 = 1.0;          ///< normalised moisture content X/X0 in (0, 1]
  double turgor = 0.0;             ///< P_T of A.13 [Pa]
  double osmotic_potential = 0.0;  ///< Pi of A.18 [Pa] (<= 0)
  double permeability = 0.0;       ///< L_p in use [m Pa^-1 s^-1]; 0 closes the wall
  double attraction_strength_ratio = 1.0;  ///< f0a / f0
  double attraction_cutoff_ratio = 2.0;    ///< rc / r0
  /// A.18 as a one-way valve: water leaves while the cell's mean gauge pressure exceeds -Pi
  /// and never flows back in (docs/model.md §3.6).
  bool outflow_only = false;

  /// Throws ParameterError naming the first invalid value, its value and valid range.
  void validate() const;
  friend bool operator==(const CellState&, const CellState&) = default;
};

/// Every value of a drying state, as `cell_fields` (cell/parameters.hpp) for the parameters.
inline constexpr std::array<Field<CellState>, 7> state_fields{{
    {.name = "x_over_x0", .member = &CellState::x_over_x0, .symbol = "X/X0",
     .range = range::half_open(0.0, 1.0), .meaning = "normalised moisture content"},
    {.name = "turgor", .member = &CellState::turgor, .symbol = "P_T", .unit = "Pa",
     .meaning = "turgor of A.13 in this state (finite)"},
    {.name = "osmotic_potential", .member = &CellState::osmotic_potential, .symbol = "Pi",
     .unit = "Pa", .range = range::non_positive(), .meaning = "osmotic potential of A.18"},
    {.name = "permeability", .member = &CellState::permeability, .symbol = "L_p",
     .unit = "m/(Pa s)", .range = range::non_negative(),
     .meaning = "wall permeability in use; 0 closes the wall"},
    {.name = "attraction_strength_ratio", .member = &CellState::attraction_strength_ratio,
     .symbol = "f0a/f0", .range = range::non_negative(),
     .meaning = "strength of the fluid-wall attraction"},
    {.name = "attraction_cutoff_ratio", .member = &CellState::attraction_cutoff_ratio,
     .symbol = "rc/r0", .range = range::above(1.0), .meaning = "cutoff of the fluid-wall attraction"},
    {.name = "outflow_only", .member = &CellState::outflow_only,
     .meaning = "A.18 as a one-way valve on the cell's mean gauge pressure: water only leaves"},
}};

inline void CellState::validate() const { validate_fields(state_fields, *this); }

/// Passes every value of the state to `ar(name, field)` as "state.<name>", in table order (the
/// names and order of the cell checkpoint).
template <class Archive>
void visit_fields(Archive& ar, CellState& s) {
  visit_field_table(ar, state_fields, s, "state.");
}

/// The relaxed fresh state, recorded once: every dried state is measured against it and the
/// contraction of A.8 uses its segment lengths as L0'.
struct FreshReference {
  std::vector<double> segment_lengths;  ///< L0' per wall segment [m]
  double fluid_mass = 0.0;              ///< total fluid mass [kg]
  double wall_particle_mass = 0.0;      ///< mass of one wall particle [kg]
  double area = 0.0;                    ///< [m^2]
  double volume = 0.0;                  ///< A Z [m^3]
};

}  // namespace turgor
