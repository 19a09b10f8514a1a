#pragma once
/// \file
/// Text shared by the scene reader, checker and printer: numbers in their shortest round-trip
/// form, TOML strings, and SceneError messages that name file, line:column and key.
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "turgor/scene/schema.hpp"

namespace turgor::scene::detail {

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

/// A place in a scene file (1-based); line 0 when none applies.
struct Location {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

/// Throws SceneError "source:line:column: key 'key': what" (parts that do not apply left out).
[[noreturn]] inline void fail(const std::string& source, Location at, std::string_view key,
                              const std::string& what) {
  std::string msg = source;
  if (at.line > 0) msg += ':' + std::to_string(at.line) + ':' + std::to_string(at.column);
  msg += ": ";
  if (!key.empty()) msg += "key '" + std::string(key) + "': ";
  msg += what;
  throw SceneError(msg, source, at.line, at.column, std::string(key));
}

/// Where the keys of one file were given, for range errors found after reading it.
class Locations {
 public:
  void note(std::string key, Location at) { where_.emplace_back(std::move(key), at); }
  [[nodiscard]] Location find(std::string_view key) const {
    for (const auto& [k, at] : where_)
      if (k == key) return at;
    return {};
  }

 private:
  std::vector<std::pair<std::string, Location>> where_;
};

}  // namespace turgor::scene::detail
