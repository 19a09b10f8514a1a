// 2. Relax one cell to its fresh state.
//
// A cell starts as a hexagon of wall particles filled with fluid on a lattice. Relaxing it
// lets the turgor pressure inflate the wall until the wall tension balances it. For a round
// cell that balance is Young-Laplace: the pressure equals the wall tension over the radius
// (per unit height). The example prints both sides.
#include <cmath>
#include <iostream>

#include <turgor/cell/cell.hpp>
#include <turgor/cell/relaxation.hpp>
#include <turgor/materials/apple.hpp>

int main() {
  turgor::Cell cell(turgor::materials::apple(48));  // 48 wall particles: coarse and quick
  const turgor::RelaxationReport report = turgor::relax(cell);
  std::cout << "relaxed in " << report.steps << " steps at dt = " << report.dt * 1e9 << " ns\n";

  const turgor::geometry::ShapeMetrics m = cell.shape();
  const double radius = std::sqrt(m.area / turgor::pi);
  const double pressure = cell.mean_pressure();
  const double laplace = cell.mean_wall_tension() / (radius * cell.height());
  std::cout << "area " << m.area * 1e12 << " um^2, roundness " << m.roundness << '\n'
            << "mean fluid pressure " << pressure / 1e3 << " kPa, wall tension / (R Z) " << laplace / 1e3
            << " kPa\n";
  return std::abs(laplace / pressure - 1.0) < 0.1 ? 0 : 1;
}
