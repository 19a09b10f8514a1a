#include "turgor/neighbors/concepts.hpp"

#include <doctest/doctest.h>

#include <span>
#include <vector>

#include "turgor/neighbors/brute_force.hpp"
#include "turgor/neighbors/cell_list.hpp"

// A named namespace (not an anonymous one) so that unused fixture members do not warn.
namespace neighbor_concept_fixtures {

using turgor::Vec2;

static_assert(turgor::NeighborSearch<turgor::CellList>);
static_assert(turgor::NeighborSearch<turgor::BruteForceNeighbors>);

// The minimal conforming type, so that each broken variant below differs in one respect.
struct Good {
  void build(std::span<const Vec2>, double) {}
  template <class F>
  void for_each_pair(std::span<const Vec2>, F&&) const {}
  template <class F>
  void for_each_neighbor(std::span<const Vec2>, const Vec2&, F&&) const {}
};
static_assert(turgor::NeighborSearch<Good>);

struct MissingNeighborQuery {
  void build(std::span<const Vec2>, double) {}
  template <class F>
  void for_each_pair(std::span<const Vec2>, F&&) const {}
};
static_assert(!turgor::NeighborSearch<MissingNeighborQuery>);

struct MissingBuild {
  template <class F>
  void for_each_pair(std::span<const Vec2>, F&&) const {}
  template <class F>
  void for_each_neighbor(std::span<const Vec2>, const Vec2&, F&&) const {}
};
static_assert(!turgor::NeighborSearch<MissingBuild>);

struct NonConstPairQuery {  // queries must work on a const (shared, already built) search
  void build(std::span<const Vec2>, double) {}
  template <class F>
  void for_each_pair(std::span<const Vec2>, F&&) {}
  template <class F>
  void for_each_neighbor(std::span<const Vec2>, const Vec2&, F&&) const {}
};
static_assert(!turgor::NeighborSearch<NonConstPairQuery>);

struct VectorBuild {  // build() must accept a span, not only a mutable std::vector
  void build(std::vector<Vec2>&, double) {}
  template <class F>
  void for_each_pair(std::span<const Vec2>, F&&) const {}
  template <class F>
  void for_each_neighbor(std::span<const Vec2>, const Vec2&, F&&) const {}
};
static_assert(!turgor::NeighborSearch<VectorBuild>);

struct WrongPairCallback {  // the pair callback must be a generic callable, not a fixed type
  using Callback = void (*)(int, int);
  void build(std::span<const Vec2>, double) {}
  void for_each_pair(std::span<const Vec2>, Callback) const {}
  template <class F>
  void for_each_neighbor(std::span<const Vec2>, const Vec2&, F&&) const {}
};
static_assert(!turgor::NeighborSearch<WrongPairCallback>);

struct NotDefaultConstructible {
  explicit NotDefaultConstructible(int) {}
  void build(std::span<const Vec2>, double) {}
  template <class F>
  void for_each_pair(std::span<const Vec2>, F&&) const {}
  template <class F>
  void for_each_neighbor(std::span<const Vec2>, const Vec2&, F&&) const {}
};
static_assert(!turgor::NeighborSearch<NotDefaultConstructible>);

static_assert(!turgor::NeighborSearch<int>);

// Generic code constrained on the concept.
template <turgor::NeighborSearch S>
int count_pairs(std::span<const Vec2> points, double cutoff) {
  S search;
  search.build(points, cutoff);
  int pairs = 0;
  search.for_each_pair(points, [&](int, int, const Vec2&, double) { ++pairs; });
  return pairs;
}

}  // namespace neighbor_concept_fixtures

TEST_CASE("NeighborSearch: generic code runs on both searches") {
  using neighbor_concept_fixtures::count_pairs;
  const std::vector<turgor::Vec2> points = {{0.0, 0.0}, {0.5, 0.0}, {0.0, 0.5}, {3.0, 3.0}};
  CHECK(count_pairs<turgor::CellList>(points, 0.6) == 2);
  CHECK(count_pairs<turgor::BruteForceNeighbors>(points, 0.6) == 2);
  CHECK(count_pairs<turgor::CellList>(points, 0.8) == 3);
  CHECK(count_pairs<turgor::BruteForceNeighbors>(points, 0.8) == 3);
}
