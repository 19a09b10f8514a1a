#pragma once
/// \file
/// Repulsion between non-bonded wall particles of one cell (the F^rw term of paper Eq. A.1,
/// the A.6 law with strength f0^rw): it stops a folding wall from passing through itself.
/// r0 = (D/D0) times the wall-wall contact length; bonded neighbours (k, k +- 1) are skipped
/// by the loop, since their bond already holds them apart.
#include "turgor/terms/context.hpp"
#include "turgor/terms/term_list.hpp"
#include "turgor/wall/lennard_jones.hpp"

namespace turgor {

struct WallWallRepulsion : LennardJonesRepulsion {
  using acts_on = acts_on::WallPair;
  [[nodiscard]] static WallWallRepulsion make(const CellTermContext& c) {
    return WallWallRepulsion{
        {c.numerics.contact_strength, c.length_scale * c.numerics.wall_wall_length}};
  }
};

}  // namespace turgor
