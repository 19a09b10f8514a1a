#pragma once
/// \file
/// The case-hardening study's measurements and tables (protocol/study.hpp runs the study).
///
/// Per cell and state a `CellRow` (shape metrics, turgor, the fluid diagnostics of
/// protocol/diagnostics.hpp, escaped fluid, steps, convergence, centroid). `write_study` writes them as DIR/study.csv;
/// `write_summary` writes DIR/summary.csv: per material x condition x state, for all cells and
/// per layer, the mean of each cell's ratio to its own fresh state (solidity: the mean itself).
/// Both write a partial table (a run still going, or one that stopped) only when it does not
/// hold fewer rows than the file there, and a complete one always: a failed or interrupted run,
/// a --resume among them, never shortens a table. `write_snapshot` writes one state of the
/// tissue as ParaView .vtp (io/vtk.hpp) and appends it to an extended-XYZ series (io/xyz.hpp).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"
#include "turgor/geometry/polygon.hpp"
#include "turgor/io/csv.hpp"
#include "turgor/io/vtk.hpp"
#include "turgor/io/xyz.hpp"
#include "turgor/protocol/diagnostics.hpp"
#include "turgor/tissue/tissue.hpp"

namespace turgor::protocol {

/// One cell's measured state.
struct CellRow {
  std::string material, condition;
  double boundary_x = 1.0, cell_x = 1.0;
  int cell_id = 0, layer = 0;
  geometry::ShapeMetrics shape{};
  double turgor_pa = 0.0;
  FluidDiagnostics fluid{};
  std::size_t escaped = 0, steps = 0;
  bool converged = true;
  Vec2 centroid = Vec2::Zero();
};

/// Writes the tissue `t` (cell i at X/X0 = xs[i]) as one .vtp (io::tissue_poly_data: cell id, layer, X/X0, kind, pressure
/// per particle; wall outlines as polylines) and appends a frame to an extended-XYZ series.
inline void write_snapshot(const Tissue& t, const std::vector<double>& xs, const std::filesystem::path& vtp,
                    io::XyzSeries& xyz, double boundary_x) {
  const io::PolyData pd = io::tissue_poly_data(t, xs, boundary_x);
  io::write_vtp(vtp, pd);
  const auto array = [](const auto& arrays, std::string_view name) -> const auto& {
    for (const auto& [n, v] : arrays)
      if (n == name) return v;
    throw Error("no array " + std::string(name));
  };
  const auto& kind = array(pd.point_ints, "kind");
  const auto& pressure = array(pd.point_scalars, "pressure_Pa");
  io::XyzFrame f;
  std::vector<std::int64_t> cell_id, layer;
  std::vector<double> kpa;
  for (std::size_t k = 0; k < pd.points.size(); ++k) {
    f.species.push_back(kind[k] == 0 ? "F" : "W");
    f.positions.push_back(pd.points[k] * 1e6);
    cell_id.push_back(array(pd.point_ints, "cell_id")[k]);
    layer.push_back(array(pd.point_ints, "layer")[k]);
    kpa.push_back(pressure[k] * 1e-3);
  }
  f.columns = {{"cell_id", cell_id}, {"layer", layer}, {"x_over_x0", array(pd.point_scalars, "x_over_x0")},
               {"pressure_kPa", kpa}};
  std::ostringstream bx;
  bx << boundary_x;
  f.info = {{"boundary_x_over_x0", bx.str()}, {"units", "um"}};
  xyz.add(f);
}

/// Appends one row per cell of `t`; `rule` is the drying reading's mass rule.
template <class MassRule>
void append_rows(std::vector<CellRow>& rows, const Tissue& t, const std::string& material,
                 const std::string& condition, double boundary_x, const std::vector<double>& xs,
                 std::size_t steps, bool converged, const MassRule& rule) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto& c = t.cell(i);
    CellRow r;
    r.material = material;
    r.condition = condition;
    r.boundary_x = boundary_x;
    r.cell_x = xs[i];
    r.cell_id = static_cast<int>(i);
    r.layer = t.layout().layer[i];
    r.shape = c.shape();
    r.turgor_pa = c.mean_pressure();
    r.fluid = measure_fluid(c, rule);
    r.escaped = c.escaped_fluid_count();
    r.steps = steps;
    r.converged = converged;
    r.centroid = geometry::centroid(std::span<const Vec2>(c.wall().position));
    rows.push_back(r);
  }
}

/// Writes DIR/study.csv: the complete table of a finished run always, a partial one (`complete`
/// false) only when it does not hold fewer rows than the file there (CsvTable::write_unless_shorter).
inline bool write_study(const std::vector<CellRow>& rows, const std::filesystem::path& path, bool complete) {
  io::CsvTable table({"material", "condition", "x_over_x0_boundary", "x_over_x0_cell",
                              "cell_id", "layer", "area_um2", "perimeter_um", "feret_um",
                              "roundness", "elongation", "compactness", "turgor_kpa", "solidity",
                              "concave_vertices", "folds", "converged", "steps", "water_mass_ratio",
                              "fluid_mass_ratio", "density_error", "fluid_fill", "void_fraction",
                              "min_abs_pressure_kpa", "escaped_fluid", "centroid_x_um", "centroid_y_um"});
  for (const CellRow& r : rows) {
    const auto& s = r.shape;
    table.add_row({r.material, r.condition, r.boundary_x, r.cell_x, r.cell_id, r.layer,
                   s.area * 1e12, s.perimeter * 1e6, s.feret_diameter * 1e6, s.roundness,
                   s.elongation, s.compactness, r.turgor_pa * 1e-3, s.solidity, s.concave_vertices,
                   s.folds, r.converged, r.steps, r.fluid.water_mass_ratio, r.fluid.fluid_mass_ratio,
                   r.fluid.density_error, r.fluid.fluid_fill, r.fluid.void_fraction,
                   r.fluid.min_absolute_pressure * 1e-3, r.escaped,
                   r.centroid.x() * 1e6, r.centroid.y() * 1e6});
  }
  if (!complete) return table.write_unless_shorter(path);
  table.write(path);
  return true;
}

/// Per material x condition x state, for all cells and per layer: the mean of each cell's ratio
/// to its own fresh state (solidity: the mean itself).
inline bool write_summary(const std::vector<CellRow>& rows, const std::filesystem::path& path, bool complete) {
  io::CsvTable table({"material", "condition", "x_over_x0_boundary", "x_over_x0_mean",
                              "layer", "A_A0", "D_D0", "P_P0", "R_R0", "EL_EL0", "C_C0", "solidity",
                              "water_mass_ratio"});
  std::map<std::tuple<std::string, std::string, int>, const CellRow*> fresh;
  for (const CellRow& r : rows)
    if (r.boundary_x == 1.0) fresh[{r.material, r.condition, r.cell_id}] = &r;
  // group keys in first-seen order
  std::vector<std::tuple<std::string, std::string, double>> groups;
  for (const CellRow& r : rows) {
    const auto key = std::make_tuple(r.material, r.condition, r.boundary_x);
    if (std::find(groups.begin(), groups.end(), key) == groups.end()) groups.push_back(key);
  }
  for (const auto& [material, condition, bx] : groups) {
    std::vector<const CellRow*> members;
    int max_layer = 0;
    for (const CellRow& r : rows)
      if (r.material == material && r.condition == condition && r.boundary_x == bx) {
        members.push_back(&r);
        max_layer = std::max(max_layer, r.layer);
      }
    double xmean = 0.0;
    for (const CellRow* r : members) xmean += r->cell_x;
    xmean /= static_cast<double>(members.size());
    for (int layer = -1; layer <= max_layer; ++layer) {
      double a = 0, d = 0, p = 0, rr = 0, el = 0, c = 0, sol = 0, water = 0;
      int n = 0;
      for (const CellRow* r : members) {
        if (layer >= 0 && r->layer != layer) continue;
        const CellRow& f = *fresh.at({material, condition, r->cell_id});
        a += r->shape.area / f.shape.area;
        d += r->shape.feret_diameter / f.shape.feret_diameter;
        p += r->shape.perimeter / f.shape.perimeter;
        rr += r->shape.roundness / f.shape.roundness;
        el += r->shape.elongation / f.shape.elongation;
        c += r->shape.compactness / f.shape.compactness;
        sol += r->shape.solidity;
        water += r->fluid.water_mass_ratio;
        ++n;
      }
      if (n == 0) continue;
      const double k = 1.0 / n;
      table.add_row({material, condition, bx, xmean,
                     layer < 0 ? std::string("all") : std::to_string(layer), a * k, d * k, p * k,
                     rr * k, el * k, c * k, sol * k, water * k});
    }
  }
  if (!complete) return table.write_unless_shorter(path);
  table.write(path);
  return true;
}

}  // namespace turgor::protocol
