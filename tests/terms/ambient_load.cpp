// The ambient pressure's load on the wall (terms/ambient_load.hpp) against the derivative of
// its energy P_amb Z (|A| - r0 P), taken here by central differences of the shoelace area and
// the perimeter written out below.
#include "turgor/terms/ambient_load.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "turgor/core/types.hpp"

namespace {

double perimeter(const std::vector<turgor::Vec2>& x) {
  double p = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) p += (x[(k + 1) % x.size()] - x[k]).norm();
  return p;
}

double shoelace(const std::vector<turgor::Vec2>& x) {
  double a = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const auto& p = x[k];
    const auto& q = x[(k + 1) % x.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

std::vector<turgor::Vec2> wobbly_polygon(int n, unsigned seed, bool clockwise) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> wobble(0.7, 1.3);
  std::vector<turgor::Vec2> x;
  for (int k = 0; k < n; ++k) {
    const double t = (clockwise ? -1.0 : 1.0) * 2.0 * turgor::pi * k / n;
    const double r = 50e-6 * wobble(rng);
    x.emplace_back(r * std::cos(t), r * std::sin(t));
  }
  return x;
}

}  // namespace

TEST_CASE("AmbientLoad: F_k = -P_amb Z d(|A| - r0 P)/dx_k, summing to zero, for either orientation") {
  const double p_amb = 101.325e3, z = 100e-6, r0 = 2e-6;
  for (bool clockwise : {false, true}) {
    const auto x = wobbly_polygon(24, 7, clockwise);
    const double orientation = shoelace(x) < 0.0 ? -1.0 : 1.0;
    CHECK(orientation == (clockwise ? -1.0 : 1.0));
    const turgor::AmbientLoad load{0.5 * orientation * p_amb * z, p_amb * z * r0};
    const std::size_t n = x.size();
    turgor::Vec2 total = turgor::Vec2::Zero();
    for (std::size_t k = 0; k < n; ++k) {
      const auto f = load.forces(x[(k + n - 1) % n], x[k], x[(k + 1) % n]);
      CHECK(f.previous.norm() == 0.0);
      CHECK(f.next.norm() == 0.0);
      total += f.middle;
      // -P Z grad_k (|A| - r0 P) by central differences
      const double h = 1e-9;
      turgor::Vec2 grad;
      for (int c = 0; c < 2; ++c) {
        auto xp = x, xm = x;
        xp[k][c] += h;
        xm[k][c] -= h;
        const auto energy = [&](const auto& y) { return std::abs(shoelace(y)) - r0 * perimeter(y); };
        grad[c] = (energy(xp) - energy(xm)) / (2.0 * h);
      }
      const turgor::Vec2 expected = -p_amb * z * grad;
      CHECK((f.middle - expected).norm() <= 1e-6 * expected.norm());
    }
    CHECK(total.norm() <= 1e-12 * p_amb * z * 50e-6);
  }
}
