#include "fluid_block.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <cmath>

#if defined(_OPENMP)
#include <omp.h>
#endif

using turgor::FluidBlock;
using turgor::FluidBlockLoop;
using turgor::FluidBlockParameters;
using turgor::Vec2;

namespace {
FluidBlockParameters small(FluidBlockLoop loop = FluidBlockLoop::gather) {
  FluidBlockParameters p;
  p.side = 16;
  p.loop = loop;
  return p;
}
FluidBlock stepped(const FluidBlockParameters& p, int steps) {
  FluidBlock b(p);
  const double dt = b.time_step();
  for (int s = 0; s < steps; ++s) b.step(dt);
  return b;
}
}  // namespace

TEST_CASE("the fluid block: N = side^2 fluid particles, a ring of 8 side wall particles") {
  const FluidBlock b(small());
  CHECK(b.size() == 256);
  CHECK(b.wall_size() == 128);
  CHECK(b.particle_mass() == turgor::test::approx(1000.0 * 4.76e-6 * 4.76e-6));
  CHECK(b.smoothing_length() == turgor::test::approx(1.3 * 4.76e-6));
  for (const Vec2& x : b.wall_position()) {
    const double l = 16 * 4.76e-6;
    CHECK((x.x() == 0.0 || x.y() == 0.0 || x.x() == l || x.y() == l));
  }
}

TEST_CASE("the unperturbed block at rest stays at rest") {
  FluidBlockParameters p = small();
  p.position_perturbation = 0.0;
  p.velocity_perturbation = 0.0;
  const FluidBlock b = stepped(p, 20);
  CHECK(b.kinetic_energy() == doctest::Approx(0.0).scale(1e-30));
  CHECK(b.max_density_error() < 1e-12);
}

TEST_CASE("the perturbed block stays bounded: density within 1 %, no particle leaves the box") {
  const FluidBlock b = stepped(small(), 400);
  CHECK(b.max_density_error() < 0.01);
  const double l = 16 * 4.76e-6;
  for (const Vec2& x : b.position()) {
    REQUIRE(x.x() > 0.0);
    REQUIRE(x.y() > 0.0);
    REQUIRE(x.x() < l);
    REQUIRE(x.y() < l);
  }
}

TEST_CASE("the gather and the pair loop give the same state up to rounding") {
  const FluidBlock a = stepped(small(FluidBlockLoop::gather), 100);
  const FluidBlock b = stepped(small(FluidBlockLoop::pairs), 100);
  const double dx = 4.76e-6;
  for (std::size_t i = 0; i < a.size(); ++i) {
    REQUIRE(std::abs(a.position()[i].x() - b.position()[i].x()) < 1e-9 * dx);
    REQUIRE(std::abs(a.position()[i].y() - b.position()[i].y()) < 1e-9 * dx);
    REQUIRE(a.density()[i] == turgor::test::approx(b.density()[i]));
  }
}

TEST_CASE("the gather loop gives bitwise the same state for 1 and 2 threads") {
#if defined(_OPENMP)
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const FluidBlock a = stepped(small(), 100);
  omp_set_num_threads(2);
  const FluidBlock b = stepped(small(), 100);
  omp_set_num_threads(before);
  for (std::size_t i = 0; i < a.size(); ++i) {
    REQUIRE(a.position()[i] == b.position()[i]);
    REQUIRE(a.velocity()[i] == b.velocity()[i]);
    REQUIRE(a.density()[i] == b.density()[i]);
  }
#else
  MESSAGE("built without OpenMP: nothing to compare");
#endif
}
