#pragma once
/// \file
/// The water network of a tissue (docs/transport.md §1): cells are nodes holding water W_i [kg],
/// shared walls are edges with a hydraulic conductance, and cells on the tissue boundary have
/// an evaporating surface. The rates of the water of every cell are
///
///   dW_i/dt = sum_j G_ij (psi_j - psi_i) - S_i e(psi_i),
///
/// with G_ij [kg s^-1 Pa^-1] the conductance of the wall between cells i and j, psi_i the water
/// potential of cell i (a WaterPotentialLaw), S_i the evaporating surface of cell i and e(psi)
/// the surface law (turgor/transport/surface.hpp), S_i e(psi_i) [kg s^-1] the evaporation.
///
/// Conductance of a shared wall. Water crosses the two plasma membranes of the cells in series
/// (the wall between them and the pectin layer are taken as far more permeable); each
/// membrane carries a volume flux L_p dpsi per unit area, so the pair carries
/// G = rho_w (L_p / 2) l Z for a contact of length l and height Z. The hydraulic
/// conductivity L_p [m s^-1 Pa^-1] is the one of A.18.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "turgor/core/error.hpp"
#include "turgor/tissue/layout.hpp"

namespace turgor::transport {

/// A shared wall between cells `a` < `b`.
struct TransportEdge {
  int a = 0;
  int b = 0;
  double conductance = 0.0;  ///< G [kg s^-1 Pa^-1]
};

/// Membranes that close as their cell dries (optional; docs/transport.md §1): each membrane's
/// L_p is multiplied by f(X) = exp(-b (1/X - 1/X0)), X = X0 W/W0 the moisture (dry basis) of
/// the membrane's own cell, the form of the moisture dependence fitted to the effective
/// diffusivity of potato by Chemkhi et al. (2004; D = D0 exp(-b/X) exp(-c/T), b = 0.0725 kg/kg).
/// A wall joins two membranes in series, so its conductance is G 2 f_a f_b / (f_a + f_b), G the
/// edge's conductance at the fresh state. This is the food-science "hardened case": a dry outer
/// layer that passes less water. b = 0 (the default) leaves every conductance constant.
struct MembraneDrying {
  double moisture_scale = 0.0;      ///< b [kg water / kg solids]; 0: off
  double fresh_moisture = 0.0;      ///< X0 [kg water / kg solids]
  std::vector<double> fresh_water;  ///< W0_i per cell [kg]

  [[nodiscard]] bool active() const noexcept { return moisture_scale > 0.0; }
  /// f and df/dW of cell i holding water w [kg].
  [[nodiscard]] std::pair<double, double> factor(std::size_t i, double w) const {
    const double x = fresh_moisture * w / fresh_water[i];
    const double f = std::exp(-moisture_scale * (1.0 / x - 1.0 / fresh_moisture));
    if (f == 0.0) return {0.0, 0.0};  // shut; x^2 may underflow too
    return {f, f * moisture_scale / (x * x) * fresh_moisture / fresh_water[i]};
  }
};

/// The cells, the shared walls and the evaporating surfaces.
struct WaterNetwork {
  std::vector<TransportEdge> edges;
  /// S_i per cell, in the unit its surface law needs (turgor/transport/surface.hpp); 0 for a
  /// cell that does not evaporate.
  std::vector<double> surface;
  /// Moisture-dependent membranes (off by default).
  MembraneDrying membranes;

  [[nodiscard]] int cell_count() const noexcept { return static_cast<int>(surface.size()); }

  /// Throws ParameterError for an edge outside the cells, a self-edge, a negative or
  /// non-finite conductance or surface.
  void validate() const {
    const int n = cell_count();
    if (n < 1) throw ParameterError("water network cell count", n, "[1, inf)");
    for (std::size_t k = 0; k < edges.size(); ++k) {
      const TransportEdge& e = edges[k];
      if (e.a < 0 || e.a >= n)
        throw ParameterError("water network edge " + std::to_string(k) + " cell a", e.a,
                             "[0, " + std::to_string(n - 1) + "]");
      if (e.b <= e.a || e.b >= n)
        throw ParameterError("water network edge " + std::to_string(k) + " cell b", e.b,
                             "(a, " + std::to_string(n - 1) + "]");
      detail::require_non_negative("water network edge " + std::to_string(k) + " conductance [kg/(s Pa)]",
                                   e.conductance);
    }
    for (std::size_t i = 0; i < surface.size(); ++i)
      detail::require_non_negative("evaporating surface of cell " + std::to_string(i), surface[i]);
    detail::require_non_negative("membrane moisture scale b [kg/kg]", membranes.moisture_scale);
    if (membranes.active()) {
      detail::require_positive("membrane fresh moisture X0 [kg/kg]", membranes.fresh_moisture);
      if (membranes.fresh_water.size() != surface.size())
        throw ParameterError("membrane fresh water count", static_cast<double>(membranes.fresh_water.size()),
                             "the network's cell count " + std::to_string(n));
      for (std::size_t i = 0; i < membranes.fresh_water.size(); ++i)
        detail::require_positive("fresh water W0 of cell " + std::to_string(i) + " [kg]", membranes.fresh_water[i]);
    }
  }
};

/// G = rho_w (L_p / 2) l Z [kg s^-1 Pa^-1]: two membranes in series across a contact of
/// length l [m] and height Z [m] (see the file comment).
[[nodiscard]] inline double wall_conductance(double permeability, double contact_length, double height,
                                             double water_density = 1000.0) {
  detail::require_non_negative("membrane hydraulic conductivity L_p [m/(s Pa)]", permeability);
  detail::require_non_negative("contact length [m]", contact_length);
  detail::require_positive("cell height Z [m]", height);
  detail::require_positive("water density [kg/m^3]", water_density);
  return water_density * 0.5 * permeability * contact_length * height;
}

/// Which boundary edges of a tissue evaporate.
enum class EvaporatingFaces {
  all,  ///< every hexagon edge on the tissue boundary (a tissue in air on all sides)
  top,  ///< only the upper edges of the top row (a slab drying through one face)
};

/// The network of a hexagonal tissue with the geometry of its initial hexagons (the relaxed
/// fresh cells are stretched by about lambda0 = 1.1, so their contacts are about 10 % longer):
/// every shared hexagon edge is a wall of length `perimeter / 6`, and every boundary edge on the chosen
/// faces an evaporating surface of area `perimeter / 6 x height` times `surface_coefficient`
/// (for the vapour law, the mass-transfer coefficient h_m [m/s], so S_i is in m^3 s^-1).
[[nodiscard]] inline WaterNetwork hexagonal_network(const TissueLayout& layout, double perimeter, double height,
                                                    double permeability, double surface_coefficient,
                                                    EvaporatingFaces faces = EvaporatingFaces::all) {
  detail::require_positive("hexagon perimeter [m]", perimeter);
  detail::require_non_negative("surface coefficient", surface_coefficient);
  const int n = layout.cell_count();
  if (n < 1) throw ParameterError("tissue cell count", n, "[1, inf)");
  const double side = perimeter / 6.0;
  const double g = wall_conductance(permeability, side, height);
  WaterNetwork net;
  net.surface.assign(static_cast<std::size_t>(n), 0.0);
  int top_row = 0;
  for (const LatticePosition& p : layout.positions) top_row = std::max(top_row, p.row);
  for (int i = 0; i < n; ++i) {
    const auto& nb = layout.neighbours[static_cast<std::size_t>(i)];
    for (int j : nb)
      if (j > i) net.edges.push_back({i, j, g});
    const LatticePosition& p = layout.positions[static_cast<std::size_t>(i)];
    int exposed = 0;
    for (int k = 0; k < 6; ++k) {
      const LatticePosition q = lattice_neighbour(p, k);
      const bool present = std::binary_search(layout.positions.begin(), layout.positions.end(), q);
      if (present) continue;
      if (faces == EvaporatingFaces::top && !(q.row > top_row)) continue;
      ++exposed;
    }
    net.surface[static_cast<std::size_t>(i)] = surface_coefficient * exposed * side * height;
  }
  return net;
}

}  // namespace turgor::transport
