#pragma once
/// \file
/// The exception hierarchy of turgor. Library code never prints and never exits: every
/// configuration error and every numerical failure is one of these exceptions.
#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace turgor {

/// Base of every exception thrown by turgor.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A parameter outside its valid range. The message names the parameter, its value and the range.
class ParameterError : public Error {
 public:
  ParameterError(std::string_view parameter, double value, std::string_view valid_range)
      : Error(compose(parameter, value, valid_range)),
        parameter_(parameter),
        value_(value),
        valid_range_(valid_range) {}

  [[nodiscard]] const std::string& parameter() const noexcept { return parameter_; }
  [[nodiscard]] double value() const noexcept { return value_; }
  [[nodiscard]] const std::string& valid_range() const noexcept { return valid_range_; }

 private:
  static std::string compose(std::string_view parameter, double value, std::string_view range) {
    std::ostringstream out;
    out.precision(10);
    out << "turgor: parameter '" << parameter << "' = " << value << " is invalid; valid range: "
        << range;
    return out.str();
  }
  std::string parameter_;
  double value_;
  std::string valid_range_;
};

/// A relaxation that reached its step cap before converging. Carries the residuals.
class ConvergenceError : public Error {
 public:
  ConvergenceError(std::string message, std::size_t steps, double area_drift,
                   double kinetic_energy)
      : Error(std::move(message)),
        steps_(steps),
        area_drift_(area_drift),
        kinetic_energy_(kinetic_energy) {}
  [[nodiscard]] std::size_t steps() const noexcept { return steps_; }
  /// Relative area drift over the last convergence window at the cap.
  [[nodiscard]] double area_drift() const noexcept { return area_drift_; }
  /// Dimensionless kinetic energy at the cap.
  [[nodiscard]] double kinetic_energy() const noexcept { return kinetic_energy_; }

 private:
  std::size_t steps_;
  double area_drift_;
  double kinetic_energy_;
};

/// The state became non-physical (NaN, Inf, a particle escaped its wall).
class InstabilityError : public Error {
 public:
  using Error::Error;
};

/// An input/output failure (file cannot be written or read).
class IoError : public Error {
 public:
  using Error::Error;
};

namespace detail {

/// Throws ParameterError unless value > 0 (and finite).
inline void require_positive(std::string_view name, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) throw ParameterError(name, value, "(0, inf)");
}
/// Throws ParameterError unless value >= 0 (and finite).
inline void require_non_negative(std::string_view name, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) throw ParameterError(name, value, "[0, inf)");
}
/// Throws ParameterError unless lo <= value <= hi.
inline void require_in_closed(std::string_view name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream range;
    range << "[" << lo << ", " << hi << "]";
    throw ParameterError(name, value, range.str());
  }
}
/// Throws ParameterError unless lo < value <= hi.
inline void require_in_half_open(std::string_view name, double value, double lo, double hi) {
  if (!(value > lo && value <= hi)) {
    std::ostringstream range;
    range << "(" << lo << ", " << hi << "]";
    throw ParameterError(name, value, range.str());
  }
}

}  // namespace detail
}  // namespace turgor
