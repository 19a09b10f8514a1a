#pragma once
/// \file
/// Contracts of the wall (DEM) module.
#include <concepts>

#include "turgor/core/types.hpp"

namespace turgor {

/// Axial law of a bonded wall segment: tension [N] and tangent stiffness [N/m] from the
/// extension ratio lambda = L / L0.
template <class T>
concept WallForce = requires(const T& w, double lambda, double l0) {
  { w.tension(lambda) } -> std::same_as<double>;
  { w.stiffness(lambda, l0) } -> std::same_as<double>;
};

/// A pair force law f(r^2) such that the force on i is f * x_ij (A.5, A.19).
template <class T>
concept PairForce = requires(const T& p, double r2) {
  { p.factor(r2) } -> std::same_as<double>;
  { p.range() } -> std::same_as<double>;
};

}  // namespace turgor
