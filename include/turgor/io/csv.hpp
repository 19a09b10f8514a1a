#pragma once
/// \file
/// A small CSV table writer (RFC 4180 quoting, '\n' line ends).
///
/// Cells are typed: a floating-point number is written in the shortest form that reads back to
/// the same double (`std::to_chars`), an integer in decimal, a bool as `true`/`false`, a string
/// as is (quoted, with inner quotes doubled, only when it contains a comma, a double quote, a
/// CR or LF, or leading/trailing blanks), and an empty cell ("no value", e.g. an empty
/// `std::optional`) as nothing. An empty *string* is written `""` so that it stays
/// distinguishable from an empty cell. Non-finite doubles are written `inf`, `-inf`, `nan`.
#include <charconv>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "turgor/core/error.hpp"
#include "turgor/io/atomic_file.hpp"

namespace turgor::io {

namespace detail {

/// Integer types that a CSV cell writes as numbers: not bool and not a character type (a
/// `char` cell would otherwise silently print its code).
template <class T>
concept CsvInteger =
    std::integral<T> && !std::same_as<T, bool> && !std::same_as<T, char> &&
    !std::same_as<T, signed char> && !std::same_as<T, unsigned char> &&
    !std::same_as<T, wchar_t> && !std::same_as<T, char8_t> && !std::same_as<T, char16_t> &&
    !std::same_as<T, char32_t>;
template <class T>
concept CsvSignedInteger = CsvInteger<T> && std::is_signed_v<T>;
template <class T>
concept CsvUnsignedInteger = CsvInteger<T> && std::is_unsigned_v<T>;

}  // namespace detail

/// One CSV cell. Implicitly constructible from every value a table row holds, so rows can be
/// written as braced lists: `table.add_row({t, step, converged, "label", maybe_value})`.
class CsvCell {
 public:
  /// The stored value; std::monostate is the empty cell.
  using Value =
      std::variant<std::monostate, double, std::int64_t, std::uint64_t, bool, std::string>;

  /// Empty cell.
  CsvCell() noexcept = default;
  /// Empty cell.
  CsvCell(std::nullopt_t) noexcept {}  // NOLINT(google-explicit-constructor)
  /// Number (float, double, long double; stored as double).
  template <std::floating_point T>
  CsvCell(T x) noexcept : value_(static_cast<double>(x)) {}  // NOLINT
  /// Signed integer (any integer type except bool and the character types).
  template <detail::CsvSignedInteger T>
  CsvCell(T x) noexcept : value_(static_cast<std::int64_t>(x)) {}  // NOLINT
  /// Unsigned integer, e.g. a std::size_t count (no bool or character types).
  template <detail::CsvUnsignedInteger T>
  CsvCell(T x) noexcept : value_(static_cast<std::uint64_t>(x)) {}  // NOLINT
  /// Bool, written true/false.
  CsvCell(bool b) noexcept : value_(b) {}  // NOLINT
  /// Text.
  CsvCell(std::string s) : value_(std::move(s)) {}  // NOLINT
  /// Text.
  CsvCell(const char* s) : value_(std::string(s)) {}  // NOLINT
  /// Text.
  CsvCell(std::string_view s) : value_(std::string(s)) {}  // NOLINT
  /// The optional's value, or an empty cell.
  template <class T>
    requires std::constructible_from<CsvCell, const T&>
  CsvCell(const std::optional<T>& x) : CsvCell() {  // NOLINT
    if (x) *this = CsvCell(*x);
  }

  [[nodiscard]] const Value& value() const noexcept { return value_; }
  [[nodiscard]] bool empty() const noexcept {
    return std::holds_alternative<std::monostate>(value_);
  }

 private:
  Value value_;
};

namespace detail {

/// True when a CSV field must be quoted (RFC 4180, plus leading/trailing blanks, which some
/// readers strip).
[[nodiscard]] inline bool csv_needs_quotes(std::string_view s) noexcept {
  if (s.empty()) return false;
  if (s.find_first_of(",\"\r\n") != std::string_view::npos) return true;
  const auto blank = [](char c) { return c == ' ' || c == '\t'; };
  return blank(s.front()) || blank(s.back());
}

inline void append_csv_text(std::string& out, std::string_view s) {
  if (!csv_needs_quotes(s)) {
    out += s;
    return;
  }
  out += '"';
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

/// Appends the shortest decimal form that parses back to exactly `x`.
template <class Number>
void append_csv_number(std::string& out, Number x) {
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x);
  if (r.ec != std::errc{}) throw Error("turgor: number formatting failed");  // cannot happen
  out.append(buf, r.ptr);
}

inline void append_csv_cell(std::string& out, const CsvCell& cell) {
  struct Visitor {
    std::string& o;
    void operator()(std::monostate) const {}
    void operator()(double x) const { append_csv_number(o, x); }
    void operator()(std::int64_t x) const { append_csv_number(o, x); }
    void operator()(std::uint64_t x) const { append_csv_number(o, x); }
    void operator()(bool b) const { o += b ? "true" : "false"; }
    void operator()(const std::string& s) const {
      if (s.empty()) {
        o += "\"\"";
      } else {
        append_csv_text(o, s);
      }
    }
  };
  std::visit(Visitor{out}, cell.value());
}

}  // namespace detail

/// A CSV table built row by row, written all-or-nothing.
class CsvTable {
 public:
  /// Column names, written as the first line. Throws ParameterError ("header length") for an
  /// empty header.
  explicit CsvTable(std::vector<std::string> header) : header_(std::move(header)) {
    if (header_.empty()) throw ParameterError("header length", 0.0, "[1, inf)");
    for (std::size_t i = 0; i < header_.size(); ++i) {
      if (i > 0) text_ += ',';
      if (header_[i].empty()) {
        text_ += "\"\"";
      } else {
        detail::append_csv_text(text_, header_[i]);
      }
    }
    text_ += '\n';
  }

  /// Appends one row. Throws ParameterError ("row length") unless it has one cell per column;
  /// the table is unchanged then.
  void add_row(const std::vector<CsvCell>& row) {
    if (row.size() != header_.size()) {
      throw ParameterError("row length", static_cast<double>(row.size()),
                           "= number of columns (" + std::to_string(header_.size()) + ")");
    }
    std::string line;
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i > 0) line += ',';
      detail::append_csv_cell(line, row[i]);
    }
    line += '\n';
    text_ += line;
    ++rows_;
  }

  [[nodiscard]] const std::vector<std::string>& header() const noexcept { return header_; }
  [[nodiscard]] std::size_t columns() const noexcept { return header_.size(); }
  /// Number of data rows (the header not counted).
  [[nodiscard]] std::size_t rows() const noexcept { return rows_; }

  /// The whole table as CSV text: header line, then one line per row, each ending in '\n'.
  [[nodiscard]] std::string to_string() const { return text_; }

  /// Writes the table to `os`.
  void write(std::ostream& os) const { os << text_; }

  /// Writes the table to `path` through AtomicFile (replacing the file only when complete).
  /// Throws IoError naming the path on failure.
  void write(const std::filesystem::path& path) const {
    write_atomically(path, [this](std::ostream& os) { write(os); });
  }

  /// Writes the table to `path` as write() does, unless the file there already holds more
  /// data rows (csv_file_rows); returns whether it wrote. For the tables a run writes as it
  /// goes: a run that fails or is interrupted part way, a --resume among them, then never
  /// replaces a longer table with a shorter one. The run's complete table is written with
  /// write().
  bool write_unless_shorter(const std::filesystem::path& path) const;

 private:
  std::vector<std::string> header_;
  std::string text_;
  std::size_t rows_ = 0;
};

/// Data records of CSV text (the header line not counted). A line end inside double quotes
/// (RFC 4180) does not end a record; a last record without a line end counts.
[[nodiscard]] inline std::size_t csv_records(std::string_view text) noexcept {
  std::size_t lines = 0;
  bool quoted = false, open_line = false;
  for (const char c : text) {
    if (c == '"') quoted = !quoted;
    if (c == '\n' && !quoted) {
      ++lines;
      open_line = false;
    } else {
      open_line = true;
    }
  }
  if (open_line) ++lines;
  return lines > 0 ? lines - 1 : 0;
}

/// Data rows of the CSV file at `path`; 0 when there is none. Throws IoError when it exists
/// and cannot be read.
[[nodiscard]] inline std::size_t csv_file_rows(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("turgor: cannot read '" + path.string() + "'");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return csv_records(text);
}

inline bool CsvTable::write_unless_shorter(const std::filesystem::path& path) const {
  if (csv_file_rows(path) > rows_) return false;
  write(path);
  return true;
}

}  // namespace turgor::io
