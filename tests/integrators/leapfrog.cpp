#include "turgor/integrators/leapfrog.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <cmath>
#include <complex>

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
/// Two first-order fields that the integrators kick together, as they kick the continuity
/// density and the velocity of SPH: q' = omega p, p' = -omega q, with no drift. It is the
/// linear acoustic mode of a weakly compressible fluid (density and velocity of one Fourier
/// mode) with the positions frozen.
struct AcousticPair {
  double q = 1.0, p = 0.0, omega = 1.0;
  double rate_q = 0.0, rate_p = 0.0, stored_q = 0.0, stored_p = 0.0;
  void compute_rates() {
    rate_q = omega * p;
    rate_p = -omega * q;
  }
  void kick(double dt) {
    q += dt * rate_q;
    p += dt * rate_p;
  }
  void drift(double) {}
  void store_rates() {
    stored_q = rate_q;
    stored_p = rate_p;
  }
  void kick_rate_change(double dt) {
    q += dt * (rate_q - stored_q);
    p += dt * (rate_p - stored_p);
  }
  [[nodiscard]] double amplitude() const { return std::hypot(q, p); }
};
/// One first-order field that decays, as the pressure error under A.18 does: q' = -lambda q.
struct Decay {
  double q = 1.0, lambda = 1.0, rate = 0.0, stored = 0.0;
  void compute_rates() { rate = -lambda * q; }
  void kick(double dt) { q += dt * rate; }
  void drift(double) {}
  void store_rates() { stored = rate; }
  void kick_rate_change(double dt) { q += dt * (rate - stored); }
};
/// |q| after n steps of the integrator from q = 1.
template <class Integrator, class System>
double after_steps(System s, int n, double dt) {
  s.compute_rates();
  for (int i = 0; i < n; ++i) Integrator{}.step(s, dt);
  return s.amplitude();
}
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

// The kick-drift-kick leapfrog half-kicks a first-order field with the rate of the last
// evaluation, and that evaluation saw the half-kicked values of every field. For two
// first-order fields that drive each other, as the continuity density and the velocity do
// in SPH, the values at the evaluations follow q~_{k+1} = (I + A) q~_k with A = dt x the
// rate matrix: forward Euler. The full-step values are q_n = (I + A/2)(I + A)^(n-1)(I + A/2) q_0.
// For the acoustic pair, I + c A is a rotation scaled by sqrt(1 + (c omega dt)^2), so the
// amplitude grows by exactly (1 + w^2/4)(1 + w^2)^((n-1)/2), w = omega dt, at every step size:
// no step is stable without dissipation (docs/solver.md, "The leapfrog's density").
TEST_CASE("leapfrog: the acoustic pair of first-order fields grows as forward Euler, at any step") {
  for (const double w : {0.05, 0.3, 1.0}) {
    const int n = 200;
    const double got = after_steps<turgor::Leapfrog>(AcousticPair{}, n, w);
    const double expected = (1.0 + 0.25 * w * w) * std::pow(1.0 + w * w, 0.5 * (n - 1));
    MESSAGE("omega dt = " << w << ": amplitude after " << n << " steps " << got << ", forward Euler " << expected);
    CHECK(got == turgor::test::approx(expected).epsilon(1e-12));
    CHECK(got > 1.0);
  }
}

// The predictor leapfrog evaluates the new rates at the predicted point p_{n+1} = q_n + A r_n,
// where r_n is the point of the previous evaluation, and q_{n+1} = q_n + A (r_n + p_{n+1}) / 2.
// Over (q_n, r_n), with A acting as the scalar a = i w on the acoustic pair, one step is the
// matrix [[1 + a/2, a/2 + a^2/2], [1, a]], whose characteristic polynomial is
// mu^2 - (1 + 3a/2) mu + a/2. Its larger root sets the growth: 1 + O(w^4) per step (Heun's
// method, which evaluates twice, would be 1 + w^4/8), so dissipation of that order holds it.
TEST_CASE("predictor leapfrog: the acoustic pair grows as the larger root of its step matrix, O(w^4)") {
  for (const double w : {0.1, 0.3, 0.5}) {
    const std::complex<double> a(0.0, w);
    const std::complex<double> root = (1.0 + 1.5 * a + std::sqrt(1.0 + a + 2.25 * a * a)) / 2.0;
    const int n = 400;
    // growth per step over the second half, after the other root (|mu| ~ w / 2) has died out
    const double growth = std::pow(after_steps<turgor::PredictorLeapfrog>(AcousticPair{}, 2 * n, w) /
                                       after_steps<turgor::PredictorLeapfrog>(AcousticPair{}, n, w),
                                   1.0 / n);
    const double leapfrog = std::sqrt(1.0 + w * w);
    MESSAGE("omega dt = " << w << ": growth per step " << growth << " (root " << std::abs(root) << "), leapfrog "
                          << leapfrog);
    CHECK(growth == turgor::test::approx(std::abs(root)).epsilon(1e-9));
    CHECK(growth - 1.0 < 0.25 * (leapfrog - 1.0));
  }
}

// For one decaying field the leapfrog's values at the evaluations follow (1 - lambda dt): stable
// up to lambda dt = 2. The predictor's step matrix above with a = -lambda dt has the root -1 at
// lambda dt = 1, so its limit is half the leapfrog's: the osmosis limit, lambda dt <= 1, is
// its stability boundary, and so is the dashpot limit for the wall's fastest damped mode.
TEST_CASE("a decaying first-order field: leapfrog stable below lambda dt = 2, predictor leapfrog below 1") {
  const auto final_value = [](auto integrator, double z) {
    Decay d;
    d.compute_rates();
    for (int i = 0; i < 400; ++i) decltype(integrator){}.step(d, z);
    return std::abs(d.q);
  };
  CHECK(final_value(turgor::Leapfrog{}, 1.95) < 1.0);
  CHECK(final_value(turgor::Leapfrog{}, 2.05) > 1.0);
  CHECK(final_value(turgor::PredictorLeapfrog{}, 0.95) < 1.0);
  CHECK(final_value(turgor::PredictorLeapfrog{}, 1.05) > 1.0);
}
