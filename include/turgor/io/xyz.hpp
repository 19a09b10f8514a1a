#pragma once
/// \file
/// Extended XYZ output (the format of ASE and OVITO): one frame per state, appended to a
/// stream, written to a `.xyz` file all-or-nothing.
///
/// A frame is the atom count, a comment line holding `Properties=` (the per-atom columns,
/// `name:type:count` with type S, R or I) and `key=value` pairs, then one line per atom. The
/// format requires positions with three components: a 2-D position is written as `pos:R:3`
/// with z = 0 (ASE's reader refuses `pos:R:2`). Numbers are written as an ostream writes them
/// by default (six significant digits): the snapshots are for looking at, the CSV tables hold
/// the full precision.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"
#include "turgor/io/atomic_file.hpp"

namespace turgor::io {

/// One per-atom column of an extended-XYZ frame (besides species and position).
struct XyzColumn {
  std::string name;
  /// I (integers), R (reals) or S (strings without blanks), one value per atom.
  std::variant<std::vector<std::int64_t>, std::vector<double>, std::vector<std::string>> values;
};

/// One frame: species and 2-D positions (written with z = 0, in the caller's unit), further
/// columns in order, and `key=value` pairs for the comment line, in order.
struct XyzFrame {
  std::vector<std::string> species;
  std::vector<Vec2> positions;
  std::vector<XyzColumn> columns;
  std::vector<std::pair<std::string, std::string>> info;
};

namespace detail {

[[nodiscard]] inline bool xyz_word(std::string_view s) {
  return !s.empty() && s.find_first_of(" \t\r\n\"=:") == std::string_view::npos;
}

inline void validate_xyz_frame(const XyzFrame& f) {
  const std::size_t n = f.species.size();
  if (f.positions.size() != n)
    throw ParameterError("xyz positions (one per species entry, " + std::to_string(n) + ")",
                         static_cast<double>(f.positions.size()), "= " + std::to_string(n));
  for (const std::string& s : f.species)
    if (!xyz_word(s)) throw Error("turgor: xyz species '" + s + "' is empty or holds a blank, quote, '=' or ':'");
  for (const XyzColumn& c : f.columns) {
    if (!xyz_word(c.name)) throw Error("turgor: xyz column name '" + c.name + "' is not a plain word");
    const std::size_t m = std::visit([](const auto& v) { return v.size(); }, c.values);
    if (m != n)
      throw ParameterError("xyz column '" + c.name + "' length", static_cast<double>(m), "= " + std::to_string(n));
    if (const auto* s = std::get_if<std::vector<std::string>>(&c.values))
      for (const std::string& v : *s)
        if (!xyz_word(v)) throw Error("turgor: xyz column '" + c.name + "': value '" + v + "' is not a plain word");
  }
  for (const auto& [k, v] : f.info)
    if (!xyz_word(k) || !xyz_word(v)) throw Error("turgor: xyz info '" + k + "=" + v + "' is not two plain words");
}

}  // namespace detail

/// Appends `frame` to `out` (validated first: nothing is written for an invalid frame).
/// Throws ParameterError or Error naming what is wrong.
inline void write_xyz_frame(std::ostream& out, const XyzFrame& frame) {
  detail::validate_xyz_frame(frame);
  std::ostringstream o;
  o << frame.species.size() << "\n" << "Properties=species:S:1:pos:R:3";
  for (const XyzColumn& c : frame.columns) {
    const char type = c.values.index() == 0 ? 'I' : c.values.index() == 1 ? 'R' : 'S';
    o << ":" << c.name << ":" << type << ":1";
  }
  for (const auto& [k, v] : frame.info) o << " " << k << "=" << v;
  o << "\n";
  for (std::size_t i = 0; i < frame.species.size(); ++i) {
    o << frame.species[i] << " " << frame.positions[i].x() << " " << frame.positions[i].y() << " 0";
    for (const XyzColumn& c : frame.columns) {
      o << " ";
      std::visit([&](const auto& v) { o << v[i]; }, c.values);
    }
    o << "\n";
  }
  out << o.str();
}

/// Frames appended one by one and written to a `.xyz` file at once, all-or-nothing.
class XyzSeries {
 public:
  void add(const XyzFrame& frame) {
    write_xyz_frame(text_, frame);
    ++frames_;
  }
  [[nodiscard]] std::size_t frames() const noexcept { return frames_; }
  [[nodiscard]] std::string to_string() const { return text_.str(); }
  /// Writes every frame to `path` through AtomicFile. Throws IoError naming the path.
  void write(const std::filesystem::path& path) const {
    write_atomically(path, [&](std::ostream& out) { out << text_.str(); });
  }

 private:
  std::ostringstream text_;
  std::size_t frames_ = 0;
};

}  // namespace turgor::io
