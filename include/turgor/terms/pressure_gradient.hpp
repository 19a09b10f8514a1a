#pragma once
/// \file
/// Pressure force between fluid particles (paper Eq. A.10), as a fluid-pair momentum term:
///
///   F_i^p = -m_i sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2) (1/Z) grad_i W_ij
///
/// evaluated from P/rho^2 per particle and 1/Z per step (sph::pressure_factor_from_terms), so
/// a pair costs no division. The pressures come from the equation of state (A.13) in the
/// cell's particle pass.
#include <span>

#include "turgor/fluid/sph.hpp"
#include "turgor/terms/context.hpp"
#include "turgor/terms/sph_pair.hpp"

namespace turgor {

struct PressureGradient {
  using acts_on = acts_on::FluidPair;
  const double* pressure_term;  ///< P/rho^2 per fluid particle
  double inverse_height;        ///< 1/Z

  [[nodiscard]] static PressureGradient make(const CellTermContext& c) noexcept {
    return {c.pressure_term.data(), c.inverse_height};
  }
  [[nodiscard]] TURGOR_ALWAYS_INLINE Vec2 acceleration(const SphPair& p) const noexcept {
    return sph::pressure_factor_from_terms(pressure_term[p.i], pressure_term[p.j], inverse_height) * p.grad;
  }
};

}  // namespace turgor
