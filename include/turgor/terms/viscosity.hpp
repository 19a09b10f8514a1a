#pragma once
/// \file
/// Viscous force between fluid particles (paper Eq. A.11), as a fluid-pair momentum term:
///
///   F_i^v = m_i sum_j m_j (mu_i + mu_j) v_ij / (rho_i rho_j) (1/Z) (1/r_ij) dW/dr
///
/// with one viscosity mu for the whole fluid, from 1/rho per particle and (mu_i + mu_j)/Z per
/// step (sph::viscous_factor_from_inverses). mu = 0 makes the term return zero without work.
#include "turgor/fluid/sph.hpp"
#include "turgor/terms/context.hpp"
#include "turgor/terms/sph_pair.hpp"

namespace turgor {

struct Viscosity {
  using acts_on = acts_on::FluidPair;
  static constexpr bool velocity_dependent = true;  ///< zero at rest (terms/sph_pair.hpp)
  const double* inverse_density;  ///< 1/rho per fluid particle
  double mu_sum_over_height;      ///< (mu_i + mu_j) / Z = 2 mu / Z [Pa s/m]
  bool active;                    ///< mu > 0

  [[nodiscard]] static Viscosity make(const CellTermContext& c) noexcept {
    const double mu = c.parameters.viscosity * c.dissipation * c.fluid_damping;
    return {c.inverse_density.data(), 2.0 * mu * c.inverse_height, mu > 0.0};
  }
  [[nodiscard]] TURGOR_ALWAYS_INLINE Vec2 acceleration(const SphPair& p) const noexcept {
    if (!active) return Vec2::Zero();
    return sph::viscous_factor_from_inverses(mu_sum_over_height, inverse_density[p.i],
                                             inverse_density[p.j], p.grad_factor) *
           p.v_ij;
  }
};

}  // namespace turgor
