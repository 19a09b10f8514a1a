#pragma once
/// \file
/// VTK XML output for ParaView: PolyData snapshots (`.vtp`) and time-series collections
/// (`.pvd`).
///
/// Files are ASCII VTK XML, `version="0.1"`, `byte_order="LittleEndian"`, with `Float64` for
/// coordinates and scalars and `Int32` for integer arrays, connectivity and offsets. Both writers
/// validate everything before opening the file and write through AtomicFile, so an invalid
/// input or a failed write never leaves a partial file behind. `append_cell`,
/// `cell_poly_data` and `tissue_poly_data` map a cell or a tissue to PolyData.
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <ostream>
#include <set>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"
#include "turgor/io/atomic_file.hpp"

namespace turgor::io {

/// One 2-D PolyData snapshot: points (written with z = 0), per-point arrays, polyline cells and
/// dataset-level field data.
struct PolyData {
  /// Point coordinates [m]; z = 0 in the file.
  std::vector<Vec2> points;
  /// Named Float64 per-point arrays, one value per point (e.g. pressure [Pa], density).
  std::vector<std::pair<std::string, std::vector<double>>> point_scalars;
  /// Named Int32 per-point arrays, one value per point (e.g. particle kind, cell id).
  std::vector<std::pair<std::string, std::vector<std::int32_t>>> point_ints;
  /// Polyline cells as point-index lists (>= 2 indices each). A closed outline repeats its
  /// first index at the end.
  std::vector<std::vector<std::int32_t>> polylines;
  /// Named Float64 arrays attached to the whole dataset (e.g. "time", "X/X0"); any length >= 1.
  std::vector<std::pair<std::string, std::vector<double>>> field_data;
  /// Emit one vertex cell per point, so that the points render in ParaView without a glyph
  /// filter.
  bool vertices = true;
};

namespace detail {

/// Escapes the five XML special characters for use inside a double-quoted attribute.
[[nodiscard]] inline std::string xml_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

/// Writes the shortest decimal form of x that reads back to the same value.
template <class Number>
void write_vtk_number(std::ostream& os, Number x) {
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x);
  if (r.ec != std::errc{}) throw Error("turgor: number formatting failed");  // cannot happen
  os.write(buf, r.ptr - buf);
}

/// VTK's ASCII reader parses numbers with operator>>, which rejects inf and nan.
inline void require_vtk_finite(const std::string& what, const std::vector<double>& v) {
  for (const double x : v) {
    if (!std::isfinite(x)) throw ParameterError(what, x, "finite (VTK ASCII cannot store it)");
  }
}

inline void require_vtk_length(const std::string& what, std::size_t n, std::size_t expected) {
  if (n != expected) {
    throw ParameterError(what, static_cast<double>(n),
                         "= number of points (" + std::to_string(expected) + ")");
  }
}

inline void require_vtk_name(std::set<std::string>& seen, const std::string& what,
                             const std::string& name) {
  if (name.empty()) throw ParameterError(what + " name", 0.0, "non-empty");
  if (!seen.insert(name).second) {
    throw ParameterError(what + " name '" + name + "'", 2.0, "used once");
  }
}

inline void validate_poly_data(const PolyData& d) {
  constexpr auto int_max = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  const std::size_t n = d.points.size();
  if (n > int_max) throw ParameterError("number of points", static_cast<double>(n), "<= 2^31-1");
  for (const Vec2& p : d.points) {
    if (!p.allFinite()) {
      throw ParameterError("point coordinates", std::isfinite(p.x()) ? p.y() : p.x(), "finite");
    }
  }
  std::set<std::string> names;
  for (const auto& [name, values] : d.point_scalars) {
    require_vtk_name(names, "point array", name);
    require_vtk_length("point scalar array '" + name + "' length", values.size(), n);
    require_vtk_finite("point scalar array '" + name + "'", values);
  }
  for (const auto& [name, values] : d.point_ints) {
    require_vtk_name(names, "point array", name);
    require_vtk_length("point int array '" + name + "' length", values.size(), n);
  }
  std::size_t connectivity = 0;
  for (const auto& line : d.polylines) {
    if (line.size() < 2) {
      throw ParameterError("polyline length", static_cast<double>(line.size()), "[2, inf)");
    }
    for (const std::int32_t i : line) {
      if (i < 0 || static_cast<std::size_t>(i) >= n) {
        throw ParameterError("polyline point index", static_cast<double>(i),
                             "[0, " + std::to_string(n) + ")");
      }
    }
    connectivity += line.size();
  }
  if (connectivity > int_max) {
    throw ParameterError("polyline connectivity length", static_cast<double>(connectivity),
                         "<= 2^31-1");
  }
  std::set<std::string> field_names;
  for (const auto& [name, values] : d.field_data) {
    require_vtk_name(field_names, "field data", name);
    if (values.empty()) throw ParameterError("field data '" + name + "' length", 0.0, "[1, inf)");
    require_vtk_finite("field data '" + name + "'", values);
  }
}

/// Writes the values of one ASCII DataArray, `per_line` values to a line.
template <class Range>
void write_vtk_values(std::ostream& os, const Range& values, std::size_t per_line,
                  std::string_view indent) {
  std::size_t k = 0;
  for (const auto& v : values) {
    if (k % per_line == 0) {
      if (k > 0) os << '\n';
      os << indent;
    } else {
      os << ' ';
    }
    write_vtk_number(os, v);
    ++k;
  }
  if (k > 0) os << '\n';
}

inline void write_vtk_cells(std::ostream& os, std::string_view tag,
                             const std::vector<std::int32_t>& connectivity,
                             const std::vector<std::int32_t>& offsets) {
  os << "      <" << tag << ">\n";
  os << "        <DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
  write_vtk_values(os, connectivity, 12, "          ");
  os << "        </DataArray>\n";
  os << "        <DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
  write_vtk_values(os, offsets, 12, "          ");
  os << "        </DataArray>\n";
  os << "      </" << tag << ">\n";
}

inline void write_vtp_body(std::ostream& os, const PolyData& d) {
  const std::size_t n = d.points.size();
  const std::size_t n_verts = d.vertices ? n : 0;
  os << "<?xml version=\"1.0\"?>\n";
  os << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  os << "  <PolyData>\n";
  if (!d.field_data.empty()) {
    os << "    <FieldData>\n";
    for (const auto& [name, values] : d.field_data) {
      os << "      <DataArray type=\"Float64\" Name=\"" << xml_escape(name)
         << "\" NumberOfTuples=\"" << values.size() << "\" format=\"ascii\">\n";
      write_vtk_values(os, values, 6, "        ");
      os << "      </DataArray>\n";
    }
    os << "    </FieldData>\n";
  }
  os << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n_verts
     << "\" NumberOfLines=\"" << d.polylines.size()
     << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";

  if (!d.point_scalars.empty() || !d.point_ints.empty()) {
    os << "      <PointData";
    if (!d.point_scalars.empty()) os << " Scalars=\"" << xml_escape(d.point_scalars[0].first) << '"';
    os << ">\n";
    for (const auto& [name, values] : d.point_scalars) {
      os << "        <DataArray type=\"Float64\" Name=\"" << xml_escape(name)
         << "\" format=\"ascii\">\n";
      write_vtk_values(os, values, 6, "          ");
      os << "        </DataArray>\n";
    }
    for (const auto& [name, values] : d.point_ints) {
      os << "        <DataArray type=\"Int32\" Name=\"" << xml_escape(name)
         << "\" format=\"ascii\">\n";
      write_vtk_values(os, values, 12, "          ");
      os << "        </DataArray>\n";
    }
    os << "      </PointData>\n";
  }

  os << "      <Points>\n";
  os << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec2& p : d.points) {
    os << "          ";
    write_vtk_number(os, p.x());
    os << ' ';
    write_vtk_number(os, p.y());
    os << " 0\n";
  }
  os << "        </DataArray>\n";
  os << "      </Points>\n";

  if (n_verts > 0) {
    std::vector<std::int32_t> ids(n);
    std::vector<std::int32_t> ends(n);
    for (std::size_t i = 0; i < n; ++i) {
      ids[i] = static_cast<std::int32_t>(i);
      ends[i] = static_cast<std::int32_t>(i + 1);
    }
    write_vtk_cells(os, "Verts", ids, ends);
  }
  if (!d.polylines.empty()) {
    std::vector<std::int32_t> connectivity;
    std::vector<std::int32_t> offsets;
    offsets.reserve(d.polylines.size());
    for (const auto& line : d.polylines) {
      connectivity.insert(connectivity.end(), line.begin(), line.end());
      offsets.push_back(static_cast<std::int32_t>(connectivity.size()));
    }
    write_vtk_cells(os, "Lines", connectivity, offsets);
  }
  os << "    </Piece>\n";
  os << "  </PolyData>\n";
  os << "</VTKFile>\n";
}

}  // namespace detail

/// Writes `data` as an ASCII VTK XML PolyData file (`.vtp`). The points get z = 0; with
/// `data.vertices` every point is also a vertex cell (offsets 1, 2, ..., N); polylines become
/// line cells (offsets = running end positions in the connectivity array, as VTK XML expects);
/// the first point scalar array, if any, is marked as the active scalars; field data is
/// written at dataset level. Throws ParameterError, before touching the file, when a per-point
/// array's length differs from the number of points (the message names the array), a value is
/// not finite, a polyline has fewer than 2 indices or an index out of range, or an array name
/// is empty or repeated; throws IoError naming the path when writing fails.
inline void write_vtp(const std::filesystem::path& path, const PolyData& data) {
  detail::validate_poly_data(data);
  write_atomically(path, [&data](std::ostream& os) { detail::write_vtp_body(os, data); });
}

/// Writes a ParaView collection (`.pvd`) listing one dataset per time step: each pair is
/// (time [s], file name). File names are written as given and are resolved by ParaView
/// relative to the `.pvd` file's directory, so pass names relative to it (with '/'
/// separators). Throws ParameterError for a non-finite time or an empty file name, IoError
/// naming the path when writing fails.
inline void write_pvd(const std::filesystem::path& path,
                      const std::vector<std::pair<double, std::string>>& timestep_and_file) {
  for (const auto& [t, file] : timestep_and_file) {
    if (!std::isfinite(t)) throw ParameterError("pvd timestep", t, "finite");
    if (file.empty()) throw ParameterError("pvd file name length", 0.0, "[1, inf)");
  }
  write_atomically(path, [&timestep_and_file](std::ostream& os) {
    os << "<?xml version=\"1.0\"?>\n";
    os << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
    os << "  <Collection>\n";
    for (const auto& [t, file] : timestep_and_file) {
      os << "    <DataSet timestep=\"";
      detail::write_vtk_number(os, t);
      os << "\" group=\"\" part=\"0\" file=\"" << detail::xml_escape(file) << "\"/>\n";
    }
    os << "  </Collection>\n";
    os << "</VTKFile>\n";
  });
}

/// A per-point array of `d` by name, created (empty) when missing.
template <class T>
[[nodiscard]] std::vector<T>& point_array(std::vector<std::pair<std::string, std::vector<T>>>& arrays,
                                          std::string_view name) {
  for (auto& [n, v] : arrays)
    if (n == name) return v;
  return arrays.emplace_back(std::string(name), std::vector<T>{}).second;
}

/// Appends one cell (a BasicCell, or anything with fluid() and wall() particle sets) to `d`:
/// the fluid particles, then the wall particles with the closed wall outline as a polyline,
/// then, when `virtual_particles`, the wall's virtual particles. Per-point arrays: `kind`
/// (0 fluid, 1 wall, 2 virtual), `pressure_Pa`, `density_kg_m3` and `mass_kg` (0 where a kind
/// has none). The one cell-to-PolyData mapping of every program.
template <class CellT>
void append_cell(PolyData& d, const CellT& cell, bool virtual_particles = false) {
  // Every array exists before any reference is taken: creating one may move the others.
  for (const char* name : {"pressure_Pa", "density_kg_m3", "mass_kg"}) (void)point_array(d.point_scalars, name);
  auto& kind = point_array(d.point_ints, "kind");
  auto& pressure = point_array(d.point_scalars, "pressure_Pa");
  auto& density = point_array(d.point_scalars, "density_kg_m3");
  auto& mass = point_array(d.point_scalars, "mass_kg");
  const auto add = [&](const Vec2& x, std::int32_t k, double p, double rho, double m) {
    d.points.push_back(x);
    kind.push_back(k);
    pressure.push_back(p);
    density.push_back(rho);
    mass.push_back(m);
  };
  const auto& f = cell.fluid();
  const auto& w = cell.wall();
  for (std::size_t i = 0; i < f.size(); ++i) add(f.position[i], 0, f.pressure[i], f.density[i], f.mass[i]);
  std::vector<std::int32_t> outline;
  for (std::size_t k = 0; k < w.size(); ++k) {
    outline.push_back(static_cast<std::int32_t>(d.points.size()));
    add(w.position[k], 1, 0.0, 0.0, w.mass);
  }
  if (!outline.empty()) {
    outline.push_back(outline.front());
    d.polylines.push_back(std::move(outline));
  }
  if (virtual_particles)
    for (std::size_t k = 0; k < w.size(); ++k) add(w.virtual_position[k], 2, 0.0, 0.0, 0.0);
}

/// One cell as PolyData (append_cell), with the field `x_over_x0`.
template <class CellT>
[[nodiscard]] PolyData cell_poly_data(const CellT& cell, double x_over_x0, bool virtual_particles = false) {
  PolyData d;
  append_cell(d, cell, virtual_particles);
  d.field_data.emplace_back("x_over_x0", std::vector<double>{x_over_x0});
  return d;
}

/// A tissue (a BasicTissue: cells() and layout()) as PolyData: every cell by append_cell, and
/// per point `cell_id`, `layer` and `x_over_x0` (`x_over_x0[i]`: cell i's moisture), with the
/// field `x_over_x0_boundary`.
template <class TissueT>
[[nodiscard]] PolyData tissue_poly_data(const TissueT& tissue, const std::vector<double>& x_over_x0,
                                        double boundary_x_over_x0) {
  if (x_over_x0.size() != tissue.cells().size())
    throw ParameterError("tissue_poly_data: X/X0 values (one per cell)", static_cast<double>(x_over_x0.size()),
                         "= " + std::to_string(tissue.cells().size()));
  PolyData d;
  std::vector<std::int32_t> cell_id, layer;
  std::vector<double> moisture;
  for (std::size_t i = 0; i < tissue.cells().size(); ++i) {
    const std::size_t before = d.points.size();
    append_cell(d, tissue.cells()[i]);
    const std::size_t n = d.points.size() - before;
    cell_id.insert(cell_id.end(), n, static_cast<std::int32_t>(i));
    layer.insert(layer.end(), n, static_cast<std::int32_t>(tissue.layout().layer[i]));
    moisture.insert(moisture.end(), n, x_over_x0[i]);
  }
  d.point_ints.emplace_back("cell_id", std::move(cell_id));
  d.point_ints.emplace_back("layer", std::move(layer));
  d.point_scalars.emplace_back("x_over_x0", std::move(moisture));
  d.field_data.emplace_back("x_over_x0_boundary", std::vector<double>{boundary_x_over_x0});
  return d;
}

}  // namespace turgor::io
