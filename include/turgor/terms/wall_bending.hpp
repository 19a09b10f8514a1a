#pragma once
/// \file
/// Bending of the wall at each vertex (paper Eq. A.7) as a vertex term: the moment
/// k_b tan(dtheta/2) applied through the turning angle's gradient (wall/bending.hpp), with
/// theta_ref = 2 pi / n_w.
#include "turgor/core/types.hpp"
#include "turgor/terms/context.hpp"
#include "turgor/terms/term_list.hpp"
#include "turgor/wall/bending.hpp"

namespace turgor {

struct WallBending : TangentBending {
  using acts_on = acts_on::WallVertex;
  [[nodiscard]] static WallBending make(const CellTermContext& c) {
    return WallBending{TangentBending(c.numerics.bending_stiffness, 2.0 * pi / c.parameters.wall_particles)};
  }
};

}  // namespace turgor
