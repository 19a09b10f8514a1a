#pragma once
/// \file
/// Contract of the mass-transfer module.
#include <concepts>

namespace turgor {

/// A mass-transfer law through the wall (a model without one drops the term from its list).
template <class T>
concept MassTransfer = requires(const T& t, double area, double rho, double p, double pi_,
                                int n) {
  { t.mass_rate(area, rho, p, pi_, n) } -> std::same_as<double>;
};

}  // namespace turgor
