#pragma once
/// \file
/// Contract of the mass-transfer module.
#include <concepts>

namespace turgor {

/// Mass transfer through the wall. `enabled` lets a cell compile the term away.
template <class T>
concept MassTransfer = requires(const T& t, double area, double rho, double p, double pi_,
                                int n) {
  { T::enabled } -> std::convertible_to<bool>;
  { t.mass_rate(area, rho, p, pi_, n) } -> std::same_as<double>;
};

}  // namespace turgor
