#pragma once
/// \file
/// The model types declared, with their default policy bundles defined: the cell's
/// (cell/policies.hpp, included) and the tissue's (`DefaultTissuePolicies`, checked by the
/// `TissuePolicies` concept). Include this where a type is only named, to avoid the loops.
#include "turgor/cell/policies.hpp"
#include "turgor/terms/cell_contact.hpp"
#include "turgor/terms/pectin.hpp"

namespace turgor {

struct CellParameters;
struct TissueParameters;
struct CellState;

template <CellPolicies Policies = DefaultCellPolicies>
class BasicCell;

/// The paper's tissue terms: pectin springs (A.21) with their dashpots, and cell contact (A.22).
struct DefaultTissuePolicies {
  using bond_terms = TermList<PectinSpring, PectinDashpot>;
  using contact_terms = TermList<CellContactRepulsion>;
};

/// Every requirement BasicTissue places on its tissue-term bundle.
template <class P>
concept TissuePolicies = TermListOn<typename P::bond_terms, acts_on::TissueBond> &&
                         TermListOn<typename P::contact_terms, acts_on::CellContact>;

template <CellPolicies Policies = DefaultCellPolicies, TissuePolicies TP = DefaultTissuePolicies>
class BasicTissue;

/// The paper's cell and tissue.
using Cell = BasicCell<DefaultCellPolicies>;
using Tissue = BasicTissue<DefaultCellPolicies, DefaultTissuePolicies>;

}  // namespace turgor
