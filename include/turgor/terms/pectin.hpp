#pragma once
/// \file
/// The pectin layer between two cells (paper Eq. A.21) as tissue-bond terms, evaluated by the
/// bond evaluation of turgor/detail/wall_loops.hpp on each pair of initially adjacent wall
/// particles (a of one cell, b of its neighbour):
///
///   PectinSpring   A.21: F_a = -k_pectin (|x_ab| - g_ab) x_ab / |x_ab|, i.e. the tension
///                  k_pectin (L - g_ab). The rest length g_ab is the bond's initial gap times
///                  the mean length scale sqrt(A/A_fresh) of its two cells, as every LJ length
///                  inside a cell follows D/D0 (a dried tissue starts rescaled; fixed rest
///                  lengths compressed every bond to the rescale factor and blew it up);
///   PectinDashpot  not in the paper: -gamma_p v_ab, gamma_p = ratio 2 sqrt(k_pectin min(m_a,
///                  m_b)). It vanishes at rest, so it leaves every equilibrium unchanged, and
///                  damps the motion of whole cells against each other.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>

#include "turgor/core/types.hpp"
#include "turgor/terms/term_list.hpp"
#include "turgor/tissue/layout.hpp"

namespace turgor {

/// What tissue terms read when they are built for one rate evaluation.
struct TissueTermContext {
  std::span<const PectinBond> bonds;
  std::span<const double> scale;  ///< per cell: sqrt(A / A_fresh), 1 before the fresh state
  std::span<const double> wall_mass;  ///< per cell: mass of one wall particle [kg]
  double pectin_stiffness;        ///< k_pectin [N/m]
  double pectin_damping_ratio;    ///< of the critical damping
  double contact_strength;        ///< f0 of A.22 [N m]
  double pectin_thickness;        ///< g [m]
};

struct PectinSpring {
  using acts_on = acts_on::TissueBond;
  const PectinBond* bonds;
  const double* scale;
  double stiffness;

  [[nodiscard]] static PectinSpring make(const TissueTermContext& c) noexcept {
    return {c.bonds.data(), c.scale.data(), c.pectin_stiffness};
  }
  /// Rest length of bond k [m].
  [[nodiscard]] double rest_length(std::size_t k) const noexcept {
    const PectinBond& b = bonds[k];
    return b.rest_length * 0.5 * (scale[static_cast<std::size_t>(b.cell_a)] + scale[static_cast<std::size_t>(b.cell_b)]);
  }
  [[nodiscard]] TURGOR_ALWAYS_INLINE double tension(double len, std::size_t k) const noexcept {
    return stiffness * (len - rest_length(k));
  }
};

struct PectinDashpot {
  using acts_on = acts_on::TissueBond;
  const PectinBond* bonds;
  const double* wall_mass;
  double stiffness;
  double ratio;

  [[nodiscard]] static PectinDashpot make(const TissueTermContext& c) noexcept {
    return {c.bonds.data(), c.wall_mass.data(), c.pectin_stiffness, c.pectin_damping_ratio};
  }
  /// gamma_p between particles of masses m_a and m_b [N s/m].
  [[nodiscard]] static double damping(double ratio, double stiffness, double m_a, double m_b) noexcept {
    return ratio * 2.0 * std::sqrt(stiffness * std::min(m_a, m_b));
  }
  [[nodiscard]] TURGOR_ALWAYS_INLINE Vec2 force(const Vec2& v_ab, std::size_t k) const noexcept {
    const PectinBond& b = bonds[k];
    return -damping(ratio, stiffness, wall_mass[static_cast<std::size_t>(b.cell_a)],
                    wall_mass[static_cast<std::size_t>(b.cell_b)]) *
           v_ab;
  }
};

}  // namespace turgor
