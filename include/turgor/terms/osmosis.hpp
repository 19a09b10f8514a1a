#pragma once
/// \file
/// Osmotic mass transfer through the wall (paper Eq. A.18) as a fluid-particle term:
///
///   dm_i/dt = -(A_c L_p rho_i / n_f) (P_i + Pi)
///
/// A_c = P Z + 2A the cylinder's surface (transfer/osmotic.hpp). P_i is the particle's own
/// pressure when `osmosis_per_particle` is set, the cell's mean pressure otherwise.
#include <cstddef>

#include "turgor/terms/context.hpp"
#include "turgor/terms/term_list.hpp"
#include "turgor/transfer/osmotic.hpp"

namespace turgor {

struct Osmosis {
  using acts_on = acts_on::FluidParticle;
  OsmoticMassTransfer law;
  const double* density;
  const double* pressure;
  double surface;            ///< A_c [m^2]
  double osmotic_potential;  ///< Pi [Pa]
  double mean_pressure;      ///< driving pressure unless per particle [Pa]
  int fluid_count;
  bool per_particle;

  [[nodiscard]] static Osmosis make(const CellTermContext& c) {
    const FluidParticles& f = c.fluid;
    const std::size_t nf = f.size();
    double mean = 0.0;
    if (!c.parameters.osmosis_per_particle) {
      for (std::size_t i = 0; i < nf; ++i) mean += f.pressure[i];
      mean /= static_cast<double>(nf);
    }
    return {OsmoticMassTransfer(c.state.permeability), f.density.data(), f.pressure.data(),
            cylinder_surface_area(c.perimeter, c.height, c.area), c.state.osmotic_potential, mean,
            static_cast<int>(nf), c.parameters.osmosis_per_particle};
  }
  [[nodiscard]] TURGOR_ALWAYS_INLINE double mass_rate(std::size_t i) const noexcept {
    const double p_i = per_particle ? pressure[i] : mean_pressure;
    return law.mass_rate(surface, density[i], p_i, osmotic_potential, fluid_count);
  }
};

}  // namespace turgor
