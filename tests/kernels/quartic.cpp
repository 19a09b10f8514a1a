#include "turgor/kernels/quartic.hpp"
#include "turgor/kernels/lattice_moment.hpp"
#include "turgor/kernels/cubic_spline.hpp"
#include "turgor/kernels/wendland_c2.hpp"
#include "turgor/core/error.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <cmath>
#include <iomanip>
#include <random>
#include <string>
#include <vector>

#include "turgor/core/types.hpp"

#include "conformance.hpp"

// The quartic dips below zero and rises again in its outer shell, so the generic shape checks
// are relaxed: dW/dr <= 0 only up to r/h = 1.8, and no sign requirement on W.
template <>
struct turgor::test::KernelConformanceTraits<turgor::QuarticKernel> {
  static constexpr double monotone_until = 1.8;
  static constexpr bool non_negative = false;
};

TEST_CASE_TEMPLATE_INVOKE(kernel_conformance, turgor::QuarticKernel);

namespace {

using turgor::QuarticKernel;

// Bisection for a sign change of g on [a, b]; returns the midpoint of the final bracket.
template <class G>
double bisect(G&& g, double a, double b) {
  double ga = g(a);
  REQUIRE(ga * g(b) < 0.0);
  for (int it = 0; it < 200 && b - a > 1e-15; ++it) {
    const double m = 0.5 * (a + b);
    const double gm = g(m);
    if ((gm < 0.0) == (ga < 0.0)) {
      a = m;
      ga = gm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

// Polynomial of Liu & Liu (2003) in its expanded textbook form, h = 1.
double textbook_value(double q) {
  if (q >= 2.0) return 0.0;
  return 15.0 / (7.0 * turgor::pi) *
         (2.0 / 3.0 - 9.0 / 8.0 * q * q + 19.0 / 24.0 * q * q * q - 5.0 / 32.0 * q * q * q * q);
}
double textbook_derivative(double q) {
  if (q >= 2.0) return 0.0;
  return 15.0 / (7.0 * turgor::pi) * (-9.0 / 4.0 * q + 19.0 / 8.0 * q * q - 5.0 / 8.0 * q * q * q);
}

}  // namespace

TEST_CASE("quartic: matches the expanded Liu & Liu polynomial") {
  const QuarticKernel k{};
  const double w0 = k.value(0.0, 1.0);
  CHECK(w0 == turgor::test::approx(10.0 / (7.0 * turgor::pi)).epsilon(1e-15));
  for (int i = 0; i <= 4000; ++i) {
    const double q = 2.2 * i / 4000.0;
    INFO("q = " << q);
    // The expanded form cancels near q = 2, so compare with an absolute tolerance on W's scale.
    CHECK(std::abs(k.value(q, 1.0) - textbook_value(q)) < 1e-14 * w0);
    CHECK(std::abs(k.derivative(q, 1.0) - textbook_derivative(q)) < 1e-14 * w0);
    for (const double h : {1.0e-3, 0.5}) {
      CHECK(std::abs(k.value(q * h, h) - textbook_value(q) / (h * h)) < 1e-14 * w0 / (h * h));
    }
  }
}

TEST_CASE("quartic: negative tail between R0 = (8 + 4 sqrt 19)/15 and 2") {
  const QuarticKernel k{};
  const double h = 1.0;
  const double w0 = k.value(0.0, h);
  auto w = [&](double q) { return k.value(q * h, h); };

  const double root = bisect(w, 1.6, 1.8);
  MESSAGE("quartic kernel: W changes sign at r/h = " << std::setprecision(17) << root);
  CHECK(root == turgor::test::approx((8.0 + 4.0 * std::sqrt(19.0)) / 15.0).epsilon(1e-13));
  CHECK(root == turgor::test::approx(QuarticKernel::negative_tail_start).epsilon(1e-13));
  CHECK(root > 1.69);
  CHECK(root < 1.70);

  // Sign change at the root, positive inside it, negative all the way to the edge.
  CHECK(w(root * (1.0 - 1e-7)) > 0.0);
  CHECK(w(root * (1.0 + 1e-7)) < 0.0);
  for (int i = 0; i <= 10000; ++i) {
    const double q_in = (root - 1e-6) * i / 10000.0;
    const double q_out = root + 1e-6 + (2.0 - 1e-9 - root - 1e-6) * i / 10000.0;
    INFO("q_in = " << q_in << ", q_out = " << q_out);
    CHECK(w(q_in) > 0.0);
    CHECK(w(q_out) < 0.0);
  }

  // The dip is shallow: golden-section search for the minimum on [1.7, 1.99].
  double a = 1.7;
  double b = 1.99;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 200 && b - a > 1e-12; ++it) {
    const double c = b - g * (b - a);
    const double d = a + g * (b - a);
    if (w(c) < w(d)) {
      b = d;
    } else {
      a = c;
    }
  }
  const double q_min = 0.5 * (a + b);
  const double w_min = w(q_min);
  MESSAGE("quartic kernel: minimum W = " << w_min << " at r/h = " << q_min
                                         << ", |W_min|/W(0) = " << std::abs(w_min) / w0);
  CHECK(q_min == turgor::test::approx(1.8).epsilon(1e-6));
  CHECK(w_min == turgor::test::approx(-19.0 / 12000.0 * 15.0 / (7.0 * turgor::pi)).epsilon(1e-10));
  CHECK(std::abs(w_min) / w0 == turgor::test::approx(19.0 / 8000.0).epsilon(1e-10));
  CHECK(std::abs(w_min) < 2.5e-3 * w0);
}

TEST_CASE("quartic: dW/dr is positive between r/h = 1.8 and 2") {
  const QuarticKernel k{};
  for (const double h : {1.0e-3, 1.0}) {
    auto dw = [&](double q) { return k.derivative(q * h, h); };
    const double root = bisect(dw, 1.7, 1.95);
    MESSAGE("quartic kernel: dW/dr changes sign at r/h = " << std::setprecision(17) << root
                                                           << " (h = " << h << ")");
    CHECK(root == turgor::test::approx(1.8).epsilon(1e-13));
    CHECK(root == turgor::test::approx(QuarticKernel::rising_tail_start).epsilon(1e-13));
    for (int i = 1; i < 10000; ++i) {
      const double q_falling = (1.8 - 1e-6) * i / 10000.0;
      const double q_rising = 1.8 + 1e-6 + (0.2 - 2e-6) * i / 10000.0;
      INFO("q_falling = " << q_falling << ", q_rising = " << q_rising);
      CHECK(dw(q_falling) < 0.0);
      CHECK(dw(q_rising) > 0.0);
    }
    // A double root at the edge: W and dW/dr both reach 0 at r = 2h.
    CHECK(std::abs(dw(2.0 - 1e-8)) < 1e-7 * k.value(0.0, h) / h);
  }
}

namespace {

// M = -sum_j A F(r_j) y_j^2 over the points of a lattice around a particle at the origin
// (A the area per point, F = (1/r) dW/dr): the share of a uniform pressure that the symmetric
// SPH pressure force (A.10) carries across a line of the lattice. In the continuum it is 1
// (-integral of F y^2 over the plane = integral of W = 1, by parts); on the lattice it is not
// (docs/transport.md §3: the cell's pressure stands 1/M above Young-Laplace). The lattices
// below have unit area per point (A = 1) and h is in their length unit.
double lattice_moment(const std::vector<turgor::Vec2>& points, double h) {
  const QuarticKernel k;
  double m = 0.0;
  for (const turgor::Vec2& d : points) {
    const double r = d.norm();
    if (r == 0.0 || r >= QuarticKernel::support_radius * h) continue;
    m -= (k.derivative(r, h) / r) * d.y() * d.y();
  }
  return m;
}

// A square lattice of unit spacing around the origin, each point displaced by up to
// `displacement` per axis (uniformly, from `rng`); the origin stays put.
std::vector<turgor::Vec2> square_lattice(int n, double displacement = 0.0,
                                         std::mt19937_64* rng = nullptr) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<turgor::Vec2> p;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) {
      turgor::Vec2 x(static_cast<double>(i), static_cast<double>(j));
      if (rng != nullptr && (i != 0 || j != 0)) {
        const double dx = u(*rng);  // two statements: the draws' order is fixed
        const double dy = u(*rng);
        x += displacement * turgor::Vec2(dx, dy);
      }
      p.push_back(x);
    }
  return p;
}

double square_lattice_moment(double h_over_dx) {
  const int n = static_cast<int>(std::ceil(QuarticKernel::support_radius * h_over_dx)) + 1;
  return lattice_moment(square_lattice(n), h_over_dx);
}

// A hexagonal lattice of unit area per point (spacing a = sqrt(2/sqrt 3)).
double hexagonal_lattice_moment(double h_over_dx) {
  const double a = std::sqrt(2.0 / std::sqrt(3.0));
  const int n = static_cast<int>(std::ceil(QuarticKernel::support_radius * h_over_dx / a)) + 2;
  std::vector<turgor::Vec2> p;
  for (int j = -n; j <= n; ++j)
    for (int i = -n; i <= n; ++i)
      p.emplace_back(a * (static_cast<double>(i) + (j % 2 != 0 ? 0.5 : 0.0)),
                     a * std::sqrt(3.0) / 2.0 * static_cast<double>(j));
  return lattice_moment(p, h_over_dx);
}

}  // namespace

TEST_CASE("quartic: the kernel gradient's second moment on a lattice, 0.9775 at h = 1.3 dx, tends to 1") {
  // 0.977502 from a separate implementation of the polynomial (Python, the lattice sum written
  // out); the cell's fluid starts on this lattice at h0 = 1.3 dx (cell/setup.hpp).
  CHECK(square_lattice_moment(1.3) == doctest::Approx(0.977502).epsilon(2e-6));
  // The continuum limit, approached with oscillations: 1.0026 at h = 3 dx, 1.0020 at 4, 1.0008
  // at 6.
  CHECK(std::abs(square_lattice_moment(3.0) - 1.0) < 3e-3);
  CHECK(std::abs(square_lattice_moment(6.0) - 1.0) < 1e-3);
  const double deficit_at_1_3 = std::abs(square_lattice_moment(1.3) - 1.0);
  CHECK(std::abs(square_lattice_moment(6.0) - 1.0) < deficit_at_1_3 / 10.0);
  // Another lattice, another moment (the separate implementation: 1.0206 at 1.3 dx).
  CHECK(hexagonal_lattice_moment(1.3) == doctest::Approx(1.0206).epsilon(1e-4));
  // A disordered square lattice keeps the square one's moment on average: every point but the
  // centre displaced by up to 0.1 dx per axis. One draw scatters by about 0.033, so the mean of
  // 2,000 has a standard error of about 7e-4; the bound, 3e-3, is four of them, whatever the
  // standard library's uniform distribution draws.
  std::mt19937_64 rng(7);
  constexpr int draws = 2000;
  double mean = 0.0;
  for (int draw = 0; draw < draws; ++draw)
    mean += lattice_moment(square_lattice(5, 0.1, &rng), 1.3) / draws;
  CHECK(std::abs(mean - 0.977502) < 3e-3);
}

TEST_CASE("square_lattice_gradient_moment: the library's moment against this file's lattice sum") {
  // The cell divides A.10 by this value with pressure_moment_correction (cell/parameters.hpp).
  for (const double h : {0.8, 1.0, 1.3, 1.6, 2.2, 3.0, 6.0})
    CHECK(turgor::square_lattice_gradient_moment<QuarticKernel>(h) ==
          doctest::Approx(square_lattice_moment(h)).epsilon(1e-13));
  CHECK(turgor::square_lattice_gradient_moment<QuarticKernel>(1.3) == doctest::Approx(0.977502).epsilon(2e-6));
  // Bad input is named, never summed: h/dx outside (0, 100].
  CHECK_THROWS_AS((void)turgor::square_lattice_gradient_moment<QuarticKernel>(0.0), turgor::ParameterError);
  CHECK_THROWS_AS((void)turgor::square_lattice_gradient_moment<QuarticKernel>(-1.0), turgor::ParameterError);
  CHECK_THROWS_AS((void)turgor::square_lattice_gradient_moment<QuarticKernel>(std::nan("")), turgor::ParameterError);
  CHECK_THROWS_AS((void)turgor::square_lattice_gradient_moment<QuarticKernel>(101.0), turgor::ParameterError);
}

TEST_CASE_TEMPLATE("square_lattice_gradient_moment tends to the continuum's 1 for every kernel", K,
                   turgor::QuarticKernel, turgor::CubicSplineKernel, turgor::WendlandC2Kernel) {
  // -integral of F y^2 over the plane is the integral of W, 1, whatever the kernel; the lattice
  // sum approaches it as the support covers more lattice points.
  const double coarse = std::abs(turgor::square_lattice_gradient_moment<K>(1.3) - 1.0);
  const double fine = std::abs(turgor::square_lattice_gradient_moment<K>(8.0) - 1.0);
  MESSAGE(std::string(K::name) << ": |M - 1| " << coarse << " at h = 1.3 dx, " << fine << " at 8 dx");
  CHECK(fine < 2e-3);
  CHECK(fine < coarse / 10.0);
}
