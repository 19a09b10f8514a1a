#pragma once
/// \file
/// The TOML layer of the scene reader: toml++ behind one function, `parse_document`, with a
/// workaround for a toml++ 3.3.0 bug (check_characters). The only scene header besides parse.hpp that needs
/// toml++ (Debian `libtomlplusplus-dev`, used header-only: TOML_HEADER_ONLY defaults to 1).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

#ifndef TOML_HEADER_ONLY
#define TOML_HEADER_ONLY 1
#endif
#include <toml++/toml.h>

#include "turgor/scene/schema.hpp"

namespace turgor::scene::detail {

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

/// A SceneError for a TOML syntax error, at its line and column.
[[nodiscard]] inline SceneError syntax_error(const toml::parse_error& e, const std::string& source) {
  const toml::source_region& where = e.source();
  std::string msg = source;
  if (where.begin.line > 0)
    msg += ':' + std::to_string(where.begin.line) + ':' + std::to_string(where.begin.column);
  msg += ": TOML syntax error: " + std::string(e.description());
  return SceneError(msg, source, where.begin.line, where.begin.column);
}

/// The TOML document `text`, or SceneError naming `source`.
[[nodiscard]] inline toml::table parse_document(std::string_view text, const std::string& source) {
  check_characters(text, source);
#if TOML_EXCEPTIONS
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw syntax_error(e, source);
  }
#else
  toml::parse_result result = toml::parse(text, source);
  if (!result) throw syntax_error(result.error(), source);
  return std::move(result).table();
#endif
}

}  // namespace turgor::scene::detail
