// capacity_check: the water capacity dW/dpsi of one turgid SPH cell, from a coupled drying run,
// against the round cell's, taken apart into its causes (docs/transport.md §3).
//
// The run is the coupled check of tests/protocol/drying_in_time_physics.cpp with its settings
// open: one apple cell (a/b = 0, so that A.8 is a spring about the fresh segment length), fresh
// and relaxed, dried by DryingInTime in air at 25 degC whose potential is --air-potential-kpa,
// for 8 time constants of the round cell. Between the fresh state and the last equilibrium it
// measures, for the wall polygon of mean radius R (the wall particles' mean distance from their
// centroid), height Z, mean gauge pressure P and mean wall tension T:
//
//   capacity_ratio    (W - W0) / (psi - psi0) over the same secant of the round cell
//                     (turgor/transport/round_cell_law.hpp, the library's round cell) between
//                     its fresh state and the same psi;
//   tangent_ratio     the same over the round cell's tangent dW/dpsi at the fresh state (what
//                     the test compares);
//   fluid_per_wall    the change of the fluid's volume sum(m/rho0), which the water W stands
//                     for, over the change of the wall polygon's volume A Z;
//   young_laplace     P R Z / T at the fresh state and at the last one (1 for pressure acting
//                     on the wall line);
//   pressure_response the change of P over that of T / (R Z): how much faster the fluid's
//                     pressure follows the wall than Young-Laplace on the wall line;
//   tension_response  the change of T over that of the round cell's tension at the same R;
//   fluid_fill        sum(m/rho) / (A Z) at the fresh state;
//   w0_ratio          the cell's fresh water over the round cell's;
//   solution_error    the largest difference of the water change W(t) - W0 from the round
//                     cell's own coupled solution (its psi(W) and the same evaporation, by RK4
//                     from its fresh state) at 0.5, 1, 2, 4 and 8 of its time constants, over
//                     the round cell's whole change: the coupled check, asked to 1 %;
//   equilibria        mechanical equilibria of the run.
//
// With --cells N > 1 the run is a zig-zag column of N such cells (block_layout with one cell
// per row), each sharing one wall of conductance G (transport/network.hpp, at --permeability)
// with the next, whose top cell alone evaporates, through its two upper edges: the row of cells
// with one evaporating end of the transport test, coupled. solution_error is then taken over
// every cell against the round cells' own network solution, and the other outputs are the
// bottom cell's. The cells of a column are glued by the pectin layer (A.21), so they are not
// free round cells.
//
// The CellParameters options override the apple preset at --wall-particles, to show which
// part of the cell sets which effect. One line of key=value pairs goes to standard output. The
// tissue steps use OpenMP: set OMP_NUM_THREADS=1 for the single cell.
#include <CLI/CLI.hpp>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include <turgor/cell/relaxation.hpp>
#include <turgor/cell/round_cell.hpp>
#include <turgor/materials/materials.hpp>
#include <turgor/protocol/drying_in_time.hpp>
#include <turgor/tissue/tissue.hpp>
#include <turgor/transport/round_cell_law.hpp>
#include <turgor/transport/water_potential.hpp>
#include <turgor/turgor.hpp>

namespace {

namespace tt = turgor::transport;

struct Snapshot {
  double radius, area, height, fluid_volume, pressure, tension, fill;
};

template <class CellT>
Snapshot snapshot(const CellT& cell) {
  turgor::Vec2 centre = turgor::Vec2::Zero();
  for (const turgor::Vec2& x : cell.wall().position) centre += x;
  centre /= static_cast<double>(cell.wall().size());
  double r = 0.0;
  for (const turgor::Vec2& x : cell.wall().position) r += (x - centre).norm();
  r /= static_cast<double>(cell.wall().size());
  double v = 0.0;
  for (double m : cell.fluid().mass) v += m / cell.parameters().fluid_density;
  return {r, std::abs(cell.polygon_area()), cell.height(), v, cell.mean_pressure(), cell.mean_wall_tension(),
          cell.fluid_fill()};
}

struct Options {
  int wall_particles = 96;
  double tolerance = 1e-5;
  double air_potential_kpa = -40.0;
  std::optional<double> contact_strength_ratio, smoothing_ratio, fluid_wall_contact_ratio, attraction_strength_ratio,
      density_diffusion;
  bool pressure_moment_correction = false;
  int cells = 1;
  std::optional<double> permeability;
};

int run(const Options& o) {
  if (!(o.tolerance > 0.0)) throw turgor::ParameterError("--tolerance", o.tolerance, "(0, inf)");
  if (o.cells < 1 || o.cells > 20) throw turgor::ParameterError("--cells", o.cells, "[1, 20]");
  if (o.permeability && !(*o.permeability > 0.0 && std::isfinite(*o.permeability)))
    throw turgor::ParameterError("--permeability", *o.permeability, "(0, inf) m/(Pa s)");
  turgor::materials::Material m = turgor::materials::apple_material(o.wall_particles);
  const double half_turgor_kpa = 0.5e-3 * m.cell.turgor;
  if (!(o.air_potential_kpa < 0.0 && o.air_potential_kpa >= -half_turgor_kpa)) {
    char range[96];
    std::snprintf(range, sizeof range, "[%g, 0) kPa: -P_T0/2 keeps the cell turgid", -half_turgor_kpa);
    throw turgor::ParameterError("--air-potential-kpa", o.air_potential_kpa, range);
  }
  m.cell.contraction_ratio = 0.0;
  if (o.contact_strength_ratio) m.cell.contact_strength_ratio = *o.contact_strength_ratio;
  if (o.smoothing_ratio) m.cell.smoothing_ratio = *o.smoothing_ratio;
  if (o.fluid_wall_contact_ratio) m.cell.fluid_wall_contact_ratio = *o.fluid_wall_contact_ratio;
  if (o.attraction_strength_ratio) m.cell.attraction_strength_ratio = *o.attraction_strength_ratio;
  if (o.density_diffusion) m.cell.density_diffusion = *o.density_diffusion;
  m.cell.pressure_moment_correction = o.pressure_moment_correction;
  m.cell.validate();

  const double pitch = turgor::lattice_pitch(m.cell.hexagon_perimeter, m.tissue.pectin_thickness);
  // One cell, or a zig-zag column of --cells (block_layout's rows of one cell), each sharing one
  // wall with the next, whose top cell alone evaporates (through its two upper edges).
  const turgor::TissueLayout layout =
      o.cells == 1 ? turgor::layout_from_positions({{0, 0}}, pitch) : turgor::block_layout(o.cells, 1, pitch);
  turgor::Tissue tissue(m.cell, layout, m.tissue);
  turgor::RelaxationSettings settings = turgor::quasi_static_settings();
  settings.force_tolerance = settings.pressure_tolerance = o.tolerance;
  settings.max_steps = 5'000'000;
  settings.fire.fresh_steps_before_fallback = 0;  // FIRE alone: at this tolerance it is slow, not stalled
  if (turgor::relax(tissue, turgor::fresh_inflation_settings(settings)).status != turgor::RelaxationStatus::converged)
    throw turgor::Error("capacity_check: the fresh cell did not converge within 5e6 steps");
  tissue.set_fresh_reference();
  const auto method = turgor::materials::for_material(turgor::TransportDrying{}, m);
  const turgor::protocol::DryingRunState fresh = turgor::protocol::fresh_drying_state(tissue, method.mass_rule);

  tt::DryingConditions c;
  c.air_temperature_c = 25.0;
  const double psi_air = o.air_potential_kpa * 1e3;
  c.relative_humidity = tt::water_activity(psi_air, c.air_temperature_k());
  c.max_water_step = 2.5e-4;
  if (o.permeability) c.membrane_permeability = *o.permeability;
  if (o.cells > 1) c.faces = tt::EvaporatingFaces::top;
  turgor::protocol::DryingInTime run(tissue, m, c, settings, fresh);

  // The round cell: dW/dpsi = 1 / (dP/dW + dPi/dW) at the fresh state, dPi/dW = -Pi0 / W0.
  using HeightLaw = typename turgor::Tissue::CellType::policies::height_law;
  const auto height = [&](double lambda) { return HeightLaw{}.height(lambda, m.cell.height); };
  const double phi_w = method.mass_rule.water_volume_fraction();
  const tt::RoundCellWaterLaw round_law(m.cell, height, phi_w, method.mass_rule.water_density);
  const double slope = tt::round_cell_slope(m.cell, height, phi_w, method.mass_rule.water_density);
  const double c_round = 1.0 / (slope - m.cell.osmotic_potential / round_law.fresh_water());

  const double t_k = c.air_temperature_k();
  const double e_slope = tt::saturation_vapour_density(t_k) * c.relative_humidity *
                         tt::constants::water_molar_volume / (tt::constants::gas_constant * t_k);
  const double surface = c.mass_transfer_coefficient * m.cell.hexagon_perimeter * m.cell.height;
  // The round cells' network (transport/network.hpp's, from the hexagon's side): a wall
  // conductance G between neighbours, and the top cell's two upper edges in a column.
  const std::size_t n = static_cast<std::size_t>(o.cells);
  const double side = m.cell.hexagon_perimeter / 6.0;
  const double g_wall = tt::wall_conductance(c.membrane_permeability, side, m.cell.height);
  std::vector<double> surfaces(n, 0.0);
  surfaces[n - 1] = n == 1 ? surface : c.mass_transfer_coefficient * 2.0 * side * m.cell.height;
  // The slowest time constant of the linearised network, dW/dt = -K (W - W_inf) with
  // K = (G L + diag(S e')) / C (L the column's graph Laplacian); for one cell C / (S e').
  double slowest = c_round / (surface * e_slope);
  double fastest_rate = 0.0;  // the largest eigenvalue, which bounds the RK4 step below
  if (n > 1) {
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    for (Eigen::Index i = 0; i + 1 < static_cast<Eigen::Index>(n); ++i) {
      k(i, i) += g_wall;
      k(i + 1, i + 1) += g_wall;
      k(i, i + 1) -= g_wall;
      k(i + 1, i) -= g_wall;
    }
    for (std::size_t i = 0; i < n; ++i) k(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)) += surfaces[i] * e_slope;
    k /= c_round;
    const Eigen::VectorXd rates = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(k).eigenvalues();
    slowest = 1.0 / rates.minCoeff();
    fastest_rate = rates.maxCoeff();
  }
  const double until = 8.0 * slowest;

  const Snapshot s0 = snapshot(tissue.cell(0));
  const double w0 = fresh.water[0], psi0 = fresh.law.potential(0, w0).psi;
  // The coupled run sampled at 1/16, 1/8, ..., 1 of `until` (0.5 to 8 of the round cells'
  // slowest time constant): each cell's water change.
  std::vector<double> times;
  std::vector<std::vector<double>> changes;
  for (double f = 1.0 / 16.0; f <= 1.0; f *= 2.0) {
    const double target = f * until;
    while (run.state().time < target * (1.0 - 1e-12)) run.step(target - run.state().time);
    if (!run.state().converged) throw turgor::Error("capacity_check: an equilibrium did not converge");
    times.push_back(run.state().time);
    std::vector<double> d(n);
    for (std::size_t i = 0; i < n; ++i) d[i] = run.state().water[i] - fresh.water[i];
    changes.push_back(std::move(d));
  }
  // The round cells' own coupled solution, by RK4 from their fresh state at the same times:
  // dW_i/dt = sum over neighbours G (psi_j - psi_i) - S_i rho_sat (a_w(psi_i) - RH), psi(W)
  // the round cell's. The error is the largest difference over the samples and cells, over
  // the largest of the round cells' whole changes.
  const tt::VapourExchange air{t_k, c.relative_humidity};
  double solution_error = 0.0;
  {
    const auto rates = [&](const std::vector<double>& w) {
      std::vector<double> psi(n), r(n, 0.0);
      for (std::size_t i = 0; i < n; ++i) psi[i] = round_law.potential(0, w[i]).psi;
      for (std::size_t i = 0; i + 1 < n; ++i) {
        const double q = g_wall * (psi[i + 1] - psi[i]);
        r[i] += q;
        r[i + 1] -= q;
      }
      for (std::size_t i = 0; i < n; ++i)
        if (surfaces[i] > 0.0) r[i] -= surfaces[i] * air.drive(psi[i]).value;
      return r;
    };
    const auto axpy = [&](const std::vector<double>& w, double a, const std::vector<double>& k) {
      std::vector<double> out(n);
      for (std::size_t i = 0; i < n; ++i) out[i] = w[i] + a * k[i];
      return out;
    };
    std::vector<std::vector<double>> round_changes;
    double t = 0.0;
    std::vector<double> w(n, round_law.fresh_water());
    // 4,000 steps over the run, and for a column at most 0.5 / (its fastest rate), well inside
    // RK4's stability limit of 2.785 (a small --permeability separates the two by 1e3 or more).
    double h_max = until / 4000.0;
    if (fastest_rate > 0.0) h_max = std::min(h_max, 0.5 / fastest_rate);
    for (const double target : times) {
      while (t < target * (1.0 - 1e-12)) {
        const double h = std::min(h_max, target - t);
        const auto k1 = rates(w), k2 = rates(axpy(w, 0.5 * h, k1)), k3 = rates(axpy(w, 0.5 * h, k2)),
                   k4 = rates(axpy(w, h, k3));
        for (std::size_t i = 0; i < n; ++i) w[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        t += h;
      }
      std::vector<double> d(n);
      for (std::size_t i = 0; i < n; ++i) d[i] = w[i] - round_law.fresh_water();
      round_changes.push_back(std::move(d));
    }
    double scale = 0.0;
    for (double d : round_changes.back()) scale = std::max(scale, std::abs(d));
    for (std::size_t k = 0; k < times.size(); ++k)
      for (std::size_t i = 0; i < n; ++i) {
        solution_error = std::max(solution_error, std::abs(changes[k][i] - round_changes[k][i]) / scale);
        if (n > 1)
          std::fprintf(stderr, "t=%.6g s cell %zu: W - W0 %.6e kg, round cells %.6e kg\n", times[k], i, changes[k][i],
                       round_changes[k][i]);
      }
  }
  const Snapshot s1 = snapshot(tissue.cell(0));
  const double w1 = run.state().water[0], psi1 = run.state().law.potential(0, w1).psi;
  for (std::size_t i = 0; i < n; ++i) {
    const double p_i = tissue.cell(i).mean_pressure();
    if (!(p_i > 0.0))
      throw turgor::Error("capacity_check: cell " + std::to_string(i) + " went slack (P = " + std::to_string(p_i) +
                          " Pa at the last equilibrium); take a wetter --air-potential-kpa");
  }
  // The round cell's water at psi1, by bisection on its psi(W) (which rises with W while turgid).
  const double wr0 = round_law.fresh_water(), psi_r0 = round_law.potential(0, wr0).psi;
  double lo = 0.5 * wr0, hi = wr0;
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    (round_law.potential(0, mid).psi < psi1 ? lo : hi) = mid;
  }
  const double c_round_secant = (0.5 * (lo + hi) - wr0) / (psi1 - psi_r0);
  const double c_sim = (w1 - w0) / (psi1 - psi0);

  const double chord_l0 = 2.0 * std::sin(turgor::pi / m.cell.wall_particles);
  const double l_fresh = chord_l0 * s0.radius;  // cancels in the difference (A.8 is linear)
  const auto round_tension = [&](double r) { return turgor::round_cell_tension(m.cell, {m.cell.turgor, 1.0, l_fresh}, r); };
  std::printf(
      "wall_particles=%d tolerance=%g capacity_ratio=%.4f tangent_ratio=%.4f fluid_per_wall=%.4f "
      "young_laplace=%.4f young_laplace_last=%.4f pressure_response=%.4f tension_response=%.4f fluid_fill=%.4f "
      "w0_ratio=%.4f solution_error=%.4f "
      "equilibria=%zu\n",
      m.cell.wall_particles, o.tolerance, c_sim / c_round_secant, c_sim / c_round,
      (s1.fluid_volume - s0.fluid_volume) / (s1.area * s1.height - s0.area * s0.height),
      s0.pressure * s0.radius * s0.height / s0.tension, s1.pressure * s1.radius * s1.height / s1.tension,
      (s1.pressure - s0.pressure) / (s1.tension / (s1.radius * s1.height) - s0.tension / (s0.radius * s0.height)),
      (s1.tension - s0.tension) / (round_tension(s1.radius) - round_tension(s0.radius)), s0.fill,
      w0 / round_law.fresh_water(), solution_error, static_cast<std::size_t>(run.state().equilibria));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The water capacity of one turgid SPH cell against the round cell's, taken apart (docs/transport.md §3)"};
  Options o;
  app.add_option("--wall-particles", o.wall_particles, "wall particles of the apple cell (a multiple of 6, >= 12)")
      ->capture_default_str();
  app.add_option("--tolerance", o.tolerance, "force and pressure tolerance of every equilibrium")->capture_default_str();
  app.add_option("--air-potential-kpa", o.air_potential_kpa, "water potential of the air [kPa], [-P_T0/2, 0)")
      ->capture_default_str();
  app.add_option("--contact-strength-ratio", o.contact_strength_ratio, "CellParameters::contact_strength_ratio");
  app.add_option("--smoothing-ratio", o.smoothing_ratio, "CellParameters::smoothing_ratio (h0/dx)");
  app.add_option("--fluid-wall-contact-ratio", o.fluid_wall_contact_ratio, "CellParameters::fluid_wall_contact_ratio (r0/dx)");
  app.add_option("--attraction-strength-ratio", o.attraction_strength_ratio, "CellParameters::attraction_strength_ratio");
  app.add_option("--density-diffusion", o.density_diffusion, "CellParameters::density_diffusion");
  app.add_option("--cells", o.cells,
                 "cells: 1, or a column of N (each sharing one wall with the next) whose top cell alone "
                 "evaporates; the other outputs are the bottom cell's")
      ->capture_default_str();
  app.add_option("--permeability", o.permeability,
                 "membrane hydraulic conductivity L_p of the cells' walls [m/(Pa s)] (default: drying_in_time's)");
  app.add_flag("--pressure-moment-correction", o.pressure_moment_correction,
               "CellParameters::pressure_moment_correction (A.10 divided by the lattice moment M)");
  CLI11_PARSE(app, argc, argv);
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "capacity_check: error: %s\n", e.what());
    return 1;
  }
}
