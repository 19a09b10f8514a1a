#pragma once
/// \file
/// A cell model as a policy bundle: a kernel, an equation of state, a height law, lists of
/// terms by what they act on, an integrator and a neighbour search.
///
/// Dropping a term is deleting it from its list (e.g. `using vertex_terms = TermList<>;` for a
/// wall without bending); the loops of turgor/detail/ then compile it away. The `CellPolicies`
/// concept, checked on the `BasicCell` template head, checks every list: each term acts on its
/// list's kind and has a role the loop of that kind calls.
#include <concepts>
#include <cstddef>
#include <type_traits>

#include "turgor/fluid/concepts.hpp"
#include "turgor/fluid/height.hpp"
#include "turgor/fluid/tait.hpp"
#include "turgor/integrators/leapfrog.hpp"
#include "turgor/kernels/concepts.hpp"
#include "turgor/kernels/quartic.hpp"
#include "turgor/neighbors/concepts.hpp"
#include "turgor/neighbors/verlet_list.hpp"
#include "turgor/terms/ambient_load.hpp"
#include "turgor/terms/continuity.hpp"
#include "turgor/terms/density_diffusion.hpp"
#include "turgor/terms/fluid_wall_contact.hpp"
#include "turgor/terms/osmosis.hpp"
#include "turgor/terms/pressure_gradient.hpp"
#include "turgor/terms/sph_pair.hpp"
#include "turgor/terms/term_list.hpp"
#include "turgor/terms/viscosity.hpp"
#include "turgor/terms/wall_bending.hpp"
#include "turgor/terms/wall_bond.hpp"
#include "turgor/terms/wall_wall_contact.hpp"
#include "turgor/wall/bending.hpp"

namespace turgor {

/// The paper's cell (A.1-A.20): quartic kernel, Tait fluid (A.13), A.17 height, SPH pressure,
/// viscosity and continuity (A.10, A.11, A.15) with delta-SPH density diffusion, fluid-wall repulsion and attraction (A.5/A.6,
/// A.19, A.20), wall-wall repulsion, Neo-Hookean spring, contraction and dashpot (A.2, A.8,
/// A.4), bending (A.7), the ambient pressure's load on the wall (docs/model.md §3.4), osmosis
/// (A.18); kick-drift-kick leapfrog over a Verlet list.
struct DefaultCellPolicies {
  using kernel = QuarticKernel;
  using equation_of_state = TaitEquationOfState;
  using height_law = WallIncompressibleHeight;
  using fluid_pair_terms = TermList<PressureGradient, Viscosity, Continuity, DensityDiffusion>;
  using fluid_wall_terms = TermList<FluidWallRepulsion, FluidWallAttraction>;
  using wall_pair_terms = TermList<WallWallRepulsion>;
  using bond_terms = TermList<WallSpring, WallContraction, WallDashpot>;
  using vertex_terms = TermList<WallBending, AmbientLoad>;
  using particle_terms = TermList<Osmosis>;
  using integrator = Leapfrog;
  using neighbor_search = VerletList;  // docs/performance.md "Verlet list": before/after
};

namespace detail {
/// Each term of a fluid-pair list is a momentum or a continuity term; of a central-pair list,
/// a CentralPairTerm; of a bond list, an axial or a velocity term; of a vertex list, a term with
/// forces(x0, x1, x2); of a particle list, a term with mass_rate(i). A term whose member does
/// not match its role exactly would otherwise be silently left out by the loop.
template <class T>
concept FluidPairRole = MomentumPairTerm<T> || ContinuityPairTerm<T> || DensityExchangePairTerm<T>;
template <class T>
concept BondRole = AxialBondTerm<T> || VelocityBondTerm<T>;
template <class T>
concept VertexRole = requires(const T& t, const Vec2& x) {
  { t.forces(x, x, x) } -> std::same_as<VertexForces>;
};
template <class T>
concept ParticleRole = requires(const T& t, std::size_t i) {
  { t.mass_rate(i) } -> std::same_as<double>;
};
template <class List, template <class> class Role>
struct all_have_role;
template <class... Ts, template <class> class Role>
struct all_have_role<TermList<Ts...>, Role> : std::bool_constant<(Role<Ts>::value && ...)> {};
template <class T> struct IsFluidPairRole : std::bool_constant<FluidPairRole<T>> {};
template <class T> struct IsCentralRole : std::bool_constant<CentralPairTerm<T>> {};
template <class T> struct IsBondRole : std::bool_constant<BondRole<T>> {};
template <class T> struct IsVertexRole : std::bool_constant<VertexRole<T>> {};
template <class T> struct IsParticleRole : std::bool_constant<ParticleRole<T>> {};
}  // namespace detail

/// Every requirement BasicCell places on a policy bundle.
template <class P>
concept CellPolicies =
    SmoothingKernel<typename P::kernel> && EquationOfState<typename P::equation_of_state> &&
    std::constructible_from<typename P::equation_of_state, double, double> &&
    HeightLaw<typename P::height_law> && std::default_initializable<typename P::height_law> &&
    TermListOn<typename P::fluid_pair_terms, acts_on::FluidPair> &&
    TermListOn<typename P::fluid_wall_terms, acts_on::FluidWallPair> &&
    TermListOn<typename P::wall_pair_terms, acts_on::WallPair> &&
    TermListOn<typename P::bond_terms, acts_on::WallBond> &&
    TermListOn<typename P::vertex_terms, acts_on::WallVertex> &&
    TermListOn<typename P::particle_terms, acts_on::FluidParticle> &&
    detail::all_have_role<typename P::fluid_pair_terms, detail::IsFluidPairRole>::value &&
    detail::all_have_role<typename P::fluid_wall_terms, detail::IsCentralRole>::value &&
    detail::all_have_role<typename P::wall_pair_terms, detail::IsCentralRole>::value &&
    detail::all_have_role<typename P::bond_terms, detail::IsBondRole>::value &&
    detail::all_have_role<typename P::vertex_terms, detail::IsVertexRole>::value &&
    detail::all_have_role<typename P::particle_terms, detail::IsParticleRole>::value &&
    NeighborSearch<typename P::neighbor_search> && std::default_initializable<typename P::integrator>;

}  // namespace turgor
