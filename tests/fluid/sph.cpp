#include "turgor/fluid/sph.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <cmath>
#include <random>
#include <vector>

#include "turgor/kernels/quartic.hpp"

using turgor::Vec2;

namespace {
/// Square lattice of spacing dx, (2n+1)^2 points centred on the origin (index 0 = centre).
std::vector<Vec2> lattice(int n, double dx) {
  std::vector<Vec2> p{Vec2::Zero()};
  for (int j = -n; j <= n; ++j)
    for (int i = -n; i <= n; ++i)
      if (i != 0 || j != 0) p.emplace_back(i * dx, j * dx);
  return p;
}
}  // namespace

TEST_CASE("A.10: the pressure pair term is antisymmetric and 1/Z-scaled") {
  const double s = turgor::sph::pressure_factor(2e5, 1000.0, 1.5e5, 1001.0, 1e-4);
  CHECK(s == turgor::test::approx(-(2e5 / 1e6 + 1.5e5 / (1001.0 * 1001.0)) / 1e-4));
  CHECK(turgor::sph::pressure_factor(1.5e5, 1001.0, 2e5, 1000.0, 1e-4) == turgor::test::approx(s));
  CHECK(turgor::sph::pressure_factor(2e5, 1000.0, 1.5e5, 1001.0, 2e-4) == turgor::test::approx(0.5 * s));
}

TEST_CASE("A.10 on a uniform lattice: a linear pressure field gives a = -grad P / rho") {
  // The symmetric pair sum approximates the gradient: sum_j m_j (P_i + P_j)/rho^2 (1/Z) grad W
  // -> grad P / rho (the P_i part cancels by symmetry, the P_j part is the SPH gradient, and Z
  // cancels against m = rho dx^2 Z). A wrong sign, a lost P_j or a wrong 1/Z fails it. A
  // uniform field is the special case grad P = 0.
  const double dx = 5e-6, h = 1.3 * dx, rho = 1000.0, p0 = 2e5, z = 1e-4;
  const Vec2 g(3e9, -1e9);  // grad P [Pa/m]
  const double m = rho * dx * dx * z;
  const turgor::QuarticKernel w{};
  const auto pts = lattice(4, dx);
  const auto pressure = [&](const Vec2& x) { return p0 + g.dot(x - pts[0]); };
  Vec2 a = Vec2::Zero();
  Vec2 a_uniform = Vec2::Zero();
  Vec2 mg = Vec2::Zero();  // the lattice's own first moment applied to g: dx^2 sum (g.x_ji) grad W
  double scale = 0.0;
  for (std::size_t j = 1; j < pts.size(); ++j) {
    const Vec2 x = pts[0] - pts[j];
    const Vec2 grad = w.gradient(x, x.norm(), h);
    a += m * turgor::sph::pressure_factor(pressure(pts[0]), rho, pressure(pts[j]), rho, z) * grad;
    mg += dx * dx * g.dot(pts[j] - pts[0]) * grad;
    const Vec2 term = m * turgor::sph::pressure_factor(p0, rho, p0, rho, z) * grad;
    a_uniform += term;
    scale += term.norm();
  }
  MESSAGE("lattice gradient " << a.transpose() << ", -grad P / rho " << (-g / rho).transpose());
  // Exact on the lattice: a = -(1/rho) M g, M the lattice's first kernel moment.
  CHECK((a + mg / rho).norm() < 1e-9 * a.norm());
  // M is the identity up to the quartic kernel's lattice sum error at h = 1.3 dx (2.3 %).
  CHECK((mg - g).norm() < 0.03 * g.norm());
  CHECK(a_uniform.norm() < 1e-12 * scale);
}

TEST_CASE("A.15 on a uniform lattice: a uniform dilation v = e x gives d rho*/dt -> -2 e rho*") {
  // rho* = Z rho = m / dx^2 for the lattice; the exact divergence of v = e x is 2e. The lattice
  // sum is a quadrature of the kernel's first moment: it approaches the exact value as h/dx
  // grows (2.2 % low at the h0 = 1.3 dx the cell uses).
  const double dx = 5e-6, z = 1e-4, rho = 1000.0, e = 10.0;  // e in 1/s
  const double m = rho * dx * dx * z, rho_star = m / (dx * dx);
  const turgor::QuarticKernel w{};
  const auto relative_error = [&](double h_over_dx) {
    const double h = h_over_dx * dx;
    double rate = 0.0;
    for (const Vec2& p : lattice(6, dx)) {
      if (p.squaredNorm() == 0.0) continue;
      const Vec2 x = -p;         // x_i - x_j with i at the origin
      const Vec2 v_ij = e * x;   // v_i - v_j for v = e x
      rate += turgor::sph::continuity_term(m, v_ij, w.gradient(x, x.norm(), h));
    }
    return std::abs(rate / (-2.0 * e * rho_star) - 1.0);
  };
  const double e13 = relative_error(1.3), e20 = relative_error(2.0);
  MESSAGE("lattice divergence error: " << e13 << " at h = 1.3 dx, " << e20 << " at h = 2 dx");
  CHECK(e13 < 0.03);
  CHECK(e20 < e13);
}

TEST_CASE("A.11: viscosity damps relative motion (dW/dr < 0) and scales as (mu_i + mu_j)/(rho_i rho_j Z)") {
  const turgor::QuarticKernel w{};
  const double r = 4e-6, h = 6.5e-6;
  const double f = turgor::sph::viscous_factor(0.05, 0.05, 1000.0, 1000.0, 1e-4, r, w.derivative(r, h));
  CHECK(f < 0.0);  // a_i += m_j f v_ij opposes v_ij
  CHECK(turgor::sph::viscous_factor(0.1, 0.1, 1000.0, 1000.0, 1e-4, r, w.derivative(r, h)) == turgor::test::approx(2.0 * f));
}

TEST_CASE("A.14: density rate from the 2-D rate, the height change and the mass change") {
  const double rho = 1000.0, m = 2.4e-12, z = 1e-4;
  // only the 2-D term: d rho/dt = (1/Z) d rho*/dt
  CHECK(turgor::sph::density_rate(rho, m, z, 5.0, 0.0, 0.0) == turgor::test::approx(5.0 / z));
  // a growing height at fixed rho* dilutes: -rho/Z dZ/dt
  CHECK(turgor::sph::density_rate(rho, m, z, 0.0, 1e-3, 0.0) == turgor::test::approx(-rho / z * 1e-3));
  // mass inflow at fixed volume raises the density in proportion: rho/m dm/dt
  CHECK(turgor::sph::density_rate(rho, m, z, 0.0, 0.0, 1e-15) == turgor::test::approx(rho / m * 1e-15));
}

TEST_CASE("pair-loop forms: the division-free factors equal A.10 and A.11's, to a few ulps") {
  // Random apple-like states: P around 0.2 MPa (either sign of P - P_T), rho within 30 % of
  // rho0, Z from 1 um to 1 m, r inside the quartic support.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const turgor::QuarticKernel kernel{};
  for (int n = 0; n < 10000; ++n) {
    const double p_i = -2e5 + 6e5 * u(rng), p_j = -2e5 + 6e5 * u(rng);
    const double rho_i = 700.0 + 600.0 * u(rng), rho_j = 700.0 + 600.0 * u(rng);
    const double z = std::pow(10.0, -6.0 + 6.0 * u(rng));
    const double mu = 0.05 * u(rng);
    const double h = 6e-6, r = 2.0 * h * (0.01 + 0.98 * u(rng));
    const double reference_s = turgor::sph::pressure_factor(p_i, rho_i, p_j, rho_j, z);
    const double s = turgor::sph::pressure_factor_from_terms(turgor::sph::pressure_term(p_i, rho_i),
                                                             turgor::sph::pressure_term(p_j, rho_j), 1.0 / z);
    // (The sum of two terms of either sign can cancel: compare on the scale of the terms.)
    const double s_scale = (std::abs(p_i) / (rho_i * rho_i) + std::abs(p_j) / (rho_j * rho_j)) / z;
    CHECK(s == turgor::test::approx(reference_s).epsilon(1e-15).scale(4e-15 * s_scale));
    const double dwdr = kernel.derivative(r, h);
    const double reference_v = turgor::sph::viscous_factor(mu, mu, rho_i, rho_j, z, r, dwdr);
    const double v = turgor::sph::viscous_factor_from_inverses(
        2.0 * mu / z, 1.0 / rho_i, 1.0 / rho_j, turgor::KernelGradientFactor<turgor::QuarticKernel>(h)(r));
    // dW/dr has a root at r = 1.8 h: there the factor itself is near zero.
    CHECK(v == turgor::test::approx(reference_v).epsilon(1e-13).scale(1e-13 * std::abs(2.0 * mu / z / (rho_i * rho_j)) *
                                                                  kernel.value(0.0, h) / (h * h)));
  }
}
