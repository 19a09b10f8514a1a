#include "turgor/neighbors/verlet_list.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "../support/pair_record.hpp"
#include "turgor/core/error.hpp"
#include "turgor/neighbors/brute_force.hpp"
#include "turgor/turgor.hpp"

namespace {

using turgor::BruteForceNeighbors;
using turgor::Vec2;
using turgor::VerletList;
using turgor::test::PairRecord;
using turgor::test::pairs_in_order;

std::vector<PairRecord> brute_pairs(const std::vector<Vec2>& p, double cutoff) {
  BruteForceNeighbors b;
  b.build(p, cutoff);
  return pairs_in_order(b, p);
}

std::vector<Vec2> jittered_lattice(int side, double spacing, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.3 * spacing, 0.3 * spacing);
  std::vector<Vec2> p;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) p.emplace_back(x * spacing + u(rng), y * spacing + u(rng));
  return p;
}

// Moves every point by a random vector of length < max_len (uniform direction).
void displace(std::vector<Vec2>& p, double max_len, std::mt19937& rng) {
  std::uniform_real_distribution<double> len(0.0, max_len);
  std::uniform_real_distribution<double> ang(0.0, 2.0 * 3.14159265358979323846);
  for (auto& x : p) {
    const double l = len(rng), a = ang(rng);
    x += Vec2(l * std::cos(a), l * std::sin(a));
  }
}

}  // namespace

TEST_CASE("VerletList: pairs in ascending (i, j) with the brute-force values, and a fresh list") {
  std::mt19937 rng(7);
  const auto p = jittered_lattice(30, 1.0, rng);
  const double cutoff = 2.6;
  VerletList v;
  v.build(p, cutoff);
  CHECK(v.rebuilds() == 1);
  CHECK(v.list_radius() == doctest::Approx(cutoff * (1.0 + VerletList::default_skin_fraction)));
  CHECK(pairs_in_order(v, p) == brute_pairs(p, cutoff));
  CHECK(v.candidate_pairs() > brute_pairs(p, cutoff).size());  // the skin holds more
}

TEST_CASE("VerletList: reused while points move less than half the skin, complete throughout") {
  std::mt19937 rng(11);
  auto p = jittered_lattice(25, 1.0, rng);
  const double cutoff = 2.6;
  const double skin = 0.2;
  VerletList v(skin);
  v.build(p, cutoff);
  // Each round moves every point by < 0.049 of the cutoff from the START, so the largest
  // displacement stays below (r_list - cutoff) / 2 = 0.1 cutoff only up to two rounds.
  for (int round = 0; round < 2; ++round) {
    displace(p, 0.049 * cutoff, rng);
    v.build(p, cutoff);
    CHECK(v.rebuilds() == 1);
    CHECK(pairs_in_order(v, p) == brute_pairs(p, cutoff));
  }
  // Many more rounds: rebuilds happen, and the pairs always match.
  for (int round = 0; round < 40; ++round) {
    displace(p, 0.049 * cutoff, rng);
    v.build(p, cutoff);
    REQUIRE(pairs_in_order(v, p) == brute_pairs(p, cutoff));
  }
  CHECK(v.rebuilds() > 1);
  CHECK(v.rebuilds() < v.builds());
  CHECK(v.builds() == 43);
}

TEST_CASE("VerletList: displacements right up to the bound never lose a pair") {
  // Adversarial: points pushed by almost exactly half the slack, in random directions, many
  // trials: the validity rule is a bound, so no pair within the cutoff may ever be missing.
  std::mt19937 rng(5);
  for (int trial = 0; trial < 30; ++trial) {
    auto p = jittered_lattice(12, 1.0, rng);
    const double cutoff = 1.7;
    VerletList v(0.1);
    v.build(p, cutoff);
    const double half_slack = 0.5 * (v.list_radius() - cutoff);
    std::uniform_real_distribution<double> ang(0.0, 6.283185307179586);
    for (auto& x : p) {
      const double a = ang(rng);
      x += 0.999999 * half_slack * Vec2(std::cos(a), std::sin(a));
    }
    v.build(p, cutoff);
    REQUIRE(v.rebuilds() == 1);
    REQUIRE(pairs_in_order(v, p) == brute_pairs(p, cutoff));
  }
}

TEST_CASE("VerletList: a cutoff that grows into the skin is served, past it rebuilds") {
  std::mt19937 rng(3);
  const auto p = jittered_lattice(20, 1.0, rng);
  VerletList v(0.1);
  v.build(p, 2.0);
  v.build(p, 2.0 * 1.0999);  // inside r_list = 2.2, nothing moved
  CHECK(v.rebuilds() == 1);
  CHECK(pairs_in_order(v, p) == brute_pairs(p, 2.0 * 1.0999));
  v.build(p, 2.3);  // beyond r_list
  CHECK(v.rebuilds() == 2);
  CHECK(v.list_radius() == doctest::Approx(2.3 * 1.1));
  CHECK(pairs_in_order(v, p) == brute_pairs(p, 2.3));
  v.build(p, 1.0);  // a shrinking cutoff is always served
  CHECK(v.rebuilds() == 2);
  CHECK(pairs_in_order(v, p) == brute_pairs(p, 1.0));
}

TEST_CASE("VerletList: for_each_neighbor after moves matches brute force") {
  std::mt19937 rng(13);
  auto p = jittered_lattice(20, 1.0, rng);
  VerletList v(0.3);
  v.build(p, 2.0);
  displace(p, 0.25, rng);
  v.build(p, 2.0);
  REQUIRE(v.rebuilds() == 1);
  BruteForceNeighbors b;
  b.build(p, 2.0);
  for (const Vec2& q : {Vec2(0.0, 0.0), Vec2(9.5, 9.5), Vec2(-1.5, 4.0), Vec2(19.9, 20.8), Vec2(50, 50)}) {
    std::vector<std::pair<int, double>> a, c;
    v.for_each_neighbor(p, q, [&](int j, const Vec2&, double r2) { a.emplace_back(j, r2); });
    b.for_each_neighbor(p, q, [&](int j, const Vec2&, double r2) { c.emplace_back(j, r2); });
    std::sort(a.begin(), a.end());
    CHECK(a == c);
  }
}

TEST_CASE("VerletList: a point count change rebuilds; empty input is valid") {
  std::mt19937 rng(17);
  auto p = jittered_lattice(10, 1.0, rng);
  VerletList v;
  v.build(p, 1.5);
  p.pop_back();
  v.build(p, 1.5);
  CHECK(v.rebuilds() == 2);
  CHECK(pairs_in_order(v, p) == brute_pairs(p, 1.5));
  std::vector<Vec2> none;
  v.build(none, 1.5);
  CHECK(pairs_in_order(v, none).empty());
}

TEST_CASE("VerletList: bad input names the parameter and leaves the list intact") {
  CHECK_THROWS_AS(VerletList(-0.1), turgor::ParameterError);
  CHECK_THROWS_AS(VerletList(2.5), turgor::ParameterError);
  CHECK_THROWS_AS(VerletList(std::numeric_limits<double>::quiet_NaN()), turgor::ParameterError);
  try {
    VerletList bad(-1.0);
    FAIL("no throw");
  } catch (const turgor::ParameterError& e) {
    CHECK(std::string(e.what()).find("skin_fraction") != std::string::npos);
  }
  std::mt19937 rng(19);
  auto p = jittered_lattice(8, 1.0, rng);
  VerletList v;
  v.build(p, 1.5);
  const auto before = pairs_in_order(v, p);
  CHECK_THROWS_AS(v.build(p, 0.0), turgor::ParameterError);
  CHECK_THROWS_AS(v.build(p, std::numeric_limits<double>::infinity()), turgor::ParameterError);
  auto broken = p;
  broken[5].x() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(v.build(broken, 1.5), turgor::InstabilityError);
  CHECK(pairs_in_order(v, p) == before);
}

namespace {
template <class N>
struct PoliciesWith : turgor::DefaultCellPolicies {
  using neighbor_search = N;
};
struct WideSkin : VerletList {
  WideSkin() : VerletList(0.6) {}
};
struct NoSkin : VerletList {
  NoSkin() : VerletList(0.0) {}
};

template <class N>
std::vector<Vec2> dried_cell_positions(int steps) {
  turgor::BasicCell<PoliciesWith<N>> cell(turgor::materials::apple(24));
  const double dt = cell.time_step_limits().stable();
  for (int i = 0; i < 200; ++i) cell.step(dt);
  cell.set_fresh_reference();
  turgor::prepare_dried_state(cell, 0.6, turgor::OsmoticDrying{});
  const double dried = cell.time_step_limits().stable();
  for (int i = 0; i < steps; ++i) cell.step(dried);
  std::vector<Vec2> out(cell.fluid().position);
  out.insert(out.end(), cell.wall().position.begin(), cell.wall().position.end());
  return out;
}
}  // namespace

TEST_CASE("VerletList in a cell: bitwise the brute-force run, for any skin") {
  // The list visits pairs in the brute-force order, so a shrinking, deforming cell follows the
  // O(N^2) oracle bit for bit, whatever the skin and however often it rebuilt.
  const int steps = 600;
  const auto oracle = dried_cell_positions<BruteForceNeighbors>(steps);
  CHECK(dried_cell_positions<VerletList>(steps) == oracle);
  CHECK(dried_cell_positions<WideSkin>(steps) == oracle);
  CHECK(dried_cell_positions<NoSkin>(steps) == oracle);
}

TEST_CASE("GatherVerletList: each query's row is the brute-force neighbour list, ascending, without itself") {
  std::mt19937 rng(23);
  auto p = jittered_lattice(18, 1.0, rng);
  const std::size_t queries = 200;  // the rest are neighbours only (like a fixed wall)
  const double cutoff = 2.2;
  turgor::GatherVerletList g(0.15);
  BruteForceNeighbors b;
  for (int round = 0; round < 12; ++round) {
    g.build(p, queries, cutoff);
    b.build(p, cutoff);
    for (std::size_t i = 0; i < queries; ++i) {
      std::vector<std::pair<int, double>> got, want;
      g.for_each_neighbor_of(p, i, [&](int j, const Vec2& x, double r2) {
        CHECK(x == p[i] - p[static_cast<std::size_t>(j)]);
        got.emplace_back(j, r2);
      });
      b.for_each_neighbor(p, p[i], [&](int j, const Vec2&, double r2) {
        if (j != static_cast<int>(i)) want.emplace_back(j, r2);
      });
      REQUIRE(got == want);  // brute force visits in ascending j
    }
    displace(p, 0.06 * cutoff, rng);
  }
  CHECK(g.rebuilds() > 1);
  CHECK(g.rebuilds() < g.builds());
  CHECK_THROWS_AS(g.build(p, p.size() + 1, cutoff), turgor::ParameterError);
  CHECK_THROWS_AS(turgor::GatherVerletList(-1.0), turgor::ParameterError);
}
