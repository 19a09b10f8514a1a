#pragma once
/// \file
/// The single-cell drying series' measurements: one `CellStateRow` per state (shape metrics,
/// mean and imposed turgor, the fluid diagnostics of protocol/diagnostics.hpp, Young-Laplace
/// ratio, dt and its limiting term, height, escaped fluid, mass spread, steps, convergence,
/// wall time), the CSV table of the rows (ratios to the first row, the fresh state) and the
/// same rows as the console table the single_cell program prints.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "turgor/geometry/polygon.hpp"
#include "turgor/io/csv.hpp"
#include "turgor/protocol/diagnostics.hpp"

namespace turgor::protocol {

struct CellStateRow {
  double x = 1.0;
  geometry::ShapeMetrics shape{};
  double mean_pressure = 0.0, imposed_turgor = 0.0;
  FluidDiagnostics fluid{};
  double laplace_ratio = NAN, dt = 0.0, height = 0.0, seconds = 0.0;
  double mass_spread = 1.0;
  std::size_t steps = 0, escaped = 0;
  bool converged = false;
  std::string limiting;
};

/// Measures `cell` at X/X0 = x after a relaxation of `steps` steps; `rule` is the drying
/// reading's mass rule (the water the fluid stands for).
template <class CellT, class MassRule>
CellStateRow measure_cell_state(const CellT& cell, double x, std::size_t steps, bool converged, double dt,
                                double seconds, const MassRule& rule, const std::string& limiting) {
  CellStateRow r;
  r.x = x;
  r.shape = cell.shape();
  r.mean_pressure = cell.mean_pressure();
  r.imposed_turgor = cell.state().turgor;
  r.fluid = measure_fluid(cell, rule);
  // Young-Laplace: mean wall tension against P R Z with R the equivalent radius; empty when
  // the state imposes no turgor (the fixed-mass reading) or the wall is not round (solidity
  // below 0.995: a wrinkled cell), where the law of a circle does not apply.
  const double load = r.mean_pressure * 0.5 * r.shape.feret_diameter * cell.height();
  if (cell.state().turgor > 0.0 && r.shape.solidity >= 0.995) r.laplace_ratio = cell.mean_wall_tension() / load;
  r.dt = dt;
  r.height = cell.height();
  r.steps = steps;
  r.converged = converged;
  r.escaped = cell.escaped_fluid_count();
  const auto [lo, hi] = std::minmax_element(cell.fluid().mass.begin(), cell.fluid().mass.end());
  r.mass_spread = *hi / *lo;
  r.seconds = seconds;
  r.limiting = limiting;
  return r;
}

/// The rows as the CSV table DIR/single_cell.csv (ratios A/A0, P/P0, D/D0, R/R0 to the first
/// row, the fresh state; laplace_ratio empty where no turgor is imposed).
[[nodiscard]] inline io::CsvTable cell_state_table(const std::vector<CellStateRow>& rows) {
  io::CsvTable table({"x_over_x0", "area_um2", "perimeter_um", "feret_um", "roundness",
                      "elongation", "compactness", "turgor_kpa", "steps", "solidity",
                      "concave_vertices", "folds", "imposed_turgor_kpa", "water_mass_ratio", "fluid_mass_ratio",
                      "density_error", "fluid_fill", "void_fraction", "min_abs_pressure_kpa",
                      "laplace_ratio", "dt_ns", "converged", "A_A0",
                      "P_P0", "D_D0", "R_R0", "C_C0", "EL_EL0", "height_um", "escaped_fluid",
                      "dt_limit", "mass_max_over_min", "wall_seconds"});
  if (rows.empty()) return table;
  const CellStateRow& f = rows.front();
  for (const CellStateRow& r : rows) {
    const auto& s = r.shape;
    std::optional<double> laplace;
    if (std::isfinite(r.laplace_ratio)) laplace = r.laplace_ratio;
    table.add_row({r.x, s.area * 1e12, s.perimeter * 1e6, s.feret_diameter * 1e6, s.roundness,
                   s.elongation, s.compactness, r.mean_pressure * 1e-3, r.steps, s.solidity,
                   s.concave_vertices, s.folds, r.imposed_turgor * 1e-3, r.fluid.water_mass_ratio,
                   r.fluid.fluid_mass_ratio, r.fluid.density_error, r.fluid.fluid_fill,
                   r.fluid.void_fraction, r.fluid.min_absolute_pressure * 1e-3, laplace, r.dt * 1e9,
                   r.converged, s.area / f.shape.area, s.perimeter / f.shape.perimeter,
                   s.feret_diameter / f.shape.feret_diameter, s.roundness / f.shape.roundness,
                   s.compactness / f.shape.compactness, s.elongation / f.shape.elongation,
                   r.height * 1e6, r.escaped, r.limiting, r.mass_spread, r.seconds});
  }
  return table;
}

/// The rows as a fixed-width console table (header line, one line per state).
[[nodiscard]] inline std::string cell_state_console(const std::vector<CellStateRow>& rows) {
  char line[512];
  std::snprintf(line, sizeof line, "%6s %10s %9s %8s %7s %6s %6s %9s %7s %8s %6s %6s %6s %6s %6s %6s %6s %5s\n",
                "X/X0", "A[um2]", "P[um]", "D[um]", "R", "EL", "C", "P[kPa]", "steps", "solidity", "A/A0", "P/P0",
                "D/D0", "R/R0", "water", "drho", "void", "conv");
  std::string text = line;
  if (rows.empty()) return text;
  const CellStateRow& f = rows.front();
  for (const CellStateRow& r : rows) {
    const auto& s = r.shape;
    std::snprintf(line, sizeof line,
                  "%6.2f %10.1f %9.2f %8.2f %7.4f %6.3f %6.3f %9.2f %7zu %8.4f %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %5s\n", r.x,
                  s.area * 1e12, s.perimeter * 1e6, s.feret_diameter * 1e6, s.roundness, s.elongation, s.compactness,
                  r.mean_pressure * 1e-3, r.steps, s.solidity, s.area / f.shape.area,
                  s.perimeter / f.shape.perimeter, s.feret_diameter / f.shape.feret_diameter,
                  s.roundness / f.shape.roundness, r.fluid.water_mass_ratio, r.fluid.density_error,
                  r.fluid.void_fraction, r.converged ? "yes" : "no");
    text += line;
  }
  return text;
}

}  // namespace turgor::protocol
