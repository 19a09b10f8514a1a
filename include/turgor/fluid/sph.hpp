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

// ---- The same factors from per-particle terms (the pair loops' form) ----------------------
// The pair loops compute P/rho^2 and 1/rho once per particle and 1/Z once per step, so that a
// pair costs no division: divisions dominated the pair loop's time (docs/performance.md). The
// results agree with pressure_factor and viscous_factor to a few ulps (tests/fluid/sph.cpp).

/// P / rho^2 [Pa m^6 kg^-2], particle i's share of A.10's factor.
[[nodiscard]] inline double pressure_term(double p, double rho) noexcept { return p / (rho * rho); }

/// A.10's factor from the two particles' pressure_term and 1/Z: -(q_i + q_j) / Z.
[[nodiscard]] inline double pressure_factor_from_terms(double q_i, double q_j, double inv_z) noexcept {
  return -(q_i + q_j) * inv_z;
}

/// A.11's factor from (mu_i + mu_j)/Z, 1/rho_i, 1/rho_j and F = (1/r) dW/dr
/// (KernelGradientFactor): (mu_i + mu_j)/Z (1/rho_i)(1/rho_j) F.
[[nodiscard]] inline double viscous_factor_from_inverses(double mu_sum_over_z, double inv_rho_i,
                                                         double inv_rho_j, double grad_factor) noexcept {
  return mu_sum_over_z * inv_rho_i * inv_rho_j * grad_factor;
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
