#pragma once
/// \file
/// Checkpoint files: one binary file holds the whole state of a cell or a tissue.
///
/// Layout (all integers little-endian as written by this host; the header records the byte
/// order and a reader on another order refuses the file):
///   magic "TURGORCK" | u32 format version (2) | u32 byte-order mark 0x01020304 |
///   turgor version (text, e.g. "0.2.0") | u64 payload size | u64 FNV-1a 64 of the payload |
///   payload = kind ("cell" or "tissue") | policy tag | metadata (string pairs) | named fields
/// The reader checks, in this order, and refuses the file with an IoError that names it:
///  - the magic, the format version and the byte order (format 1, written by turgor 0.1,
///    carried no version and no checksum: it is refused as such, never read);
///  - the turgor version: a checkpoint is read only by the version that wrote it, and the
///    error names both versions;
///  - the payload size against the file's size (a truncated or extended file), and the
///    checksum against the payload (a flipped byte anywhere in the payload);
///  - every field's name and type code, and every length against the bytes left, so a file
///    of the wrong kind or policies is refused naming the field and what was found.
/// A checkpoint that passes them all is the bytes that were written, never a wrong state.
///
/// What is stored: every primary parameter, the drying state, the fresh reference, every
/// particle field (positions, velocities, accelerations, densities and their rates, masses and
/// their rates, pressures), the wall particle mass and damping, height, smoothing length,
/// time and step count; for a tissue also its parameters, its layout, the per-cell fresh areas
/// and length scales, the boundary moisture and the pectin bonds. Derived constants
/// (DerivedNumerics, the force laws) are rebuilt from the parameters, exactly as the
/// constructor builds them, and the bonds the layout gives must join the same particles as the
/// stored ones, with rest lengths equal to a relative 1e-9 (the stored ones are kept), so a
/// loaded object continues bit for bit like the one that was saved (same build;
/// tests/io/checkpoint.cpp). A build with other floating-point flags loads the file, and
/// continues it as that build would.
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <iterator>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeinfo>
#include <vector>

#include "turgor/config.hpp"
#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"
#include "turgor/io/atomic_file.hpp"

namespace turgor::io {

/// Format 2 added the turgor version, the payload size and the checksum (format 1: turgor 0.1).
inline constexpr std::uint32_t checkpoint_format_version = 2;

/// The turgor version a checkpoint of this build records and accepts.
inline constexpr std::string_view checkpoint_turgor_version = TURGOR_VERSION_STRING;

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

/// FNV-1a, 64 bit, over `bytes`: the payload checksum. Not cryptographic; it finds flipped,
/// zeroed or shifted bytes, which is what a damaged file has.
[[nodiscard]] constexpr std::uint64_t fnv1a64(std::string_view bytes) noexcept {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : bytes) {
    h ^= static_cast<std::uint8_t>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

/// Longest turgor version text a header may hold: a longer one is a damaged header.
inline constexpr std::uint64_t max_version_length = 64;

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
  /// The start of the payload: kind, policy tag and metadata. The file header (magic,
  /// versions, size, checksum) is written around the payload by save_checkpoint.
  void header(std::string_view kind, std::string_view policies, const CheckpointMetadata& meta) {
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

  /// Reads the start of the payload; returns the metadata. Throws unless kind and policies
  /// match. (load_checkpoint has checked the file header, the size and the checksum.)
  CheckpointMetadata header(std::string_view kind, std::string_view policies) {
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

namespace detail {

template <class T>
void put(std::string& out, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

/// Reads a T at `at` of `bytes`, advancing `at`; false when fewer than sizeof(T) bytes are left.
template <class T>
[[nodiscard]] bool get(std::string_view bytes, std::size_t& at, T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  if (bytes.size() - at < sizeof v) return false;
  std::memcpy(&v, bytes.data() + at, sizeof v);
  at += sizeof v;
  return true;
}

[[noreturn]] inline void refuse(const std::filesystem::path& path, const std::string& what) {
  throw IoError("turgor: checkpoint '" + path.string() + "': " + what);
}

/// Checks the file header of `bytes` (the whole file) and returns the payload: the bytes the
/// checksum covers. Throws IoError naming the file for every mismatch (file comment).
[[nodiscard]] inline std::string_view checked_payload(const std::filesystem::path& path, std::string_view bytes) {
  std::size_t at = 0;
  std::array<char, 8> magic{};
  if (bytes.size() < magic.size()) refuse(path, "truncated while reading the magic (" + std::to_string(bytes.size()) + " bytes)");
  std::memcpy(magic.data(), bytes.data(), magic.size());
  at = magic.size();
  if (magic != checkpoint_magic) refuse(path, "not a turgor checkpoint (bad magic)");
  std::uint32_t format = 0;
  if (!get(bytes, at, format)) refuse(path, "truncated while reading the format version");
  const std::string this_build =
      "this is turgor " + std::string(checkpoint_turgor_version) + " (checkpoint format " +
      std::to_string(checkpoint_format_version) + ")";
  if (format == 1)
    refuse(path, "written by turgor 0.1 (checkpoint format 1, which has no version and no checksum); " +
                     this_build + ", which does not read it: recompute the state");
  if (format != checkpoint_format_version)
    refuse(path, "format version " + std::to_string(format) + ", " + this_build + ", which reads version " +
                     std::to_string(checkpoint_format_version));
  std::uint32_t mark = 0;
  if (!get(bytes, at, mark)) refuse(path, "truncated while reading the byte order");
  if (mark != byte_order_mark) refuse(path, "written on a machine of another byte order");
  std::uint64_t n = 0;
  if (!get(bytes, at, n)) refuse(path, "truncated while reading the turgor version");
  if (n > max_version_length || n > bytes.size() - at)
    refuse(path, "damaged header: a turgor version of " + std::to_string(n) + " bytes");
  const std::string_view version = bytes.substr(at, static_cast<std::size_t>(n));
  at += static_cast<std::size_t>(n);
  if (version != checkpoint_turgor_version)
    refuse(path, "written by turgor " + std::string(version) + ", " + this_build +
                     ": a checkpoint is read only by the version that wrote it; recompute the state");
  std::uint64_t size = 0, checksum = 0;
  if (!get(bytes, at, size)) refuse(path, "truncated while reading the payload size");
  if (!get(bytes, at, checksum)) refuse(path, "truncated while reading the checksum");
  const std::uint64_t left = bytes.size() - at;
  if (size > left)
    refuse(path, "truncated: the header announces " + std::to_string(size) + " payload bytes, the file holds " +
                     std::to_string(left));
  if (size < left) refuse(path, std::to_string(left - size) + " unexpected bytes after the payload");
  const std::string_view payload = bytes.substr(at);
  if (const std::uint64_t found = fnv1a64(payload); found != checksum) {
    std::ostringstream msg;
    msg << std::hex << "corrupt: the payload's checksum is 0x" << found << ", the file records 0x" << checksum
        << " (FNV-1a 64 over " << std::dec << size << " bytes)";
    refuse(path, msg.str());
  }
  return payload;
}

}  // namespace detail

/// Saves `object` (a BasicCell or BasicTissue: anything with `checkpoint_kind()` and
/// `visit_checkpoint(archive)`) to `path`, atomically (io/atomic_file.hpp), with this build's
/// turgor version and the payload's checksum (file comment).
template <class T>
void save_checkpoint(const std::filesystem::path& path, const T& object, const CheckpointMetadata& meta = {}) {
  std::ostringstream body(std::ios::binary);
  CheckpointWriter w(body);
  w.header(T::checkpoint_kind(), detail::policy_tag<typename T::policies>(), meta);
  // The writer only reads: visit_checkpoint is shared with loading, hence non-const.
  const_cast<T&>(object).visit_checkpoint(w);
  const std::string payload = std::move(body).str();
  std::string head(detail::checkpoint_magic.data(), detail::checkpoint_magic.size());
  detail::put(head, checkpoint_format_version);
  detail::put(head, detail::byte_order_mark);
  detail::put(head, static_cast<std::uint64_t>(checkpoint_turgor_version.size()));
  head.append(checkpoint_turgor_version);
  detail::put(head, static_cast<std::uint64_t>(payload.size()));
  detail::put(head, detail::fnv1a64(payload));
  write_atomically(path, [&](std::ostream& out) {
    out.write(head.data(), static_cast<std::streamsize>(head.size()));
    out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
  });
}

/// Loads a T saved by save_checkpoint. Throws IoError naming the file when it is missing or
/// unreadable, of another format or turgor version (naming both), truncated, corrupt (checksum),
/// of another kind or policy set; `meta` receives the metadata.
template <class T>
[[nodiscard]] T load_checkpoint(const std::filesystem::path& path, CheckpointMetadata* meta = nullptr) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("turgor: cannot open checkpoint '" + path.string() + "'");
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw IoError("turgor: read error in checkpoint '" + path.string() + "'");
  const std::string_view payload = detail::checked_payload(path, bytes);
  std::istringstream body(std::string(payload), std::ios::binary);
  CheckpointReader r(body, path.string(), payload.size());
  CheckpointMetadata m = r.header(T::checkpoint_kind(), detail::policy_tag<typename T::policies>());
  T object = T::from_checkpoint(r);
  r.finish();
  if (meta) *meta = std::move(m);
  return object;
}

}  // namespace turgor::io
