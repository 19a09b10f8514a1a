#pragma once
/// \file
/// Writes a Scene as TOML: every key, each with a comment giving its meaning, unit and valid
/// range. `parse_scene(to_toml(s), ...)` gives back `s`, and printing that gives the same text
/// (numbers use the shortest round-trip form of std::to_chars; [cell] and [tissue] values are
/// printed as the file wrote them).
#include <cstddef>
#include <sstream>
#include <string>
#include <string_view>

#include "turgor/scene/format.hpp"
#include "turgor/scene/schema.hpp"

namespace turgor::scene {
namespace detail {

/// The TOML value of key `key` of table `section` (a key of `other_keys`); "" for a key that
/// is never printed (`resolution`).
[[nodiscard]] inline std::string value_text(const Scene& s, std::string_view section,
                                            std::string_view key) {
  const std::string k = dotted(section, key);
  if (k == "material") return quote(s.material);
  if (k == "method") return quote(name(s.method));
  if (k == "states") return format_list(s.states);
  if (k == "output.directory") return quote(s.output.directory);
  if (k == "output.figures") return s.output.figures ? "true" : "false";
  if (k == "relaxation.solver") return quote(name(s.relaxation.solver));
  if (k == "relaxation.integrator") return quote(name(s.relaxation.integrator));
  if (k == "layout.kind") return quote(name(s.layout.kind));
  if (k == "layout.rows") return std::to_string(s.layout.rows);
  if (k == "layout.columns") return std::to_string(s.layout.columns);
  if (k == "layout.positions") {
    std::string p = "[";
    for (std::size_t i = 0; i < s.layout.positions.size(); ++i)
      p += (i ? ", [" : "[") + std::to_string(s.layout.positions[i].row) + ", " +
           std::to_string(s.layout.positions[i].column) + "]";
    return p + "]";
  }
  if (k == "case_hardening.fractions") return format_list(s.case_hardening);
  if (k == "drying.faces") return quote(transport::name(s.drying.faces));
  return {};
}

/// The TOML value of a [cell] or [tissue] field, in its key's unit.
template <class P>
[[nodiscard]] std::string value_text(const Scene& s, std::string_view section,
                                     const Field<P>& field, const P& object) {
  if (field.is_bool()) return field.get(object) != 0.0 ? "true" : "false";
  if (field.is_integer()) return std::to_string(static_cast<long long>(field.get(object)));
  return format_double(scene_value(s, section, field, object));
}

/// The printed comment of a field: "P_T0, fresh turgor [kPa], (0, inf)".
template <class P>
[[nodiscard]] std::string comment(const Field<P>& field) {
  std::string c;
  if (!field.symbol.empty() && field.symbol.front() != '(') c.append(field.symbol).append(", ");
  c.append(field.meaning);
  if (!field.scene.unit.empty()) c.append(" [").append(field.scene.unit).append("]");
  return c + ", " + scene_range(field);
}

}  // namespace detail

/// Whether to_toml writes the comments (meaning, unit, range) beside the values.
enum class Comments { yes, no };

/// The scene as TOML: every parameter, each with a comment giving its unit, meaning and valid
/// range. With Comments::no only the tables and the `key = value` lines: the scene's values
/// alone, which a checkpoint's fingerprint compares (a reworded comment then refuses no
/// --resume).
[[nodiscard]] inline std::string to_toml(const Scene& s, Comments comments = Comments::yes) {
  std::ostringstream o;
  const bool with_comments = comments == Comments::yes;
  const auto line = [&](std::string_view key, const std::string& value, std::string_view note) {
    std::string kv = std::string(key) + " = " + value;
    if (!with_comments) {
      o << kv << '\n';
      return;
    }
    if (kv.size() < 38) kv.resize(38, ' ');
    o << kv << "  # " << note << '\n';
  };
  if (with_comments)
    o << "# turgor scene (docs/scene.md): every parameter of a run. Keys carry their unit in the\n"
         "# name (_um, _kpa, _mpa, ...); keys without one are dimensionless. Accepted by --scene.\n";
  for (std::string_view section : sections) {
    if (!section.empty()) o << "\n[" << section << "]\n";
    for (const KeyDoc& k : other_keys) {
      if (k.section != section) continue;
      const std::string value = detail::value_text(s, section, k.key);
      if (value.empty()) {
        if (with_comments) o << "# " << k.key << " = " << k.meaning << '\n';  // resolution
      } else {
        line(k.key, value, k.meaning);
      }
    }
    for_each_field(s, [&](std::string_view table, const auto& field, const auto& object) {
      if (table == section)
        line(field.scene.key, detail::value_text(s, table, field, object), detail::comment(field));
    });
  }
  return o.str();
}

}  // namespace turgor::scene
