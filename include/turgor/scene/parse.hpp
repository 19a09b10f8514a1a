#pragma once
/// \file
/// Reads scene files: `parse_scene` applies a TOML text on top of a Scene, `load_scene` a file.
///
/// Merging: a program starts from its own defaults (a Scene), the file is applied on top of
/// them, then the program applies the command-line options it was given. Unknown keys (in any
/// table), wrong types, values out of range, syntax errors and unreadable files are all
/// SceneError. An integer is accepted where a float is expected (if exactly representable); a
/// float is never accepted where an integer is. [cell] and [tissue] keys are the field tables'
/// scene keys, converted to SI as schema.hpp describes.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <ios>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <variant>
#include <vector>

#include "turgor/materials/materials.hpp"
#include "turgor/scene/check.hpp"
#include "turgor/scene/document.hpp"
#include "turgor/scene/format.hpp"
#include "turgor/scene/schema.hpp"

namespace turgor::scene {
namespace detail {

/// Every key a table of a scene file accepts, in printing order ("" is the top level).
[[nodiscard]] inline std::vector<std::string_view> keys_of(std::string_view section) {
  std::vector<std::string_view> keys;
  for (const KeyDoc& k : other_keys)
    if (k.section == section) keys.push_back(k.key);
  if (section.empty())
    for (std::string_view t : sections)
      if (!t.empty()) keys.push_back(t);
  for_each_table([&](std::string_view table, const auto& fields, auto) {
    if (table == section)
      for (const auto& f : fields) keys.push_back(f.scene.key);
  });
  return keys;
}

/// Reads the nodes of one TOML document, reporting against one source name.
class Reader {
 public:
  explicit Reader(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(const toml::node& n, std::string_view key, const std::string& what) const {
    detail::fail(source_, location(n), key, what);
  }
  /// The value of a string key that names one of a set (`from_name` maps a name to it or to
  /// nullopt). Any other name fails, naming the key, the value and `valid`.
  template <class FromName>
  [[nodiscard]] auto named(const toml::node& n, std::string_view key, std::string_view what, FromName from_name,
                           std::string_view valid) const {
    const std::string text = string(n, key);
    const auto v = from_name(text);
    if (!v) fail(n, key, "unknown " + std::string(what) + " " + quote(text) + "; valid: " + std::string(valid));
    return *v;
  }
  [[nodiscard]] static Location location(const toml::node& n) {
    return {n.source().begin.line, n.source().begin.column};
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
    fail(n, key, "expects " + std::string(expected) + ", got " + describe(n));
  }

  [[nodiscard]] double number(const toml::node& n, std::string_view key) const {
    if (const auto* f = n.as_floating_point()) return f->get();
    if (const auto* i = n.as_integer()) {
      const std::int64_t v = i->get();
      // Exactly representable only: |v| <= 2^53 (a larger integer would be rounded).
      constexpr std::int64_t exact = std::int64_t{1} << 53;
      if (v > exact || v < -exact)
        fail(n, key, "integer " + std::to_string(v) +
                         " is not exactly representable as a float; valid range: "
                         "[-2^53, 2^53] for integers, or write a float");
      return static_cast<double>(v);
    }
    wrong_type(n, key, "a number (float or integer)");
  }
  [[nodiscard]] std::int64_t integer(const toml::node& n, std::string_view key, std::int64_t lo,
                                     std::int64_t hi) const {
    const auto* i = n.as_integer();
    if (!i) wrong_type(n, key, "an integer");
    const std::int64_t v = i->get();
    if (v < lo || v > hi)
      fail(n, key, "value " + std::to_string(v) + " is out of range; valid range: [" +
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

  /// Refuses every key of table `section` that `keys_of(section)` does not list, naming them.
  void only_known(const toml::table& t, std::string_view section) const {
    const std::vector<std::string_view> known = keys_of(section);
    for (auto&& [k, v] : t) {
      if (std::find(known.begin(), known.end(), k.str()) != known.end()) continue;
      std::string valid;
      for (std::string_view s : known) valid += (valid.empty() ? "" : ", ") + std::string(s);
      detail::fail(source_, {k.source().begin.line, k.source().begin.column},
                   dotted(section, k.str()),
                   "unknown key" + std::string(section.empty() ? "" : " in [" + std::string(section) + "]") +
                       "; valid keys: " + valid);
    }
  }

  /// Remembers where a key was given, for range errors found later.
  void note(std::string key, const toml::node& n) { where_.note(std::move(key), location(n)); }
  [[nodiscard]] const Locations& locations() const noexcept { return where_; }
  [[nodiscard]] const std::string& source() const noexcept { return source_; }

 private:
  std::string source_;
  Locations where_;
};

/// The TOML table of each section that has field keys (null when the file has none).
struct SectionTables {
  std::string_view section;
  const toml::table* table;
};

/// Reads the field keys of `tables` into `s` ([cell] and [tissue] in SI). A value equal to the
/// preset's in the key's unit gives the preset's SI value exactly.
inline void read_fields(Reader& r, Scene& s, std::initializer_list<SectionTables> tables,
                        std::optional<Resolution> resolution) {
  const auto& names = materials::material_names;
  const bool known = std::find(names.begin(), names.end(), s.material) != names.end();
  // The preset's values do not depend on its wall-particle count (only the count does).
  std::optional<Scene> preset;  // none for an unknown material: the checker refuses it later
  if (known) {
    preset.emplace();
    set_preset(*preset, s.material, wall_particles(Resolution::paper));
  }
  const auto read = [&](std::string_view section, const auto& field, auto& object, const auto& preset_object) {
    const toml::table* t = nullptr;
    for (const SectionTables& st : tables)
      if (st.section == section) t = st.table;
    const toml::node* v = t ? t->get(field.scene.key) : nullptr;
    if (!v) return;
    const std::string key = dotted(section, field.scene.key);
    std::visit(
        [&](auto member) {
          using T = std::remove_reference_t<decltype(object.*member)>;
          if constexpr (std::is_same_v<T, bool>) {
            object.*member = r.boolean(*v, key);
          } else if constexpr (std::is_integral_v<T>) {
            const auto n = static_cast<T>(r.integer(*v, key, static_cast<std::int64_t>(field.range.lo),
                                                    static_cast<std::int64_t>(scene_max(field))));
            if (field.name == "wall_particles" && resolution && n != wall_particles(*resolution))
              r.fail(*v, key,
                     "value " + std::to_string(n) + " contradicts resolution = \"" +
                         std::string(name(*resolution)) + "\" (" +
                         std::to_string(wall_particles(*resolution)) +
                         " wall particles); give one of the two");
            object.*member = n;
          } else {
            const double value = r.number(*v, key);
            r.note(key, *v);
            const int e = field.scene.exponent;
            const double given = preset ? preset_object.*member : 0.0;
            object.*member = preset && value == from_si(given, e) ? given : to_si(value, e);
            s.written.values[key] = value;
          }
        },
        field.member);
  };
  const Scene& from = preset ? *preset : s;
  for_each_table([&](std::string_view section, const auto& fields, auto part) {
    for (const auto& f : fields) read(section, f, part(s), part(from));
  });
}

}  // namespace detail

/// Applies the TOML scene `text` on top of `defaults` and checks the result. `source_name`
/// names the text in every message (usually the file name). Throws SceneError.
[[nodiscard]] inline Scene parse_scene(std::string_view text, std::string_view source_name,
                                       const Scene& defaults = Scene{}) {
  detail::Reader r(source_name);
  const toml::table root = detail::parse_document(text, r.source());
  Scene s = defaults;
  r.only_known(root, "");

  // The preset first: the [cell] and [tissue] values start from it.
  if (const toml::node* n = root.get("material")) {
    const std::string& m = r.string(*n, "material");
    const auto& names = materials::material_names;
    if (std::find(names.begin(), names.end(), m) == names.end())
      r.fail(*n, "material", "unknown material " + detail::quote(m) +
                                 "; valid materials: apple, potato, carrot, grape");
    detail::set_preset(s, m, s.cell.wall_particles);
  }
  const toml::table* cell = nullptr;
  if (const toml::node* n = root.get("cell")) cell = &r.table(*n, "cell");
  std::optional<Resolution> resolution;
  if (const toml::node* n = root.get("resolution")) {
    resolution = r.named(*n, "resolution", "resolution", resolution_from_name,
                         "coarse (48 wall particles), paper (96), fine (192)");
    s.cell.wall_particles = wall_particles(*resolution);
    r.note("resolution", *n);
  }
  if (const toml::node* n = root.get("method"))
    s.method = r.named(*n, "method", "method", method_from_name, "water_content, osmotic, fixed_mass");
  if (const toml::node* n = root.get("states")) {
    s.states = r.numbers(*n, "states");
    r.note("states", *n);
  }

  if (const toml::node* n = root.get("output")) {
    const toml::table& t = r.table(*n, "output");
    r.only_known(t, "output");
    if (const toml::node* v = t.get("directory")) {
      s.output.directory = r.string(*v, "output.directory");
      if (s.output.directory.empty()) r.fail(*v, "output.directory", "must not be empty");
    }
    if (const toml::node* v = t.get("figures")) s.output.figures = r.boolean(*v, "output.figures");
  }
  const toml::table* relaxation = nullptr;
  if (const toml::node* n = root.get("relaxation")) {
    relaxation = &r.table(*n, "relaxation");
    r.only_known(*relaxation, "relaxation");
    if (const toml::node* v = relaxation->get("solver"))
      s.relaxation.solver = r.named(*v, "relaxation.solver", "solver", solver_from_name, "quasi_static, dynamic");
    if (const toml::node* v = relaxation->get("integrator"))
      s.relaxation.integrator = r.named(*v, "relaxation.integrator", "integrator", integrator_from_name,
                                        "automatic, leapfrog, predictor_leapfrog");
  }
  if (cell) r.only_known(*cell, "cell");
  const toml::table* tissue = nullptr;
  if (const toml::node* n = root.get("tissue")) {
    tissue = &r.table(*n, "tissue");
    r.only_known(*tissue, "tissue");
  }
  const toml::table* drying = nullptr;
  if (const toml::node* n = root.get("drying")) {
    drying = &r.table(*n, "drying");
    r.only_known(*drying, "drying");
    if (const toml::node* v = drying->get("faces")) {
      if (!transport::faces_from_name(r.string(*v, "drying.faces"), s.drying.faces))
        r.fail(*v, "drying.faces",
               "unknown faces " + detail::quote(r.string(*v, "drying.faces")) + "; valid: all, top");
    }
  }
  detail::read_fields(r, s, {{"relaxation", relaxation}, {"cell", cell}, {"tissue", tissue}, {"drying", drying}},
                      resolution);

  if (const toml::node* n = root.get("layout")) {
    const toml::table& t = r.table(*n, "layout");
    r.only_known(t, "layout");
    // A layout that cannot be built is reported at its positions, else its kind, else [layout].
    const toml::node* blame = t.get("positions") ? t.get("positions") : t.get("kind");
    r.note("layout", blame ? *blame : *n);
    if (const toml::node* v = t.get("kind"))
      s.layout.kind = r.named(*v, "layout.kind", "layout kind", layout_kind_from_name, "paper, block, positions");
    if (const toml::node* v = t.get("rows"))
      s.layout.rows = static_cast<int>(r.integer(*v, "layout.rows", 1, 1000));
    if (const toml::node* v = t.get("columns"))
      s.layout.columns = static_cast<int>(r.integer(*v, "layout.columns", 1, 1000));
    if (const toml::node* v = t.get("positions")) {
      const toml::array& a = r.array(*v, "layout.positions");
      if (a.size() > 10000)
        r.fail(*v, "layout.positions",
               std::to_string(a.size()) + " positions; valid range: [1, 10000] cells");
      s.layout.positions.clear();
      for (std::size_t i = 0; i < a.size(); ++i) {
        const std::string key = "layout.positions[" + std::to_string(i) + "]";
        const toml::array& pair = r.array(*a.get(i), key);
        if (pair.size() != 2)
          r.fail(*a.get(i), key,
                 "expects [row, column], got an array of " + std::to_string(pair.size()) + " elements");
        s.layout.positions.push_back(
            {static_cast<int>(r.integer(*pair.get(0), key + "[0] (row)", -10000, 10000)),
             static_cast<int>(r.integer(*pair.get(1), key + "[1] (column)", -10000, 10000))});
      }
    }
  }
  if (const toml::node* n = root.get("case_hardening")) {
    const toml::table& t = r.table(*n, "case_hardening");
    r.only_known(t, "case_hardening");
    if (const toml::node* v = t.get("fractions")) {
      s.case_hardening = r.numbers(*v, "case_hardening.fractions");
      r.note("case_hardening.fractions", *v);
    }
  }
  (void)detail::check(s, r.source(), r.locations());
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

}  // namespace turgor::scene
