#include "turgor/neighbors/cell_list.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <new>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "turgor/core/error.hpp"
#include "turgor/neighbors/brute_force.hpp"
#include "../support/pair_record.hpp"

// Count every heap allocation in this test executable, to check that a warm rebuild and the
// queries allocate nothing. (Array forms and the sized delete forward to these by default.)
namespace {
std::atomic<std::size_t> g_allocations{0};
}
[[gnu::noinline]] void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

using turgor::BruteForceNeighbors;
using turgor::CellList;
using turgor::Vec2;

using turgor::test::by_index;
using turgor::test::PairRecord;

struct NeighborRecord {
  int j;
  double dx;
  double dy;
  double r2;
  bool operator==(const NeighborRecord&) const = default;
};

template <class Search>
std::vector<PairRecord> sorted_pairs(const Search& search, const std::vector<Vec2>& points) {
  std::vector<PairRecord> out;
  search.for_each_pair(points, [&](int i, int j, const Vec2& x_ij, double r2) {
    out.push_back({i, j, x_ij.x(), x_ij.y(), r2});
  });
  std::sort(out.begin(), out.end(), by_index);
  return out;
}

template <class Search>
std::vector<NeighborRecord> sorted_neighbors(const Search& search,
                                             const std::vector<Vec2>& points, const Vec2& q) {
  std::vector<NeighborRecord> out;
  search.for_each_neighbor(points, q, [&](int j, const Vec2& x_qj, double r2) {
    out.push_back({j, x_qj.x(), x_qj.y(), r2});
  });
  std::sort(out.begin(), out.end(),
            [](const NeighborRecord& a, const NeighborRecord& b) { return a.j < b.j; });
  return out;
}

std::string describe(const PairRecord& p) {
  std::ostringstream s;
  s.precision(17);
  s << "(i=" << p.i << ", j=" << p.j << ", x_ij=(" << p.dx << ", " << p.dy << "), r2=" << p.r2
    << ")";
  return s.str();
}

// Builds a CellList and the brute-force oracle on the same points and requires identical pair
// sets, bit for bit, plus identical neighbour sets for a few query points. Returns the number of
// pairs.
std::size_t check_against_brute_force(const std::vector<Vec2>& points, double cutoff,
                                      const std::vector<Vec2>& queries = {}) {
  CellList cells;
  cells.build(points, cutoff);
  BruteForceNeighbors brute;
  brute.build(points, cutoff);

  // The grid invariants: never more than 4 cells per point, never narrower than the cutoff.
  CHECK(cells.cell_count() <= std::max<std::size_t>(4 * points.size(), 1));
  CHECK(cells.cell_size() >= cutoff);

  const std::vector<PairRecord> got = sorted_pairs(cells, points);
  const std::vector<PairRecord> want = sorted_pairs(brute, points);
  bool ordered = true;
  bool unique = true;
  for (std::size_t k = 0; k < got.size(); ++k) {
    ordered = ordered && got[k].i < got[k].j;
    unique = unique && (k == 0 || got[k].i != got[k - 1].i || got[k].j != got[k - 1].j);
  }
  CHECK(ordered);
  CHECK(unique);
  REQUIRE(got.size() == want.size());
  const auto mismatch = std::mismatch(got.begin(), got.end(), want.begin());
  if (mismatch.first != got.end()) {
    FAIL_CHECK("first mismatch: cell list " << describe(*mismatch.first) << " vs brute force "
                                            << describe(*mismatch.second));
  }

  for (const Vec2& q : queries) {
    const std::vector<NeighborRecord> got_n = sorted_neighbors(cells, points, q);
    const std::vector<NeighborRecord> want_n = sorted_neighbors(brute, points, q);
    INFO("query (" << q.x() << ", " << q.y() << ")");
    CHECK(got_n.size() == want_n.size());
    CHECK(got_n == want_n);
  }
  return got.size();
}

enum class Cloud { uniform, clustered, ring };
const char* cloud_name(Cloud c) {
  switch (c) {
    case Cloud::uniform: return "uniform square";
    case Cloud::clustered: return "clustered";
    case Cloud::ring: return "ring";
  }
  return "?";
}

// Points in a box of side `box` with lower-left corner at (-0.3 box, 0.2 box).
std::vector<Vec2> make_cloud(Cloud kind, int n, double box, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Vec2> points;
  points.reserve(static_cast<std::size_t>(n));
  const Vec2 corner(-0.3 * box, 0.2 * box);
  switch (kind) {
    case Cloud::uniform:
      for (int k = 0; k < n; ++k) points.emplace_back(corner + box * Vec2(unit(rng), unit(rng)));
      break;
    case Cloud::clustered: {
      // A few tight Gaussian blobs plus a sprinkle of background points.
      std::vector<Vec2> centres;
      for (int c = 0; c < 5; ++c) centres.emplace_back(corner + box * Vec2(unit(rng), unit(rng)));
      for (int k = 0; k < n; ++k) {
        if (k % 10 == 0) {
          points.emplace_back(corner + box * Vec2(unit(rng), unit(rng)));
        } else {
          const Vec2& c = centres[static_cast<std::size_t>(k) % centres.size()];
          points.emplace_back(c + 0.03 * box * Vec2(gauss(rng), gauss(rng)));
        }
      }
      break;
    }
    case Cloud::ring: {
      // A closed cell wall: points round a circle with a little radial jitter, shuffled.
      const Vec2 centre = corner + 0.5 * box * Vec2(1.0, 1.0);
      for (int k = 0; k < n; ++k) {
        const double angle = 2.0 * turgor::pi * (k + 0.2 * unit(rng)) / n;
        const double radius = 0.5 * box * (1.0 + 0.002 * gauss(rng));
        points.emplace_back(centre + radius * Vec2(std::cos(angle), std::sin(angle)));
      }
      std::shuffle(points.begin(), points.end(), rng);
      break;
    }
  }
  return points;
}

}  // namespace

TEST_CASE("CellList matches brute force on random clouds") {
  const double box = 2.5;
  std::size_t total_pairs = 0;
  for (const std::uint64_t seed : {0x1001ULL, 0x2002ULL, 0x3003ULL}) {
    MESSAGE("random clouds: seed = " << seed);
    std::mt19937_64 rng(seed);
    for (const Cloud kind : {Cloud::uniform, Cloud::clustered, Cloud::ring}) {
      for (const int n : {0, 1, 2, 3, 17, 200, 1000, 5000}) {
        for (const double fraction : {0.001, 0.02, 0.1, 0.5, 1.7}) {
          // Keep the all-pairs oracle and the pair vectors small (at most ~1e5 pairs).
          if (n > 1000 && fraction > 0.02) continue;
          if (n > 200 && fraction > 0.1) continue;
          const std::vector<Vec2> points = make_cloud(kind, n, box, rng);
          const double cutoff = fraction * box;
          std::vector<Vec2> queries = {Vec2(0.0, 1.0), Vec2(-5.0, -5.0), Vec2(1e6, 0.0)};
          if (n > 0) {
            queries.push_back(points.front());
            queries.push_back(points.back() + Vec2(0.3 * cutoff, -0.2 * cutoff));
          }
          CAPTURE(seed);
          INFO(cloud_name(kind) << ", n = " << n << ", cutoff = " << cutoff);
          total_pairs += check_against_brute_force(points, cutoff, queries);
        }
      }
    }
  }
  MESSAGE("random clouds: " << total_pairs << " pairs compared");
  CHECK(total_pairs > 100000);
}

TEST_CASE("CellList::for_each_pair_in_rows: the rows in order are for_each_pair's sequence, visit for visit") {
  // The tissue's contact pass evaluates the rows concurrently and applies them in row order
  // (detail::evaluate_contact_row), which is only the serial pass if this holds exactly.
  std::mt19937_64 rng(0x4004ULL);
  std::size_t compared = 0;
  for (const Cloud kind : {Cloud::uniform, Cloud::clustered, Cloud::ring}) {
    for (const int n : {0, 1, 40, 2000}) {
      const std::vector<Vec2> points = make_cloud(kind, n, 2.5, rng);
      turgor::CellList grid;
      grid.build(points, 0.07);
      struct Visit {
        int i, j;
        Vec2 x_ij;
        double r2;
        bool operator==(const Visit&) const = default;
      };
      std::vector<Visit> serial, by_rows, reversed;
      grid.for_each_pair(points, [&](int i, int j, const Vec2& x, double r2) { serial.push_back({i, j, x, r2}); });
      const int rows = grid.rows();
      INFO(cloud_name(kind) << ", n = " << n << ", rows = " << rows);
      CHECK(rows == (n == 0 ? 0 : grid.cells_y()));
      for (int row = 0; row < rows; ++row)
        grid.for_each_pair_in_rows(points, row, row + 1,
                                   [&](int i, int j, const Vec2& x, double r2) { by_rows.push_back({i, j, x, r2}); });
      CHECK(by_rows == serial);
      // Rows visited back to front, each into its own buffer, and concatenated in row order.
      std::vector<std::vector<Visit>> buffers(static_cast<std::size_t>(rows));
      for (int row = rows - 1; row >= 0; --row)
        grid.for_each_pair_in_rows(points, row, row + 1, [&](int i, int j, const Vec2& x, double r2) {
          buffers[static_cast<std::size_t>(row)].push_back({i, j, x, r2});
        });
      for (const auto& b : buffers) reversed.insert(reversed.end(), b.begin(), b.end());
      CHECK(reversed == serial);
      // A range of rows is the rows it holds.
      if (rows >= 3) {
        std::vector<Visit> middle, expected;
        grid.for_each_pair_in_rows(points, 1, rows - 1,
                                   [&](int i, int j, const Vec2& x, double r2) { middle.push_back({i, j, x, r2}); });
        for (int row = 1; row < rows - 1; ++row)
          expected.insert(expected.end(), buffers[static_cast<std::size_t>(row)].begin(),
                          buffers[static_cast<std::size_t>(row)].end());
        CHECK(middle == expected);
      }
      compared += serial.size();
    }
  }
  MESSAGE(compared << " visits compared");
  CHECK(compared > 1000);
}

TEST_CASE("CellList::for_each_neighbor matches brute force at random query points") {
  const std::uint64_t seed = 0x4004ULL;
  MESSAGE("neighbour queries: seed = " << seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-0.5, 1.5);  // also outside the box
  for (const Cloud kind : {Cloud::uniform, Cloud::clustered, Cloud::ring}) {
    const std::vector<Vec2> points = make_cloud(kind, 3000, 1.0, rng);
    for (const double cutoff : {0.004, 0.05, 0.3}) {
      std::vector<Vec2> queries;
      for (int k = 0; k < 60; ++k) queries.emplace_back(unit(rng), unit(rng));
      for (int k = 0; k < 20; ++k) queries.push_back(points[static_cast<std::size_t>(k) * 97]);
      INFO(cloud_name(kind) << ", cutoff = " << cutoff);
      CellList cells;
      cells.build(points, cutoff);
      BruteForceNeighbors brute;
      brute.build(points, cutoff);
      std::size_t found = 0;
      for (const Vec2& q : queries) {
        const std::vector<NeighborRecord> got = sorted_neighbors(cells, points, q);
        const std::vector<NeighborRecord> want = sorted_neighbors(brute, points, q);
        INFO("query (" << q.x() << ", " << q.y() << ")");
        CHECK(got.size() == want.size());
        CHECK(got == want);
        found += got.size();
      }
      CHECK(found > 0);
    }
  }
}

TEST_CASE("CellList: degenerate inputs") {
  SUBCASE("all points equal") {
    const std::vector<Vec2> points(1500, Vec2(0.7, -0.2));
    CellList cells;
    cells.build(points, 0.1);
    CHECK(cells.cell_count() == 1);
    std::size_t pairs = 0;
    bool all_zero = true;
    bool ordered = true;
    std::vector<int> degree(points.size(), 0);
    cells.for_each_pair(points, [&](int i, int j, const Vec2& x_ij, double r2) {
      ++pairs;
      all_zero = all_zero && r2 == 0.0 && x_ij.x() == 0.0 && x_ij.y() == 0.0;
      ordered = ordered && i < j;
      ++degree[static_cast<std::size_t>(i)];
      ++degree[static_cast<std::size_t>(j)];
    });
    CHECK(pairs == 1500u * 1499u / 2u);
    CHECK(all_zero);
    CHECK(ordered);
    CHECK(std::all_of(degree.begin(), degree.end(), [](int d) { return d == 1499; }));
    check_against_brute_force(std::vector<Vec2>(60, Vec2(1.0, 1.0)), 0.5, {Vec2(1.0, 1.2)});
  }
  SUBCASE("points on lines") {
    std::mt19937_64 rng(0x5005ULL);
    MESSAGE("lines: seed = " << 0x5005ULL);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const Vec2& direction : {Vec2(1.0, 0.0), Vec2(0.0, 1.0), Vec2(0.6, 0.8)}) {
      std::vector<Vec2> points;
      for (int k = 0; k < 2500; ++k) points.emplace_back(Vec2(0.1, 0.2) + 10.0 * unit(rng) * direction);
      for (const double cutoff : {1e-4, 0.004, 0.1}) {
        INFO("direction (" << direction.x() << ", " << direction.y() << "), cutoff " << cutoff);
        check_against_brute_force(points, cutoff, {points[5], Vec2(0.1, 0.2)});
      }
    }
  }
  SUBCASE("one point and two points") {
    const std::vector<Vec2> one = {{3.0, 4.0}};
    CellList cells;
    cells.build(one, 1.0);
    CHECK(cells.size() == 1);
    int hits = 0;
    cells.for_each_pair(one, [&](int, int, const Vec2&, double) { ++hits; });
    CHECK(hits == 0);
    cells.for_each_neighbor(one, Vec2(3.5, 4.5), [&](int j, const Vec2& x_qj, double r2) {
      CHECK(j == 0);
      CHECK(x_qj.x() == 0.5);
      CHECK(r2 == 0.5);
      ++hits;
    });
    CHECK(hits == 1);
    check_against_brute_force({{0.0, 0.0}, {0.5, 0.5}}, 1.0, {Vec2(0.0, 0.9)});
    check_against_brute_force({{0.0, 0.0}, {0.5, 0.5}}, 0.5, {Vec2(0.0, 0.9)});
  }
  SUBCASE("huge bounding box relative to the cutoff: the cell count stays capped") {
    std::mt19937_64 rng(0x6006ULL);
    MESSAGE("huge box: seed = " << 0x6006ULL);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Vec2> points;
    for (int k = 0; k < 2000; ++k) points.emplace_back(unit(rng), unit(rng));
    points.emplace_back(1e9, 1e9);  // outliers stretch the box to 1e9 x 1e9 / cutoff 0.03
    points.emplace_back(-1e9, 0.5);
    points.emplace_back(1e9 + 0.01, 1e9);
    const std::size_t pairs = check_against_brute_force(points, 0.03, {Vec2(0.5, 0.5), Vec2(1e9, 1e9)});
    CHECK(pairs > 0);
    CellList cells;
    cells.build(points, 0.03);
    CHECK(cells.cell_count() <= 4 * points.size());
    CHECK(cells.cell_size() > 1e5);

    // A line 1e12 long with a micrometre cutoff: 1e18 cells if uncapped.
    std::vector<Vec2> line;
    for (int k = 0; k < 3000; ++k) line.emplace_back(1e12 * unit(rng), -7.0);
    for (int k = 0; k < 50; ++k) line.emplace_back(5e11 + 1e-7 * k, -7.0);  // a close-packed run
    check_against_brute_force(line, 1e-6, {Vec2(5e11, -7.0)});
    cells.build(line, 1e-6);
    CHECK(cells.cell_count() <= 4 * line.size());
  }
  SUBCASE("coordinates so far apart that their difference overflows") {
    const std::vector<Vec2> points = {
        {-1e308, 0.0}, {1e308, 0.0}, {1e308, 1e-3}, {1e308, 5.0}, {-1e308, 2e-3}};
    CellList cells;
    cells.build(points, 0.01);
    CHECK(cells.cell_count() == 1);
    CHECK(check_against_brute_force(points, 0.01, {Vec2(1e308, 0.0), Vec2(-1e308, 0.0)}) == 2);
    int hits = 0;
    cells.for_each_neighbor(points, Vec2(1e308, 0.0), [&](int j, const Vec2&, double) {
      CHECK((j == 1 || j == 2));
      ++hits;
    });
    CHECK(hits == 2);
  }
  SUBCASE("tiny and huge cutoffs") {
    std::mt19937_64 rng(0x7007ULL);
    MESSAGE("tiny/huge cutoff: seed = " << 0x7007ULL);
    const std::vector<Vec2> points = make_cloud(Cloud::uniform, 600, 1.0, rng);
    CHECK(check_against_brute_force(points, 1e-12, {points[3]}) == 0);
    CHECK(check_against_brute_force(points, 1e6, {Vec2(0.0, 0.0)}) == 600u * 599u / 2u);
    CellList cells;
    cells.build(points, 1e6);
    CHECK(cells.cell_count() == 1);
    cells.build(points, std::numeric_limits<double>::max());  // finite, so valid
    int hits = 0;
    cells.for_each_neighbor(points, Vec2(0.0, 0.0), [&](int, const Vec2&, double) { ++hits; });
    CHECK(hits == 600);
  }
  SUBCASE("the cutoff is strict, also across cell boundaries") {
    // Integer lattice, cutoff exactly 1: no pair qualifies although each point has 4 points
    // at distance exactly 1, many of them in the neighbouring cell.
    std::vector<Vec2> points;
    for (int x = 0; x < 30; ++x)
      for (int y = 0; y < 30; ++y) points.emplace_back(x, y);
    CHECK(check_against_brute_force(points, 1.0, {Vec2(3.0, 4.0)}) == 0);
    CHECK(check_against_brute_force(points, std::nextafter(1.0, 2.0), {Vec2(3.0, 4.0)}) ==
          2u * 30u * 29u);
  }
}

TEST_CASE("CellList: rebuilding with different point counts and cutoffs") {
  std::mt19937_64 rng(0x8008ULL);
  MESSAGE("rebuild: seed = " << 0x8008ULL);
  CellList cells;
  BruteForceNeighbors brute;
  int round = 0;
  for (const int n : {1000, 10, 0, 3000, 1, 2000, 2000}) {
    for (const double cutoff : {0.005, 0.04}) {
      const Cloud kind = (round++ % 2 == 0) ? Cloud::clustered : Cloud::ring;
      const std::vector<Vec2> points = make_cloud(kind, n, 1.0, rng);
      cells.build(points, cutoff);
      brute.build(points, cutoff);
      INFO(cloud_name(kind) << ", n = " << n << ", cutoff = " << cutoff);
      CHECK(cells.size() == static_cast<std::size_t>(n));
      CHECK(cells.cutoff() == cutoff);
      const std::vector<PairRecord> got = sorted_pairs(cells, points);
      const std::vector<PairRecord> want = sorted_pairs(brute, points);
      CHECK(got.size() == want.size());
      CHECK(got == want);
      const Vec2 q(0.5, 0.5);
      CHECK(sorted_neighbors(cells, points, q) == sorted_neighbors(brute, points, q));
    }
  }
}

TEST_CASE("CellList: invalid input throws and leaves the previous index intact") {
  const std::vector<Vec2> points = {{0.0, 0.0}, {0.1, 0.0}, {5.0, 5.0}};
  CellList cells;
  cells.build(points, 0.5);
  for (const double bad : {0.0, -0.5, -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()}) {
    INFO("cutoff = " << bad);
    bool thrown = false;
    try {
      cells.build(points, bad);
    } catch (const turgor::ParameterError& e) {
      thrown = true;
      CHECK(std::string(e.what()).find("cutoff") != std::string::npos);
      CHECK(e.parameter() == "cutoff");
    }
    CHECK(thrown);
  }
  std::vector<Vec2> broken = points;
  broken.emplace_back(std::numeric_limits<double>::infinity(), 0.0);
  CHECK_THROWS_AS(cells.build(broken, 0.5), turgor::InstabilityError);
  broken.back() = Vec2(0.0, std::numeric_limits<double>::quiet_NaN());
  CHECK_THROWS_AS(cells.build(broken, 0.5), turgor::InstabilityError);
  // Still the index of `points` with cutoff 0.5.
  CHECK(cells.size() == points.size());
  CHECK(cells.cutoff() == 0.5);
  CHECK(sorted_pairs(cells, points).size() == 1);
}

TEST_CASE("CellList: a million points on a shuffled lattice") {
  const int side = 1000;
  std::vector<Vec2> points;
  points.reserve(static_cast<std::size_t>(side) * side);
  for (int x = 0; x < side; ++x)
    for (int y = 0; y < side; ++y) points.emplace_back(x, y);
  std::mt19937_64 rng(0x9009ULL);
  MESSAGE("lattice shuffle: seed = " << 0x9009ULL);
  std::shuffle(points.begin(), points.end(), rng);

  CellList cells;
  std::vector<int> degree(points.size());
  // Cutoff 1.2: the four axis neighbours. Cutoff 1.5: the diagonals as well.
  for (const double cutoff : {1.2, 1.5}) {
    cells.build(points, cutoff);
    std::fill(degree.begin(), degree.end(), 0);
    std::size_t pairs = 0;
    bool ok = true;
    cells.for_each_pair(points, [&](int i, int j, const Vec2& x_ij, double r2) {
      ++pairs;
      ++degree[static_cast<std::size_t>(i)];
      ++degree[static_cast<std::size_t>(j)];
      ok = ok && i < j && r2 == x_ij.squaredNorm() && (r2 == 1.0 || r2 == 2.0);
    });
    const std::size_t n1 = side - 1;
    const std::size_t expected = 2 * side * n1 + (cutoff > 1.42 ? 2 * n1 * n1 : 0);
    INFO("cutoff = " << cutoff);
    CHECK(ok);
    CHECK(pairs == expected);
    CHECK(std::accumulate(degree.begin(), degree.end(), std::size_t{0}) == 2 * expected);
    CHECK(*std::max_element(degree.begin(), degree.end()) == (cutoff > 1.42 ? 8 : 4));
    // The point (500, 500) sees exactly its lattice neighbours plus itself.
    int hits = 0;
    cells.for_each_neighbor(points, Vec2(500.0, 500.0), [&](int, const Vec2&, double) { ++hits; });
    CHECK(hits == (cutoff > 1.42 ? 9 : 5));
  }
}

TEST_CASE("CellList: a warm rebuild and the queries allocate nothing") {
  std::mt19937_64 rng(0xA00AULL);
  MESSAGE("allocation check: seed = " << 0xA00AULL);
  std::vector<Vec2> points = make_cloud(Cloud::uniform, 20000, 1.0, rng);
  std::normal_distribution<double> jitter(0.0, 1e-3);
  CellList cells;
  cells.build(points, 0.01);  // cold: allocates

  std::size_t pairs = 0;
  int hits = 0;
  const std::size_t before = g_allocations.load();
  for (int step = 0; step < 5; ++step) {
    for (Vec2& p : points) p += Vec2(jitter(rng), jitter(rng));  // the particles move a little
    cells.build(points, 0.01);
    cells.for_each_pair(points, [&](int, int, const Vec2&, double) { ++pairs; });
    cells.for_each_neighbor(points, Vec2(0.5, 0.5), [&](int, const Vec2&, double) { ++hits; });
  }
  const std::size_t after = g_allocations.load();
  CHECK(after - before == 0);
  CHECK(pairs > 0);

  // Fewer points, then as many again: still within the grown capacity.
  const std::size_t before_smaller = g_allocations.load();
  const std::span<const Vec2> half(points.data(), points.size() / 2);
  cells.build(half, 0.01);
  cells.build(points, 0.01);
  CHECK(g_allocations.load() - before_smaller == 0);
}
