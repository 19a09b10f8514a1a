#pragma once
/// \file
/// Checks a Scene against every valid range (the field tables' ranges for [relaxation], [cell]
/// and [tissue])
/// and turns it into a materials::Material. Errors are SceneError naming the source and, for
/// keys read from a file, their line.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <string>
#include <string_view>

#include "turgor/cell/drying.hpp"
#include "turgor/cell/time_step.hpp"
#include "turgor/core/error.hpp"
#include "turgor/materials/materials.hpp"
#include "turgor/scene/format.hpp"
#include "turgor/scene/schema.hpp"

namespace turgor::scene {
namespace detail {

/// Checks every value of `s`; messages name `source` and the locations in `at`. Returns the
/// material of the scene.
[[nodiscard]] inline materials::Material check(const Scene& s, const std::string& source,
                                               const Locations& at) {
  const auto bad = [&](std::string_view key, const std::string& value, const std::string& why) {
    fail(source, at.find(key), key, "value " + value + " is invalid: " + why);
  };
  const auto& names = materials::material_names;
  if (std::find(names.begin(), names.end(), s.material) == names.end())
    bad("material", quote(s.material), "valid materials: apple, potato, carrot, grape");
  for_each_field(s, [&](std::string_view section, const auto& field, const auto& object) {
    if (field.is_bool()) return;
    const double si = field.get(object);
    if (field.is_integer()) {
      if (si < field.range.lo || si > scene_max(field))
        bad(dotted(section, field.scene.key), std::to_string(static_cast<long long>(si)),
            "valid range: " + scene_range(field));
      return;
    }
    try {
      field.check(si);
    } catch (const ParameterError& e) {
      const double value = scene_value(s, section, field, object);
      std::string why = e.what();
      if (field.scene.exponent != 0)
        why += " (checked in SI: " + format_double(value) + " " + std::string(field.scene.unit) +
               " = " + format_double(si) + " " + std::string(field.unit) + ")";
      bad(dotted(section, field.scene.key), format_double(value), why);
    }
  });
  const materials::Material m{s.material, s.cell, s.tissue, s.fresh_moisture_dry_basis, s.solids_density};

  if (s.states.empty()) bad("states", "[]", "valid range: at least one state");
  for (std::size_t i = 0; i < s.states.size(); ++i)
    if (!(s.states[i] > 0.0 && s.states[i] <= 1.0))
      fail(source, at.find("states"), "states[" + std::to_string(i) + "]",
           "value " + format_double(s.states[i]) + " is out of range; valid range: (0, 1]");
  try {
    turgor::validate(case_hardening_profile(s));
  } catch (const ParameterError& e) {
    bad("case_hardening.fractions", format_list(s.case_hardening), e.what());
  }
  if (s.output.directory.empty()) bad("output.directory", "\"\"", "must not be empty");
  if (s.relaxation.solver == RelaxationSolver::quasi_static && !(s.relaxation.force_tolerance > 0.0))
    bad("relaxation.force_tolerance", format_double(s.relaxation.force_tolerance),
        "valid range with solver = \"quasi_static\": (0, inf); the area-drift criterion (0) is the dynamic solver's only");
  if (!is_valid_permeability_factor(s.relaxation.permeability_factor))
    bad("relaxation.permeability_factor", format_double(s.relaxation.permeability_factor),
        "valid range: " + std::string(permeability_factor_rule));
  const LayoutSection& l = s.layout;
  if (l.rows < 1 || l.rows > 1000) bad("layout.rows", std::to_string(l.rows), "valid range: [1, 1000]");
  if (l.columns < 1 || l.columns > 1000)
    bad("layout.columns", std::to_string(l.columns), "valid range: [1, 1000]");
  if (l.kind == LayoutKind::block && l.rows * l.columns > 10000)
    bad("layout.rows", std::to_string(l.rows) + " x " + std::to_string(l.columns) + " columns",
        "valid range: at most 10000 cells");
  if (l.positions.size() > 10000)
    bad("layout.positions", std::to_string(l.positions.size()) + " positions",
        "valid range: [1, 10000] cells");
  for (const LatticePosition& p : l.positions)
    if (std::abs(p.row) > 10000 || std::abs(p.column) > 10000)
      bad("layout.positions", "[" + std::to_string(p.row) + ", " + std::to_string(p.column) + "]",
          "valid range: rows and columns in [-10000, 10000]");
  try {
    (void)tissue_layout(s, m);
  } catch (const ParameterError& e) {
    bad("layout", std::string(name(l.kind)), e.what());
  }
  return m;
}

}  // namespace detail

/// Checks every value of a Scene built or changed in code (e.g. by command-line options);
/// messages name `source_name`. Throws SceneError.
inline void validate(const Scene& s, std::string_view source_name = "scene") {
  (void)detail::check(s, std::string(source_name), {});
}

/// The material of the scene: its [cell] and [tissue] values under the name of its preset.
/// Checks every value; throws SceneError.
[[nodiscard]] inline materials::Material to_material(const Scene& s) {
  return detail::check(s, "scene", {});
}

/// The relaxation settings of the scene's [relaxation] (the caller adds an observer):
/// solver, step cap, tolerances; with the residual criterion convergence is checked every 50
/// steps (a check costs one pass over the particles). Kinetic damping is for the caller to set
/// (the study uses it in dried states only, and only with the dynamic solver).
[[nodiscard]] inline RelaxationSettings relaxation_settings(const Scene& s) {
  RelaxationSettings r;
  r.solver = s.relaxation.solver;
  r.integrator = s.relaxation.integrator;
  r.max_steps = static_cast<std::size_t>(s.relaxation.max_steps);
  r.force_tolerance = s.relaxation.force_tolerance;
  r.pressure_tolerance = s.relaxation.pressure_tolerance;
  r.area_drift_tolerance = s.relaxation.area_drift_tolerance;
  r.kinetic_energy_tolerance = s.relaxation.kinetic_energy_tolerance;
  r.fire.fluid_damping = s.relaxation.fluid_damping;
  r.fire.permeability_factor = s.relaxation.permeability_factor;
  r.fire.fresh_steps_before_fallback = static_cast<std::size_t>(s.relaxation.fresh_fire_steps);
  r.fire.power_at_rest = s.relaxation.fire_power_at_rest;
  r.fire.fluid_inertia = s.relaxation.fluid_inertia;
  if (r.force_tolerance > 0.0) r.check_interval = quasi_static_settings().check_interval;
  return r;
}

/// Calls `f(method)` with the scene's drying reading as its policy object (cell/drying.hpp).
/// The method's mass rule holds the apple's X0 and solids density; a program applies each
/// material's own with materials::for_material.
template <class F>
decltype(auto) with_drying_method(const Scene& s, F&& f) {
  switch (s.method) {
    case Method::osmotic: return f(OsmoticDrying{});
    case Method::fixed_mass: return f(FixedMassDrying{});
    case Method::water_content: break;
  }
  return f(WaterContentDrying{});
}

}  // namespace turgor::scene
