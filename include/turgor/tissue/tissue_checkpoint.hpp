#pragma once
/// \file
/// BasicTissue's checkpoint fields: its parameters and layout, and its state with the pectin
/// bonds, which are compared with the ones its layout gives. Part of tissue/tissue.hpp.
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "turgor/tissue/tissue.hpp"

namespace turgor {

template <CellPolicies Policies, TissuePolicies TP>
template <class Archive>
void BasicTissue<Policies, TP>::visit_header(Archive& ar, TissueParameters& tp, TissueLayout& layout) {
  visit_fields(ar, tp);  // "tissue.<name>", in tissue_fields order
  ar("layout.pitch", layout.pitch);
  std::vector<int> rows, columns;
  for (const LatticePosition& q : layout.positions) {
    rows.push_back(q.row);
    columns.push_back(q.column);
  }
  ar("layout.rows", rows);
  ar("layout.columns", columns);
  std::vector<Vec2> centres = layout.centres;
  ar("layout.centres", centres);
  if constexpr (Archive::loading) {
    if (rows.size() != columns.size() || rows.empty()) ar.fail("layout rows and columns differ in length");
    if (!(layout.pitch > 0.0)) ar.fail("layout pitch is not positive");
    std::vector<LatticePosition> positions;
    for (std::size_t i = 0; i < rows.size(); ++i) positions.push_back({rows[i], columns[i]});
    try {
      layout = layout_from_positions(std::move(positions), layout.pitch);
    } catch (const Error& e) {
      ar.fail(std::string("invalid layout: ") + e.what());
    }
    if (centres.size() != layout.centres.size()) ar.fail("layout centres do not match its positions");
    layout.centres = std::move(centres);  // the saved ones: a layout may sit anywhere
  }
}
template <CellPolicies Policies, TissuePolicies TP>
template <class Archive>
void BasicTissue<Policies, TP>::visit_state(Archive& ar) {
  ar("tissue.fresh_area", fresh_area_);
  ar("tissue.scale", scale_);
  ar("tissue.boundary_x", boundary_x_);
  ar("tissue.steps", steps_);
  // The bonds are rebuilt from the layout by the constructor; the saved ones are compared
  // with them, so a file whose bonds differ (another pairing rule, a corrupted layout) is
  // refused instead of silently re-bonded.
  std::vector<int> ca, pa, cb, pb;
  std::vector<double> rest;
  for (const PectinBond& b : bonds_) {
    ca.push_back(b.cell_a);
    pa.push_back(b.particle_a);
    cb.push_back(b.cell_b);
    pb.push_back(b.particle_b);
    rest.push_back(b.rest_length);
  }
  const std::vector<int> ca0 = ca, pa0 = pa, cb0 = cb, pb0 = pb;
  const std::vector<double> rest0 = rest;
  ar("bonds.cell_a", ca);
  ar("bonds.particle_a", pa);
  ar("bonds.cell_b", cb);
  ar("bonds.particle_b", pb);
  ar("bonds.rest_length", rest);
  if constexpr (Archive::loading) {
    if (ca != ca0 || pa != pa0 || cb != cb0 || pb != pb0 || rest.size() != rest0.size())
      ar.fail("its " + std::to_string(ca.size()) + " pectin bonds join other particles than the " +
              std::to_string(ca0.size()) + " its layout gives");
    // The rest lengths are compared to a relative 1e-9, not bit for bit: a build with other
    // floating-point contraction (-march=native, another compiler) computes the layout's
    // lengths a few ulp apart, and its checkpoints must still load. The saved lengths are
    // then kept, so a resumed run continues as the one that wrote the file.
    for (std::size_t k = 0; k < rest.size(); ++k) {
      if (!(std::abs(rest[k] - rest0[k]) <= 1e-9 * std::abs(rest0[k]))) {
        std::ostringstream m;
        m.precision(17);
        m << "pectin bond " << k << "'s rest length " << rest[k] << " m differs from the " << rest0[k]
          << " m its layout gives";
        ar.fail(m.str());
      }
      bonds_[k].rest_length = rest[k];
    }
  }
}

}  // namespace turgor
