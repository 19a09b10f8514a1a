#pragma once
/// \file
/// The view of one SPH pair that fluid-pair terms (A.10, A.11, A.15) are evaluated on, and
/// their two roles.
///
/// The loop computes the kernel-gradient factor F = (1/r) dW/dr once per pair, division free
/// (KernelGradientFactor), and hands every fluid-pair term the same view. A *momentum* term
/// returns the pair's acceleration factor: a_i += m_j value and a_j -= m_i value, so momentum
/// is conserved. A *continuity* term returns the rate of the 2-D density: d rho*_i/dt +=
/// m_j value and d rho*_j/dt += m_i value. A *density-exchange* term returns both particles'
/// density rates itself (DensityExchange). A momentum term whose value depends on the
/// velocities (the viscosity, A.11) says so with `static constexpr bool velocity_dependent =
/// true;`: the loop can then keep its share of the accelerations apart, which is what the
/// forces at rest are without it (FireSettings::power_at_rest). A velocity-dependent term that
/// does not say so is counted among the forces at rest.
#include <concepts>
#include <cstddef>
#include <type_traits>

#include "turgor/core/types.hpp"
#include "turgor/terms/term_list.hpp"

namespace turgor {

struct SphPair {
  std::size_t i, j;    ///< fluid particle indices
  double grad_factor;  ///< F = (1/r) dW/dr [1/m^4]
  Vec2 grad;           ///< grad_i W_ij = F x_ij [1/m^3]
  Vec2 v_ij;           ///< v_i - v_j [m/s]
};

template <class T>
concept MomentumPairTerm = TermOn<T, acts_on::FluidPair> && requires(const T& t, const SphPair& p) {
  { t.acceleration(p) } -> std::same_as<Vec2>;
};

template <class T>
concept ContinuityPairTerm = TermOn<T, acts_on::FluidPair> && requires(const T& t, const SphPair& p) {
  { t.density_rate(p) } -> std::same_as<double>;
};

/// What a density-exchange term adds to the 2-D density rates of the pair's two particles.
struct DensityExchange {
  double to_i;
  double to_j;
};

/// A term that moves density between the pair (e.g. DensityDiffusion): d rho*_i/dt += to_i,
/// d rho*_j/dt += to_j, with the masses already in the values.
template <class T>
concept DensityExchangePairTerm = TermOn<T, acts_on::FluidPair> && requires(const T& t, const SphPair& p) {
  { t.density_exchange(p) } -> std::same_as<DensityExchange>;
};

template <class T>
struct IsMomentumPairTerm : std::bool_constant<MomentumPairTerm<T>> {};
/// Whether a term declares `velocity_dependent = true` (file comment).
template <class T>
concept DeclaresVelocityDependence = requires { T::velocity_dependent; } && T::velocity_dependent;

/// The momentum terms that depend on the velocities, and those that do not (forces at rest).
template <class T>
struct IsVelocityMomentumPairTerm : std::bool_constant<MomentumPairTerm<T> && DeclaresVelocityDependence<T>> {};
template <class T>
struct IsStaticMomentumPairTerm : std::bool_constant<MomentumPairTerm<T> && !DeclaresVelocityDependence<T>> {};
template <class T>
struct IsContinuityPairTerm : std::bool_constant<ContinuityPairTerm<T>> {};
template <class T>
struct IsDensityExchangePairTerm : std::bool_constant<DensityExchangePairTerm<T>> {};

}  // namespace turgor
