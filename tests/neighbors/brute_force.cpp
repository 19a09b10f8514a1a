#include "turgor/neighbors/brute_force.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "turgor/core/error.hpp"

namespace {

using turgor::BruteForceNeighbors;
using turgor::Vec2;

struct Pair {
  int i;
  int j;
  Vec2 x_ij;
  double r2;
};

std::vector<Pair> pairs_of(const BruteForceNeighbors& search, const std::vector<Vec2>& points) {
  std::vector<Pair> out;
  search.for_each_pair(points, [&](int i, int j, const Vec2& x_ij, double r2) {
    out.push_back({i, j, x_ij, r2});
  });
  return out;
}

}  // namespace

TEST_CASE("BruteForceNeighbors: hand-checked configuration") {
  // 0 --1.0-- 1 --2.0-- 2 on the x axis, 3 above 0 at 0.5, 4 far away.
  const std::vector<Vec2> points = {{0.0, 0.0}, {1.0, 0.0}, {3.0, 0.0}, {0.0, 0.5}, {50.0, 50.0}};
  BruteForceNeighbors search;
  search.build(points, 1.5);
  CHECK(search.cutoff() == 1.5);
  CHECK(search.size() == points.size());

  const std::vector<Pair> pairs = pairs_of(search, points);
  // Within 1.5: (0,1) at 1, (0,3) at 0.5, (1,3) at sqrt(1.25); (1,2) at 2 is out.
  REQUIRE(pairs.size() == 3);
  CHECK(std::tie(pairs[0].i, pairs[0].j) == std::tuple(0, 1));
  CHECK(std::tie(pairs[1].i, pairs[1].j) == std::tuple(0, 3));
  CHECK(std::tie(pairs[2].i, pairs[2].j) == std::tuple(1, 3));
  CHECK(pairs[0].x_ij.x() == -1.0);
  CHECK(pairs[0].x_ij.y() == 0.0);
  CHECK(pairs[0].r2 == 1.0);
  CHECK(pairs[1].x_ij.y() == -0.5);
  CHECK(pairs[1].r2 == 0.25);
  CHECK(pairs[2].x_ij.x() == 1.0);
  CHECK(pairs[2].x_ij.y() == -0.5);
  CHECK(pairs[2].r2 == 1.25);

  std::vector<int> found;
  search.for_each_neighbor(points, Vec2(0.9, 0.1), [&](int j, const Vec2& x_qj, double r2) {
    CHECK(r2 == turgor::test::approx((Vec2(0.9, 0.1) - points[j]).squaredNorm()));
    CHECK(x_qj.x() == 0.9 - points[j].x());
    found.push_back(j);
  });
  CHECK(found == std::vector<int>{0, 1, 3});
}

TEST_CASE("BruteForceNeighbors: the cutoff is strict") {
  const std::vector<Vec2> points = {{0.0, 0.0}, {1.0, 0.0}, {0.0, 2.0}};
  BruteForceNeighbors search;
  search.build(points, 1.0);  // |x_0 - x_1| = 1 exactly: not a neighbour
  CHECK(pairs_of(search, points).empty());
  int hits = 0;
  search.for_each_neighbor(points, Vec2(0.0, 1.0), [&](int, const Vec2&, double) { ++hits; });
  CHECK(hits == 0);  // both 0 and 2 are exactly 1 away
  search.build(points, std::nextafter(1.0, 2.0));
  CHECK(pairs_of(search, points).size() == 1);
}

TEST_CASE("BruteForceNeighbors: every pair once, i < j, for coincident points") {
  const std::vector<Vec2> points(40, Vec2(0.25, -3.0));
  BruteForceNeighbors search;
  search.build(points, 1e-9);
  const std::vector<Pair> pairs = pairs_of(search, points);
  CHECK(pairs.size() == 40 * 39 / 2);
  std::vector<std::vector<int>> seen(40, std::vector<int>(40, 0));
  for (const Pair& p : pairs) {
    CHECK(p.i < p.j);
    CHECK(p.r2 == 0.0);
    ++seen[p.i][p.j];
  }
  for (int i = 0; i < 40; ++i)
    for (int j = i + 1; j < 40; ++j) CHECK(seen[i][j] == 1);
}

TEST_CASE("BruteForceNeighbors: empty input, one point, rebuild with another size") {
  BruteForceNeighbors search;
  const std::vector<Vec2> none;
  search.build(none, 1.0);
  CHECK(pairs_of(search, none).empty());
  int hits = 0;
  search.for_each_neighbor(none, Vec2(0.0, 0.0), [&](int, const Vec2&, double) { ++hits; });
  CHECK(hits == 0);

  const std::vector<Vec2> one = {{2.0, 2.0}};
  search.build(one, 1.0);
  CHECK(pairs_of(search, one).empty());
  search.for_each_neighbor(one, Vec2(2.5, 2.0), [&](int j, const Vec2&, double r2) {
    CHECK(j == 0);
    CHECK(r2 == 0.25);
    ++hits;
  });
  CHECK(hits == 1);

  const std::vector<Vec2> three = {{0.0, 0.0}, {0.1, 0.0}, {0.2, 0.0}};
  search.build(three, 0.15);
  CHECK(search.size() == 3);
  CHECK(pairs_of(search, three).size() == 2);
}

TEST_CASE("BruteForceNeighbors: invalid cutoff and non-finite points throw") {
  BruteForceNeighbors search;
  const std::vector<Vec2> points = {{0.0, 0.0}, {1.0, 0.0}};
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity()}) {
    INFO("cutoff = " << bad);
    CHECK_THROWS_AS(search.build(points, bad), turgor::ParameterError);
    try {
      search.build(points, bad);
    } catch (const turgor::ParameterError& e) {
      CHECK(std::string(e.what()).find("cutoff") != std::string::npos);
      CHECK(e.parameter() == "cutoff");
    }
  }
  const std::vector<Vec2> broken = {{0.0, 0.0}, {std::numeric_limits<double>::quiet_NaN(), 0.0}};
  CHECK_THROWS_AS(search.build(broken, 1.0), turgor::InstabilityError);
}
