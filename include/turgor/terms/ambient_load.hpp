#pragma once
/// \file
/// The ambient pressure's load on the wall as a vertex term (docs/model.md §3.4):
///
///   F_k = -P_amb Z d(A - r0 P)/dx_k,
///   dA/dx_k = (1/2) J (x_{k+1} - x_{k-1}),   dP/dx_k = e_{k-1,k} - e_{k,k+1},
///
/// for a counter-clockwise wall, with J the rotation by -90 degrees ((x, y) -> (y, -x)), A the
/// enclosed area, P the perimeter, e the unit vectors along the segments, Z the current height
/// (A.17) and r0 the current fluid-wall contact length (A.5, times D/D0). It is the force of a
/// uniform outside pressure P_amb acting on the wall line offset inward by r0, the line where
/// the fluid's first layer sits and presses: the equation of state holds the fluid at
/// P_amb + P_T (fluid/tait.hpp), so the load cancels the ambient part of the fluid's push and
/// the wall feels only the gauge pressure. On the wall line itself (r0 = 0) the load would
/// exceed the fluid's ambient push by P_amb r0 / R: 1.4 % of the fresh apple's turgor load at
/// 96 wall particles, which made a slack cell at zero gauge pressure collapse and moved the
/// fresh area by 0.9 % (docs/decisions.md "Ambient pressure"). The force derives from the
/// energy P_amb Z (A - r0 P), so it is conservative. Without an ambient pressure (P_amb = 0)
/// the term adds nothing.
#include "turgor/core/types.hpp"
#include "turgor/terms/context.hpp"
#include "turgor/terms/term_list.hpp"
#include "turgor/wall/bending.hpp"

namespace turgor {

struct AmbientLoad {
  using acts_on = acts_on::WallVertex;
  double half_load;    ///< orientation P_amb Z / 2 [N/m]
  double offset_load;  ///< P_amb Z r0 [N]

  [[nodiscard]] static AmbientLoad make(const CellTermContext& c) {
    const double pz = c.parameters.ambient_pressure * c.height;
    return {0.5 * c.orientation * pz, pz * c.length_scale * c.numerics.fluid_wall_length};
  }
  [[nodiscard]] TURGOR_ALWAYS_INLINE VertexForces forces(const Vec2& previous, const Vec2& middle,
                                                         const Vec2& next) const noexcept {
    const Vec2 chord = next - previous;
    const Vec2 in = middle - previous, out = next - middle;
    const Vec2 perimeter_gradient = in / in.norm() - out / out.norm();
    return {Vec2::Zero(),
            Vec2(-half_load * chord.y(), half_load * chord.x()) + offset_load * perimeter_gradient,
            Vec2::Zero()};
  }
};

}  // namespace turgor
