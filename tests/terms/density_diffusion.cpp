// delta-SPH density diffusion (terms/density_diffusion.hpp): nothing at uniform density, the
// volume-weighted density sum kept, the flow from dense to sparse.
#include "turgor/terms/density_diffusion.hpp"

#include <doctest/doctest.h>

#include <vector>

TEST_CASE("DensityDiffusion: zero at uniform density, antisymmetric with volume weights, dense to sparse") {
  const std::vector<double> rho{1000.0, 1000.0, 1030.0};
  std::vector<double> inv;
  for (double r : rho) inv.push_back(1.0 / r);
  const std::vector<double> m{2e-12, 2.2e-12, 1.9e-12};
  const turgor::DensityDiffusion d{rho.data(), inv.data(), m.data(), -2.0 * 0.1 * 4e-6 * 77.0 * 1e-4};
  const double f = -3.0e20;  // (1/r) dW/dr < 0 inside the support
  const turgor::SphPair uniform{0, 1, f, turgor::Vec2(1e-6 * f, 0.0), turgor::Vec2::Zero()};
  const auto e0 = d.density_exchange(uniform);
  CHECK(e0.to_i == 0.0);
  CHECK(e0.to_j == 0.0);
  const turgor::SphPair dense{0, 2, f, turgor::Vec2(1e-6 * f, 0.0), turgor::Vec2::Zero()};
  const auto e = d.density_exchange(dense);
  CHECK(e.to_i > 0.0);  // particle 0 is sparser than 2: its density rises
  CHECK(e.to_j < 0.0);
  // sum_i V_i d rho_i/dt = 0 for the pair, V = m / rho
  const double v_sum = m[0] * inv[0] * e.to_i + m[2] * inv[2] * e.to_j;
  CHECK(std::abs(v_sum) <= 1e-12 * std::abs(m[0] * inv[0] * e.to_i));
}
