#pragma once
/// \file
/// Scene files: every primary parameter of a run in one TOML file (docs/scene.md).
///
/// Optional component. This is the only turgor header that needs toml++ (Debian
/// `libtomlplusplus-dev`, header-only: TOML_HEADER_ONLY defaults to 1 here, so no link library
/// is needed); it is not part of the umbrella header `turgor/turgor.hpp`, and the rest of the
/// library needs only Eigen.
///
/// A `Scene` holds what a program runs: the material preset its [cell] and [tissue] values
/// start from, every CellParameters and TissueParameters field, the tissue layout, the
/// case-hardening profile, the states, the drying method, the relaxation controls and the
/// output folder. Scene keys carry their unit in the name (`turgor_kpa`, `height_um`) and the
/// Scene stores the values in those units, exactly as written; `to_material` is the one place
/// that converts them to SI. A value equal to the preset's (in the key's unit) gives the
/// preset's SI value bit for bit, so a printed default scene runs exactly the built-in defaults.
///
/// Merging: a program starts from its own defaults (a Scene), `parse_scene`/`load_scene` apply
/// the file on top of them, and the program applies the command-line options it was given.
/// `to_toml` prints every parameter; its output parses back to an identical Scene and prints
/// identically (numbers use the shortest round-trip form of std::to_chars).
///
/// Errors: `SceneError`, whose message names the file and, where they apply, the line and
/// column, the key, the value and the valid range (range checks are the library's own
/// `validate()` messages). Unknown keys (in any table), wrong types, values out of range,
/// syntax errors and unreadable files are all errors. An integer is accepted where a float is
/// expected (if exactly representable); a float is never accepted where an integer is.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <ios>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#ifndef TOML_HEADER_ONLY
#define TOML_HEADER_ONLY 1
#endif
#include <toml++/toml.h>

#include "turgor/cell/parameters.hpp"
#include "turgor/cell/relaxation.hpp"
#include "turgor/core/error.hpp"
#include "turgor/materials/materials.hpp"
#include "turgor/tissue/case_hardening.hpp"
#include "turgor/tissue/layout.hpp"
#include "turgor/tissue/tissue.hpp"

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
enum class Method { osmotic, fixed_mass };
/// Shape of the tissue: the paper's 23 cells, a rows x columns block, or explicit positions.
enum class LayoutKind { paper, block, positions };
/// Wall particles per cell by name: coarse 48, paper 96, fine 192.
enum class Resolution { coarse, paper, fine };

[[nodiscard]] constexpr std::string_view name(Method m) noexcept {
  return m == Method::osmotic ? "osmotic" : "fixed_mass";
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
  if (s == "osmotic") return Method::osmotic;
  if (s == "fixed_mass") return Method::fixed_mass;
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

/// [cell]: every CellParameters primary field and the material's fresh moisture, in the units
/// the key names (um, MPa, kPa; SI otherwise). Defaults: the apple preset at 96 particles.
struct CellSection {
  int wall_particles = 96;
  double smoothing_ratio = 0;
  double hexagon_perimeter_um = 0;
  double height_um = 0;
  double wall_thickness_um = 0;
  double shear_modulus_mpa = 0;
  double beta = 0;
  double wall_density_kg_per_m3 = 0;
  double damping_ratio = 0;
  double wall_inertia_scale = 0;
  double bending_scale = 0;
  double contraction_rigidity_n = 0;
  double contraction_ratio = 0;
  double fluid_density_kg_per_m3 = 0;
  double compression_modulus_mpa = 0;
  double viscosity_pa_s = 0;
  double turgor_kpa = 0;
  double osmotic_potential_kpa = 0;
  double permeability_m_per_pa_s = 0;
  bool osmosis_per_particle = true;
  double contact_strength_ratio = 0;
  double fluid_wall_contact_ratio = 0;
  double wall_wall_contact_ratio = 0;
  double attraction_strength_ratio = 0;
  double attraction_cutoff_ratio = 0;
  double fresh_moisture_kg_per_kg = 0;  ///< Material::fresh_moisture_dry_basis
  friend bool operator==(const CellSection&, const CellSection&) = default;
};

/// [tissue]: every TissueParameters field, in the units the key names.
struct TissueSection {
  double pectin_thickness_um = 0;
  double pectin_stiffness_ratio = 0;
  double contact_strength_ratio = 0;
  double pectin_damping_ratio = 0;
  friend bool operator==(const TissueSection&, const TissueSection&) = default;
};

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
  std::int64_t max_steps = static_cast<std::int64_t>(RelaxationSettings{}.max_steps);
  std::int64_t kinetic_damping = 0;  ///< steps between kinetic-damping samples; 0 = off
  double area_drift_tolerance = RelaxationSettings{}.area_drift_tolerance;
  double kinetic_energy_tolerance = RelaxationSettings{}.kinetic_energy_tolerance;
  friend bool operator==(const RelaxationSection&, const RelaxationSection&) = default;
};

/// [output]: where a program writes.
struct OutputSection {
  std::string directory = "turgor_out";
  bool figures = true;
  friend bool operator==(const OutputSection&, const OutputSection&) = default;
};

struct Scene;
namespace detail {
/// The [cell] and [tissue] sections of preset `material` (wall particles: `wall_particles`).
inline void set_preset(Scene& s, std::string_view material, int wall_particles);
}  // namespace detail

/// Everything a run needs, in the units of the scene keys. Default: apple at the paper's
/// resolution, the 23-cell tissue, the paper's case-hardening profile, states 1.0 .. 0.3,
/// osmotic drying; each program adjusts these built-in defaults before applying a file.
struct Scene {
  std::string material = "apple";
  Method method = Method::osmotic;
  std::vector<double> states{1.0, 0.8, 0.6, 0.4, 0.3};  ///< boundary X/X0, each in (0, 1]
  CellSection cell;
  TissueSection tissue;
  LayoutSection layout;
  std::vector<double> case_hardening{CaseHardeningProfile{}.fractions};
  RelaxationSection relaxation;
  OutputSection output;

  Scene() { detail::set_preset(*this, material, cell.wall_particles); }
  friend bool operator==(const Scene&, const Scene&) = default;
};

namespace detail {

inline constexpr std::array<std::string_view, 4> scene_materials{"apple", "potato", "carrot",
                                                                  "grape"};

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

/// A [cell] or [tissue] quantity: where it lives in the Scene, where in the Material, its unit.
struct Quantity {
  std::string_view table;
  std::string_view key;
  double& (*in_scene)(Scene&);
  double& (*in_material)(materials::Material&);
  int exponent;  ///< SI value = scene value x 10^exponent
  std::string_view comment;
};

#define TURGOR_SCENE_QUANTITY(table, key, material_field, exponent, comment)                 \
  Quantity {                                                                                 \
    #table, #key, [](Scene& s) -> double& { return s.table.key; },                           \
        [](materials::Material& m) -> double& { return m.material_field; }, exponent, comment \
  }
/// Every floating-point quantity of [cell] and [tissue], in printing order. The one place that
/// knows the SI conversion of each key.
inline const std::array<Quantity, 28> quantities{{
    TURGOR_SCENE_QUANTITY(cell, smoothing_ratio, cell.smoothing_ratio, 0, "h0/dx, [0.5, 3]"),
    TURGOR_SCENE_QUANTITY(cell, hexagon_perimeter_um, cell.hexagon_perimeter, -6,
                          "perimeter of the initial hexagon [um], (0, inf)"),
    TURGOR_SCENE_QUANTITY(cell, height_um, cell.height, -6, "Z0, initial cell height [um], (0, inf)"),
    TURGOR_SCENE_QUANTITY(cell, wall_thickness_um, cell.wall_thickness, -6,
                          "T0, wall thickness [um], (0, inf)"),
    TURGOR_SCENE_QUANTITY(cell, shear_modulus_mpa, cell.shear_modulus, 6,
                          "G, wall shear modulus [MPa], (0, inf)"),
    TURGOR_SCENE_QUANTITY(cell, beta, cell.beta, 0, "beta of A.3, [0, 1]"),
    TURGOR_SCENE_QUANTITY(cell, wall_density_kg_per_m3, cell.wall_density, 0,
                          "wall density [kg/m^3] (wall inertia only), (0, inf)"),
    TURGOR_SCENE_QUANTITY(cell, damping_ratio, cell.damping_ratio, 0,
                          "wall dashpot as a fraction of critical damping, [0, inf)"),
    TURGOR_SCENE_QUANTITY(cell, wall_inertia_scale, cell.wall_inertia_scale, 0,
                          "relaxation lever: wall mass multiplier, [0.001, 1e6]"),
    TURGOR_SCENE_QUANTITY(cell, bending_scale, cell.bending_scale, 0,
                          "k_b / beam value E Z0 T0^3/(6 L0), [0, inf)"),
    TURGOR_SCENE_QUANTITY(cell, contraction_rigidity_n, cell.contraction_rigidity, 0,
                          "k_wc L0 of A.8 [N], [0, inf)"),
    TURGOR_SCENE_QUANTITY(cell, contraction_ratio, cell.contraction_ratio, 0, "a/b of A.8, [0, 1]"),
    TURGOR_SCENE_QUANTITY(cell, fluid_density_kg_per_m3, cell.fluid_density, 0,
                          "rho0, fluid density [kg/m^3], (0, inf)"),
    TURGOR_SCENE_QUANTITY(cell, compression_modulus_mpa, cell.compression_modulus, 6,
                          "K, fluid compression modulus [MPa], (0, inf)"),
    TURGOR_SCENE_QUANTITY(cell, viscosity_pa_s, cell.viscosity, 0, "mu [Pa s], [0, inf)"),
    TURGOR_SCENE_QUANTITY(cell, turgor_kpa, cell.turgor, 3, "P_T0, fresh turgor [kPa], (0, inf)"),
    TURGOR_SCENE_QUANTITY(cell, osmotic_potential_kpa, cell.osmotic_potential, 3,
                          "Pi of the fresh state [kPa], (-inf, 0]"),
    TURGOR_SCENE_QUANTITY(cell, permeability_m_per_pa_s, cell.permeability, 0,
                          "L_p [m/(Pa s)], [0, inf)"),
    TURGOR_SCENE_QUANTITY(cell, contact_strength_ratio, cell.contact_strength_ratio, 0,
                          "f0 / (|P_T0| dx Z0 r0) of the LJ contacts, (0, inf)"),
    TURGOR_SCENE_QUANTITY(cell, fluid_wall_contact_ratio, cell.fluid_wall_contact_ratio, 0,
                          "r0/dx of fluid-wall repulsion, (0, 1]"),
    TURGOR_SCENE_QUANTITY(cell, wall_wall_contact_ratio, cell.wall_wall_contact_ratio, 0,
                          "r0/L0 of wall-wall repulsion, (0, 1]"),
    TURGOR_SCENE_QUANTITY(cell, attraction_strength_ratio, cell.attraction_strength_ratio, 0,
                          "f0a/f0 of the fluid-wall attraction, [0, inf)"),
    TURGOR_SCENE_QUANTITY(cell, attraction_cutoff_ratio, cell.attraction_cutoff_ratio, 0,
                          "rc/r0 of the fluid-wall attraction, (1, inf)"),
    TURGOR_SCENE_QUANTITY(cell, fresh_moisture_kg_per_kg, fresh_moisture_dry_basis, 0,
                          "X0, fresh moisture [kg water / kg solids], (0, inf)"),
    TURGOR_SCENE_QUANTITY(tissue, pectin_thickness_um, tissue.pectin_thickness, -6,
                          "g, gap between neighbouring walls [um], (0, inf)"),
    TURGOR_SCENE_QUANTITY(tissue, pectin_stiffness_ratio, tissue.pectin_stiffness_ratio, 0,
                          "k_pectin / k_w, [0, inf)"),
    TURGOR_SCENE_QUANTITY(tissue, contact_strength_ratio, tissue.contact_strength_ratio, 0,
                          "f0 of A.22 / f0 of the fluid-wall contact, [0, inf)"),
    TURGOR_SCENE_QUANTITY(tissue, pectin_damping_ratio, tissue.pectin_damping_ratio, 0,
                          "pectin dashpot / critical damping, [0, inf)"),
}};
#undef TURGOR_SCENE_QUANTITY

inline void set_preset(Scene& s, std::string_view material, int wall_particles) {
  materials::Material m = materials::material(material, wall_particles);
  s.material = std::string(material);
  s.cell.wall_particles = wall_particles;
  s.cell.osmosis_per_particle = m.cell.osmosis_per_particle;
  for (const Quantity& q : quantities) q.in_scene(s) = from_si(q.in_material(m), q.exponent);
}

// ---- formatting ----------------------------------------------------------------------------

/// Shortest decimal that reads back as exactly `v`, always a TOML float ("457.0", "1e-05").
[[nodiscard]] inline std::string format_double(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::array<char, 64> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  std::string s(buf.data(), res.ptr);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

/// A TOML basic string (quoted, with escapes).
[[nodiscard]] inline std::string quote(std::string_view s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"') out += "\\\"";
    else if (ch == '\\') out += "\\\\";
    else if (ch == '\n') out += "\\n";
    else if (ch == '\t') out += "\\t";
    else if (c < 0x20 || c == 0x7f) {
      constexpr char hex[] = "0123456789ABCDEF";
      out += "\\u00";
      out += hex[c >> 4];
      out += hex[c & 0xf];
    } else {
      out += ch;
    }
  }
  out += '"';
  return out;
}

[[nodiscard]] inline std::string format_list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + format_double(v[i]);
  return s + "]";
}

// ---- parsing -------------------------------------------------------------------------------

/// Reads a TOML document and reports against one source name.
class Reader {
 public:
  Reader(std::string_view source, const Scene& defaults) : source_(source), scene_(defaults) {}

  [[noreturn]] void fail(const toml::source_region* where, std::string_view key,
                         const std::string& what) const {
    std::string msg = source_;
    std::uint32_t line = 0, column = 0;
    if (where && where->begin.line > 0) {
      line = where->begin.line;
      column = where->begin.column;
      msg += ':' + std::to_string(line) + ':' + std::to_string(column);
    }
    msg += ": ";
    if (!key.empty()) msg += "key '" + std::string(key) + "': ";
    msg += what;
    throw SceneError(msg, source_, line, column, std::string(key));
  }

  /// A short description of a node for messages: its value (truncated) or its kind.
  [[nodiscard]] static std::string describe(const toml::node& n) {
    if (const auto* s = n.as_string()) {
      const std::string& v = s->get();
      return "string " + quote(v.size() > 60 ? v.substr(0, 60) + "..." : v);
    }
    if (const auto* i = n.as_integer()) return "integer " + std::to_string(i->get());
    if (const auto* f = n.as_floating_point()) return "float " + format_double(f->get());
    if (const auto* b = n.as_boolean()) return std::string("boolean ") + (b->get() ? "true" : "false");
    if (const auto* a = n.as_array()) return "an array of " + std::to_string(a->size()) + " elements";
    if (n.is_table()) return "a table";
    return "a date/time";
  }

  [[noreturn]] void wrong_type(const toml::node& n, std::string_view key, std::string_view expected) const {
    fail(&n.source(), key, "expects " + std::string(expected) + ", got " + describe(n));
  }

  [[nodiscard]] double number(const toml::node& n, std::string_view key) const {
    if (const auto* f = n.as_floating_point()) return f->get();
    if (const auto* i = n.as_integer()) {
      const std::int64_t v = i->get();
      // Exactly representable only: |v| <= 2^53 (a larger integer would be rounded).
      constexpr std::int64_t exact = std::int64_t{1} << 53;
      if (v > exact || v < -exact)
        fail(&n.source(), key, "integer " + std::to_string(v) +
                                   " is not exactly representable as a float; valid range: "
                                   "[-2^53, 2^53] for integers, or write a float");
      return static_cast<double>(v);
    }
    wrong_type(n, key, "a number (float or integer)");
    return 0.0;  // unreachable
  }
  [[nodiscard]] std::int64_t integer(const toml::node& n, std::string_view key, std::int64_t lo,
                                     std::int64_t hi) const {
    const auto* i = n.as_integer();
    if (!i) wrong_type(n, key, "an integer");
    const std::int64_t v = i->get();
    if (v < lo || v > hi)
      fail(&n.source(), key, "value " + std::to_string(v) + " is out of range; valid range: [" +
                                 std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  [[nodiscard]] const std::string& string(const toml::node& n, std::string_view key) const {
    const auto* s = n.as_string();
    if (!s) wrong_type(n, key, "a string");
    return s->get();
  }
  [[nodiscard]] bool boolean(const toml::node& n, std::string_view key) const {
    const auto* b = n.as_boolean();
    if (!b) wrong_type(n, key, "a boolean (true or false)");
    return b->get();
  }
  [[nodiscard]] const toml::table& table(const toml::node& n, std::string_view key) const {
    const auto* t = n.as_table();
    if (!t) wrong_type(n, key, "a table");
    return *t;
  }
  [[nodiscard]] const toml::array& array(const toml::node& n, std::string_view key) const {
    const auto* a = n.as_array();
    if (!a) wrong_type(n, key, "an array");
    return *a;
  }
  [[nodiscard]] std::vector<double> numbers(const toml::node& n, std::string_view key) const {
    std::vector<double> v;
    const toml::array& a = array(n, key);
    for (std::size_t i = 0; i < a.size(); ++i)
      v.push_back(number(*a.get(i), std::string(key) + "[" + std::to_string(i) + "]"));
    return v;
  }

  /// Refuses every key of `t` not in `known`, naming the valid keys.
  void only(const toml::table& t, std::string_view prefix,
            std::initializer_list<std::string_view> known) const {
    for (auto&& [k, v] : t) {
      if (std::find(known.begin(), known.end(), k.str()) != known.end()) continue;
      std::string valid;
      for (std::string_view s : known) valid += (valid.empty() ? "" : ", ") + std::string(s);
      const std::string full = prefix.empty() ? std::string(k.str()) : std::string(prefix) + "." + std::string(k.str());
      fail(&k.source(), full,
           "unknown key" + std::string(prefix.empty() ? "" : " in [" + std::string(prefix) + "]") +
               "; valid keys: " + valid);
    }
  }
  /// Refuses every key of `t` that names no quantity of `table_name` (or an extra key).
  void only_quantities(const toml::table& t, std::string_view table_name,
                       std::initializer_list<std::string_view> extra) const {
    for (auto&& [k, v] : t) {
      bool ok = std::find(extra.begin(), extra.end(), k.str()) != extra.end();
      for (const Quantity& q : quantities) ok = ok || (q.table == table_name && q.key == k.str());
      if (ok) continue;
      std::string valid;
      for (std::string_view s : extra) valid += (valid.empty() ? "" : ", ") + std::string(s);
      for (const Quantity& q : quantities)
        if (q.table == table_name) valid += (valid.empty() ? "" : ", ") + std::string(q.key);
      fail(&k.source(), std::string(table_name) + "." + std::string(k.str()),
           "unknown key in [" + std::string(table_name) + "]; valid keys: " + valid);
    }
  }

  /// Remembers where a key was given, for range errors found later.
  void note(std::string key, const toml::node& n) { where_.emplace_back(std::move(key), n.source()); }
  [[nodiscard]] const toml::source_region* where(std::string_view key) const {
    for (const auto& [k, r] : where_)
      if (k == key) return &r;
    return nullptr;
  }

  Scene& scene() noexcept { return scene_; }
  [[nodiscard]] const std::string& source() const noexcept { return source_; }

 private:
  std::string source_;
  Scene scene_;
  std::vector<std::pair<std::string, toml::source_region>> where_;
};

/// Checks every value of `s` against its valid range. Errors name `r`'s source and, for keys
/// it saw, their line. Returns the material with the scene's values in SI.
[[nodiscard]] inline materials::Material check(const Scene& s, const Reader& r);

/// Refuses non-ASCII characters outside comments and one-line strings, where TOML allows none.
/// Needed, not only stricter: toml++ 3.3.0 (Debian 12) reaches __builtin_unreachable() - undefined
/// behaviour - when it tests some such characters (U+00A1-U+0499, U+2D8E-U+3187) for whitespace,
/// e.g. `height_um = 5µm` (found by tests/fuzz/scene_fuzz.cpp). It tests every character of a
/// bare value up to the next whitespace, ',', ']', '}' or '#', so a quote inside such a run
/// (`x = 0"é"`) does not open a string here either. Multi-line strings, where toml++ also tests
/// characters for whitespace, must be ASCII.
inline void check_characters(std::string_view text, const std::string& source) {
  enum class In { toml, comment, basic, literal, multi_basic, multi_literal };
  In in = In::toml;
  bool bare = false;       // inside a run of bare characters that toml++ may scan ahead over
  bool key = true;         // a '=' here ends a key (line start, after '{' or a ',' in '{}')
  std::string brackets;    // open '[' and '{'
  std::uint32_t line = 1, column = 0;
  std::size_t i = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;  // a UTF-8 byte-order mark
  const auto at = [&](std::string_view s) { return text.substr(i, s.size()) == s; };
  // Skips the rest of a closing delimiter; up to two more quotes belong to the string.
  const auto close = [&](char quote) {
    while (i + 3 < text.size() && text[i + 3] == quote) ++i;
    i += 2;
    in = In::toml;
  };
  for (; i < text.size(); ++i) {
    const char c = text[i];
    const auto byte = static_cast<unsigned char>(c);
    if ((byte & 0xC0u) != 0x80u) ++column;
    if (c == '\n') {
      ++line;
      column = 0;
      if (in != In::multi_basic && in != In::multi_literal) {
        in = In::toml;
        bare = false;
        key = brackets.empty();
      }
      continue;
    }
    if (byte >= 0x80u && in != In::comment && in != In::basic && in != In::literal) {
      throw SceneError(source + ':' + std::to_string(line) + ':' + std::to_string(column) +
                           ": non-ASCII character outside a comment or a one-line string; "
                           "valid: ASCII, and UTF-8 only in comments and \"...\" or '...' strings",
                       source, line, column);
    }
    switch (in) {
      case In::toml:
        if (c == '#') {
          in = In::comment;
        } else if (c == ' ' || c == '\t' || c == '\r') {
          bare = false;
        } else if (c == ',') {
          bare = false;
          key = !brackets.empty() && brackets.back() == '{';
        } else if (c == ']' || c == '}') {
          bare = false;
          if (!brackets.empty()) brackets.pop_back();
        } else if (c == '[' || c == '{') {
          if (brackets.size() < 4096) brackets += c;
          key = c == '{';
        } else if (c == '=') {
          if (key) bare = false;
          key = false;
        } else if ((c == '"' || c == '\'') && !bare) {
          if (at("\"\"\"") || at("'''")) {
            in = c == '"' ? In::multi_basic : In::multi_literal;
            i += 2;
          } else {
            in = c == '"' ? In::basic : In::literal;
          }
        } else {
          bare = true;
        }
        break;
      case In::comment:
        break;
      case In::basic:
        if (c == '\\' && i + 1 < text.size() && text[i + 1] != '\n') ++i;
        else if (c == '"') in = In::toml;
        break;
      case In::multi_basic:
        if (c == '\\' && i + 1 < text.size() && text[i + 1] != '\n') ++i;
        else if (at("\"\"\"")) close('"');
        break;
      case In::literal:
        if (c == '\'') in = In::toml;
        break;
      case In::multi_literal:
        if (at("'''")) close('\'');
        break;
    }
  }
}

[[nodiscard]] inline toml::table parse_document(std::string_view text, const std::string& source) {
  check_characters(text, source);
#if TOML_EXCEPTIONS
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const toml::source_region& where = e.source();
    std::string msg = source;
    if (where.begin.line > 0)
      msg += ':' + std::to_string(where.begin.line) + ':' + std::to_string(where.begin.column);
    msg += ": TOML syntax error: " + std::string(e.description());
    throw SceneError(msg, source, where.begin.line, where.begin.column);
  }
#else
  toml::parse_result result = toml::parse(text, source);
  if (!result) {
    const toml::parse_error& e = result.error();
    const toml::source_region& where = e.source();
    std::string msg = source;
    if (where.begin.line > 0)
      msg += ':' + std::to_string(where.begin.line) + ':' + std::to_string(where.begin.column);
    msg += ": TOML syntax error: " + std::string(e.description());
    throw SceneError(msg, source, where.begin.line, where.begin.column);
  }
  return std::move(result).table();
#endif
}

}  // namespace detail

/// Applies the TOML scene `text` on top of `defaults` and checks the result. `source_name`
/// names the text in every message (usually the file name). Throws SceneError.
[[nodiscard]] inline Scene parse_scene(std::string_view text, std::string_view source_name,
                                       const Scene& defaults = Scene{}) {
  using detail::Quantity;
  detail::Reader r(source_name, defaults);
  const toml::table root = detail::parse_document(text, r.source());
  Scene& s = r.scene();
  r.only(root, "", {"material", "method", "resolution", "states", "output", "relaxation", "cell",
                    "tissue", "layout", "case_hardening"});

  // The preset first: the [cell] and [tissue] values start from it.
  if (const toml::node* n = root.get("material")) {
    const std::string& m = r.string(*n, "material");
    if (std::find(detail::scene_materials.begin(), detail::scene_materials.end(), m) ==
        detail::scene_materials.end())
      r.fail(&n->source(), "material", "unknown material " + detail::quote(m) +
                                           "; valid materials: apple, potato, carrot, grape");
    detail::set_preset(s, m, s.cell.wall_particles);
  }
  const toml::table* cell = nullptr;
  if (const toml::node* n = root.get("cell")) cell = &r.table(*n, "cell");
  std::optional<Resolution> resolution;
  if (const toml::node* n = root.get("resolution")) {
    resolution = resolution_from_name(r.string(*n, "resolution"));
    if (!resolution)
      r.fail(&n->source(), "resolution",
             "unknown resolution " + detail::quote(r.string(*n, "resolution")) +
                 "; valid: coarse (48 wall particles), paper (96), fine (192)");
    s.cell.wall_particles = wall_particles(*resolution);
    r.note("resolution", *n);
  }
  if (const toml::node* n = root.get("method")) {
    const auto m = method_from_name(r.string(*n, "method"));
    if (!m)
      r.fail(&n->source(), "method", "unknown method " + detail::quote(r.string(*n, "method")) +
                                         "; valid: osmotic, fixed_mass");
    s.method = *m;
  }
  if (const toml::node* n = root.get("states")) {
    s.states = r.numbers(*n, "states");
    r.note("states", *n);
  }

  if (const toml::node* n = root.get("output")) {
    const toml::table& t = r.table(*n, "output");
    r.only(t, "output", {"directory", "figures"});
    if (const toml::node* v = t.get("directory")) {
      s.output.directory = r.string(*v, "output.directory");
      if (s.output.directory.empty()) r.fail(&v->source(), "output.directory", "must not be empty");
    }
    if (const toml::node* v = t.get("figures")) s.output.figures = r.boolean(*v, "output.figures");
  }
  if (const toml::node* n = root.get("relaxation")) {
    const toml::table& t = r.table(*n, "relaxation");
    r.only(t, "relaxation",
           {"max_steps", "kinetic_damping", "area_drift_tolerance", "kinetic_energy_tolerance"});
    if (const toml::node* v = t.get("max_steps"))
      s.relaxation.max_steps = r.integer(*v, "relaxation.max_steps", 1, 100000000);
    if (const toml::node* v = t.get("kinetic_damping"))
      s.relaxation.kinetic_damping = r.integer(*v, "relaxation.kinetic_damping", 0, 1000000);
    if (const toml::node* v = t.get("area_drift_tolerance")) {
      s.relaxation.area_drift_tolerance = r.number(*v, "relaxation.area_drift_tolerance");
      r.note("relaxation.area_drift_tolerance", *v);
    }
    if (const toml::node* v = t.get("kinetic_energy_tolerance")) {
      s.relaxation.kinetic_energy_tolerance = r.number(*v, "relaxation.kinetic_energy_tolerance");
      r.note("relaxation.kinetic_energy_tolerance", *v);
    }
  }
  if (cell) {
    r.only_quantities(*cell, "cell", {"wall_particles", "osmosis_per_particle"});
    if (const toml::node* v = cell->get("wall_particles")) {
      const int nw = static_cast<int>(r.integer(*v, "cell.wall_particles", 12, 100000));
      if (resolution && nw != wall_particles(*resolution))
        r.fail(&v->source(), "cell.wall_particles",
               "value " + std::to_string(nw) + " contradicts resolution = \"" +
                   std::string(name(*resolution)) + "\" (" +
                   std::to_string(wall_particles(*resolution)) +
                   " wall particles); give one of the two");
      s.cell.wall_particles = nw;
    }
    if (const toml::node* v = cell->get("osmosis_per_particle"))
      s.cell.osmosis_per_particle = r.boolean(*v, "cell.osmosis_per_particle");
  }
  const toml::table* tissue = nullptr;
  if (const toml::node* n = root.get("tissue")) {
    tissue = &r.table(*n, "tissue");
    r.only_quantities(*tissue, "tissue", {});
  }
  for (const Quantity& q : detail::quantities) {
    const toml::table* t = q.table == "cell" ? cell : tissue;
    if (!t) continue;
    if (const toml::node* v = t->get(q.key)) {
      const std::string key = std::string(q.table) + "." + std::string(q.key);
      q.in_scene(s) = r.number(*v, key);
      r.note(key, *v);
    }
  }

  if (const toml::node* n = root.get("layout")) {
    const toml::table& t = r.table(*n, "layout");
    r.only(t, "layout", {"kind", "rows", "columns", "positions"});
    // A layout that cannot be built is reported at its positions, else its kind, else [layout].
    const toml::node* blame = t.get("positions") ? t.get("positions") : t.get("kind");
    r.note("layout", blame ? *blame : *n);
    if (const toml::node* v = t.get("kind")) {
      const auto k = layout_kind_from_name(r.string(*v, "layout.kind"));
      if (!k)
        r.fail(&v->source(), "layout.kind",
               "unknown layout kind " + detail::quote(r.string(*v, "layout.kind")) +
                   "; valid: paper, block, positions");
      s.layout.kind = *k;
    }
    if (const toml::node* v = t.get("rows"))
      s.layout.rows = static_cast<int>(r.integer(*v, "layout.rows", 1, 1000));
    if (const toml::node* v = t.get("columns"))
      s.layout.columns = static_cast<int>(r.integer(*v, "layout.columns", 1, 1000));
    if (const toml::node* v = t.get("positions")) {
      const toml::array& a = r.array(*v, "layout.positions");
      if (a.size() > 10000)
        r.fail(&v->source(), "layout.positions",
               std::to_string(a.size()) + " positions; valid range: [1, 10000] cells");
      s.layout.positions.clear();
      for (std::size_t i = 0; i < a.size(); ++i) {
        const std::string key = "layout.positions[" + std::to_string(i) + "]";
        const toml::array& pair = r.array(*a.get(i), key);
        if (pair.size() != 2)
          r.fail(&a.get(i)->source(), key,
                 "expects [row, column], got an array of " + std::to_string(pair.size()) +
                     " elements");
        s.layout.positions.push_back(
            {static_cast<int>(r.integer(*pair.get(0), key + "[0] (row)", -10000, 10000)),
             static_cast<int>(r.integer(*pair.get(1), key + "[1] (column)", -10000, 10000))});
      }
    }
  }
  if (const toml::node* n = root.get("case_hardening")) {
    const toml::table& t = r.table(*n, "case_hardening");
    r.only(t, "case_hardening", {"fractions"});
    if (const toml::node* v = t.get("fractions")) {
      s.case_hardening = r.numbers(*v, "case_hardening.fractions");
      r.note("case_hardening.fractions", *v);
    }
  }
  (void)detail::check(s, r);
  return s;
}

/// Reads and parses the scene file `path` on top of `defaults`. Throws SceneError naming the
/// file when it cannot be read or parsed.
[[nodiscard]] inline Scene load_scene(const std::filesystem::path& path,
                                      const Scene& defaults = Scene{}) {
  const std::string source = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw SceneError(source + ": cannot read scene file: it is a directory", source);
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw SceneError(source + ": cannot read scene file: " +
                         (std::filesystem::exists(path, ec) ? "permission denied or unreadable"
                                                            : "no such file"),
                     source);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw SceneError(source + ": cannot read scene file: read error", source);
  return parse_scene(text, source, defaults);
}

/// Checks every value of a Scene built or changed in code (e.g. by command-line options);
/// messages name `source_name`. Throws SceneError.
inline void validate(const Scene& s, std::string_view source_name = "scene") {
  const detail::Reader r(source_name, s);
  (void)detail::check(s, r);
}

/// The material of the scene: the preset `s.material` at `s.cell.wall_particles`, with every
/// [cell] and [tissue] value converted to SI (a value equal to the preset's, in the key's unit,
/// keeps the preset's SI value exactly). Checks every value; throws SceneError.
[[nodiscard]] inline materials::Material to_material(const Scene& s) {
  const detail::Reader r("scene", s);
  return detail::check(s, r);
}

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

inline materials::Material check(const Scene& s, const Reader& r) {
  const auto bad = [&](std::string_view key, const std::string& value, const std::string& why) {
    r.fail(r.where(key), key, "value " + value + " is invalid: " + why);
  };
  if (std::find(scene_materials.begin(), scene_materials.end(), s.material) == scene_materials.end())
    bad("material", quote(s.material), "valid materials: apple, potato, carrot, grape");
  if (s.cell.wall_particles < 12 || s.cell.wall_particles > 100000)
    bad("cell.wall_particles", std::to_string(s.cell.wall_particles), "valid range: [12, 100000]");
  materials::Material preset = materials::material(s.material, s.cell.wall_particles);
  materials::Material m = preset;
  m.cell.osmosis_per_particle = s.cell.osmosis_per_particle;
  Scene copy = s;  // the accessors take a mutable Scene
  for (const Quantity& q : quantities) {
    const double value = q.in_scene(copy);
    const double given_preset = q.in_material(preset);
    q.in_material(m) = value == from_si(given_preset, q.exponent) ? given_preset : to_si(value, q.exponent);
    const std::string key = std::string(q.table) + "." + std::string(q.key);
    try {
      if (q.table == "tissue") m.tissue.validate();
      else if (q.key == "fresh_moisture_kg_per_kg")
        turgor::detail::require_positive("fresh moisture X0 [kg/kg]", m.fresh_moisture_dry_basis);
      else m.cell.validate();
    } catch (const ParameterError& e) {
      std::string why = e.what();
      if (q.exponent != 0) {
        const bool micro = q.exponent < 0;
        why += " (checked in SI: " + format_double(value) + (micro ? " um = " : q.exponent == 3 ? " kPa = " : " MPa = ") +
               format_double(q.in_material(m)) + (micro ? " m)" : " Pa)");
      }
      bad(key, format_double(value), why);
    }
  }
  if (s.states.empty()) bad("states", "[]", "valid range: at least one state");
  for (std::size_t i = 0; i < s.states.size(); ++i)
    if (!(s.states[i] > 0.0 && s.states[i] <= 1.0))
      r.fail(r.where("states"), "states[" + std::to_string(i) + "]",
             "value " + format_double(s.states[i]) + " is out of range; valid range: (0, 1]");
  try {
    turgor::validate(case_hardening_profile(s));
  } catch (const ParameterError& e) {
    bad("case_hardening.fractions", format_list(s.case_hardening), e.what());
  }
  if (s.relaxation.max_steps < 1 || s.relaxation.max_steps > 100000000)
    bad("relaxation.max_steps", std::to_string(s.relaxation.max_steps), "valid range: [1, 100000000]");
  if (s.relaxation.kinetic_damping < 0 || s.relaxation.kinetic_damping > 1000000)
    bad("relaxation.kinetic_damping", std::to_string(s.relaxation.kinetic_damping),
        "valid range: [0, 1000000]");
  const double at = s.relaxation.area_drift_tolerance, kt = s.relaxation.kinetic_energy_tolerance;
  if (!(at > 0.0) || !std::isfinite(at))
    bad("relaxation.area_drift_tolerance", format_double(at), "valid range: (0, inf)");
  if (!(kt > 0.0) || !std::isfinite(kt))
    bad("relaxation.kinetic_energy_tolerance", format_double(kt), "valid range: (0, inf)");
  if (s.output.directory.empty()) bad("output.directory", "\"\"", "must not be empty");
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

/// The scene as TOML: every parameter, each with a comment giving its unit, meaning and valid
/// range. `parse_scene(to_toml(s), ...)` gives back `s`, and printing that gives the same text.
[[nodiscard]] inline std::string to_toml(const Scene& s) {
  using detail::format_double;
  using detail::quote;
  std::ostringstream o;
  const auto line = [&](std::string_view key, const std::string& value, std::string_view comment) {
    std::string kv = std::string(key) + " = " + value;
    if (kv.size() < 38) kv.resize(38, ' ');
    o << kv << "  # " << comment << '\n';
  };
  o << "# turgor scene (docs/scene.md): every parameter of a run. Keys carry their unit in the\n"
       "# name (_um, _kpa, _mpa, ...); keys without one are dimensionless. Accepted by --scene.\n";
  line("material", quote(s.material),
       "preset the [cell] and [tissue] values start from: apple | potato | carrot | grape");
  line("method", quote(name(s.method)), "drying method: osmotic | fixed_mass");
  line("states", detail::format_list(s.states), "boundary X/X0 of the states, each in (0, 1]");
  o << "# resolution = \"coarse\" | \"paper\" | \"fine\" sets [cell] wall_particles = 48 | 96 | 192\n";
  Scene copy = s;
  o << "\n[output]\n";
  line("directory", quote(s.output.directory), "output folder (created)");
  line("figures", s.output.figures ? "true" : "false", "draw the matplotlib figures");
  o << "\n[relaxation]\n";
  line("max_steps", std::to_string(s.relaxation.max_steps), "step cap per state, [1, 1e8]");
  line("kinetic_damping", std::to_string(s.relaxation.kinetic_damping),
       "steps between kinetic-damping samples in dried states, 0 = off, [0, 1e6]");
  line("area_drift_tolerance", format_double(s.relaxation.area_drift_tolerance),
       "relative area drift over the window that counts as converged, (0, inf)");
  line("kinetic_energy_tolerance", format_double(s.relaxation.kinetic_energy_tolerance),
       "KE / (P_T0 A_hex Z0) that counts as converged, (0, inf)");
  for (std::string_view table : {"cell", "tissue"}) {
    o << "\n[" << table << "]\n";
    if (table == "cell") {
      line("wall_particles", std::to_string(s.cell.wall_particles),
           "n_w, wall particles per cell, [12, 100000] (a multiple of 6 for tissues)");
      line("osmosis_per_particle", s.cell.osmosis_per_particle ? "true" : "false",
           "A.18 driven by each particle's pressure (true) or the cell's mean (false)");
    }
    for (const detail::Quantity& q : detail::quantities)
      if (q.table == table) line(q.key, format_double(q.in_scene(copy)), q.comment);
  }
  o << "\n[layout]\n";
  line("kind", quote(name(s.layout.kind)),
       "paper (the 23-cell tissue) | block (rows x columns) | positions (the list below)");
  line("rows", std::to_string(s.layout.rows), "block only: rows, [1, 1000]");
  line("columns", std::to_string(s.layout.columns), "block only: columns, [1, 1000]");
  std::string positions = "[";
  for (std::size_t i = 0; i < s.layout.positions.size(); ++i)
    positions += (i ? ", [" : "[") + std::to_string(s.layout.positions[i].row) + ", " +
                 std::to_string(s.layout.positions[i].column) + "]";
  positions += "]";
  line("positions", positions, "positions only: [row, column] lattice positions, connected");
  o << "\n[case_hardening]\n";
  line("fractions", detail::format_list(s.case_hardening),
       "fraction of the boundary's moisture loss dried by layer 0, 1, ...; each in [0, 1]");
  return o.str();
}

}  // namespace scene
}  // namespace turgor
