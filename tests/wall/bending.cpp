#include "turgor/wall/bending.hpp"

#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <cmath>
#include <random>
#include <vector>

using turgor::Vec2;

namespace {
std::vector<Vec2> regular_polygon(int n, double r) {
  std::vector<Vec2> v;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * turgor::pi * k / n;
    v.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return v;
}
}  // namespace

TEST_CASE("bending vanishes at the reference angle (a regular n-gon, reference 2 pi / n)") {
  const int n = 96;
  const auto poly = regular_polygon(n, 80e-6);
  const turgor::TangentBending b(2e-9, 2 * turgor::pi / n);
  for (int k = 0; k < n; ++k) {
    const auto f = b.forces(poly[(k + n - 1) % n], poly[k], poly[(k + 1) % n]);
    CHECK(f.middle.norm() < 1e-12 * 2e-9 / 5e-6);
    CHECK(f.previous.norm() < 1e-12 * 2e-9 / 5e-6);
  }
}

TEST_CASE("bending restores toward the reference angle") {
  // Path x0 -> x1 -> x2 left to right. A straight path has theta = 0 < theta_ref: the middle
  // particle is pushed down, the side that makes the path turn left (positive theta). A middle
  // particle pulled down by more than the reference makes theta > theta_ref and is pushed up.
  const double theta_ref = 2 * turgor::pi / 96;
  const turgor::TangentBending b(2e-9, theta_ref);
  const Vec2 x0(-1e-6, 0), x1(0, 0), x2(1e-6, 0);
  const auto straight = b.forces(x0, x1, x2);
  CHECK(straight.middle.y() < 0.0);
  CHECK(std::abs(straight.middle.x()) < 1e-12 * std::abs(straight.middle.y()));
  const Vec2 x1_bent(0, -0.3e-6);
  CHECK(turgor::turning_angle(x0, x1_bent, x2) > theta_ref);
  const auto bent = b.forces(x0, x1_bent, x2);
  CHECK(bent.middle.y() > 0.0);
  // moving along the force lowers the energy
  const double e0 = b.energy(turgor::turning_angle(x0, x1_bent, x2));
  const Vec2 moved = x1_bent + 1e-3 * 1e-6 * bent.middle.normalized();
  CHECK(b.energy(turgor::turning_angle(x0, moved, x2)) < e0);
}

TEST_CASE("bending forces are the gradient of U = -2 k_b ln cos(dtheta/2), sum to zero, no torque") {
  std::mt19937 rng(12345);
  MESSAGE("seed 12345");
  std::uniform_real_distribution<double> u(-0.4e-6, 0.4e-6);
  const turgor::TangentBending b(2e-9, 0.065);
  for (int trial = 0; trial < 20; ++trial) {
    Vec2 x[3] = {Vec2(-1e-6 + u(rng), u(rng)), Vec2(u(rng), u(rng)), Vec2(1e-6 + u(rng), 0.3e-6 + u(rng))};
    const auto f = b.forces(x[0], x[1], x[2]);
    const Vec2 fs[3] = {f.previous, f.middle, f.next};
    CHECK((fs[0] + fs[1] + fs[2]).norm() < 1e-9 * fs[1].norm());
    double torque = 0;
    for (int p = 0; p < 3; ++p) torque += turgor::cross(x[p], fs[p]);
    CHECK(std::abs(torque) < 1e-9 * fs[1].norm() * 1e-6);
    for (int p = 0; p < 3; ++p) {
      for (int c = 0; c < 2; ++c) {
        const double d = 1e-12;
        Vec2 xp[3] = {x[0], x[1], x[2]}, xm[3] = {x[0], x[1], x[2]};
        xp[p][c] += d;
        xm[p][c] -= d;
        const double ep = b.energy(turgor::turning_angle(xp[0], xp[1], xp[2]));
        const double em = b.energy(turgor::turning_angle(xm[0], xm[1], xm[2]));
        CHECK(fs[p][c] == turgor::test::approx(-(ep - em) / (2 * d)).epsilon(1e-5).scale(1e-6 * fs[1].norm()));
      }
    }
    // outer particle magnitude is A.7's k_b tan(dtheta/2) / L
    const double theta = turgor::turning_angle(x[0], x[1], x[2]);
    const double l1 = (x[1] - x[0]).norm();
    CHECK(f.previous.norm() == turgor::test::approx(std::abs(2e-9 * std::tan(0.5 * (theta - 0.065))) / l1));
  }
}
