// Conservation laws of one cell and the integrator's observed order on the real system.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "turgor/cell/cell.hpp"
#include "turgor/materials/apple.hpp"

namespace {

/// A coarse apple cell with random velocities (printed seed) so every term is active.
turgor::Cell stirred_cell(turgor::CellParameters p, unsigned seed, double speed) {
  turgor::Cell c(p);
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, speed);
  for (auto& v : c.fluid().velocity) v = turgor::Vec2(n(rng), n(rng));
  for (auto& v : c.wall().velocity) v = turgor::Vec2(n(rng), n(rng));
  c.compute_rates();
  return c;
}

double momentum_scale(const turgor::Cell& c, double speed) {
  return (c.total_fluid_mass() + c.wall().mass * static_cast<double>(c.wall().size())) * speed;
}

/// A step held fixed over the run: half the starting state's stable step. With the preset's
/// K = 60 MPa the acoustic limit binds, and the unrelaxed cell's density transient lowers it
/// (4.8 ns at the start, 2.1 ns by step 400 at 48 wall particles); a run held at the starting
/// limit goes non-finite near step 550. The laws under test hold at any stable step.
double fixed_step(const turgor::Cell& c) { return 0.5 * c.time_step_limits().stable(); }

}  // namespace

TEST_CASE("with L_p = 0 the total fluid mass is constant to round-off") {
  turgor::CellParameters p = turgor::materials::apple(48);
  p.permeability = 0.0;
  turgor::Cell c(p);
  const double m0 = c.total_fluid_mass();
  const double dt = fixed_step(c);
  for (int i = 0; i < 2000; ++i) c.step(dt);
  CHECK(std::abs(c.total_fluid_mass() - m0) <= 1e-14 * m0);
}

TEST_CASE("an isolated cell conserves linear momentum with every force on, and angular momentum without dissipation") {
  const unsigned seed = 20261213;
  MESSAGE("seed " << seed);
  const double speed = 0.05;  // m/s
  SUBCASE("all terms, L_p = 0: linear momentum") {
    turgor::CellParameters p = turgor::materials::apple(48);
    p.permeability = 0.0;  // osmosis adds mass at rest in the lab frame: it changes momentum
    turgor::Cell c = stirred_cell(p, seed, speed);
    const turgor::Vec2 p0 = c.momentum();
    const double dt = fixed_step(c);
    for (int i = 0; i < 1000; ++i) c.step(dt);
    CHECK((c.momentum() - p0).norm() < 1e-12 * momentum_scale(c, speed));
  }
  SUBCASE("no dashpot, no viscosity: angular momentum too") {
    turgor::CellParameters p = turgor::materials::apple(48);
    p.permeability = 0.0;
    p.damping_ratio = 0.0;  // A.4 acts on the full relative velocity: not a central force
    p.viscosity = 0.0;      // A.11 acts along v_ij, not r_ij: not central either
    turgor::Cell c = stirred_cell(p, seed, speed);
    const turgor::Vec2 p0 = c.momentum();
    const double l0 = c.angular_momentum();
    const double dt = 0.5 * c.time_step_limits().stable();
    for (int i = 0; i < 1000; ++i) c.step(dt);
    const double scale = momentum_scale(c, speed);
    CHECK((c.momentum() - p0).norm() < 1e-12 * scale);
    const double radius = 0.5 * c.shape().feret_diameter;
    CHECK(std::abs(c.angular_momentum() - l0) < 1e-11 * scale * radius);
  }
}

namespace {
template <class Integrator_, class Height_>
struct OrderPolicies : turgor::DefaultCellPolicies {
  using integrator = Integrator_;
  using height_law = Height_;
};

/// Observed orders from position differences at dt, dt/2, dt/4, dt/8 (undamped cell).
template <class Policies>
std::pair<double, double> observed_order() {
  turgor::CellParameters p = turgor::materials::apple(24);
  p.damping_ratio = 0.0;
  p.viscosity = 0.0;
  p.permeability = 0.0;
  turgor::BasicCell<Policies> start(p);
  std::mt19937 rng(7u);
  std::normal_distribution<double> n(0.0, 0.02);
  for (auto& v : start.fluid().velocity) v = turgor::Vec2(n(rng), n(rng));
  for (auto& v : start.wall().velocity) v = turgor::Vec2(n(rng), n(rng));
  start.compute_rates();
  const double dt0 = 0.5 * start.time_step_limits().stable();
  const int n0 = 200;
  const auto run = [&](int refine) {
    turgor::BasicCell<Policies> c = start;
    for (int i = 0; i < n0 * refine; ++i) c.step(dt0 / refine);
    return c;
  };
  const auto a = run(1), b = run(2), c = run(4), d = run(8);
  const auto distance = [](const auto& x, const auto& y) {
    double s = 0.0;
    for (std::size_t i = 0; i < x.fluid().size(); ++i)
      s += (x.fluid().position[i] - y.fluid().position[i]).squaredNorm();
    for (std::size_t k = 0; k < x.wall().size(); ++k)
      s += (x.wall().position[k] - y.wall().position[k]).squaredNorm();
    return std::sqrt(s);
  };
  const double e1 = distance(a, b), e2 = distance(b, c), e3 = distance(c, d);
  return {std::log2(e1 / e2), std::log2(e2 / e3)};
}
}  // namespace

TEST_CASE("observed order of the leapfrogs on the undamped cell (measured and reported)") {
  using turgor::FixedHeight, turgor::WallIncompressibleHeight;
  const auto plain = observed_order<OrderPolicies<turgor::Leapfrog, WallIncompressibleHeight>>();
  const auto predicted = observed_order<OrderPolicies<turgor::PredictorLeapfrog, WallIncompressibleHeight>>();
  const auto plain_fixed = observed_order<OrderPolicies<turgor::Leapfrog, FixedHeight>>();
  const auto predicted_fixed = observed_order<OrderPolicies<turgor::PredictorLeapfrog, FixedHeight>>();
  MESSAGE("undamped 24-particle cell, observed orders (dt/2->dt/4, dt/4->dt/8): leapfrog "
          << plain.first << ", " << plain.second << "; predictor " << predicted.first << ", "
          << predicted.second << "; with fixed height: leapfrog " << plain_fixed.first << ", "
          << plain_fixed.second << "; predictor " << predicted_fixed.first << ", "
          << predicted_fixed.second);
  // Converging at all (order well above 0) is what is asserted; the values are reported.
  CHECK(plain.second > 0.8);
  CHECK(predicted.second > 0.8);
}
