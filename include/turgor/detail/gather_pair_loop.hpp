#pragma once
/// \file
/// The loop layer, part 4: the gather form of the fluid pair pass (internal).
///
/// Each fluid particle i sums over its own row of a GatherVerletList (fluid neighbours first,
/// in ascending index, then wall particles), so nothing is scattered and the rows can run in
/// parallel: the result is bitwise the same for any thread count. Every pair is evaluated
/// twice (once from each side), unlike cell_pair_pass. All fluid particles have one mass m,
/// taken out of the fluid sums. `finish(i, a_i, drho_star_i)` receives the particle's
/// acceleration and 2-D density rate; it runs inside the parallel loop, so it must write only
/// particle i's data and must not throw.
#include <cmath>
#include <cstddef>
#include <span>

#include "turgor/config.hpp"
#include "turgor/core/types.hpp"
#include "turgor/kernels/concepts.hpp"
#include "turgor/neighbors/verlet_list.hpp"
#include "turgor/terms/sph_pair.hpp"
#include "turgor/terms/term_list.hpp"

namespace turgor::detail {

template <SmoothingKernel Kernel, class FluidPairTerms, class FluidWallTerms, class Finish>
void gather_pair_pass(const GatherVerletList& list, std::span<const Vec2> points, std::size_t n_fluid,
                      double smoothing_length, double mass, const Vec2* velocity,
                      const FluidPairTerms& fluid_pair, const FluidWallTerms& fluid_wall, Finish&& finish) {
  const double support = Kernel::support_radius * smoothing_length;
  const double support2 = support * support;
  const KernelGradientFactor<Kernel> grad_factor(smoothing_length);
  const double inv_m = 1.0 / mass;
  const int nf = static_cast<int>(n_fluid);
  const Vec2* x = points.data();
  const auto n = static_cast<std::ptrdiff_t>(n_fluid);
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
  for (std::ptrdiff_t s = 0; s < n; ++s) {
    const auto i = static_cast<std::size_t>(s);
    const std::span<const int> row = list.candidates(i);
    const Vec2 x_i = x[i];
    Vec2 sum_pair = Vec2::Zero();
    double sum_vg = 0.0;
    double exchange = 0.0;  // density-exchange terms, masses included
    std::size_t k = 0;
    for (; k < row.size() && row[k] < nf; ++k) {
      const auto j = static_cast<std::size_t>(row[k]);
      const Vec2 x_ij = x_i - x[j];
      const double r2 = x_ij.squaredNorm();
      if (r2 >= support2 || r2 <= 0.0) continue;
      const double f_w = grad_factor(std::sqrt(r2));  // (1/r) dW/dr
      const SphPair pair{i, j, f_w, f_w * x_ij, velocity[i] - velocity[j]};
      sum_pair += sum_terms<IsMomentumPairTerm>(fluid_pair, Vec2(Vec2::Zero()),
                                                [&](const auto& t) TURGOR_ALWAYS_INLINE { return t.acceleration(pair); });
      sum_vg += sum_terms<IsContinuityPairTerm>(fluid_pair, 0.0, [&](const auto& t) TURGOR_ALWAYS_INLINE { return t.density_rate(pair); });
      if constexpr (any_term<IsDensityExchangePairTerm, FluidPairTerms>)
        exchange += sum_terms<IsDensityExchangePairTerm>(fluid_pair, 0.0, [&](const auto& t) TURGOR_ALWAYS_INLINE {
          return t.density_exchange(pair).to_i;
        });
    }
    Vec2 a = mass * sum_pair;
    const double d = mass * sum_vg + exchange;
    for (; k < row.size(); ++k) {
      const Vec2 x_ij = x_i - x[static_cast<std::size_t>(row[k])];
      const double r2 = x_ij.squaredNorm();
      const double f = sum_terms<AnyTerm>(fluid_wall, 0.0, [&](const auto& t) TURGOR_ALWAYS_INLINE { return t.factor(r2); });
      if (f != 0.0) a += (f * inv_m) * x_ij;
    }
    finish(i, a, d);
  }
}

}  // namespace turgor::detail
