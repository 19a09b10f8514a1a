// 5. Adding a custom term.
//
// A model is lists of terms (cell/policies.hpp). A term states what it acts on, how it is
// built for one rate evaluation, and the member its loop calls. This one is an extra linear
// spring on each wall segment toward the segment's fresh length: a wall that resists any
// change of its fresh perimeter. Adding it is adding it to the bond list; everything else
// (the loops, the integrator, relaxation) is unchanged.
#include <iostream>

#include <turgor/cell/cell.hpp>
#include <turgor/cell/drying.hpp>
#include <turgor/cell/relaxation.hpp>
#include <turgor/materials/apple.hpp>

struct FreshLengthSpring {
  using acts_on = turgor::acts_on::WallBond;  // one wall segment (k, k+1)
  const double* fresh_length;                 // per segment [m]; null before the fresh state
  double stiffness;                           // [N/m]

  static FreshLengthSpring make(const turgor::CellTermContext& c) {
    return {c.has_fresh_reference() ? c.fresh.segment_lengths.data() : nullptr,
            0.5 * c.numerics.wall_stiffness};
  }
  double tension(double len, std::size_t k) const noexcept {  // the AxialBondTerm role
    return fresh_length ? stiffness * (len - fresh_length[k]) : 0.0;
  }
  double axial_stiffness() const noexcept { return fresh_length ? stiffness : 0.0; }  // for the time step
};

struct StiffWallModel : turgor::DefaultCellPolicies {
  using bond_terms = turgor::TermList<turgor::WallSpring, turgor::WallContraction, turgor::WallDashpot,
                                      FreshLengthSpring>;
};
static_assert(turgor::CellPolicies<StiffWallModel>);

template <class CellT>
double dried_area_ratio() {
  CellT cell(turgor::materials::apple(48));
  (void)turgor::relax(cell);
  cell.set_fresh_reference();
  // The osmotic reading: its dried area is set by the wall alone (the fluid refills to P_T), so
  // a stiffer wall shows in it. Under the default water-content reading the contents' volume
  // sets a slack cell's area and the spring would change its shape instead.
  turgor::prepare_dried_state(cell, 0.6, turgor::OsmoticDrying{});
  (void)turgor::relax(cell);
  return cell.shape().area / cell.fresh().area;
}

int main() {
  const double plain = dried_area_ratio<turgor::Cell>();
  const double stiff = dried_area_ratio<turgor::BasicCell<StiffWallModel>>();
  std::cout << "A/A0 at X/X0 = 0.6: paper model " << plain << ", with the extra spring " << stiff << '\n';
  return stiff > plain ? 0 : 1;  // the spring resists the contraction, so the cell keeps more area
}
