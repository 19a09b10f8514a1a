#pragma once
/// \file
/// Terms as value types: what a term acts on, lists of terms, and the roles a loop asks of them.
///
/// A term is one equation of the model (or a tight group), bound to the particles it acts on
/// and to where its parameters come from. Its type states
///   - `using acts_on = ...;` one of the kinds below, and
///   - `static T make(const Context&)`, which builds it for one rate evaluation from the
///     context of that evaluation (terms/context.hpp for a cell, TissueTermContext in
///     terms/pectin.hpp for a tissue),
/// plus the member the loop of its kind calls (the role concepts below). The loops in
/// turgor/detail/ are the only code that iterates over pairs, bonds and vertices; a model is
/// lists of terms (`TermList<...>`), and dropping a term is deleting it from its list.
#include <concepts>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

#include "turgor/config.hpp"
#include "turgor/core/types.hpp"

namespace turgor {

/// The particle sets a term can act on.
namespace acts_on {
struct FluidPair {};      ///< two fluid particles of one cell closer than the kernel support
struct FluidWallPair {};  ///< a fluid particle and a wall or virtual (segment midpoint) particle
struct WallPair {};       ///< two wall particles of one cell that are not bonded
struct WallBond {};       ///< the segment (k, k+1) of a cell's wall chain
struct WallVertex {};     ///< the vertex (k-1, k, k+1) of a cell's wall chain
struct FluidParticle {};  ///< one fluid particle (per-particle rates such as mass transfer)
struct TissueBond {};     ///< two wall particles of neighbouring cells joined by pectin
struct CellContact {};    ///< a wall particle and a wall segment of another cell
}  // namespace acts_on

/// A compile-time list of terms.
template <class... Ts>
struct TermList {
  static constexpr std::size_t size = sizeof...(Ts);
  using tuple = std::tuple<Ts...>;
};

template <class T, class Kind>
concept TermOn = std::same_as<typename T::acts_on, Kind>;

namespace detail {
template <class List, class Kind>
struct all_act_on;
template <class... Ts, class Kind>
struct all_act_on<TermList<Ts...>, Kind> : std::bool_constant<(TermOn<Ts, Kind> && ...)> {};

template <class List, class T>
struct list_contains;
template <class... Ts, class T>
struct list_contains<TermList<Ts...>, T> : std::bool_constant<(std::same_as<Ts, T> || ...)> {};

template <class List>
struct is_term_list : std::false_type {};
template <class... Ts>
struct is_term_list<TermList<Ts...>> : std::true_type {};
}  // namespace detail

/// A TermList whose every term acts on `Kind`.
template <class List, class Kind>
concept TermListOn = detail::is_term_list<List>::value && detail::all_act_on<List, Kind>::value;

/// Whether `List` holds the term `T` (e.g. to skip a stable-step limit of a dropped term).
template <class List, class T>
inline constexpr bool has_term = detail::list_contains<List, T>::value;

namespace detail {
template <class... Ts, class Context>
[[nodiscard]] std::tuple<Ts...> make_terms_of(TermList<Ts...>*, const Context& ctx) {
  return std::tuple<Ts...>{Ts::make(ctx)...};
}
}  // namespace detail

/// Builds every term of `List` for one evaluation: a tuple of `Ts::make(ctx)...`.
template <class List, class Context>
[[nodiscard]] typename List::tuple make_terms(const Context& ctx) {
  return detail::make_terms_of(static_cast<List*>(nullptr), ctx);
}

/// Sums `eval(term)` over the terms of a tuple for which `Selected<term type>` holds, left to
/// right, starting from the first selected term's value (not from zero): a list of one term
/// then costs and rounds exactly like the term written alone. `zero` is returned when no term
/// is selected.
template <template <class> class Selected, class R, class Tuple, class Eval>
[[nodiscard]] TURGOR_ALWAYS_INLINE inline R sum_terms(const Tuple& terms, const R& zero, Eval&& eval) {
  R s = zero;
  bool started = false;  // constant after inlining: the branches fold away
  std::apply(
      [&](const auto&... t) TURGOR_ALWAYS_INLINE {
        [[maybe_unused]] const auto add = [&](const auto& term) TURGOR_ALWAYS_INLINE {
          if constexpr (Selected<std::remove_cvref_t<decltype(term)>>::value) {
            if (started) {
              s += eval(term);
            } else {
              s = eval(term);
              started = true;
            }
          }
        };
        (add(t), ...);
      },
      terms);
  return s;
}

/// Selects every term (for sum_terms).
template <class>
struct AnyTerm : std::true_type {};

/// Whether any term of a tuple satisfies `Selected`.
template <template <class> class Selected, class Tuple>
inline constexpr bool any_term = []<class... Ts>(std::tuple<Ts...>*) {
  return (Selected<Ts>::value || ...);
}(static_cast<Tuple*>(nullptr));

/// Calls `f(term)` for every term of a tuple, in order.
template <class Tuple, class F>
TURGOR_ALWAYS_INLINE inline void for_each_term(const Tuple& terms, F&& f) {
  std::apply([&](const auto&... t) TURGOR_ALWAYS_INLINE { (f(t), ...); }, terms);
}

// ---- Roles: what the loop of each kind calls ----------------------------------------------

/// A central pair law: the force on particle i is factor(r^2) x_ij (x_ij = x_i - x_j), zero
/// beyond range(). Fluid-wall and wall-wall pair terms have this role.
template <class T>
concept CentralPairTerm = requires(const T& t, double r2) {
  { t.factor(r2) } -> std::same_as<double>;
  { t.range() } -> std::same_as<double>;
};

/// An axial bond law: tension [N] (positive pulls the two particles together) of a bond of
/// current length `len` [m], bond index `k`.
template <class T>
concept AxialBondTerm = requires(const T& t, double len, std::size_t k) {
  { t.tension(len, k) } -> std::same_as<double>;
};

/// A bond term that states its axial stiffness [N/m] for the stable time step (the wall-spring
/// limit of cell/time_step.hpp). A custom stiff bond term without it makes the step too long.
template <class T>
concept AxialStiffness = requires(const T& t) {
  { t.axial_stiffness() } -> std::same_as<double>;
};

/// A bond term acting on the relative velocity v_kj = v_k - v_j of bond `k`: force [N] on k.
template <class T>
concept VelocityBondTerm = requires(const T& t, const Vec2& v, std::size_t k) {
  { t.force(v, k) } -> std::same_as<Vec2>;
};

}  // namespace turgor
