#pragma once
/// \file
/// Fluid-wall contact terms (paper Eqs. A.5, A.6, A.19, A.20): central LJ 8-4 forces between a
/// fluid particle and a wall or virtual (segment midpoint) particle, f x_ij on the fluid
/// particle and its reaction on the wall (a virtual particle's split half and half onto the
/// two ends of its segment).
///
///   FluidWallRepulsion  A.5/A.6 (on the wall) and A.19 (on the fluid): f0 = contact strength,
///                       r0 = (D/D0) times the fluid-wall contact length;
///   FluidWallAttraction A.20: the same law beyond r0, tapered to zero at rc (wall/
///                       lennard_jones.hpp), strength and cutoff from the drying state.
/// Both lengths follow the cell's length scale D/D0, as h does (A.12).
#include "turgor/terms/context.hpp"
#include "turgor/terms/term_list.hpp"
#include "turgor/wall/lennard_jones.hpp"

namespace turgor {

struct FluidWallRepulsion : LennardJonesRepulsion {
  using acts_on = acts_on::FluidWallPair;
  [[nodiscard]] static FluidWallRepulsion make(const CellTermContext& c) {
    return FluidWallRepulsion{
        {c.numerics.contact_strength, c.length_scale * c.numerics.fluid_wall_length}};
  }
};

struct FluidWallAttraction : LennardJonesAttraction {
  using acts_on = acts_on::FluidWallPair;
  [[nodiscard]] static FluidWallAttraction make(const CellTermContext& c) {
    const double r0 = c.length_scale * c.numerics.fluid_wall_length;
    return FluidWallAttraction{{c.state.attraction_strength_ratio * c.numerics.contact_strength,
                                r0, c.state.attraction_cutoff_ratio * r0}};
  }
};

}  // namespace turgor
