// The water network and its integrator (turgor/transport/): conservation by construction,
// the bookkeeping of evaporation, and the closed-form solution of the discrete diffusion
// equation of a row of cells (its eigen-expansion), with the cells' capacity from a round-cell
// law written out in the tests (tests/support/round_cell_oracle.hpp), not taken from the library.
#include <doctest/doctest.h>

#include "../support/approx.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "turgor/materials/apple.hpp"
#include "turgor/core/error.hpp"
#include "turgor/tissue/layout.hpp"
#include "turgor/fluid/height.hpp"
#include "turgor/transport/equilibrium_law.hpp"
#include "turgor/transport/network.hpp"
#include "turgor/transport/round_cell_law.hpp"
#include "turgor/transport/surface.hpp"
#include "turgor/transport/water_potential.hpp"
#include "turgor/transport/water_transport.hpp"

#include "../support/round_cell_oracle.hpp"

namespace tt = turgor::transport;

namespace {

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

// A nonlinear cell: a linear wall of capacity C about W0 plus a concentrating solute (van 't
// Hoff), psi = (W - W0)/C + Pi0 W0/W.
struct Law {
  double w0, pi0, capacity;
  [[nodiscard]] tt::CellPotential potential(int, double w) const {
    return {(w - w0) / capacity + tt::osmotic_potential(pi0, w0, w), 1.0 / capacity - pi0 * w0 / (w * w)};
  }
};

}  // namespace

TEST_CASE("water potential, activity and vapour: textbook values") {
  // Saturation vapour pressure against the IAPWS-95 values (3169.9 Pa at 25 degC, 12352 Pa at
  // 50 degC, from the steam tables): Buck's fit within 0.3 %.
  CHECK(std::abs(tt::saturation_vapour_pressure(298.15) / 3169.9 - 1.0) < 3e-3);
  CHECK(std::abs(tt::saturation_vapour_pressure(323.15) / 12352.0 - 1.0) < 3e-3);
  // psi of air at RH 0.99 and 20 degC: about -1.36 MPa (R T ln(a_w) / Vw; Nobel's table).
  CHECK(tt::water_potential_of_activity(0.99, 293.15) == turgor::test::approx(-1.36e6).epsilon(5e-3));
  CHECK(tt::water_activity(tt::water_potential_of_activity(0.7, 300.0), 300.0) == turgor::test::approx(0.7).epsilon(1e-13));
  CHECK(tt::water_activity(0.0, 300.0) == 1.0);
  CHECK(tt::osmotic_potential(-200e3, 2.0, 1.0) == turgor::test::approx(-400e3));
  CHECK_THROWS_AS((void)tt::water_activity(0.0, 200.0), turgor::ParameterError);
  CHECK_THROWS_AS((void)tt::water_potential_of_activity(0.0, 300.0), turgor::ParameterError);
  CHECK_THROWS_AS((void)tt::water_potential_of_activity(1.2, 300.0), turgor::ParameterError);
  CHECK_THROWS_AS((void)tt::osmotic_potential(1.0, 1.0, 1.0), turgor::ParameterError);
  CHECK_THROWS_AS((void)tt::osmotic_potential(-1.0, 1.0, 0.0), turgor::ParameterError);
  const tt::VapourExchange air{300.0, 0.5};
  CHECK(air.drive(air.equilibrium_potential()).value == turgor::test::approx(0.0).scale(1e-3));
  // de/dpsi against a central difference.
  const double psi = -2e6, d = 1e2;
  const double fd = (air.drive(psi + d).value - air.drive(psi - d).value) / (2 * d);
  CHECK(air.drive(psi).derivative == turgor::test::approx(fd).epsilon(1e-6));
}

TEST_CASE("hexagonal network: walls, surfaces, faces") {
  const auto layout = turgor::block_layout(10, 10, 80e-6);
  const double perimeter = 457e-6, z = 100e-6, lp = 1e-13, hm = 0.03;
  const auto net = tt::hexagonal_network(layout, perimeter, z, lp, hm);
  CHECK(static_cast<int>(net.edges.size()) == turgor::shared_edge_count(layout));
  const double side = perimeter / 6.0;
  CHECK(net.edges[0].conductance == turgor::test::approx(1000.0 * 0.5 * lp * side * z));
  int exposed_cells = 0;
  for (int i = 0; i < layout.cell_count(); ++i) {
    const bool boundary = layout.layer[static_cast<std::size_t>(i)] == 0;
    CHECK((net.surface[static_cast<std::size_t>(i)] > 0.0) == boundary);
    exposed_cells += boundary;
    // Exposed edges = 6 - neighbours.
    const double edges = 6.0 - static_cast<double>(layout.neighbours[static_cast<std::size_t>(i)].size());
    if (edges > 0) CHECK(net.surface[static_cast<std::size_t>(i)] == turgor::test::approx(hm * edges * side * z));
    else CHECK(net.surface[static_cast<std::size_t>(i)] == 0.0);
  }
  CHECK(exposed_cells == 36);
  const auto slab = tt::hexagonal_network(layout, perimeter, z, lp, hm, tt::EvaporatingFaces::top);
  for (int i = 0; i < layout.cell_count(); ++i) {
    const bool top = layout.positions[static_cast<std::size_t>(i)].row == 9;
    CHECK((slab.surface[static_cast<std::size_t>(i)] > 0.0) == top);
    if (top) CHECK(slab.surface[static_cast<std::size_t>(i)] == turgor::test::approx(hm * 2 * side * z));
  }
  tt::WaterNetwork bad = net;
  bad.edges[3].conductance = -1.0;
  CHECK_THROWS_AS(bad.validate(), turgor::ParameterError);
  bad = net;
  bad.edges[0].b = 500;
  CHECK_THROWS_AS(bad.validate(), turgor::ParameterError);
}

TEST_CASE("transport between cells conserves water to 1e-12 and equalises the potential") {
  const auto layout = turgor::block_layout(5, 6, 80e-6);
  auto net = tt::hexagonal_network(layout, 457e-6, 100e-6, 1e-13, 0.0);  // no evaporation
  const int n = layout.cell_count();
  tt::LinearWaterLaw law;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  std::vector<double> w(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    law.reference_water.push_back(1e-9);
    law.reference_potential.push_back(0.0);
    law.capacity.push_back(1e-15 * u(rng));  // unequal cells
    w[static_cast<std::size_t>(i)] = 1e-9 * u(rng);
  }
  const double total0 = sum(w);
  tt::WaterTransport transport(net, law, tt::LinearExchange{});
  for (int k = 0; k < 20; ++k) {
    transport.advance(w, 200.0 * (k + 1));
    CHECK(std::abs(sum(w) - total0) <= 1e-12 * total0);
  }
  CHECK(transport.totals().evaporated == 0.0);
  transport.advance(w, 2e6);  // ~100 of the block's slowest time scales (~2e4 s)
  CHECK(std::abs(sum(w) - total0) <= 1e-12 * total0);
  // Equilibrium: one potential everywhere, the one that holds the total water.
  double cap = 0.0, held = 0.0;
  for (int i = 0; i < n; ++i) {
    cap += law.capacity[static_cast<std::size_t>(i)];
    held += law.reference_water[static_cast<std::size_t>(i)];
  }
  const double psi_eq = (total0 - held) / cap;
  for (int i = 0; i < n; ++i)
    CHECK(law.potential(i, w[static_cast<std::size_t>(i)]).psi == turgor::test::approx(psi_eq).scale(1.0).epsilon(1e-6));
}

TEST_CASE("evaporation bookkeeping: water lost equals the integral of the surface flux") {
  // A 6 x 6 block in air at 40 % RH, cells with a concentrating solute (van 't Hoff) and a
  // linear wall: nonlinear in both the law and the surface.
  const auto layout = turgor::block_layout(6, 6, 80e-6);
  auto net = tt::hexagonal_network(layout, 457e-6, 100e-6, 1e-13, 0.03);
  std::vector<double> w(static_cast<std::size_t>(layout.cell_count()), 1.6e-9);
  const double total0 = sum(w);
  tt::WaterTransport transport(net, Law{1.6e-9, -200e3, 1e-15}, tt::VapourExchange{313.15, 0.4});
  double evaporated = 0.0;
  for (int k = 0; k < 12; ++k) {
    evaporated += transport.advance(w, 50.0);
    const double lost = total0 - sum(w);
    CHECK(lost > 0.0);
    CHECK(std::abs(lost - evaporated) <= 1e-9 * lost);
    CHECK(std::abs(transport.totals().evaporated - evaporated) <= 1e-12 * evaporated);
  }
  // The outer cells are drier than the centre ones.
  const auto& layer = layout.layer;
  double outer = 0.0, inner = 0.0;
  int n_outer = 0, n_inner = 0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (layer[i] == 0) { outer += w[i]; ++n_outer; }
    if (layer[i] == 2) { inner += w[i]; ++n_inner; }
  }
  CHECK(outer / n_outer < inner / n_inner);
}

TEST_CASE("membranes that close as their cell dries: the series conductance, conservation, a slower interior") {
  // Two cells by hand: f(X) = exp(-b (1/X - 1/X0)) per membrane, two membranes in series give
  // G 2 f_a f_b / (f_a + f_b).
  const tt::LinearWaterLaw law{{1.6e-9, 0.4e-9}, {0.0, -3e6}, {1e-15, 1e-15}};
  tt::WaterNetwork two;
  two.edges = {{0, 1, 4e-19}};
  two.surface = {0.0, 0.0};
  two.membranes = {0.5, 5.25, {1.6e-9, 1.6e-9}};
  const std::vector<double> w{1.6e-9, 0.4e-9};
  std::vector<double> rate(2);
  tt::WaterTransport t2(two, law, tt::LinearExchange{});
  (void)t2.rates(w, rate);
  const auto f = [](double x) { return std::exp(-0.5 * (1.0 / (5.25 * x) - 1.0 / 5.25)); };
  const double g = 4e-19 * 2.0 * f(1.0) * f(0.25) / (f(1.0) + f(0.25));
  CHECK(rate[1] == turgor::test::approx(g * (0.0 - (-3e6))).epsilon(1e-12));
  CHECK(rate[0] == turgor::test::approx(-rate[1]).epsilon(1e-15));
  // The block of the bookkeeping test with closing membranes: water lost is still the
  // evaporation integral, the total is conserved without a surface, and the interior keeps
  // more water than with constant membranes (the dry outer layer passes less).
  const auto layout = turgor::block_layout(6, 6, 80e-6);
  const auto n = static_cast<std::size_t>(layout.cell_count());
  const auto run = [&](double b) {
    auto net = tt::hexagonal_network(layout, 457e-6, 100e-6, 1e-13, 0.03);
    net.membranes = {b, 5.25, std::vector<double>(n, 1.6e-9)};
    std::vector<double> wk(n, 1.6e-9);
    const double total0 = sum(wk);
    tt::WaterTransport transport(net, Law{1.6e-9, -200e3, 1e-15}, tt::VapourExchange{313.15, 0.4});
    double evaporated = 0.0;
    for (int k = 0; k < 12; ++k) {
      evaporated += transport.advance(wk, 50.0);
      CHECK(std::abs((total0 - sum(wk)) - evaporated) <= 1e-9 * (total0 - sum(wk)));
    }
    double inner = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      if (layout.layer[i] == 2) inner += wk[i];
    return inner;
  };
  const double inner_constant = run(0.0), inner_closing = run(0.5);
  MESSAGE("interior water: constant membranes " << inner_constant << " kg, closing (b = 0.5) " << inner_closing);
  CHECK(inner_closing > inner_constant);
  auto closed = tt::hexagonal_network(layout, 457e-6, 100e-6, 1e-13, 0.0);
  closed.membranes = {0.5, 5.25, std::vector<double>(n, 1.6e-9)};
  std::vector<double> wc(n);
  for (std::size_t i = 0; i < n; ++i) wc[i] = (0.2 + 0.8 * static_cast<double>(i % 5) / 4.0) * 1.6e-9;
  const double before = sum(wc);
  tt::WaterTransport tc(closed, Law{1.6e-9, -200e3, 1e-15}, tt::LinearExchange{});
  (void)tc.advance(wc, 1e4);
  CHECK(std::abs(sum(wc) - before) <= 1e-12 * before);
  // Refused: a negative b, a missing fresh water.
  tt::WaterNetwork bad = two;
  bad.membranes.moisture_scale = -1.0;
  CHECK_THROWS_AS(bad.validate(), turgor::ParameterError);
  bad.membranes = {0.5, 5.25, {1.6e-9}};
  CHECK_THROWS_AS(bad.validate(), turgor::ParameterError);
}

TEST_CASE("Newton's Jacobian against finite differences of the rates") {
  // A wrong Jacobian entry only slows Newton down, so no other test would see it. A 4 x 4
  // block with a nonlinear law (van 't Hoff and a linear wall), vapour exchange, and membranes
  // that close with the cells' moisture, at unequal waters: every entry of dF/dW against
  // central differences of rates().
  const auto layout = turgor::block_layout(4, 4, 80e-6);
  const auto n = static_cast<std::size_t>(layout.cell_count());
  for (const double b : {0.0, 0.3}) {
    auto net = tt::hexagonal_network(layout, 457e-6, 100e-6, 1e-13, 0.03);
    net.membranes = {b, 5.25, std::vector<double>(n, 1.6e-9)};
    tt::WaterTransport transport(net, Law{1.6e-9, -200e3, 1e-15}, tt::VapourExchange{313.15, 0.4});
    std::vector<double> w(n);
    for (std::size_t i = 0; i < n; ++i) w[i] = (0.15 + 0.85 * static_cast<double>((7 * i) % n) / static_cast<double>(n)) * 1.6e-9;
    const Eigen::MatrixXd j = transport.rate_jacobian(w);
    double largest = 0.0, worst = 0.0;
    for (std::size_t c = 0; c < n; ++c) {
      std::vector<double> up = w, down = w, ru(n), rd(n);
      const double h = 1e-6 * w[c];
      up[c] += h;
      down[c] -= h;
      (void)transport.rates(up, ru);
      (void)transport.rates(down, rd);
      for (std::size_t r = 0; r < n; ++r) {
        const double fd = (ru[r] - rd[r]) / (2.0 * h);
        largest = std::max(largest, std::abs(fd));
        worst = std::max(worst, std::abs(fd - j(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c))));
      }
    }
    CAPTURE(b);
    CHECK(largest > 0.0);
    CHECK(worst <= 1e-6 * largest);
  }
}

TEST_CASE("a row of round cells with one evaporating end: the eigen-expansion to 1e-6") {
  // The capacity of a fresh apple cell from the round-cell oracle (A.2, A.3, A.8's spring with
  // a/b = 0, A.17, van 't Hoff: tests/support/round_cell_oracle.hpp).
  turgor::CellParameters p = turgor::materials::apple(48);
  p.contraction_ratio = 0.0;
  const turgor::test::RoundCellOracle cell(p);
  const double c = cell.capacity();
  REQUIRE(c > 0.0);
  const int n = 10;
  const double g = tt::wall_conductance(1e-13, p.hexagon_perimeter / 6.0, p.height);
  const double g_surface = 0.5 * g;  // the Robin end: e = psi - psi_air, S_0 = g/2
  const double psi_air = -50e3;      // small: every cell stays turgid and linear
  tt::WaterNetwork net;
  net.surface.assign(n, 0.0);
  net.surface[0] = g_surface;
  for (int i = 0; i + 1 < n; ++i) net.edges.push_back({i, i + 1, g});
  const double w0 = cell.w0;
  tt::LinearWaterLaw law{std::vector<double>(n, w0), std::vector<double>(n, 0.0), std::vector<double>(n, c)};
  tt::TransportSettings s;
  s.tolerance = 1e-9;
  tt::WaterTransport transport(net, law, tt::LinearExchange{psi_air}, s);

  // dW/dt = -M (W - W_inf), M = (L_G + g_s e0 e0^T) / C, symmetric: W(t) = W_inf + V e^{-Lt} V^T (W0 - W_inf).
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) {
    m(i, i) += g; m(i + 1, i + 1) += g; m(i, i + 1) -= g; m(i + 1, i) -= g;
  }
  m(0, 0) += g_surface;
  m /= c;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m);
  const Eigen::VectorXd w_inf = Eigen::VectorXd::Constant(n, w0 + c * psi_air);
  const Eigen::VectorXd d0 = Eigen::VectorXd::Constant(n, w0) - w_inf;
  const double slowest = 1.0 / eig.eigenvalues().minCoeff();
  std::vector<double> w(n, w0);
  double t = 0.0;
  for (const double f : {0.01, 0.1, 0.3, 1.0, 3.0}) {
    const double target = f * slowest;
    transport.advance(w, target - t);
    t = target;
    const Eigen::VectorXd decay = (-eig.eigenvalues().array() * t).exp().matrix();
    const Eigen::VectorXd exact = w_inf + eig.eigenvectors() * decay.asDiagonal() * eig.eigenvectors().transpose() * d0;
    double err = 0.0;
    for (int i = 0; i < n; ++i) err = std::max(err, std::abs(w[static_cast<std::size_t>(i)] - exact[i]));
    CAPTURE(f);
    CAPTURE(err / d0.cwiseAbs().maxCoeff());
    CHECK(err <= 1e-6 * d0.cwiseAbs().maxCoeff());
  }
  // The water lost is the flux integral to rounding.
  CHECK(std::abs((n * w0 - sum(w)) - transport.totals().evaporated) <= 1e-9 * transport.totals().evaporated);
}

TEST_CASE("water transport refuses bad input with the parameter named") {
  tt::WaterNetwork net;
  net.surface = {0.0, 1.0};
  net.edges = {{0, 1, 1e-19}};
  tt::LinearWaterLaw law{{1e-9, 1e-9}, {0.0, 0.0}, {1e-15, 1e-15}};
  tt::WaterTransport transport(net, law, tt::LinearExchange{-1e5});
  std::vector<double> wrong(3, 1e-9);
  CHECK_THROWS_AS(transport.advance(wrong, 1.0), turgor::ParameterError);
  std::vector<double> w(2, 1e-9);
  CHECK_THROWS_AS(transport.advance(w, -1.0), turgor::ParameterError);
  std::vector<double> dry{1e-9, 0.0};
  std::vector<double> rate(2);
  CHECK_THROWS_AS((void)transport.rates(dry, rate), turgor::ParameterError);
  CHECK_THROWS_AS(tt::WaterTransport(net, law, tt::VapourExchange{300.0, 1.5}), turgor::ParameterError);
  tt::TransportSettings s;
  s.tolerance = 0.0;
  CHECK_THROWS_AS(tt::WaterTransport(net, law, tt::LinearExchange{}, s), turgor::ParameterError);
}

TEST_CASE("round_cell_slope: dP/dW of the fresh round cell along the water path, A.8 included") {
  // Against the oracle's total derivative (tests/support/round_cell_oracle.hpp): P(R, X/X0(W(R)))
  // and W(R) by central differences. With a/b = 0.5 the contraction tied to X/X0 makes it
  // negative (docs/transport.md §6.1).
  for (const double ab : {0.0, 0.5}) {
    turgor::CellParameters p = turgor::materials::apple(48);
    p.contraction_ratio = ab;
    const turgor::test::RoundCellOracle o(p);
    const double dr = 1e-6 * o.r0;
    const auto pressure = [&](double r) { return o.pressure(r, o.water(r) / o.w0); };
    const double exact = (pressure(o.r0 + dr) - pressure(o.r0 - dr)) / (o.water(o.r0 + dr) - o.water(o.r0 - dr));
    const turgor::WallIncompressibleHeight law{};
    const double phi_w = (o.x0 / o.rho_w) / (o.x0 / o.rho_w + 1.0 / o.rho_s);
    const double slope = tt::round_cell_slope(p, [&](double l) { return law.height(l, p.height); }, phi_w);
    CAPTURE(ab);
    MESSAGE("a/b " << ab << ": dP/dW " << slope << " Pa/kg, oracle " << exact);
    CHECK(slope == turgor::test::approx(exact).epsilon(1e-3));  // a 0.01 % secant against a tangent
  }
  CHECK_THROWS_AS((void)tt::round_cell_slope(turgor::materials::apple(48), [](double) { return 1e-4; }, 1.5),
                  turgor::ParameterError);
}

TEST_CASE("RoundCellWaterLaw against the round cell written out in the test oracle") {
  // W0, psi(W) along the drying path and the capacity at the fresh state, from the oracle
  // (tests/support/round_cell_oracle.hpp), which shares no code with the law; the law's table
  // interpolates linearly in steps of W0/4000. Below the water at which the round wall's
  // tension would turn compressive the law's pressure is 0 and psi is van 't Hoff's alone.
  for (const double ab : {0.0, 0.5}) {
    turgor::CellParameters p = turgor::materials::apple(48);
    p.contraction_ratio = ab;
    const turgor::test::RoundCellOracle o(p);
    const turgor::WallIncompressibleHeight h{};
    const double phi_w = (o.x0 / o.rho_w) / (o.x0 / o.rho_w + 1.0 / o.rho_s);
    const tt::RoundCellWaterLaw law(p, [&](double l) { return h.height(l, p.height); }, phi_w);
    CAPTURE(ab);
    CHECK(law.fresh_water() == turgor::test::approx(o.w0).epsilon(1e-9));
    CHECK(std::abs(law.potential(0, o.w0).psi) < 1e-6 * p.turgor);  // fresh: psi0 = P_T0 + Pi0 = 0
    int compared = 0;
    const double dr = 0.002 * o.r0;
    for (double r = o.r0; r > 0.5 * o.r0; r -= dr) {
      const double w = o.water(r);
      // The table's one cell across the point where the wall goes slack interpolates a kink to
      // first order only: samples next to it are left out.
      if ((o.pressure(r - dr, o.water(r - dr) / o.w0) > 0.0) != (o.pressure(r + dr, o.water(r + dr) / o.w0) > 0.0))
        continue;
      if (o.pressure(r, w / o.w0) <= 0.0) {  // slack: P = 0 in the law
        CHECK(law.potential(0, w).psi == turgor::test::approx(-p.turgor * o.w0 / w).epsilon(1e-9));
        continue;
      }
      CHECK(law.potential(0, w).psi == turgor::test::approx(o.psi(r)).epsilon(1e-5).scale(p.turgor));
      ++compared;
    }
    CHECK(compared >= 2);
    CHECK(1.0 / law.potential(0, o.w0 * (1.0 - 1e-3)).derivative ==
          turgor::test::approx(o.capacity()).epsilon(0.02));  // a table secant near W0 against a tangent
  }
}

TEST_CASE("evaporation of one boundary cell by hand, and the equilibrium law's secant") {
  // One cell at psi = -1 MPa in air at 25 degC and RH 0.5, h_m 0.03 m/s over 1e-8 m^2:
  // E = h_m A p_sat M_w / (R T) (a_w - RH), with p_sat = 611.21 exp(17.502 25 / 265.97) Pa and
  // a_w = exp(psi M_w / (rho_w R T)) written out here.
  const double t = 298.15, r = 8.314462618, mw = 18.01528e-3, vw = mw / 997.05;
  const double psat = 611.21 * std::exp(17.502 * 25.0 / (25.0 + 240.97));
  const double aw = std::exp(-1e6 * vw / (r * t));
  const double by_hand = 0.03 * 1e-8 * psat * mw / (r * t) * (aw - 0.5);
  tt::WaterNetwork net;
  net.surface = {0.03 * 1e-8};
  tt::LinearWaterLaw law{{1e-9}, {-1e6}, {1e-15}};
  tt::WaterTransport transport(net, law, tt::VapourExchange{t, 0.5});
  CHECK(transport.evaporation(std::vector<double>{1e-9})[0] == turgor::test::approx(by_hand).epsilon(1e-12));

  tt::EquilibriumWaterLaw e{{2e-9}, {2e-9}, {2e5}, {4e15}, -2e5, 1e16};
  e.validate(1);
  // psi = P + s (W - W_i) + Pi0 W0 / W, and its derivative.
  const tt::CellPotential c = e.potential(0, 1.9e-9);
  CHECK(c.psi == turgor::test::approx(2e5 + 4e15 * (-1e-10) - 2e5 * 2e-9 / 1.9e-9));
  CHECK(c.derivative == turgor::test::approx(4e15 + 2e5 * 2e-9 / (1.9e-9 * 1.9e-9)));
  e.update(0, 1.9e-9, 1.7e5, 0.95, 1.0);  // the mechanics moved 0.05: the secant
  CHECK(e.slope[0] == turgor::test::approx((1.7e5 - 2e5) / (-0.05 * 2e-9)));
  CHECK(e.pressure[0] == 1.7e5);
  CHECK(e.water[0] == 1.9e-9);
  e.update(0, 1.5e-9, 1.6e5, 0.95, 0.95);  // at the mechanics floor: the slope stays
  CHECK(e.slope[0] == turgor::test::approx(3e14));
  e.update(0, 1.5e-9, -1e9, 0.9, 0.95);  // a noisy secant is clamped to max_slope
  CHECK(e.slope[0] == 1e16);
  CHECK_THROWS_AS(e.validate(2), turgor::ParameterError);
}
