#pragma once
// Oracle of BasicCell::set_split_velocity_forces for a cell or a tissue: the accelerations with
// the split kept, against the same system evaluated without it, moving and at rest.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "turgor/core/types.hpp"
#include "turgor/protocol/guards.hpp"

namespace turgor::test {

struct SplitComparison {
  double at_rest_error = 0.0;   ///< max |a - a_v - a_rest| / max |a_rest|
  double total_error = 0.0;     ///< max |a - a_plain| / max |a_rest| (a_plain: evaluated without the split)
  double velocity_share = 0.0;  ///< max |a_v| / max |a_rest|
  bool sizes_match = true;      ///< every split array has one entry per particle
  bool plain_empty = true;      ///< without the split the arrays are empty
};

namespace detail {
template <class S>
std::vector<std::vector<Vec2>> accelerations(const S& s, bool velocity_part) {
  std::vector<std::vector<Vec2>> out;
  turgor::detail::for_each_guarded_cell(s, [&](std::size_t, const auto& c) {
    out.push_back(velocity_part ? c.fluid().velocity_acceleration : c.fluid().acceleration);
    out.push_back(velocity_part ? c.wall().velocity_acceleration : c.wall().acceleration);
  });
  return out;
}
}  // namespace detail

/// `system` is left as it is; the comparison is made on copies.
template <class S>
SplitComparison compare_split(const S& system) {
  S split = system;
  split.set_split_velocity_forces(true);
  split.compute_rates();
  S plain = system;
  plain.compute_rates();
  S rest = system;
  rest.stop_motion();
  rest.compute_rates();
  const auto a = detail::accelerations(split, false);
  const auto av = detail::accelerations(split, true);
  const auto ap = detail::accelerations(plain, false);
  const auto ap_v = detail::accelerations(plain, true);
  const auto ar = detail::accelerations(rest, false);
  SplitComparison r;
  double scale = 0.0;
  for (const auto& set : ar)
    for (const Vec2& x : set) scale = std::max(scale, x.norm());
  for (std::size_t s = 0; s < a.size(); ++s) {
    r.plain_empty = r.plain_empty && ap_v[s].empty();
    if (av[s].size() != a[s].size()) {
      r.sizes_match = false;
      continue;
    }
    for (std::size_t i = 0; i < a[s].size(); ++i) {
      r.at_rest_error = std::max(r.at_rest_error, (a[s][i] - av[s][i] - ar[s][i]).norm() / scale);
      r.total_error = std::max(r.total_error, (a[s][i] - ap[s][i]).norm() / scale);
      r.velocity_share = std::max(r.velocity_share, av[s][i].norm() / scale);
    }
  }
  return r;
}

}  // namespace turgor::test
