#pragma once
/// \file
/// Osmotic mass transfer through the wall (paper Eq. A.18) as a fluid-particle term:
///
///   dm_i/dt = -(A_c L_p rho_i / n_f) (P_i + Pi)
///
/// A_c = P Z + 2A the cylinder's surface (transfer/osmotic.hpp). P_i is the gauge pressure
/// (absolute minus P_amb): the particle's own when `osmosis_per_particle` is set, the cell's
/// mean otherwise.
///
/// With the state's `outflow_only` (the water-content reading, cell/drying.hpp) A.18 is a
/// one-way valve driven by the cell's mean gauge pressure and shared in proportion to mass:
///
///   dm_i/dt = min(0, -A_c L_p rho_mean (P_mean + Pi)) m_i / M,
///
/// rho_mean the cell's mean density and M its fluid mass. The cell loses what A.18 gives for its
/// mean pressure and density, and every parcel of sap the same fraction of its mass, so the
/// valve keeps the ratios of the particle masses. Shared equally instead (A.18's form,
/// rho_i / n_f in place of rho_mean m_i / M), it took the same mass from every particle, and so a
/// larger fraction from the light ones that the fresh inflation leaves next to the wall: in
/// the carrot tissue at 96 wall particles one kept 0.34 of its fresh mass where its cell kept
/// 0.49, and sat at -22 MPa, 6.4 % below rho0 (docs/decisions.md "The valve shares the outflow
/// by mass"). It acts on the mean, not per particle, because the density of single particles
/// scatters about rho0 at the wall; a per-particle valve would let out the mass of every
/// particle above rho0 and never take it back, and so drain a cell that is on average below
/// -Pi (docs/decisions.md "A one-way valve"). The valve is also quasi-static: its rate is
/// scaled by 1 / (1 + KE_f / (1e-5 E_ref)), KE_f the fluid's kinetic energy and E_ref =
/// P_T0 A Z the relaxation's energy scale, so it acts on the equilibrium pressure and not on
/// the pressure peaks of the transient after a state change (a taut cell at P = 0.4 P_T(x)
/// lost 1.9 % of its water through them without the gate); at a converged state (KE_f < 1e-6
/// E_ref) the gate is above 0.9, and it changes no equilibrium.
#include <algorithm>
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
  double ambient;            ///< P_amb [Pa]
  double mean_pressure;      ///< mean absolute pressure, driving unless per particle [Pa]
  int fluid_count;
  bool per_particle;
  bool outflow_only;
  double gate;               ///< the valve's quasi-static gate in (0, 1]; 1 without the valve
  const double* mass;        ///< m per fluid particle
  double mean_density;       ///< the cell's mean density [kg/m^3] (valve only; 0 otherwise)
  double mass_total;         ///< the cell's fluid mass M [kg] (valve only; 0 otherwise)

  [[nodiscard]] static Osmosis make(const CellTermContext& c) {
    const FluidParticles& f = c.fluid;
    const std::size_t nf = f.size();
    const bool valve = c.state.outflow_only;
    const bool per_particle = c.parameters.osmosis_per_particle && !valve;
    // One pass for the mean pressure (unless per particle) and, for the valve, the fluid's
    // kinetic energy, mean density and mass (valve implies the mean).
    double mean = 0.0, ke = 0.0, density = 0.0, total_mass = 0.0;
    if (!per_particle) {
      for (std::size_t i = 0; i < nf; ++i) {
        mean += f.pressure[i];
        if (valve) {
          ke += 0.5 * f.mass[i] * f.velocity[i].squaredNorm();
          density += f.density[i];
          total_mass += f.mass[i];
        }
      }
      mean /= static_cast<double>(nf);
      density /= static_cast<double>(nf);
    }
    const double gate = valve ? 1.0 / (1.0 + ke / (1e-5 * c.parameters.turgor * c.area * c.height)) : 1.0;
    return {OsmoticMassTransfer(c.state.permeability * c.permeability_factor), f.density.data(), f.pressure.data(),
            cylinder_surface_area(c.perimeter, c.height, c.area), c.state.osmotic_potential,
            c.parameters.ambient_pressure, mean, static_cast<int>(nf), per_particle, valve, gate, f.mass.data(), density, total_mass};
  }
  [[nodiscard]] TURGOR_ALWAYS_INLINE double mass_rate(std::size_t i) const noexcept {
    const double p_i = (per_particle ? pressure[i] : mean_pressure) - ambient;
    if (outflow_only)  // the cell's A.18 outflow, shared by mass
      return gate * std::min(0.0, law.mass_rate(surface, mean_density, p_i, osmotic_potential, 1)) * mass[i] / mass_total;
    return law.mass_rate(surface, density[i], p_i, osmotic_potential, fluid_count);
  }
};

}  // namespace turgor
