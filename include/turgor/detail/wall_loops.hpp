#pragma once
/// \file
/// The loop layer, part 2: the bonded terms of a closed wall chain (internal).
///
/// Bonds: for segment (k, j = k+1 mod n) with d = x_j - x_k, L = |d|, the force on k is
/// (sum of the axial terms' tensions / L) d plus the velocity terms' force on v_k - v_j, and
/// the opposite acts on j. Vertices: each vertex term's three forces at (k-1, k, k+1).
/// Tissue bonds use the same bond evaluation (bond_force).
#include <cstddef>
#include <span>
#include <type_traits>
#include <vector>

#include "turgor/config.hpp"
#include "turgor/core/types.hpp"
#include "turgor/terms/term_list.hpp"

namespace turgor::detail {

template <class T>
struct IsAxialBondTerm : std::bool_constant<AxialBondTerm<T>> {};
template <class T>
struct IsVelocityBondTerm : std::bool_constant<VelocityBondTerm<T>> {};

/// Adds the velocity terms' forces on the first particle of bond `k` to `f`, v = v_first -
/// v_second (in term order: bond_force and bond_velocity_force share it).
template <class BondTerms>
inline void add_velocity_bond_forces(const BondTerms& terms, std::size_t k, const Vec2& v, Vec2& f) {
  if constexpr (any_term<IsVelocityBondTerm, BondTerms>) {
    for_each_term(terms, [&](const auto& t) TURGOR_ALWAYS_INLINE {
      if constexpr (VelocityBondTerm<std::remove_cvref_t<decltype(t)>>) f += t.force(v, k);
    });
  }
}

/// Force on the first particle of bond `k` from its terms: d = x_second - x_first, L = |d|,
/// v = v_first - v_second.
template <class BondTerms>
[[nodiscard]] inline Vec2 bond_force(const BondTerms& terms, std::size_t k, const Vec2& d, double len,
                                     const Vec2& v) {
  Vec2 f = Vec2::Zero();
  if constexpr (any_term<IsAxialBondTerm, BondTerms>) {
    const double tension = sum_terms<IsAxialBondTerm>(terms, 0.0, [&](const auto& t) TURGOR_ALWAYS_INLINE { return t.tension(len, k); });
    f = (tension / len) * d;
  }
  add_velocity_bond_forces(terms, k, v, f);
  return f;
}

/// The velocity terms' share of bond_force (zero at rest): v = v_first - v_second.
template <class BondTerms>
[[nodiscard]] inline Vec2 bond_velocity_force(const BondTerms& terms, std::size_t k, const Vec2& v) {
  Vec2 f = Vec2::Zero();
  add_velocity_bond_forces(terms, k, v, f);
  return f;
}

/// Adds the bond terms' forces of every segment of the closed chain to `force`, and where
/// `velocity_force` is given, the velocity terms' share of them to it as well.
template <class BondTerms>
void wall_bond_pass(std::span<const Vec2> x, std::span<const Vec2> v, const BondTerms& terms,
                    std::vector<Vec2>& force, std::vector<Vec2>* velocity_force = nullptr) {
  if constexpr (std::tuple_size_v<BondTerms> > 0) {
    const std::size_t n = x.size();
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t j = (k + 1) % n;
      const Vec2 d = x[j] - x[k];
      const double len = d.norm();
      const Vec2 f = bond_force(terms, k, d, len, v[k] - v[j]);
      force[k] += f;
      force[j] -= f;
      if constexpr (any_term<IsVelocityBondTerm, BondTerms>) {
        if (velocity_force != nullptr) {
          const Vec2 fv = bond_velocity_force(terms, k, v[k] - v[j]);
          (*velocity_force)[k] += fv;
          (*velocity_force)[j] -= fv;
        }
      }
    }
  }
}

/// Adds the vertex terms' forces at every vertex of the closed chain to `force`.
template <class VertexTerms>
void wall_vertex_pass(std::span<const Vec2> x, const VertexTerms& terms, std::vector<Vec2>& force) {
  if constexpr (std::tuple_size_v<VertexTerms> > 0) {
    const std::size_t n = x.size();
    for_each_term(terms, [&](const auto& t) TURGOR_ALWAYS_INLINE {
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t p = (k + n - 1) % n, q = (k + 1) % n;
        const auto vf = t.forces(x[p], x[k], x[q]);
        force[p] += vf.previous;
        force[k] += vf.middle;
        force[q] += vf.next;
      }
    });
  }
}

}  // namespace turgor::detail
