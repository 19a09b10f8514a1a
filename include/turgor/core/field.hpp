#pragma once
/// \file
/// Field tables: one description per parameter (name, member, symbol, unit, valid range,
/// meaning, scene key) that validation, checkpoints, scene files and their documentation all
/// read, so a parameter is described once (cell/parameters.hpp, tissue/parameters.hpp).
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <variant>

#include "turgor/core/error.hpp"

namespace turgor {

/// A valid range of a number: lo .. hi, each end open or closed, plus an optional reason that
/// the error message appends. Infinite ends are always open; values must be finite.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = true;
  bool hi_open = true;
  std::string_view reason{};  ///< appended to the range text after ": "

  [[nodiscard]] constexpr bool contains(double v) const noexcept {
    if (!(v == v) || v == std::numeric_limits<double>::infinity() ||
        v == -std::numeric_limits<double>::infinity())
      return false;
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  /// "(0, inf)", "[0.5, 3]", "[12, inf): reason". Bounds are divided by `scale` (a unit).
  [[nodiscard]] std::string text(double scale = 1.0) const {
    std::ostringstream o;
    const auto bound = [&](double b) {
      if (std::isinf(b)) o << (b > 0 ? "inf" : "-inf");
      else o << (b == 0.0 ? 0.0 : b / scale);
    };
    o << (lo_open ? '(' : '[');
    bound(lo);
    o << ", ";
    bound(hi);
    o << (hi_open ? ')' : ']');
    if (!reason.empty()) o << ": " << reason;
    return o.str();
  }
};

namespace range {
inline constexpr double inf = std::numeric_limits<double>::infinity();
[[nodiscard]] constexpr Range positive() noexcept { return {0.0, inf, true, true}; }
[[nodiscard]] constexpr Range non_negative() noexcept { return {0.0, inf, false, true}; }
[[nodiscard]] constexpr Range non_positive() noexcept { return {-inf, 0.0, true, false}; }
[[nodiscard]] constexpr Range above(double lo) noexcept { return {lo, inf, true, true}; }
[[nodiscard]] constexpr Range at_least(double lo, std::string_view reason = {}) noexcept {
  return {lo, inf, false, true, reason};
}
[[nodiscard]] constexpr Range closed(double lo, double hi) noexcept { return {lo, hi, false, false}; }
[[nodiscard]] constexpr Range half_open(double lo, double hi) noexcept { return {lo, hi, true, false}; }
}  // namespace range

/// Where a parameter lives in a scene file: its key (the unit is part of the name) and the
/// power of ten from the key's unit to SI (SI value = scene value x 10^exponent).
struct SceneKey {
  std::string_view key;
  std::string_view unit{};  ///< the key's unit as a reader writes it ("um", "kPa"); "" if none
  int exponent = 0;
};

/// One parameter of struct P. `member` is an integer, double or bool; bool fields have no range.
template <class P>
struct Field {
  std::string_view name;  ///< the C++ member's name (checkpoint and scene key stem)
  std::variant<int P::*, std::int64_t P::*, double P::*, bool P::*> member;
  std::string_view symbol{};  ///< the paper's symbol or the ratio it is ("P_T0", "h0/dx")
  std::string_view unit{};    ///< SI unit; "" for dimensionless values
  Range range{};
  std::string_view meaning{};  ///< one line: what the value is
  SceneKey scene{};

  /// "turgor P_T0 [Pa]": the name error messages use.
  [[nodiscard]] std::string label() const {
    std::string s(name);
    if (!symbol.empty()) s.append(" ").append(symbol);
    if (!unit.empty()) s.append(" [").append(unit).append("]");
    return s;
  }
  [[nodiscard]] constexpr bool is_bool() const noexcept {
    return std::holds_alternative<bool P::*>(member);
  }
  [[nodiscard]] constexpr bool is_integer() const noexcept {
    return std::holds_alternative<int P::*>(member) ||
           std::holds_alternative<std::int64_t P::*>(member);
  }
  /// The field of `p` as a double (bool as 0 or 1).
  [[nodiscard]] double get(const P& p) const {
    return std::visit([&](auto m) { return static_cast<double>(p.*m); }, member);
  }
  /// Throws ParameterError naming the field, `value` and the range unless `value` is in it.
  void check(double value) const {
    if (!is_bool() && !range.contains(value)) throw ParameterError(label(), value, range.text());
  }
};

/// Checks every field of `p` in table order; throws ParameterError for the first invalid one.
template <class P, std::size_t N>
void validate_fields(const std::array<Field<P>, N>& fields, const P& p) {
  for (const Field<P>& f : fields)
    if (!f.is_bool()) f.check(f.get(p));  // a bool has no range
}

/// Passes every field of `p` to `ar(prefix + name, member)` in table order (the checkpoint
/// archive interface of io/checkpoint.hpp).
template <class Archive, class P, std::size_t N>
void visit_field_table(Archive& ar, const std::array<Field<P>, N>& fields, P& p,
                       std::string_view prefix) {
  for (const Field<P>& f : fields) {
    std::string name(prefix);
    name.append(f.name);
    std::visit([&](auto m) { ar(std::string_view(name), p.*m); }, f.member);
  }
}

}  // namespace turgor
