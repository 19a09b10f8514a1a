#include "turgor/kernels/wendland_c2.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <cmath>

#include "conformance.hpp"

TEST_CASE_TEMPLATE_INVOKE(kernel_conformance, turgor::WendlandC2Kernel);

namespace {

using turgor::WendlandC2Kernel;

double textbook_value(double q) {
  if (q >= 2.0) return 0.0;
  return 7.0 / (4.0 * turgor::pi) * std::pow(1.0 - 0.5 * q, 4) * (2.0 * q + 1.0);
}

}  // namespace

TEST_CASE("Wendland C2: closed form and special values") {
  const WendlandC2Kernel k{};
  for (const double h : {1.0e-3, 1.0, 2.0}) {
    const double s = 7.0 / (4.0 * turgor::pi * h * h);
    CHECK(k.value(0.0, h) == turgor::test::approx(s).epsilon(1e-15));
    CHECK(k.value(h, h) == turgor::test::approx(s * 3.0 / 16.0).epsilon(1e-15));
    CHECK(k.derivative(h, h) == turgor::test::approx(-5.0 * s / (8.0 * h)).epsilon(1e-15));
    for (int i = 0; i <= 2200; ++i) {
      const double q = i / 1000.0;
      INFO("q = " << q << ", h = " << h);
      CHECK(std::abs(k.value(q * h, h) - textbook_value(q) / (h * h)) < 1e-14 * s);
    }
  }
}

TEST_CASE("Wendland C2: strictly positive and strictly decreasing inside the support") {
  const WendlandC2Kernel k{};
  const double h = 0.01;
  double previous = k.value(0.0, h);
  for (int i = 1; i < 20000; ++i) {
    const double r = 2.0 * h * i / 20000.0;
    const double w = k.value(r, h);
    INFO("r/h = " << r / h);
    CHECK(w > 0.0);
    CHECK(w < previous);
    CHECK(k.derivative(r, h) < 0.0);
    previous = w;
  }
  // dW/dr / r is finite as r -> 0 (the gradient has no 1/r singularity): -5 sigma / h^4.
  const double r = 1e-9 * h;
  CHECK(k.derivative(r, h) / r ==
        turgor::test::approx(-5.0 * 7.0 / (4.0 * turgor::pi) / (h * h * h * h)).epsilon(1e-8));
}
