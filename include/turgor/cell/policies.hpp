#pragma once
/// \file
/// A cell model as a policy bundle: a kernel, an equation of state, a height law, lists of
/// terms by what they act on, an integrator and a neighbour search.
///
/// Dropping a term is deleting it from its list (e.g. `using vertex_terms = TermList<>;` for a
/// wall without bending); the loops of turgor/detail/ then compile it away. The `CellPolicies`
/// concept, checked on the `BasicCell` template head, states every requirement.
#include <concepts>

#include "turgor/fluid/concepts.hpp"
#include "turgor/fluid/height.hpp"
#include "turgor/fluid/tait.hpp"
#include "turgor/integrators/leapfrog.hpp"
#include "turgor/kernels/concepts.hpp"
#include "turgor/kernels/quartic.hpp"
#include "turgor/neighbors/concepts.hpp"
#include "turgor/neighbors/verlet_list.hpp"
#include "turgor/terms/continuity.hpp"
#include "turgor/terms/fluid_wall_contact.hpp"
#include "turgor/terms/osmosis.hpp"
#include "turgor/terms/pressure_gradient.hpp"
#include "turgor/terms/term_list.hpp"
#include "turgor/terms/viscosity.hpp"
#include "turgor/terms/wall_bending.hpp"
#include "turgor/terms/wall_bond.hpp"
#include "turgor/terms/wall_wall_contact.hpp"

namespace turgor {

/// The paper's cell (A.1-A.20): quartic kernel, Tait fluid (A.13), A.17 height, SPH pressure,
/// viscosity and continuity (A.10, A.11, A.15), fluid-wall repulsion and attraction (A.5/A.6,
/// A.19, A.20), wall-wall repulsion, Neo-Hookean spring, contraction and dashpot (A.2, A.8,
/// A.4), bending (A.7), osmosis (A.18); kick-drift-kick leapfrog over a Verlet list.
struct DefaultCellPolicies {
  using kernel = QuarticKernel;
  using equation_of_state = TaitEquationOfState;
  using height_law = WallIncompressibleHeight;
  using fluid_pair_terms = TermList<PressureGradient, Viscosity, Continuity>;
  using fluid_wall_terms = TermList<FluidWallRepulsion, FluidWallAttraction>;
  using wall_pair_terms = TermList<WallWallRepulsion>;
  using bond_terms = TermList<WallSpring, WallContraction, WallDashpot>;
  using vertex_terms = TermList<WallBending>;
  using particle_terms = TermList<Osmosis>;
  using integrator = Leapfrog;
  using neighbor_search = VerletList;  // docs/performance.md "Verlet list": before/after
};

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
    NeighborSearch<typename P::neighbor_search> && std::default_initializable<typename P::integrator>;

}  // namespace turgor
