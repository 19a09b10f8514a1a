#pragma once
/// \file
/// What a scene file holds (docs/scene.md): the `Scene`, its sections, its keys and their
/// units, and `SceneError`. No TOML here: parse.hpp reads a Scene, print.hpp writes one and
/// check.hpp checks one.
///
/// [cell] and [tissue] are the field tables `cell_fields` (cell/parameters.hpp) and
/// `tissue_fields` (tissue/parameters.hpp), plus the material's fresh moisture
/// (`scene_fields` below). The Scene stores them in SI, as CellParameters and
/// TissueParameters; a file's keys carry their unit in the name (`turgor_kpa`) and are
/// converted when read: a value equal to the preset's (in the key's unit) gives the preset's SI
/// value bit for bit, any other value is value x 10^exponent, one correctly rounded operation.
/// The Scene also remembers the value as written so that it prints back exactly.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "turgor/cell/parameters.hpp"
#include "turgor/cell/relaxation.hpp"
#include "turgor/core/error.hpp"
#include "turgor/core/field.hpp"
#include "turgor/materials/materials.hpp"
#include "turgor/tissue/case_hardening.hpp"
#include "turgor/tissue/layout.hpp"
#include "turgor/tissue/parameters.hpp"
#include "turgor/transport/conditions.hpp"

namespace turgor {

/// A scene file that cannot be used: unreadable, not TOML, an unknown key, a wrong type or a
/// value out of range. The message names the file and, where they apply, line, key, value and
/// valid range.
class SceneError : public Error {
 public:
  SceneError(std::string message, std::string source, std::uint32_t line = 0,
             std::uint32_t column = 0, std::string key = {})
      : Error(std::move(message)),
        source_(std::move(source)),
        line_(line),
        column_(column),
        key_(std::move(key)) {}
  /// The file name (or the name given to parse_scene).
  [[nodiscard]] const std::string& source() const noexcept { return source_; }
  /// 1-based line of the offending value or key; 0 when no line applies.
  [[nodiscard]] std::uint32_t line() const noexcept { return line_; }
  [[nodiscard]] std::uint32_t column() const noexcept { return column_; }
  /// Dotted key ("cell.turgor_kpa"); empty when no key applies.
  [[nodiscard]] const std::string& key() const noexcept { return key_; }

 private:
  std::string source_;
  std::uint32_t line_;
  std::uint32_t column_;
  std::string key_;
};

namespace scene {

/// Drying method of the dried states (cell/drying.hpp).
enum class Method { water_content, osmotic, fixed_mass };
/// Shape of the tissue: the paper's 23 cells, a rows x columns block, or explicit positions.
enum class LayoutKind { paper, block, positions };
/// Wall particles per cell by name: coarse 48, paper 96, fine 192.
enum class Resolution { coarse, paper, fine };

[[nodiscard]] constexpr std::string_view name(Method m) noexcept {
  return m == Method::water_content ? "water_content" : m == Method::osmotic ? "osmotic" : "fixed_mass";
}
[[nodiscard]] constexpr std::string_view name(LayoutKind k) noexcept {
  return k == LayoutKind::paper ? "paper" : k == LayoutKind::block ? "block" : "positions";
}
[[nodiscard]] constexpr std::string_view name(Resolution r) noexcept {
  return r == Resolution::coarse ? "coarse" : r == Resolution::paper ? "paper" : "fine";
}
[[nodiscard]] constexpr int wall_particles(Resolution r) noexcept {
  return r == Resolution::coarse ? 48 : r == Resolution::paper ? 96 : 192;
}
[[nodiscard]] constexpr std::optional<Method> method_from_name(std::string_view s) noexcept {
  if (s == "water_content") return Method::water_content;
  if (s == "osmotic") return Method::osmotic;
  if (s == "fixed_mass") return Method::fixed_mass;
  return std::nullopt;
}
[[nodiscard]] constexpr std::optional<RelaxationSolver> solver_from_name(std::string_view s) noexcept {
  if (s == "quasi_static") return RelaxationSolver::quasi_static;
  if (s == "dynamic") return RelaxationSolver::dynamic;
  return std::nullopt;
}
[[nodiscard]] constexpr std::optional<TimeIntegrator> integrator_from_name(std::string_view s) noexcept {
  if (s == "automatic") return TimeIntegrator::automatic;
  if (s == "leapfrog") return TimeIntegrator::leapfrog;
  if (s == "predictor_leapfrog") return TimeIntegrator::predictor_leapfrog;
  return std::nullopt;
}
[[nodiscard]] constexpr std::optional<Resolution> resolution_from_name(std::string_view s) noexcept {
  if (s == "coarse") return Resolution::coarse;
  if (s == "paper") return Resolution::paper;
  if (s == "fine") return Resolution::fine;
  return std::nullopt;
}
[[nodiscard]] constexpr std::optional<LayoutKind> layout_kind_from_name(std::string_view s) noexcept {
  if (s == "paper") return LayoutKind::paper;
  if (s == "block") return LayoutKind::block;
  if (s == "positions") return LayoutKind::positions;
  return std::nullopt;
}

/// [layout]: which cells a tissue has. rows/columns apply to `block`, positions to `positions`.
struct LayoutSection {
  LayoutKind kind = LayoutKind::paper;
  int rows = 5;
  int columns = 5;
  std::vector<LatticePosition> positions;
  friend bool operator==(const LayoutSection&, const LayoutSection&) = default;
};

/// [relaxation]: the step cap and convergence tolerances of every state (cell/relaxation.hpp).
struct RelaxationSection {
  /// The solver of every equilibrium state: quasi-static (FIRE) by default in every program.
  RelaxationSolver solver = quasi_static_settings().solver;
  /// The step of either solver (RelaxationSettings::integrator): the predictor leapfrog by
  /// default (quasi_static_settings()).
  TimeIntegrator integrator = quasi_static_settings().integrator;
  std::int64_t max_steps = static_cast<std::int64_t>(RelaxationSettings{}.max_steps);
  std::int64_t kinetic_damping = 0;  ///< steps between kinetic-damping samples; 0 = off (dynamic only)
  /// The residual criterion of both solvers (cell/quasi_static.hpp); 0 selects the area drift
  /// (dynamic only).
  double force_tolerance = quasi_static_settings().force_tolerance;
  double pressure_tolerance = quasi_static_settings().pressure_tolerance;
  double area_drift_tolerance = RelaxationSettings{}.area_drift_tolerance;
  double kinetic_energy_tolerance = RelaxationSettings{}.kinetic_energy_tolerance;
  /// Factor on the fluid's viscosity while the quasi-static solver relaxes (FireSettings::fluid_damping).
  double fluid_damping = quasi_static_settings().fire.fluid_damping;
  /// Factor on the wall permeability while the quasi-static solver relaxes, 0 = automatic
  /// (FireSettings::permeability_factor).
  double permeability_factor = quasi_static_settings().fire.permeability_factor;
  /// FIRE's steps in the fresh inflation before the dynamic solver goes on, 0 = FIRE alone
  /// (FireSettings::fresh_steps_before_fallback).
  std::int64_t fresh_fire_steps = static_cast<std::int64_t>(quasi_static_settings().fire.fresh_steps_before_fallback);
  /// FIRE steers by the forces at rest in dried states (FireSettings::power_at_rest; off).
  bool fire_power_at_rest = quasi_static_settings().fire.power_at_rest;
  /// Factor on the fluid particles' inertia while the quasi-static solver relaxes a dried state
  /// (FireSettings::fluid_inertia; 1 = off).
  double fluid_inertia = quasi_static_settings().fire.fluid_inertia;
  friend bool operator==(const RelaxationSection&, const RelaxationSection&) = default;
};

/// [output]: where a program writes.
struct OutputSection {
  std::string directory = "turgor_out";
  bool figures = true;
  friend bool operator==(const OutputSection&, const OutputSection&) = default;
};

/// The values of [cell] and [tissue] keys as a file wrote them, in the key's unit, by dotted
/// key: printing gives them back digit for digit. How a value was written never makes two
/// scenes differ, so this compares equal to any other.
struct WrittenValues {
  std::map<std::string, double, std::less<>> values;
  friend bool operator==(const WrittenValues&, const WrittenValues&) noexcept { return true; }
};

struct Scene;
namespace detail {
/// Sets [cell] and [tissue] to preset `material` at `wall_particles` wall particles.
inline void set_preset(Scene& s, std::string_view material, int wall_particles);
}  // namespace detail

/// Everything a run needs. Default: apple at the paper's resolution, the 23-cell tissue, the
/// paper's case-hardening profile, states 1.0 .. 0.3, the water-content drying reading; each program adjusts
/// these built-in defaults before applying a file. [cell] and [tissue] are in SI.
struct Scene {
  std::string material = "apple";
  Method method = Method::water_content;
  std::vector<double> states{1.0, 0.8, 0.6, 0.4, 0.3};  ///< boundary X/X0, each in (0, 1]
  CellParameters cell;                ///< [cell], SI
  double fresh_moisture_dry_basis = 0;  ///< [cell] X0 [kg water / kg solids]
  double solids_density = 0;            ///< [cell] rho_s [kg m^-3] of the dry solids
  TissueParameters tissue;            ///< [tissue], SI
  LayoutSection layout;
  std::vector<double> case_hardening{CaseHardeningProfile{}.fractions};
  RelaxationSection relaxation;
  transport::DryingConditions drying;  ///< [drying]: drying in time (drying_in_time only)
  OutputSection output;
  WrittenValues written;  ///< [cell]/[tissue] values as the file wrote them (printing only)

  Scene() { detail::set_preset(*this, material, cell.wall_particles); }
  friend bool operator==(const Scene&, const Scene&) = default;
};

/// The [cell] keys that are not CellParameters fields: the material's fresh moisture and solids density.
inline constexpr std::array<Field<Scene>, 2> scene_fields{{
    {.name = "fresh_moisture_dry_basis", .member = &Scene::fresh_moisture_dry_basis,
     .symbol = "X0", .unit = "kg/kg", .range = range::positive(),
     .meaning = "fresh moisture content, kg water per kg solids",
     .scene = {"fresh_moisture_kg_per_kg", "kg/kg"}},
    {.name = "solids_density", .member = &Scene::solids_density, .symbol = "rho_s",
     .unit = "kg/m^3", .range = range::positive(),
     .meaning = "density of the dry solids (ideal-shrinkage volume rule of water_content)",
     .scene = {"solids_density_kg_per_m3", "kg/m^3"}},
}};

/// [relaxation]: the step cap and convergence tolerances of every state.
inline constexpr std::array<Field<RelaxationSection>, 11> relaxation_fields{{
    {.name = "max_steps", .member = &RelaxationSection::max_steps,
     .range = range::closed(1, 100000000), .meaning = "step cap per state",
     .scene = {"max_steps"}},
    {.name = "kinetic_damping", .member = &RelaxationSection::kinetic_damping,
     .range = range::closed(0, 1000000),
     .meaning = "steps between kinetic-damping samples in dried states, 0 = off (used by the study)",
     .scene = {"kinetic_damping"}},
    {.name = "force_tolerance", .member = &RelaxationSection::force_tolerance,
     .range = range::non_negative(),
     .meaning = "rms net force per particle / (P_T0 Z0 L0) that counts as converged; 0 = area drift instead (dynamic only)",
     .scene = {"force_tolerance"}},
    {.name = "pressure_tolerance", .member = &RelaxationSection::pressure_tolerance,
     .range = range::positive(),
     .meaning = "pressure balance |P - (-Pi)| / P_T0 where A.18 is open that counts as converged",
     .scene = {"pressure_tolerance"}},
    {.name = "area_drift_tolerance", .member = &RelaxationSection::area_drift_tolerance,
     .range = range::positive(),
     .meaning = "relative area drift over the window that counts as converged (force_tolerance = 0 only)",
     .scene = {"area_drift_tolerance"}},
    {.name = "kinetic_energy_tolerance", .member = &RelaxationSection::kinetic_energy_tolerance,
     .range = range::positive(), .meaning = "KE / (P_T0 A_hex Z0) that counts as converged",
     .scene = {"kinetic_energy_tolerance"}},
    {.name = "fluid_damping", .member = &RelaxationSection::fluid_damping,
     .range = range::closed(min_fluid_damping, max_fluid_damping),
     .meaning = "quasi-static dried states only: factor on the fluid's viscosity while relaxing (vanishes at rest; 1 = the model's; "
                "below 1 with integrator = predictor_leapfrog, the default, the fluid creeps to rest sooner; docs/solver.md)",
     .scene = {"fluid_damping"}},
    {.name = "permeability_factor", .member = &RelaxationSection::permeability_factor,
     .range = {0.0, max_permeability_factor, false, false, permeability_factor_rule},
     .meaning = "quasi-static dried states only: factor on the wall permeability L_p while relaxing, 0 = "
                "as fast as the step allows, else at least 1 (1 = the model's; docs/solver.md)",
     .scene = {"permeability_factor"}},
    {.name = "fresh_fire_steps", .member = &RelaxationSection::fresh_fire_steps,
     .range = range::closed(0, 100000000),
     .meaning = "quasi-static fresh states only: FIRE's steps; not converged by then, the state goes on with the "
                "dynamic solver (0 = FIRE alone; dried states use FIRE alone; docs/solver.md)",
     .scene = {"fresh_fire_steps"}},
    {.name = "fire_power_at_rest", .member = &RelaxationSection::fire_power_at_rest,
     .meaning = "quasi-static dried states only: FIRE's power and the scale of its velocity mixing from the forces at rest, without "
                "the viscosity and the dashpots (fresh states: as stepped; docs/solver.md)",
     .scene = {"fire_power_at_rest"}},
    {.name = "fluid_inertia", .member = &RelaxationSection::fluid_inertia,
     .range = range::closed(1.0, max_fluid_inertia),
     .meaning = "quasi-static dried states only: factor on the fluid particles' inertia while relaxing, not their mass "
                "or any force (1 = off; 3 took apple's and potato's dried states in fewer steps, grape's and carrot's in more; docs/solver.md)",
     .scene = {"fluid_inertia"}},
}};

/// Calls `f(section, table, part)` for each field table of the scene ([relaxation], [cell],
/// [tissue]), in printing order; `part(scene)` is the object the table describes.
template <class F>
void for_each_table(F&& f) {
  f(std::string_view("relaxation"), relaxation_fields, [](auto& s) -> auto& { return s.relaxation; });
  f(std::string_view("cell"), cell_fields, [](auto& s) -> auto& { return s.cell; });
  f(std::string_view("cell"), scene_fields, [](auto& s) -> auto& { return s; });
  f(std::string_view("tissue"), tissue_fields, [](auto& s) -> auto& { return s.tissue; });
  f(std::string_view("drying"), transport::drying_fields, [](auto& s) -> auto& { return s.drying; });
}
/// Calls `f(section, field, object)` for every field key of `s`, in printing order. `S` is Scene or const Scene.
template <class S, class F>
void for_each_field(S& s, F&& f) {
  for_each_table([&](std::string_view section, const auto& table, auto part) {
    for (const auto& field : table) f(section, field, part(s));
  });
}

/// A key of the scene that is not a field of a table: its table ("" for the top level), name,
/// TOML type and meaning (with its valid range), for the printer's comments and docs/scene.md.
struct KeyDoc {
  std::string_view section;
  std::string_view key;
  std::string_view type;
  std::string_view meaning;     ///< the printed comment
  std::string_view more = {};   ///< what docs/scene.md adds to it
};
/// Every such key, in printing order. `resolution` is read, never printed (its line is a comment).
inline constexpr std::array<KeyDoc, 14> other_keys{{
    {"", "material", "string",
     "preset the [cell] and [tissue] values start from: apple | potato | carrot | grape"},
    {"", "method", "string", "drying reading: water_content (default) | osmotic | fixed_mass"},
    {"", "states", "array of floats", "boundary X/X0 of the states, each in (0, 1]",
     "At least one. The fresh state 1.0 is always run first, then the others from wettest to driest"},
    {"", "resolution", "string",
     "\"coarse\" | \"paper\" | \"fine\" sets [cell] wall_particles = 48 | 96 | 192"},
    {"output", "directory", "string", "output folder (created)", "Not empty"},
    {"output", "figures", "boolean", "draw the matplotlib figures"},
    {"relaxation", "solver", "string",
     "quasi_static (FIRE, default) | dynamic (time-accurate, with kinetic damping)"},
    {"relaxation", "integrator", "string",
     "the step: predictor_leapfrog (default) | leapfrog | automatic (predictor_leapfrog for the dynamic solver, leapfrog for FIRE)",
     "The leapfrog is forward Euler for the density and the velocity of an acoustic mode; the dynamic solver settles "
     "dried cells at 60 MPa only with the predictor leapfrog, on which FIRE with fluid_damping = 0.1 settles dried states "
     "in fewer steps (docs/solver.md, \"The residual at rest, and the fluid's creep\"). The fresh inflation of the "
     "quasi-static solver always steps the leapfrog"},
    {"layout", "kind", "string",
     "paper (the 23-cell tissue) | block (rows x columns) | positions (the list below)"},
    {"layout", "rows", "integer", "block only: rows, [1, 1000]", "At most 10000 cells"},
    {"layout", "columns", "integer", "block only: columns, [1, 1000]", "At most 10000 cells"},
    {"layout", "positions", "array of [row, column] integer pairs",
     "positions only: [row, column] lattice positions, connected",
     "1-10000 distinct, edge-connected positions, each coordinate in [-10000, 10000]"},
    {"case_hardening", "fractions", "array of floats",
     "fraction of the boundary's moisture loss dried by layer 0, 1, ...; each in [0, 1]",
     "The last also for deeper layers; at least one. `[1.0]` is uniform drying"},
    {"drying", "faces", "string",
     "evaporating faces of drying_in_time: all (every boundary edge) | top (a slab drying through its upper face)"},
}};
/// The tables of a scene file in printing order ("" is the top level).
inline constexpr std::array<std::string_view, 8> sections{
    "", "output", "relaxation", "cell", "tissue", "layout", "case_hardening", "drying"};

/// The case-hardening profile of the scene (fractions per layer).
[[nodiscard]] inline CaseHardeningProfile case_hardening_profile(const Scene& s) {
  return CaseHardeningProfile{s.case_hardening};
}

/// The resolution whose wall-particle count the scene uses, if it is one of the three.
[[nodiscard]] inline std::optional<Resolution> resolution_of(const Scene& s) noexcept {
  for (Resolution r : {Resolution::coarse, Resolution::paper, Resolution::fine})
    if (wall_particles(r) == s.cell.wall_particles) return r;
  return std::nullopt;
}

/// The tissue layout of the scene for material `m` (pitch = lattice_pitch(perimeter, g)).
/// Throws ParameterError (e.g. positions not connected).
[[nodiscard]] inline TissueLayout tissue_layout(const Scene& s, const materials::Material& m) {
  const double pitch = lattice_pitch(m.cell.hexagon_perimeter, m.tissue.pectin_thickness);
  switch (s.layout.kind) {
    case LayoutKind::block:
      return block_layout(s.layout.rows, s.layout.columns, pitch);
    case LayoutKind::positions:
      return layout_from_positions(s.layout.positions, pitch);
    case LayoutKind::paper:
      break;
  }
  return paper_tissue_layout(pitch);
}

namespace detail {

/// The most wall particles a scene accepts (the library has no upper limit): the bound of an
/// integer field without one.
inline constexpr int max_wall_particles = 100000;

/// 10^e for 0 <= e <= 22: exact doubles.
[[nodiscard]] constexpr double power_of_ten(int e) noexcept {
  double p = 1.0;
  for (int i = 0; i < e; ++i) p *= 10.0;
  return p;
}
/// Scene unit -> SI: value x 10^exponent, one correctly rounded operation by an exact power.
[[nodiscard]] constexpr double to_si(double value, int exponent) noexcept {
  return exponent >= 0 ? value * power_of_ten(exponent) : value / power_of_ten(-exponent);
}
/// SI -> scene unit, the inverse operation.
[[nodiscard]] constexpr double from_si(double value, int exponent) noexcept {
  return exponent >= 0 ? value / power_of_ten(exponent) : value * power_of_ten(-exponent);
}

/// "cell.turgor_kpa"
[[nodiscard]] inline std::string dotted(std::string_view section, std::string_view key) {
  std::string s(section);
  if (!s.empty()) s += '.';
  s.append(key);
  return s;
}

/// The value of `field` of `object` in its scene key's unit: as the file wrote it when that
/// still gives the stored SI value, else converted from SI.
template <class P>
[[nodiscard]] double scene_value(const Scene& s, std::string_view section, const Field<P>& field,
                                 const P& object) {
  const double si = field.get(object);
  const auto w = s.written.values.find(dotted(section, field.scene.key));
  if (w != s.written.values.end() && to_si(w->second, field.scene.exponent) == si) return w->second;
  return from_si(si, field.scene.exponent);
}

/// The largest value of an integer field that a scene accepts.
template <class P>
[[nodiscard]] constexpr double scene_max(const Field<P>& field) noexcept {
  return field.range.hi == range::inf ? max_wall_particles : field.range.hi;
}

/// The valid range of `field` as a scene accepts it, in its key's unit ("[12, 100000]").
template <class P>
[[nodiscard]] std::string scene_range(const Field<P>& field) {
  if (field.is_bool()) return "true | false";
  if (field.is_integer())
    return std::string("[")
        .append(std::to_string(static_cast<long long>(field.range.lo)))
        .append(", ")
        .append(std::to_string(static_cast<long long>(scene_max(field))))
        .append("]");
  Range r = field.range;
  r.reason = {};
  return r.text(to_si(1.0, field.scene.exponent));
}

inline void set_preset(Scene& s, std::string_view material, int wall_particles) {
  const materials::Material m = materials::material(material, wall_particles);
  s.material = std::string(material);
  s.cell = m.cell;
  s.tissue = m.tissue;
  s.fresh_moisture_dry_basis = m.fresh_moisture_dry_basis;
  s.solids_density = m.solids_density;
  s.written.values.clear();
}

}  // namespace detail
}  // namespace scene
}  // namespace turgor
