#pragma once
/// \file
/// Density diffusion of delta-SPH (Molteni & Colagrossi, "A simple procedure to improve the
/// pressure evaluation in hydrodynamic context using the SPH", Comput. Phys. Commun. 180, 2009),
/// as a fluid-pair term added to the continuity equation (A.15):
///
///   d rho_i / dt += delta h c0 sum_j psi_ij . grad_i W_ij V_j,
///   psi_ij = 2 (rho_j - rho_i) (x_j - x_i) / |x_j - x_i|^2,   V_j = m_j / rho_j,
///
/// with c0 = sqrt(7 K / rho0) the sound speed at rho0 and h the smoothing length. With
/// grad_i W_ij = F x_ij (F = (1/r) dW/dr) the pair's term is -2 delta h c0 (rho_j - rho_i) F V_j.
/// It is antisymmetric in i and j with the volumes as weights, so sum_i V_i d rho_i / dt gains
/// nothing; it vanishes for a uniform density, so it leaves a fluid at rest at uniform density
/// (every equilibrium of a closed cell without gravity) alone.
///
/// Why it is here (docs/decisions.md "Density diffusion"): the continuity density of a particle
/// next to the wall sees a truncated kernel, and over the large deformation of a drying cell
/// it drifted by up to 6 % from its neighbours' (measured: apple at 96 wall particles, X/X0 =
/// 0.3, all extremes in the layer next to the wall), held there by the wall contact. The term
/// pulls it back toward its neighbours. `CellParameters::density_diffusion` is delta; 0 turns
/// it off.
#include <cmath>

#include "turgor/terms/context.hpp"
#include "turgor/terms/sph_pair.hpp"
#include "turgor/terms/term_list.hpp"

namespace turgor {

struct DensityDiffusion {
  using acts_on = acts_on::FluidPair;
  const double* density;          ///< rho per fluid particle
  const double* inverse_density;  ///< 1 / rho per fluid particle
  const double* mass;             ///< m per fluid particle
  double coefficient;             ///< -2 delta h c0 Z [m^2/s]: the 2-D density rate's factor

  [[nodiscard]] static DensityDiffusion make(const CellTermContext& c) noexcept {
    const CellParameters& p = c.parameters;
    const double c0 = std::sqrt(7.0 * p.compression_modulus / p.fluid_density);
    return {c.fluid.density.data(), c.inverse_density.data(), c.fluid.mass.data(),
            -2.0 * p.density_diffusion * c.smoothing_length * c0 * c.height};
  }
  /// The pair's contributions to d rho*_i/dt and d rho*_j/dt (rho* = Z rho, as A.15).
  [[nodiscard]] TURGOR_ALWAYS_INLINE DensityExchange density_exchange(const SphPair& p) const noexcept {
    const double g = coefficient * (density[p.j] - density[p.i]) * p.grad_factor;
    return {g * mass[p.j] * inverse_density[p.j], -g * mass[p.i] * inverse_density[p.i]};
  }
};

}  // namespace turgor
