#include "turgor/tissue/layout.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace {

using turgor::LatticePosition;
using turgor::TissueLayout;

constexpr double perimeter = 457.0e-6;  // apple-sized hexagon [m]
constexpr double g = 1.0e-6;            // pectin thickness [m]

double pitch() { return turgor::lattice_pitch(perimeter, g); }

// Shared edges counted from the neighbour lists, independently of shared_edge_count.
int count_edges(const TissueLayout& layout) {
  int pairs = 0;
  for (int a = 0; a < layout.cell_count(); ++a) {
    for (int b : layout.neighbours[static_cast<std::size_t>(a)]) {
      if (a < b) ++pairs;
    }
  }
  return pairs;
}

int count_layer(const TissueLayout& layout, int l) {
  return static_cast<int>(std::count(layout.layer.begin(), layout.layer.end(), l));
}

// Neighbour lists agree with the geometry: neighbours are exactly the cells at distance pitch.
void check_geometry(const TissueLayout& layout) {
  const double p = layout.pitch;
  for (int a = 0; a < layout.cell_count(); ++a) {
    const auto& list = layout.neighbours[static_cast<std::size_t>(a)];
    CHECK(std::is_sorted(list.begin(), list.end()));
    for (int b = 0; b < layout.cell_count(); ++b) {
      if (a == b) continue;
      const double d =
          (layout.centres[static_cast<std::size_t>(a)] - layout.centres[static_cast<std::size_t>(b)]).norm();
      const bool listed = std::binary_search(list.begin(), list.end(), b);
      if (listed) {
        CHECK(d == turgor::test::approx(p).epsilon(1e-12));
      } else {
        CHECK(d > 1.5 * p);
      }
    }
  }
}

}  // namespace

TEST_CASE("the paper's 23-cell tissue: rows 5-4-5-4-5, ids bottom-left first, 16/6/1 layers") {
  const TissueLayout t = turgor::paper_tissue_layout(pitch());
  REQUIRE(t.cell_count() == 23);
  REQUIRE(t.centres.size() == 23);
  REQUIRE(t.neighbours.size() == 23);
  REQUIRE(t.layer.size() == 23);
  const int lengths[5] = {5, 4, 5, 4, 5};
  int id = 0;
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < lengths[r]; ++c, ++id) {
      CHECK(t.positions[static_cast<std::size_t>(id)] == LatticePosition{r, c});
    }
  }
  // ids increase with y, then with x
  for (std::size_t i = 1; i < 23; ++i) {
    const auto& a = t.centres[i - 1];
    const auto& b = t.centres[i];
    CHECK((b.y() > a.y() + 1e-12 || (std::abs(b.y() - a.y()) < 1e-12 && b.x() > a.x())));
  }
  // rows of 4 sit in the gaps of the rows of 5
  CHECK(t.centres[5].x() == turgor::test::approx(0.5 * pitch()));
  CHECK(t.centres[5].y() == turgor::test::approx(0.5 * std::sqrt(3.0) * pitch()));
  check_geometry(t);

  CHECK(count_layer(t, 0) == 16);
  CHECK(count_layer(t, 1) == 6);
  CHECK(count_layer(t, 2) == 1);
  CHECK(*std::max_element(t.layer.begin(), t.layer.end()) == 2);
  // the centre cell is id 11, at row 2, column 2, with six neighbours all in layer 1
  CHECK(t.layer[11] == 2);
  CHECK(t.positions[11] == LatticePosition{2, 2});
  CHECK(t.neighbours[11] == std::vector<int>{6, 7, 10, 12, 15, 16});
  for (int n : t.neighbours[11]) CHECK(t.layer[static_cast<std::size_t>(n)] == 1);
  // the tissue's centroid is the centre cell's centre
  turgor::Vec2 mean = turgor::Vec2::Zero();
  for (const auto& c : t.centres) mean += c;
  mean /= 23.0;
  CHECK((mean - t.centres[11]).norm() < 1e-12 * pitch());

  // 18 edges within the rows, 4 per cell of a 4-row to the rows above and below
  CHECK(count_edges(t) == 18 + 4 * 4 * 2);
  CHECK(turgor::shared_edge_count(t) == count_edges(t));
}

TEST_CASE("layers of blocks: boundary cells have fewer than six neighbours, depth by hops") {
  const TissueLayout b9 = turgor::block_layout(9, 9, 1.0);
  check_geometry(b9);
  CHECK(*std::max_element(b9.layer.begin(), b9.layer.end()) == 4);
  CHECK(count_layer(b9, 0) == 32);  // the rim of a 9 x 9 block
  CHECK(b9.layer[4 * 9 + 4] == 4);  // the middle cell
  for (int i = 0; i < b9.cell_count(); ++i) {
    const auto& p = b9.positions[static_cast<std::size_t>(i)];
    const bool rim = p.row == 0 || p.row == 8 || p.column == 0 || p.column == 8;
    CHECK((b9.layer[static_cast<std::size_t>(i)] == 0) == rim);
    CHECK((b9.neighbours[static_cast<std::size_t>(i)].size() < 6) == rim);
    // neighbouring cells differ by at most one layer
    for (int n : b9.neighbours[static_cast<std::size_t>(i)]) {
      CHECK(std::abs(b9.layer[static_cast<std::size_t>(n)] - b9.layer[static_cast<std::size_t>(i)]) <= 1);
    }
  }
  const TissueLayout one = turgor::block_layout(1, 1, 1.0);
  CHECK(one.cell_count() == 1);
  CHECK(one.neighbours[0].empty());
  CHECK(one.layer[0] == 0);
  CHECK(turgor::shared_edge_count(one) == 0);

  const TissueLayout b22 = turgor::block_layout(2, 2, 1.0);
  check_geometry(b22);
  CHECK(count_edges(b22) == 5);
  CHECK(std::count(b22.layer.begin(), b22.layer.end(), 0) == 4);
}

TEST_CASE("layout_from_positions sorts deterministically and refuses bad sets") {
  const std::vector<LatticePosition> a{{1, 0}, {0, 1}, {0, 0}};
  const std::vector<LatticePosition> b{{0, 0}, {1, 0}, {0, 1}};
  const TissueLayout la = turgor::layout_from_positions(a, 2.0);
  const TissueLayout lb = turgor::layout_from_positions(b, 2.0);
  CHECK(la.positions == lb.positions);
  CHECK(la.neighbours == lb.neighbours);
  CHECK(la.positions == std::vector<LatticePosition>{{0, 0}, {0, 1}, {1, 0}});
  CHECK(count_edges(la) == 3);  // a triangle of three mutually adjacent cells
  check_geometry(la);

  // negative rows: -1 is an odd row, shifted right like row 1
  const TissueLayout neg = turgor::layout_from_positions({{-1, 0}, {0, 0}, {0, 1}}, 1.0);
  CHECK(neg.centres[0].x() == turgor::test::approx(0.5));
  CHECK(count_edges(neg) == 3);
  check_geometry(neg);

  CHECK_THROWS_AS(static_cast<void>(turgor::layout_from_positions({}, 1.0)), turgor::ParameterError);
  CHECK_THROWS_AS(static_cast<void>(turgor::layout_from_positions({{0, 0}, {0, 1}, {0, 0}}, 1.0)),
                  turgor::ParameterError);
  // (0, 0) and (0, 2) do not share an edge
  CHECK_THROWS_AS(static_cast<void>(turgor::layout_from_positions({{0, 0}, {0, 2}}, 1.0)),
                  turgor::ParameterError);
  CHECK_THROWS_AS(static_cast<void>(turgor::layout_from_positions({{0, 0}}, 0.0)), turgor::ParameterError);
  CHECK_THROWS_AS(static_cast<void>(turgor::block_layout(0, 3, 1.0)), turgor::ParameterError);
  CHECK_THROWS_AS(static_cast<void>(turgor::block_layout(3, 0, 1.0)), turgor::ParameterError);
  CHECK_THROWS_AS(static_cast<void>(turgor::paper_tissue_layout(-1.0)), turgor::ParameterError);
  try {
    static_cast<void>(turgor::block_layout(2, -1, 1.0));
    FAIL("expected ParameterError");
  } catch (const turgor::ParameterError& e) {
    CHECK(e.parameter() == "columns");
    CHECK(e.value() == -1.0);
  }
}

TEST_CASE("facing edges: edge k of a cell faces edge k+3 of its neighbour, g apart") {
  const TissueLayout t = turgor::paper_tissue_layout(pitch());
  const int n_w = 24, m = n_w / 6;
  for (int a = 0; a < t.cell_count(); ++a) {
    const auto wa = turgor::wall_positions(t, a, perimeter, n_w);
    for (int b : t.neighbours[static_cast<std::size_t>(a)]) {
      const int k = turgor::facing_edge(t, a, b);
      CHECK(turgor::facing_edge(t, b, a) == (k + 3) % 6);
      const auto wb = turgor::wall_positions(t, b, perimeter, n_w);
      const turgor::Vec2 mid_a = 0.5 * (wa[static_cast<std::size_t>(k * m)] +
                                        wa[static_cast<std::size_t>(((k + 1) * m) % n_w)]);
      const int kb = (k + 3) % 6;
      const turgor::Vec2 mid_b = 0.5 * (wb[static_cast<std::size_t>(kb * m)] +
                                        wb[static_cast<std::size_t>(((kb + 1) * m) % n_w)]);
      CHECK((mid_b - mid_a).norm() == turgor::test::approx(g).epsilon(1e-6));
    }
  }
  CHECK_THROWS_AS(static_cast<void>(turgor::facing_edge(t, 0, 2)), turgor::ParameterError);
  CHECK_THROWS_AS(static_cast<void>(turgor::facing_edge(t, 0, 23)), turgor::ParameterError);
}

TEST_CASE("wall_positions is hexagon_wall at the cell centre and wants n_w divisible by 6") {
  const TissueLayout t = turgor::paper_tissue_layout(pitch());
  const auto w = turgor::wall_positions(t, 11, perimeter, 96);
  const auto ref = turgor::hexagon_wall(t.centres[11], perimeter, 96);
  REQUIRE(w.size() == 96);
  for (std::size_t i = 0; i < 96; ++i) CHECK((w[i] - ref[i]).norm() == 0.0);
  try {
    static_cast<void>(turgor::wall_positions(t, 0, perimeter, 100));
    FAIL("expected ParameterError");
  } catch (const turgor::ParameterError& e) {
    CHECK(e.parameter() == "wall_particles");
    CHECK(e.value() == 100.0);
  }
  CHECK_THROWS_AS(static_cast<void>(turgor::wall_positions(t, 0, perimeter, 0)), turgor::ParameterError);
  CHECK_THROWS_AS(static_cast<void>(turgor::wall_positions(t, 23, perimeter, 96)), turgor::ParameterError);
  CHECK_THROWS_AS(static_cast<void>(turgor::wall_positions(t, -1, perimeter, 96)), turgor::ParameterError);
  CHECK_THROWS_AS(static_cast<void>(turgor::wall_positions(t, 0, 0.0, 96)), turgor::ParameterError);
  // a hexagon too big for the pitch would overlap its neighbours
  CHECK_THROWS_AS(static_cast<void>(turgor::wall_positions(t, 0, 4.0 * perimeter, 96)),
                  turgor::ParameterError);
}

namespace {

using Pair = std::tuple<int, int, int, int>;  // (cell_a, particle_a, cell_b, particle_b), a < b

// Every bond joins two neighbouring cells, is g long, appears once. Brute force over all pairs
// of particles of different cells: the bonded pairs are exactly those at distance g (to
// rounding), and every other pair is at least sqrt(g^2 + s^2) apart, s = P/n_w the spacing.
void check_bonds(const TissueLayout& t, int n_w, double gap = g) {
  const auto bonds = turgor::pectin_bonds(t, perimeter, n_w, gap);
  const int edges = count_edges(t);
  CHECK(static_cast<int>(bonds.size()) == edges * (n_w / 6 + 1));
  CHECK(turgor::pectin_bond_count(turgor::shared_edge_count(t), n_w) == edges * (n_w / 6 + 1));

  std::set<Pair> bonded;
  for (const auto& b : bonds) {
    CHECK(b.cell_a < b.cell_b);
    const auto& list = t.neighbours[static_cast<std::size_t>(b.cell_a)];
    CHECK(std::binary_search(list.begin(), list.end(), b.cell_b));
    CHECK(b.particle_a >= 0);
    CHECK(b.particle_a < n_w);
    CHECK(b.particle_b >= 0);
    CHECK(b.particle_b < n_w);
    CHECK(b.rest_length == turgor::test::approx(gap).epsilon(1e-9));
    CHECK(bonded.insert({b.cell_a, b.particle_a, b.cell_b, b.particle_b}).second);
  }

  std::vector<std::vector<turgor::Vec2>> walls;
  for (int c = 0; c < t.cell_count(); ++c) walls.push_back(turgor::wall_positions(t, c, perimeter, n_w));
  const double s = perimeter / n_w;
  const double next = std::sqrt(gap * gap + s * s);
  std::set<Pair> at_gap;
  double nearest_other = INFINITY;
  for (int a = 0; a < t.cell_count(); ++a) {
    for (int b = a + 1; b < t.cell_count(); ++b) {
      for (int i = 0; i < n_w; ++i) {
        for (int j = 0; j < n_w; ++j) {
          const double d = (walls[static_cast<std::size_t>(a)][static_cast<std::size_t>(i)] -
                            walls[static_cast<std::size_t>(b)][static_cast<std::size_t>(j)])
                               .norm();
          if (std::abs(d - gap) <= 1e-9 * gap) {
            at_gap.insert({a, i, b, j});
          } else {
            nearest_other = std::min(nearest_other, d);
          }
        }
      }
    }
  }
  CHECK(at_gap == bonded);
  if (t.cell_count() > 1) CHECK(nearest_other >= next * (1.0 - 1e-9));
}

}  // namespace

TEST_CASE("pectin bonds: facing particles line up exactly, count E (n_w/6 + 1)") {
  const double p = pitch();
  SUBCASE("23-cell tissue") {
    const TissueLayout t = turgor::paper_tissue_layout(p);
    CHECK(count_edges(t) == 50);
    for (int n_w : {6, 24, 96}) check_bonds(t, n_w);
    CHECK(turgor::pectin_bonds(t, perimeter, 96, g).size() == 50 * 17);
  }
  SUBCASE("a gap wider than the particle spacing pairs the same way") {
    const double wide = 6.0e-6;  // > P/96 = 4.76 um
    const TissueLayout t = turgor::paper_tissue_layout(turgor::lattice_pitch(perimeter, wide));
    check_bonds(t, 96, wide);
  }
  SUBCASE("2 x 2 block") {
    const TissueLayout t = turgor::block_layout(2, 2, p);
    CHECK(count_edges(t) == 5);
    for (int n_w : {12, 96}) check_bonds(t, n_w);
  }
  SUBCASE("3 cells around a triple junction: each of the three corners has two bonds") {
    const TissueLayout t = turgor::layout_from_positions({{0, 0}, {0, 1}, {1, 0}}, p);
    CHECK(count_edges(t) == 3);
    check_bonds(t, 48);
    const auto bonds = turgor::pectin_bonds(t, perimeter, 48, g);
    CHECK(bonds.size() == 3 * 9);
    // the junction is above the shared edge of cells 0 and 1: cell 0's vertex 5 (angle 30 deg,
    // index 5 m = 40), cell 1's vertex 1 (150 deg, index 8) and cell 2's vertex 3 (270 deg, 24)
    auto degree = [&bonds](int cell, int particle) {
      int n = 0;
      for (const auto& b : bonds) {
        if ((b.cell_a == cell && b.particle_a == particle) || (b.cell_b == cell && b.particle_b == particle)) ++n;
      }
      return n;
    };
    CHECK(degree(0, 40) == 2);
    CHECK(degree(1, 8) == 2);
    CHECK(degree(2, 24) == 2);
    // interior particles of a shared edge and the outer corners have one bond
    CHECK(degree(0, 36) == 1);
    CHECK(degree(0, 32) == 1);  // vertex 4 of cell 0: a boundary corner shared with cell 1 only
  }
  SUBCASE("3 cells in a row") {
    const TissueLayout t = turgor::layout_from_positions({{0, 0}, {0, 1}, {0, 2}}, p);
    CHECK(count_edges(t) == 2);
    check_bonds(t, 18);
  }
  SUBCASE("1 cell: no bonds") {
    const TissueLayout t = turgor::block_layout(1, 1, p);
    CHECK(turgor::pectin_bonds(t, perimeter, 96, g).empty());
    CHECK(turgor::pectin_bond_count(0, 96) == 0);
  }
}

TEST_CASE("pectin bonds are deterministic and refuse bad parameters") {
  const TissueLayout t = turgor::paper_tissue_layout(pitch());
  const auto a = turgor::pectin_bonds(t, perimeter, 24, g);
  const auto b = turgor::pectin_bonds(turgor::paper_tissue_layout(pitch()), perimeter, 24, g);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(std::tie(a[i].cell_a, a[i].particle_a, a[i].cell_b, a[i].particle_b) ==
          std::tie(b[i].cell_a, b[i].particle_a, b[i].cell_b, b[i].particle_b));
  }
  auto refuses = [&t](double per, int n_w, double gap, const char* name) {
    try {
      static_cast<void>(turgor::pectin_bonds(t, per, n_w, gap));
      FAIL("expected ParameterError");
    } catch (const turgor::ParameterError& e) {
      CHECK(e.parameter() == name);
    }
  };
  refuses(perimeter, 100, g, "wall_particles");
  refuses(perimeter, 96, 0.0, "pectin thickness g [m]");
  refuses(perimeter, 96, -g, "pectin thickness g [m]");
  refuses(perimeter, 96, perimeter / 12, "pectin thickness g [m]");  // not thinner than side / 2
  refuses(perimeter, 96, 2.0 * g, "pectin thickness g [m]");         // not the gap the pitch leaves
  refuses(0.0, 96, g, "perimeter [m]");
  // a layout built for a thick gap: the thickness bound, not the pitch, refuses it
  const double thick = perimeter / 12;
  const TissueLayout wide = turgor::paper_tissue_layout(turgor::lattice_pitch(perimeter, thick));
  try {
    static_cast<void>(turgor::pectin_bonds(wide, perimeter, 96, thick));
    FAIL("expected ParameterError");
  } catch (const turgor::ParameterError& e) {
    CHECK(e.parameter() == "pectin thickness g [m]");
    CHECK(e.valid_range().find("perimeter / 12") != std::string::npos);
  }
  // a consistent but coarser wall (n_w = 6) with the apple-sized default gap is fine
  CHECK(turgor::pectin_bonds(t, perimeter, 6, g).size() == 50 * 2);
  CHECK_THROWS_AS(static_cast<void>(turgor::pectin_bond_count(-1, 96)), turgor::ParameterError);
  CHECK_THROWS_AS(static_cast<void>(turgor::lattice_pitch(perimeter, 0.0)), turgor::ParameterError);
  CHECK(turgor::lattice_pitch(perimeter, g) ==
        turgor::test::approx(2.0 * (perimeter / 6.0) * std::sqrt(3.0) / 2.0 + g).epsilon(1e-14));
}
