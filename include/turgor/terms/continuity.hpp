#pragma once
/// \file
/// SPH continuity equation of the 2-D density (paper Eq. A.15), as a fluid-pair continuity
/// term:
///
///   d rho*_i / dt = sum_j m_j v_ij . grad_i W_ij,   rho* = Z rho
///
/// written with m_j (the paper writes m_i; they agree while masses are equal, and m_j is the
/// mass-weighted form when osmosis makes them differ). A.14 turns it into d rho/dt
/// (sph::density_rate) in the cell's particle pass.
#include "turgor/terms/context.hpp"
#include "turgor/terms/sph_pair.hpp"

namespace turgor {

struct Continuity {
  using acts_on = acts_on::FluidPair;
  template <class Context>
  [[nodiscard]] static Continuity make(const Context&) noexcept {
    return {};
  }
  [[nodiscard]] TURGOR_ALWAYS_INLINE double density_rate(const SphPair& p) const noexcept { return p.v_ij.dot(p.grad); }
};

}  // namespace turgor
