#pragma once
/// \file
/// The loop layer, part 1: one fused pass over a cell's particle pairs (internal).
///
/// The points are the cell's fluid [0, n_f), wall [n_f, n_f + n_w) and virtual particles
/// [n_f + n_w, n_f + 2 n_w), searched together; the neighbour search visits each pair once
/// with i < j. Every pair goes to the terms of its kind:
///   - fluid-fluid within the kernel support: the momentum terms' sum s (a_i += m_j s,
///     a_j -= m_i s) and the continuity terms' sum c (d rho*_i += m_j c, d rho*_j += m_i c);
///   - fluid with wall or virtual: the central terms' factor sum f, force f x_ij on the fluid
///     particle, its reaction on the wall particle (a virtual particle's split half and half
///     onto the two ends of its segment);
///   - wall with wall, not bonded: the central terms' factor sum, equal and opposite.
/// Where the caller asks for it (CellPairOutputs::velocity_acceleration), the momentum terms
/// that declare velocity_dependent (terms/sph_pair.hpp) are also summed apart into that
/// array, so that the acceleration minus it is the acceleration at rest. Without it the pass
/// is the one of earlier versions, bit for bit.
/// The pair's kernel factor is computed without a division (KernelGradientFactor).
#include <cmath>
#include <cstddef>
#include <span>
#include <type_traits>
#include <vector>

#include "turgor/config.hpp"
#include "turgor/core/types.hpp"
#include "turgor/kernels/concepts.hpp"
#include "turgor/terms/sph_pair.hpp"
#include "turgor/terms/term_list.hpp"

namespace turgor::detail {

/// Outputs of the pair pass: fluid accelerations and 2-D density rates are accumulated (the
/// caller zeroes them), forces on wall particles go to `wall_force` [N].
struct CellPairOutputs {
  Vec2* acceleration;
  double* density_rate;
  std::vector<Vec2>& wall_force;
  /// The velocity-dependent terms' share of `acceleration`, accumulated like it; nullptr: not kept.
  Vec2* velocity_acceleration = nullptr;
};

/// One pass over every pair of `neighbors` (built over `points`), evaluating the three tuples
/// of terms. `mass` and `velocity` are the fluid's.
template <SmoothingKernel Kernel, class Neighbors, class FluidPairTerms, class FluidWallTerms,
          class WallPairTerms>
void cell_pair_pass(Neighbors& neighbors, std::span<const Vec2> points, int n_fluid, int n_wall,
                    double smoothing_length, const double* mass, const Vec2* velocity,
                    const FluidPairTerms& fluid_pair, const FluidWallTerms& fluid_wall,
                    const WallPairTerms& wall_pair, CellPairOutputs out) {
  constexpr bool has_momentum = any_term<IsMomentumPairTerm, FluidPairTerms>;
  constexpr bool has_continuity = any_term<IsContinuityPairTerm, FluidPairTerms>;
  constexpr bool has_exchange = any_term<IsDensityExchangePairTerm, FluidPairTerms>;
  constexpr bool has_fluid_wall = std::tuple_size_v<FluidWallTerms> > 0;
  constexpr bool has_wall_pair = std::tuple_size_v<WallPairTerms> > 0;
  const double support = Kernel::support_radius * smoothing_length;
  const double support2 = support * support;
  const KernelGradientFactor<Kernel> grad_factor(smoothing_length);
  // Local copies: the pair loop then reads the terms' constants from registers, not through
  // references that the stores to acc and drho might alias.
  const FluidPairTerms fp = fluid_pair;
  const FluidWallTerms fw = fluid_wall;
  const WallPairTerms wp = wall_pair;
  Vec2* const acc = out.acceleration;
  double* const drho = out.density_rate;
  std::vector<Vec2>& fx = out.wall_force;
  Vec2* const vacc = out.velocity_acceleration;
  const auto nw = static_cast<std::size_t>(n_wall);
  constexpr bool has_velocity_terms = any_term<IsVelocityMomentumPairTerm, FluidPairTerms>;

  // Split: whether the velocity-dependent momentum terms are also summed apart (one
  // instantiation each way, so the pass without it is unchanged).
  const auto pass = [&]<bool Split>(std::bool_constant<Split>) TURGOR_ALWAYS_INLINE {
    neighbors.for_each_pair(points, [&](int i, int j, const Vec2& x_ij, double r2) TURGOR_ALWAYS_INLINE {
      if (j < n_fluid) {
        if (r2 >= support2 || r2 <= 0.0) return;
        const auto ui = static_cast<std::size_t>(i);
        const auto uj = static_cast<std::size_t>(j);
        const double f_w = grad_factor(std::sqrt(r2));  // (1/r) dW/dr
        const SphPair pair{ui, uj, f_w, f_w * x_ij, velocity[ui] - velocity[uj]};
        const double m_i = mass[ui], m_j = mass[uj];
        if constexpr (has_momentum && Split && has_velocity_terms) {
          const auto eval = [&](const auto& t) TURGOR_ALWAYS_INLINE { return t.acceleration(pair); };
          const Vec2 s_v = sum_terms<IsVelocityMomentumPairTerm>(fp, Vec2(Vec2::Zero()), eval);
          const Vec2 s = sum_terms<IsStaticMomentumPairTerm>(fp, Vec2(Vec2::Zero()), eval) + s_v;
          acc[ui] += m_j * s;
          acc[uj] -= m_i * s;
          vacc[ui] += m_j * s_v;
          vacc[uj] -= m_i * s_v;
        } else if constexpr (has_momentum) {
          const Vec2 s = sum_terms<IsMomentumPairTerm>(fp, Vec2(Vec2::Zero()),
                                                       [&](const auto& t) TURGOR_ALWAYS_INLINE { return t.acceleration(pair); });
          acc[ui] += m_j * s;
          acc[uj] -= m_i * s;
        }
        if constexpr (has_continuity) {
          const double c = sum_terms<IsContinuityPairTerm>(fp, 0.0,
                                                           [&](const auto& t) TURGOR_ALWAYS_INLINE { return t.density_rate(pair); });
          drho[ui] += m_j * c;
          drho[uj] += m_i * c;
        }
        if constexpr (has_exchange) {
          for_each_term(fp, [&](const auto& t) TURGOR_ALWAYS_INLINE {
            if constexpr (DensityExchangePairTerm<std::remove_cvref_t<decltype(t)>>) {
              const DensityExchange e = t.density_exchange(pair);
              drho[ui] += e.to_i;
              drho[uj] += e.to_j;
            }
          });
        }
        return;
      }
      if (i < n_fluid) {
        if constexpr (has_fluid_wall) {
          const double f = sum_terms<AnyTerm>(fw, 0.0, [&](const auto& t) TURGOR_ALWAYS_INLINE { return t.factor(r2); });
          if (f == 0.0) return;
          const Vec2 force = f * x_ij;  // on fluid i
          const auto ui = static_cast<std::size_t>(i);
          acc[ui] += force / mass[ui];
          if (j < n_fluid + n_wall) {
            fx[static_cast<std::size_t>(j - n_fluid)] -= force;
          } else {
            const auto k = static_cast<std::size_t>(j - n_fluid - n_wall);
            fx[k] -= 0.5 * force;
            fx[(k + 1) % nw] -= 0.5 * force;
          }
        }
        return;
      }
      if constexpr (has_wall_pair) {
        if (j >= n_fluid + n_wall) return;  // a virtual particle only meets fluid
        const int a = i - n_fluid, b = j - n_fluid;
        const int gap = b - a;                      // b > a
        if (gap <= 1 || gap >= n_wall - 1) return;  // bonded neighbours (including the closing bond)
        const double f = sum_terms<AnyTerm>(wp, 0.0, [&](const auto& t) TURGOR_ALWAYS_INLINE { return t.factor(r2); });
        if (f == 0.0) return;
        fx[static_cast<std::size_t>(a)] += f * x_ij;
        fx[static_cast<std::size_t>(b)] -= f * x_ij;
      }
    });
  };
  if (vacc != nullptr) {
    pass(std::true_type{});
  } else {
    pass(std::false_type{});
  }
}

/// The largest range of a tuple of central pair terms (0 for none).
template <class Tuple>
[[nodiscard]] double largest_range(const Tuple& terms) {
  double r = 0.0;
  for_each_term(terms, [&](const auto& t) TURGOR_ALWAYS_INLINE { r = std::max(r, t.range()); });
  return r;
}

}  // namespace turgor::detail
