// 3. Dry one cell.
//
// A dried state is imposed on the relaxed fresh cell: a drying method turns X/X0 into the
// state's turgor, osmotic potential and wall contraction, and a second relaxation finds the
// new equilibrium. Every shape ratio is taken against the fresh reference. The relaxations use
// the programs' quasi-static solver, FIRE (docs/solver.md); the time-accurate default,
// RelaxationSettings{} (the predictor leapfrog), settles them too, at equilibria that
// docs/solver.md compares with FIRE's.
#include <iostream>

#include <turgor/cell/cell.hpp>
#include <turgor/cell/drying.hpp>
#include <turgor/cell/relaxation.hpp>
#include <turgor/materials/apple.hpp>

int main() {
  turgor::Cell cell(turgor::materials::apple(48));
  const turgor::RelaxationSettings settings = turgor::quasi_static_settings();
  (void)turgor::relax(cell, turgor::fresh_inflation_settings(settings));
  cell.set_fresh_reference();
  const double a0 = cell.fresh().area;

  for (double x : {0.8, 0.6}) {
    turgor::prepare_dried_state(cell, x, turgor::WaterContentDrying{});  // starts from the last equilibrium
    const turgor::RelaxationReport report = turgor::relax(cell, settings);
    const turgor::geometry::ShapeMetrics m = cell.shape();
    std::cout << "X/X0 = " << x << ": A/A0 = " << m.area / a0 << ", solidity " << m.solidity << ", turgor "
              << cell.mean_pressure() / 1e3 << " kPa (" << report.steps << " steps)\n";
  }
  return cell.shape().area < a0 ? 0 : 1;  // a dried cell is smaller
}
