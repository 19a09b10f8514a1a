#pragma once
/// \file
/// The drying state a cell is relaxed in, and the fresh reference it is measured against.
#include <vector>

namespace turgor {

/// What a state imposes (docs/model.md §6). Set by a drying method (cell/drying.hpp).
struct CellState {
  double x_over_x0 = 1.0;          ///< normalised moisture content X/X0 in (0, 1]
  double turgor = 0.0;             ///< P_T of A.13 [Pa]
  double osmotic_potential = 0.0;  ///< Pi of A.18 [Pa] (<= 0)
  double permeability = 0.0;       ///< L_p in use [m Pa^-1 s^-1]; 0 closes the wall
  double attraction_strength_ratio = 1.0;  ///< f0a / f0
  double attraction_cutoff_ratio = 2.0;    ///< rc / r0
};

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
