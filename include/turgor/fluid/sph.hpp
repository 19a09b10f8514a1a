#pragma once
/// \file
/// SPH pair terms of the cell fluid with the 1/Z height factor (paper Eqs. A.10, A.11, A.15).
///
/// For fluid particles i, i' (here i, j) with masses m [kg], densities rho [kg m^-3],
/// pressures P [Pa], viscosities mu [Pa s], cell height Z [m] and kernel gradient
/// grad_i W_ij [m^-3]:
///
///   A.10  F_i^p = -m_i sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2) (1/Z) grad_i W_ij
///   A.11  F_i^v =  m_i sum_j m_j (mu_i + mu_j) v_ij / (rho_i rho_j) (1/Z) (1/r_ij) dW/dr
///   A.15  d(rho_i^*)/dt = sum_j m_j v_ij . grad_i W_ij,   rho^* = Z rho the 2-D density
///
/// The 1/Z factor turns the 3-D mass and density into their 2-D counterparts: the pressure
/// force is that of the in-plane stress P Z acting on the cell's height. A.15 is written with
/// m_j (the paper writes m_i; the two agree while masses are equal, and m_j is the standard,
/// mass-weighted form when osmosis makes them differ). These functions return per-pair
/// accelerations (force / m_i) so the pair loop can apply them symmetrically.
#include "turgor/core/types.hpp"

namespace turgor::sph {

/// Pressure factor of A.10, s = -(P_i/rho_i^2 + P_j/rho_j^2) / Z. The pair accelerations are
/// a_i += m_j s grad_i W_ij and a_j -= m_i s grad_i W_ij, which conserves momentum.
[[nodiscard]] inline double pressure_factor(double p_i, double rho_i, double p_j, double rho_j,
                                            double z) noexcept {
  return -(p_i / (rho_i * rho_i) + p_j / (rho_j * rho_j)) / z;
}

/// Viscous factor of A.11: (mu_i + mu_j) / (rho_i rho_j) (1/Z) (1/r) dW/dr; the pair
/// acceleration of i is m_j * factor * v_ij (and of j, -m_i * factor * v_ij).
[[nodiscard]] inline double viscous_factor(double mu_i, double mu_j, double rho_i, double rho_j,
                                           double z, double r, double dwdr) noexcept {
  return (mu_i + mu_j) / (rho_i * rho_j) / z * (dwdr / r);
}

/// Rate of the 2-D density of A.15 contributed to i by j: m_j v_ij . grad_i W_ij.
[[nodiscard]] inline double continuity_term(double m_j, const Vec2& v_ij,
                                            const Vec2& grad_i_w) noexcept {
  return m_j * v_ij.dot(grad_i_w);
}

/// Density rate of A.14: d rho/dt = (1/Z) d rho^*/dt - (rho/Z) dZ/dt + (rho/m) dm/dt.
[[nodiscard]] inline double density_rate(double rho, double m, double z, double rho_star_rate,
                                         double z_rate, double mass_rate) noexcept {
  return rho_star_rate / z - rho / z * z_rate + rho / m * mass_rate;
}

}  // namespace turgor::sph
