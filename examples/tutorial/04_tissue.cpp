// 4. A tissue.
//
// Cells sit on a hexagonal lattice, a pectin gap g apart, and pectin springs join the facing
// wall particles of neighbours (A.21); walls that come closer than g repel (A.22). Here seven
// coarse cells, a centre and its ring, are relaxed to the fresh state.
#include <iostream>

#include <turgor/cell/relaxation.hpp>
#include <turgor/materials/apple.hpp>
#include <turgor/tissue/tissue.hpp>

int main() {
  const turgor::CellParameters cell = turgor::materials::apple(36);
  const turgor::TissueParameters lamella{};  // g = 2 um, k_pectin = 0.1 k_wall
  const double pitch = turgor::lattice_pitch(cell.hexagon_perimeter, lamella.pectin_thickness);
  const turgor::TissueLayout layout =
      turgor::layout_from_positions({{0, 1}, {0, 2}, {1, 0}, {1, 1}, {1, 2}, {2, 1}, {2, 2}}, pitch);

  turgor::Tissue tissue(cell, layout, lamella);
  std::cout << tissue.size() << " cells, " << tissue.bonds().size() << " pectin bonds\n";
  const turgor::RelaxationReport report = turgor::relax(tissue);
  std::cout << "relaxed in " << report.steps << " steps\n";
  for (std::size_t c = 0; c < tissue.size(); ++c)
    std::cout << "cell " << c << " (layer " << layout.layer[c] << "): area " << tissue.cell(c).shape().area * 1e12
              << " um^2\n";
  return tissue.interpenetrations() == 0 ? 0 : 1;
}
