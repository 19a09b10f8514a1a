#pragma once
/// \file
/// Checkpoint files: one binary file holds the whole state of a cell or a tissue.
///
/// Layout (all integers little-endian as written by this host; the header records the byte
/// order and a reader on another order refuses the file):
///   magic "TURGORCK" | u32 format version | u32 byte-order mark 0x01020304 | kind ("cell" or
///   "tissue") | policy tag | metadata (string pairs) | named fields
/// Every field is stored with its name and a type code, and the reader checks both, so a file
/// from another format version, a truncated file or a file of the wrong kind gives an IoError
/// that names the file, the field and what was found - never a silently wrong state.
///
/// What is stored: every primary parameter, the drying state, the fresh reference, every
/// particle field (positions, velocities, accelerations, densities and their rates, masses and
/// their rates, pressures), the wall particle mass and damping, height, smoothing length,
/// time and step count; for a tissue also its parameters, its layout, the per-cell fresh areas
/// and length scales, the boundary moisture and the pectin bonds. Derived constants
/// (DerivedNumerics, the force laws) are rebuilt from the parameters, exactly as the
/// constructor builds them, and the bonds the layout gives must equal the stored ones, so a
/// loaded object continues bit for bit like the one that was saved (same build;
/// tests/io/checkpoint.cpp).
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeinfo>
#include <vector>

#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"
#include "turgor/io/atomic_file.hpp"

namespace turgor::io {

inline constexpr std::uint32_t checkpoint_format_version = 1;

/// Free-form key/value pairs stored with a checkpoint (what a program needs to resume).
using CheckpointMetadata = std::map<std::string, std::string>;

namespace detail {

inline constexpr std::array<char, 8> checkpoint_magic{'T', 'U', 'R', 'G', 'O', 'R', 'C', 'K'};
inline constexpr std::uint32_t byte_order_mark = 0x01020304u;

enum class FieldType : std::uint8_t { f64 = 1, i64 = 2, boolean = 3, text = 4, f64s = 5, vec2s = 6, i64s = 7 };

[[nodiscard]] inline const char* type_name(FieldType t) {
  switch (t) {
    case FieldType::f64: return "double";
    case FieldType::i64: return "integer";
    case FieldType::boolean: return "bool";
    case FieldType::text: return "string";
    case FieldType::f64s: return "double array";
    case FieldType::vec2s: return "Vec2 array";
    case FieldType::i64s: return "integer array";
  }
  return "unknown";
}

template <class T>
constexpr FieldType field_type_of() {
  if constexpr (std::is_same_v<T, double>) return FieldType::f64;
  else if constexpr (std::is_same_v<T, bool>) return FieldType::boolean;
  else if constexpr (std::is_integral_v<T>) return FieldType::i64;
  else if constexpr (std::is_same_v<T, std::string>) return FieldType::text;
  else if constexpr (std::is_same_v<T, std::vector<double>>) return FieldType::f64s;
  else if constexpr (std::is_same_v<T, std::vector<Vec2>>) return FieldType::vec2s;
  else if constexpr (std::is_same_v<T, std::vector<int>>) return FieldType::i64s;
  else static_assert(sizeof(T) == 0, "turgor: no checkpoint encoding for this type");
}

/// Name of a policy set, to refuse a file saved with other compile-time policies.
template <class P>
[[nodiscard]] std::string policy_tag() {
  return typeid(P).name();
}

}  // namespace detail

/// Writes named fields to a binary stream. `operator()(name, value)` is the archive interface
/// shared with CheckpointReader, so one visit function describes both directions.
class CheckpointWriter {
 public:
  static constexpr bool loading = false;
  explicit CheckpointWriter(std::ostream& out) : out_(out) {}

  template <class T>
  void operator()(std::string_view name, const T& value) {
    write_text(name);
    raw(static_cast<std::uint8_t>(detail::field_type_of<T>()));
    payload(value);
  }
  void header(std::string_view kind, std::string_view policies, const CheckpointMetadata& meta) {
    out_.write(detail::checkpoint_magic.data(), detail::checkpoint_magic.size());
    raw(checkpoint_format_version);
    raw(detail::byte_order_mark);
    write_text(kind);
    write_text(policies);
    raw(static_cast<std::uint64_t>(meta.size()));
    for (const auto& [k, v] : meta) {
      write_text(k);
      write_text(v);
    }
  }

 private:
  template <class T>
  void raw(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void write_text(std::string_view s) {
    raw(static_cast<std::uint64_t>(s.size()));
    out_.write(s.data(), static_cast<std::streamsize>(s.size()));
  }
  void payload(double v) { raw(v); }
  void payload(bool v) { raw(static_cast<std::uint8_t>(v ? 1 : 0)); }
  template <class I>
    requires(std::is_integral_v<I> && !std::is_same_v<I, bool>)
  void payload(I v) {
    raw(static_cast<std::int64_t>(v));
  }
  void payload(const std::string& v) { write_text(v); }
  void payload(const std::vector<double>& v) {
    raw(static_cast<std::uint64_t>(v.size()));
    out_.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(double)));
  }
  void payload(const std::vector<Vec2>& v) {
    raw(static_cast<std::uint64_t>(v.size()));
    for (const Vec2& x : v) {
      raw(x.x());
      raw(x.y());
    }
  }
  void payload(const std::vector<int>& v) {
    raw(static_cast<std::uint64_t>(v.size()));
    for (int x : v) raw(static_cast<std::int64_t>(x));
  }

  std::ostream& out_;
};

/// Reads what CheckpointWriter wrote, checking every field's name and type and every length
/// against the bytes left. Errors are IoError naming the source and the field.
class CheckpointReader {
 public:
  static constexpr bool loading = true;
  CheckpointReader(std::istream& in, std::string source, std::uint64_t size)
      : in_(in), source_(std::move(source)), left_(size) {}

  template <class T>
  void operator()(std::string_view name, T& value) {
    const std::string found = read_text("field name");
    if (found != name) fail("expected field '" + std::string(name) + "', found '" + found + "'");
    const auto type = static_cast<detail::FieldType>(raw<std::uint8_t>(name));
    if (type != detail::field_type_of<T>())
      fail("field '" + std::string(name) + "' holds a " + detail::type_name(type) + ", expected a " +
           detail::type_name(detail::field_type_of<T>()));
    payload(name, value);
  }

  /// Reads the header; returns the metadata. Throws unless kind and policies match.
  CheckpointMetadata header(std::string_view kind, std::string_view policies) {
    std::array<char, 8> magic{};
    bytes("magic", magic.data(), magic.size());
    if (magic != detail::checkpoint_magic) fail("not a turgor checkpoint (bad magic)");
    const auto version = raw<std::uint32_t>("format version");
    if (version != checkpoint_format_version)
      fail("format version " + std::to_string(version) + ", this build reads version " +
           std::to_string(checkpoint_format_version));
    if (raw<std::uint32_t>("byte order") != detail::byte_order_mark)
      fail("written on a machine of another byte order");
    const std::string k = read_text("kind");
    if (k != kind) fail("holds a " + k + ", expected a " + std::string(kind));
    const std::string p = read_text("policies");
    if (p != policies)
      fail("saved with other compile-time policies (" + p + "), this type uses " + std::string(policies));
    CheckpointMetadata meta;
    const auto n = raw<std::uint64_t>("metadata count");
    for (std::uint64_t i = 0; i < n; ++i) {
      std::string key = read_text("metadata key");
      meta[key] = read_text("metadata value");
    }
    return meta;
  }
  /// Throws unless every byte was read.
  void finish() const {
    if (left_ != 0) fail(std::to_string(left_) + " unexpected bytes after the last field");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw IoError("turgor: checkpoint '" + source_ + "': " + what);
  }

 private:
  void bytes(std::string_view what, char* dst, std::uint64_t n) {
    if (n > left_) fail("truncated while reading " + std::string(what));
    in_.read(dst, static_cast<std::streamsize>(n));
    if (!in_) fail("read error while reading " + std::string(what));
    left_ -= n;
  }
  template <class T>
  T raw(std::string_view what) {
    T v{};
    bytes(what, reinterpret_cast<char*>(&v), sizeof v);
    return v;
  }
  std::string read_text(std::string_view what) {
    const auto n = raw<std::uint64_t>(what);
    if (n > left_) fail("truncated while reading " + std::string(what));
    std::string s(static_cast<std::size_t>(n), '\0');
    bytes(what, s.data(), n);
    return s;
  }
  std::uint64_t count(std::string_view name, std::uint64_t element_size) {
    const auto n = raw<std::uint64_t>(name);
    if (n > left_ / element_size) fail("truncated in field '" + std::string(name) + "'");
    return n;
  }
  void payload(std::string_view name, double& v) { v = raw<double>(name); }
  void payload(std::string_view name, bool& v) {
    const auto b = raw<std::uint8_t>(name);
    if (b > 1) fail("field '" + std::string(name) + "' is not a bool");
    v = b == 1;
  }
  template <class I>
    requires(std::is_integral_v<I> && !std::is_same_v<I, bool>)
  void payload(std::string_view name, I& v) {
    const auto x = raw<std::int64_t>(name);
    if (std::is_unsigned_v<I> && x < 0) fail("field '" + std::string(name) + "' is negative");
    v = static_cast<I>(x);
  }
  void payload(std::string_view name, std::string& v) { v = read_text(name); }
  void payload(std::string_view name, std::vector<double>& v) {
    v.resize(static_cast<std::size_t>(count(name, sizeof(double))));
    bytes(name, reinterpret_cast<char*>(v.data()), v.size() * sizeof(double));
  }
  void payload(std::string_view name, std::vector<Vec2>& v) {
    v.resize(static_cast<std::size_t>(count(name, 2 * sizeof(double))));
    for (Vec2& x : v) {
      x.x() = raw<double>(name);
      x.y() = raw<double>(name);
    }
  }
  void payload(std::string_view name, std::vector<int>& v) {
    v.resize(static_cast<std::size_t>(count(name, sizeof(std::int64_t))));
    for (int& x : v) x = static_cast<int>(raw<std::int64_t>(name));
  }

  std::istream& in_;
  std::string source_;
  std::uint64_t left_;
};

/// Saves `object` (a BasicCell or BasicTissue: anything with `checkpoint_kind()` and
/// `visit_checkpoint(archive)`) to `path`, atomically (io/atomic_file.hpp).
template <class T>
void save_checkpoint(const std::filesystem::path& path, const T& object, const CheckpointMetadata& meta = {}) {
  write_atomically(path, [&](std::ostream& out) {
    CheckpointWriter w(out);
    w.header(T::checkpoint_kind(), detail::policy_tag<typename T::policies>(), meta);
    // The writer only reads: visit_checkpoint is shared with loading, hence non-const.
    const_cast<T&>(object).visit_checkpoint(w);
  });
}

/// Loads a T saved by save_checkpoint. Throws IoError when the file is missing, unreadable,
/// truncated, of another kind, policy set or format version; `meta` receives the metadata.
template <class T>
[[nodiscard]] T load_checkpoint(const std::filesystem::path& path, CheckpointMetadata* meta = nullptr) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("turgor: cannot open checkpoint '" + path.string() + "'");
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw IoError("turgor: cannot read the size of checkpoint '" + path.string() + "': " + ec.message());
  CheckpointReader r(in, path.string(), size);
  CheckpointMetadata m = r.header(T::checkpoint_kind(), detail::policy_tag<typename T::policies>());
  T object = T::from_checkpoint(r);
  r.finish();
  if (meta) *meta = std::move(m);
  return object;
}

}  // namespace turgor::io
