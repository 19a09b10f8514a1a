#pragma once
// One reported neighbour pair (i, j, x_ij, r2), comparable field by field, for the neighbour
// search tests: two searches agree when their records agree exactly.
#include <vector>

#include "turgor/core/types.hpp"

namespace turgor::test {

struct PairRecord {
  int i;
  int j;
  double dx;
  double dy;
  double r2;
  bool operator==(const PairRecord&) const = default;
};

[[nodiscard]] inline bool by_index(const PairRecord& a, const PairRecord& b) {
  return a.i != b.i ? a.i < b.i : a.j < b.j;
}

/// The pairs of a built search, in the order it visits them.
template <class Search>
[[nodiscard]] std::vector<PairRecord> pairs_in_order(const Search& s, const std::vector<Vec2>& p) {
  std::vector<PairRecord> out;
  s.for_each_pair(p, [&](int i, int j, const Vec2& x, double r2) { out.push_back({i, j, x.x(), x.y(), r2}); });
  return out;
}

}  // namespace turgor::test
