#pragma once
/// \file
/// The stable time step of an explicit cell step, from every stiff term.
///
///   acoustic     C_cfl h / (c_max + |v|_max)          C_cfl = 0.25
///   viscous      0.125 h^2 rho0 / mu
///   wall spring  0.3 sqrt(m_w / (k_axial + k_wc + 8 k_b / L^2))   stiffest segment
///   dashpot      m_w / (4 gamma)    (the explicit limit of a chain with dashpots on both
///                                    sides of a particle is m_w/(2 gamma); the trial cell
///                                    needed the extra factor 1/2: trial-cell.md §4.2)
///   contact      0.3 sqrt(m / k_LJ)  k_LJ the LJ stiffness at 0.9 r0, m the lighter particle
///
/// All limits are reported so a user sees which term sets dt.
#include <algorithm>
#include <limits>
#include <string_view>

namespace turgor {

struct TimeStepLimits {
  static constexpr double cfl = 0.25;
  static constexpr double spring_factor = 0.3;
  static constexpr double viscous_factor = 0.125;

  double acoustic = std::numeric_limits<double>::infinity();     ///< [s]
  double viscous = std::numeric_limits<double>::infinity();      ///< [s]
  double wall_spring = std::numeric_limits<double>::infinity();  ///< [s]
  double dashpot = std::numeric_limits<double>::infinity();      ///< [s]
  double contact = std::numeric_limits<double>::infinity();      ///< [s]

  /// The smallest limit [s].
  [[nodiscard]] double stable() const noexcept {
    return std::min({acoustic, viscous, wall_spring, dashpot, contact});
  }
  /// Name of the term that sets the stable step.
  [[nodiscard]] std::string_view limiting() const noexcept {
    const double s = stable();
    if (s == dashpot) return "dashpot";
    if (s == wall_spring) return "wall_spring";
    if (s == acoustic) return "acoustic";
    if (s == contact) return "contact";
    return "viscous";
  }
};

}  // namespace turgor
