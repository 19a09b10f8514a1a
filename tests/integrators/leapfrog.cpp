#include "turgor/integrators/leapfrog.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <cmath>

#include "turgor/integrators/concepts.hpp"

namespace {
/// x'' = -omega^2 x.
struct Oscillator {
  double x = 1.0, v = 0.0, a = 0.0, omega = 2.0, stored = 0.0;
  void compute_rates() { a = -omega * omega * x; }
  void kick(double dt) { v += dt * a; }
  void drift(double dt) { x += dt * v; }
  void store_rates() { stored = a; }
  void kick_rate_change(double dt) { v += dt * (a - stored); }
};
/// x'' = -omega^2 x - c x': a velocity-dependent rate, like SPH viscosity and continuity.
struct DampedOscillator : Oscillator {
  double c = 0.5;
  void compute_rates() { a = -omega * omega * x - c * v; }
};
struct NotASystem {
  void kick(double) {}
};
template <class Integrator>
double error_at(double dt, double t_end) {
  Oscillator o;
  o.compute_rates();
  const int n = static_cast<int>(std::lround(t_end / dt));
  for (int i = 0; i < n; ++i) Integrator{}.step(o, dt);
  return std::abs(o.x - std::cos(o.omega * t_end)) + std::abs(o.v + o.omega * std::sin(o.omega * t_end));
}
/// Error of the damped oscillator against its closed form (underdamped).
template <class Integrator>
double damped_error_at(double dt, double t_end) {
  DampedOscillator o;
  o.compute_rates();
  const int n = static_cast<int>(std::lround(t_end / dt));
  for (int i = 0; i < n; ++i) Integrator{}.step(o, dt);
  const double g = 0.5 * o.c, w = std::sqrt(o.omega * o.omega - g * g);
  const double x = std::exp(-g * t_end) * (std::cos(w * t_end) + g / w * std::sin(w * t_end));
  return std::abs(o.x - x);
}
}  // namespace

static_assert(turgor::KickDriftSystem<Oscillator>);
static_assert(!turgor::KickDriftSystem<NotASystem>);
static_assert(turgor::Integrator<turgor::Leapfrog, Oscillator>);
static_assert(turgor::PredictableSystem<Oscillator>);
static_assert(!turgor::PredictableSystem<NotASystem>);

TEST_CASE_TEMPLATE("both leapfrogs are second order on a harmonic oscillator", I, turgor::Leapfrog,
                   turgor::PredictorLeapfrog) {
  const double t = 5.0;
  const double e1 = error_at<I>(0.01, t), e2 = error_at<I>(0.005, t), e3 = error_at<I>(0.0025, t);
  const double order1 = std::log2(e1 / e2), order2 = std::log2(e2 / e3);
  MESSAGE(I::name << ": observed orders " << order1 << ", " << order2);
  CHECK(order1 == turgor::test::approx(2.0).epsilon(0.05));
  CHECK(order2 == turgor::test::approx(2.0).epsilon(0.05));
}

TEST_CASE("with a velocity-dependent force the plain leapfrog drops to first order, the predictor keeps second") {
  const double t = 5.0;
  const auto order = [&](auto integrator) {
    using I = decltype(integrator);
    return std::log2(damped_error_at<I>(0.005, t) / damped_error_at<I>(0.0025, t));
  };
  const double plain = order(turgor::Leapfrog{}), predicted = order(turgor::PredictorLeapfrog{});
  MESSAGE("damped oscillator: leapfrog order " << plain << ", predictor leapfrog order " << predicted);
  CHECK(plain == turgor::test::approx(1.0).epsilon(0.1));
  CHECK(predicted == turgor::test::approx(2.0).epsilon(0.05));
}

TEST_CASE("leapfrog keeps the oscillator energy bounded over many periods") {
  Oscillator o;
  o.compute_rates();
  double emax = 0, emin = 1e9;
  for (int i = 0; i < 200000; ++i) {
    turgor::Leapfrog{}.step(o, 0.05);
    const double e = 0.5 * o.v * o.v + 0.5 * o.omega * o.omega * o.x * o.x;
    emax = std::max(emax, e);
    emin = std::min(emin, e);
  }
  CHECK((emax - emin) / 2.0 < 0.01);  // E0 = 2; relative oscillation O((omega dt)^2)
}
