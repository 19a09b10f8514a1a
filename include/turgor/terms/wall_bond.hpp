#pragma once
/// \file
/// Terms of a wall segment (k, k+1), evaluated by the bond loop (turgor/detail/wall_loops.hpp):
/// the force on k is (sum of tensions / L) (x_{k+1} - x_k) plus the velocity terms' force,
/// and the opposite acts on k+1.
///
///   WallSpring       A.2 (with A.3): the Neo-Hookean tension G Z0 T0 f(L / L0);
///   WallContraction  A.8: k_wc [L - L0'(1 - (a/b)(1 - X/X0))], L0' the segment's relaxed fresh
///                    length; zero until the fresh state is recorded;
///   WallDashpot      A.4: -gamma v_kj on the full relative velocity.
#include <cstddef>

#include "turgor/terms/context.hpp"
#include "turgor/terms/term_list.hpp"
#include "turgor/wall/contraction.hpp"
#include "turgor/wall/dashpot.hpp"
#include "turgor/wall/neo_hookean.hpp"

namespace turgor {

struct WallSpring {
  using acts_on = acts_on::WallBond;
  NeoHookeanWall law;
  double segment_length;  ///< L0, the undeformed segment [m]

  [[nodiscard]] static WallSpring make(const CellTermContext& c) {
    const CellParameters& p = c.parameters;
    return {NeoHookeanWall(p.shear_modulus, p.height, p.wall_thickness, p.beta), c.numerics.segment_length};
  }
  [[nodiscard]] TURGOR_ALWAYS_INLINE double tension(double len, std::size_t /*k*/) const noexcept {
    return law.tension(len / segment_length);
  }
};

struct WallContraction {
  using acts_on = acts_on::WallBond;
  LinearContraction law;
  const double* fresh_length;  ///< L0' per segment; null before the fresh reference
  double x_over_x0;

  [[nodiscard]] static WallContraction make(const CellTermContext& c) {
    return {LinearContraction(c.numerics.contraction_stiffness, c.parameters.contraction_ratio),
            c.has_fresh_reference() ? c.fresh.segment_lengths.data() : nullptr, c.state.x_over_x0};
  }
  [[nodiscard]] TURGOR_ALWAYS_INLINE double tension(double len, std::size_t k) const noexcept {
    if (fresh_length == nullptr) return 0.0;
    return law.tension(len, fresh_length[k], x_over_x0);
  }
  /// k_wc once the fresh state is recorded (before it the term exerts nothing).
  [[nodiscard]] double axial_stiffness() const noexcept { return fresh_length == nullptr ? 0.0 : law.stiffness(); }
};

struct WallDashpot {
  using acts_on = acts_on::WallBond;
  LinearDashpot law;
  [[nodiscard]] static WallDashpot make(const CellTermContext& c) { return {LinearDashpot(c.damping)}; }
  [[nodiscard]] TURGOR_ALWAYS_INLINE Vec2 force(const Vec2& v_kj, std::size_t /*k*/) const noexcept { return law.force(v_kj); }
};

}  // namespace turgor
