#include "turgor/cell/setup.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <cmath>

TEST_CASE("the lattice rule gives the paper's 656 fluid particles for 96 wall particles") {
  const double perimeter = 457.0e-6;
  const auto fluid = turgor::hexagon_fluid_lattice(turgor::Vec2::Zero(), perimeter, perimeter / 96);
  CHECK(fluid.size() == 656);
  // the count follows from n_w alone, not from the cell size
  CHECK(turgor::hexagon_fluid_lattice(turgor::Vec2(1e-3, 2e-3), 3 * perimeter, 3 * perimeter / 96).size() == 656);
}

TEST_CASE("wall particles are equally spaced on a closed counter-clockwise hexagon") {
  const double perimeter = 457.0e-6;
  for (int n : {12, 48, 96, 100}) {
    const auto wall = turgor::hexagon_wall(turgor::Vec2::Zero(), perimeter, n);
    REQUIRE(wall.size() == static_cast<std::size_t>(n));
    double area2 = 0.0, length = 0.0;
    for (int k = 0; k < n; ++k) {
      const auto& a = wall[static_cast<std::size_t>(k)];
      const auto& b = wall[static_cast<std::size_t>((k + 1) % n)];
      area2 += turgor::cross(a, b);
      length += (b - a).norm();
    }
    CHECK(area2 > 0.0);  // counter-clockwise
    const double side = perimeter / 6.0;
    const double hexagon_area = 1.5 * std::sqrt(3.0) * side * side;
    if (n % 6 == 0) {  // a particle on every corner: the polygon is the hexagon
      CHECK(0.5 * area2 == turgor::test::approx(hexagon_area).epsilon(1e-9));
      CHECK(length == turgor::test::approx(perimeter).epsilon(1e-12));
    } else {  // corners cut: slightly inside the hexagon
      CHECK(0.5 * area2 < hexagon_area);
      CHECK(0.5 * area2 > 0.99 * hexagon_area);
    }
  }
  // pointy-top: the first particle is the top vertex
  const auto wall = turgor::hexagon_wall(turgor::Vec2::Zero(), 6.0, 96);
  CHECK(wall[0].x() == turgor::test::approx(0.0).scale(1.0));
  CHECK(wall[0].y() == turgor::test::approx(1.0));
}

TEST_CASE("every lattice point is inside the hexagon with the stated clearance") {
  const double perimeter = 457.0e-6, dx = perimeter / 96;
  const auto corners = turgor::hexagon_vertices(turgor::Vec2::Zero(), perimeter / 6);
  for (const auto& p : turgor::hexagon_fluid_lattice(turgor::Vec2::Zero(), perimeter, dx))
    CHECK(turgor::inside_distance(corners, p) >= turgor::lattice_clearance * dx);
}

TEST_CASE("too few wall particles or a bad perimeter are refused") {
  CHECK_THROWS_AS(turgor::hexagon_wall(turgor::Vec2::Zero(), 1e-4, 5), turgor::ParameterError);
  CHECK_THROWS_AS(turgor::hexagon_wall(turgor::Vec2::Zero(), -1e-4, 96), turgor::ParameterError);
  CHECK_THROWS_AS(turgor::hexagon_fluid_lattice(turgor::Vec2::Zero(), 1e-4, 0.0), turgor::ParameterError);
}
