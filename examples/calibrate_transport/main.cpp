// calibrate_transport: a reproducible fit of the transport's two free parameters, the membrane
// hydraulic conductivity L_p of the cell-to-cell path and the surface mass-transfer coefficient
// h_m, to the drying curve of an apple slice (docs/transport.md §8).
//
// The data. No tabulated drying curve of apple was found (docs/transport.md §5); what the
// literature gives is the effective moisture diffusivity that its authors fitted to their
// curves with Fick's second law for a slab with an equilibrium surface. The target is that
// curve, the one the published D_eff stands for: MR(t) = sum_n 8/((2n+1)^2 pi^2)
// exp(-(2n+1)^2 pi^2 D_eff t / (4 L^2)), L the half-thickness of a slice dried from both faces,
// sampled at --points times from MR 1 down to --until-mr. Default D_eff 3.36e-10 m^2/s, the
// geometric middle of the 2.27e-10 to 4.97e-10 m^2/s measured on 5 and 9 mm organic apple slices
// at 40-60 degC ("The thin layer drying characteristics of organic apple slices", J. Food Eng.;
// the authors, not shown where the range was found, are taken to be Sacilik and Elicin, 2006),
// with the 5 mm slice.
//
// The model. One column of cells through the half-thickness of a slab that is uniform sideways:
// cell 0 evaporates at the surface (its two upper hexagon edges, as hexagonal_network counts
// them), the last cell sits at the slab's mid-plane (no flux), and neighbouring layers of the
// honeycomb are joined through two walls per cell (conductance 2 G, G = rho_w (L_p/2) l Z). The
// layer pitch is 1.5 hexagon sides, so the column has round(L / 1.5 s) cells. Each cell's water
// potential is the round cell's (turgor/transport/round_cell_law.hpp): no mechanical
// equilibrium per step, which is what makes a fit of many runs affordable. MR is the column's
// water over its fresh water (the equilibrium moisture at the air's humidity, about 2 % of X0
// for apple, is neglected on both sides).
//
// The fit. Levenberg-Marquardt (Eigen's unsupported module) on log10 L_p and log10 h_m, with a
// central-difference Jacobian; the residuals are MR_model - MR_target at the sample times. The
// uncertainty printed is the one of the least-squares fit, s^2 (J^T J)^-1 with s^2 = RSS/(m-p):
// it measures how well the model's curve can take the target's shape, not a measurement error
// (the target has none of its own); --diffusivity at the ends of the measured range gives the
// spread that the data's own scatter implies.
//
// Outputs in DIR: calibration.csv (the target, the fitted model and the residual at every
// sample), fit.txt (the fitted values, their uncertainty, RMSE and Biot number).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <unsupported/Eigen/LevenbergMarquardt>

#include <turgor/io/atomic_file.hpp>
#include <turgor/io/csv.hpp>
#include <turgor/materials/materials.hpp>
#include <turgor/transport/conditions.hpp>
#include <turgor/transport/network.hpp>
#include <turgor/transport/round_cell_law.hpp>
#include <turgor/transport/surface.hpp>
#include <turgor/transport/water_potential.hpp>
#include <turgor/transport/water_transport.hpp>
#include <turgor/turgor.hpp>

namespace {

namespace tt = turgor::transport;

/// Fick's slab with an equilibrium surface: the moisture ratio after time t [s].
double fick_slab(double diffusivity, double half_thickness, double t) {
  double mr = 0.0;
  for (int n = 0; n < 200; ++n) {
    const double k = 2.0 * n + 1.0;
    const double term = 8.0 / (k * k * turgor::pi * turgor::pi) *
                        std::exp(-k * k * turgor::pi * turgor::pi * diffusivity * t / (4.0 * half_thickness * half_thickness));
    mr += term;
    if (term < 1e-17) break;
  }
  return t <= 0.0 ? 1.0 : mr;
}

struct Column {
  tt::RoundCellWaterLaw law;
  int cells = 0;
  double side = 0.0;    ///< hexagon side [m]
  double height = 0.0;  ///< fresh cell height Z0 [m]
  double moisture_scale = 0.0;  ///< b of MembraneDrying [kg/kg]; 0: constant L_p
  double fresh_moisture = 0.0;  ///< X0 [kg/kg]
};

/// The column's network for L_p [m/(s Pa)] and h_m [m/s] (see the file comment).
tt::WaterNetwork column_network(const Column& c, double permeability, double mass_transfer) {
  tt::WaterNetwork net;
  net.surface.assign(static_cast<std::size_t>(c.cells), 0.0);
  const double g = 2.0 * tt::wall_conductance(permeability, c.side, c.height);
  for (int i = 0; i + 1 < c.cells; ++i) net.edges.push_back({i, i + 1, g});
  net.surface[0] = mass_transfer * 2.0 * c.side * c.height;
  net.membranes.moisture_scale = c.moisture_scale;
  net.membranes.fresh_moisture = c.fresh_moisture;
  net.membranes.fresh_water.assign(static_cast<std::size_t>(c.cells), c.law.fresh_water());
  return net;
}

/// MR of the column at every sample time, fresh at t = 0; each cell's X/X0 into `profiles`
/// (one vector per sample) when given.
std::vector<double> model_curve(const Column& c, const tt::VapourExchange& air, double permeability,
                                double mass_transfer, const std::vector<double>& times,
                                std::vector<std::vector<double>>* profiles = nullptr) {
  tt::TransportSettings settings;
  settings.tolerance = 1e-7;
  tt::WaterTransport transport(column_network(c, permeability, mass_transfer), c.law, air, settings);
  const double w0 = c.law.fresh_water();
  std::vector<double> w(static_cast<std::size_t>(c.cells), w0), mr;
  double t = 0.0;
  for (double tk : times) {
    if (tk > t) transport.advance(w, tk - t);
    t = tk;
    double sum = 0.0;
    for (double wi : w) sum += wi;
    mr.push_back(sum / (w0 * c.cells));
    if (profiles != nullptr) {
      profiles->emplace_back();
      for (double wi : w) profiles->back().push_back(wi / w0);
    }
  }
  return mr;
}

/// The least-squares problem in q = (log10 L_p, log10 h_m), or q = (log10 L_p) alone.
struct Fit : Eigen::DenseFunctor<double> {
  const Column* column;
  const tt::VapourExchange* air;
  std::vector<double> times, target;
  double fixed_mass_transfer = 0.0;  ///< > 0: h_m is held at this value
  int evaluations = 0;

  Fit(const Column& c, const tt::VapourExchange& a, std::vector<double> t, std::vector<double> y, int parameters)
      : Eigen::DenseFunctor<double>(parameters, static_cast<int>(t.size())), column(&c), air(&a),
        times(std::move(t)), target(std::move(y)) {}

  [[nodiscard]] double mass_transfer(const InputType& q) const {
    return fixed_mass_transfer > 0.0 ? fixed_mass_transfer : std::pow(10.0, q(1));
  }
  int operator()(const InputType& q, ValueType& r) {
    ++evaluations;
    const std::vector<double> mr = model_curve(*column, *air, std::pow(10.0, q(0)), mass_transfer(q), times);
    for (std::size_t k = 0; k < mr.size(); ++k) r(static_cast<Eigen::Index>(k)) = mr[k] - target[k];
    return 0;
  }
  int df(const InputType& q, JacobianType& j) {
    const double h = 3e-3;  // in log10: 0.7 % of the parameter, far above the transport's error
    for (Eigen::Index p = 0; p < q.size(); ++p) {
      InputType up = q, down = q;
      up(p) += h;
      down(p) -= h;
      ValueType ru(values()), rd(values());
      (*this)(up, ru);
      (*this)(down, rd);
      j.col(p) = (ru - rd) / (2.0 * h);
    }
    return 0;
  }
};

int run(double diffusivity, double thickness_mm, double until_mr, int points, bool fit_surface,
        double start_lp, double start_hm, double moisture_scale, const std::vector<double>& synthetic,
        bool evaluate_only, const std::string& out) {
  turgor::detail::require_non_negative("--permeability-moisture-scale [kg/kg]", moisture_scale);
  turgor::detail::require_positive("--diffusivity [m^2/s]", diffusivity);
  turgor::detail::require_positive("--thickness-mm", thickness_mm);
  if (!(until_mr > 0.05 && until_mr < 1.0)) throw turgor::ParameterError("--until-mr", until_mr, "(0.05, 1)");
  if (points < 4) throw turgor::ParameterError("--points", points, "[4, inf)");

  const turgor::materials::Material m = turgor::materials::apple_material(48);
  const turgor::CellParameters& p = m.cell;
  turgor::FluidMassRule rule;
  rule.kind = turgor::FluidMassRule::Kind::ideal_shrinkage;
  rule.fresh_moisture_dry_basis = m.fresh_moisture_dry_basis;
  rule.solids_density = m.solids_density;
  const auto height = [&](double lambda) { return turgor::WallIncompressibleHeight{}.height(lambda, p.height); };
  const tt::DryingConditions conditions;  // 50 degC, RH 0.25 (transport/conditions.hpp)
  const tt::VapourExchange air{conditions.air_temperature_k(), conditions.relative_humidity};

  const double half = 0.5 * thickness_mm * 1e-3;
  const double side = p.hexagon_perimeter / 6.0;
  Column column{tt::RoundCellWaterLaw(p, height, rule.water_volume_fraction(), rule.water_density),
                std::max(2, static_cast<int>(std::lround(half / (1.5 * side)))), side, p.height, moisture_scale,
                m.fresh_moisture_dry_basis};

  // Sample times: evenly spaced up to the time the target reaches until_mr.
  double lo = 0.0, hi = half * half / diffusivity;
  while (fick_slab(diffusivity, half, hi) > until_mr) hi *= 2.0;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (fick_slab(diffusivity, half, mid) > until_mr ? lo : hi) = mid;
  }
  std::vector<double> times, target;
  for (int k = 1; k <= points; ++k) {
    times.push_back(hi * k / points);
    target.push_back(fick_slab(diffusivity, half, times.back()));
  }
  // A check of the fit itself: the target is the model's own curve at known parameters, which
  // the fit must return.
  if (!synthetic.empty()) {
    turgor::detail::require_positive("--synthetic L_p [m/(s Pa)]", synthetic.at(0));
    turgor::detail::require_positive("--synthetic h_m [m/s]", synthetic.at(1));
    target = model_curve(column, air, synthetic[0], synthetic[1], times);
  }

  const int np = fit_surface ? 2 : 1;
  Fit fit(column, air, times, target, np);
  if (!fit_surface) fit.fixed_mass_transfer = start_hm;
  Eigen::VectorXd q(np);
  q(0) = std::log10(start_lp);
  if (fit_surface) q(1) = std::log10(start_hm);
  Eigen::LevenbergMarquardt<Fit> lm(fit);
  lm.setXtol(1e-10);
  lm.setFtol(1e-12);
  lm.setMaxfev(400);
  // --evaluate-only: the model at the first guess, no fit (status written as "none").
  int status = 0;
  if (!evaluate_only) {
    try {
      status = static_cast<int>(lm.minimize(q));
    } catch (const std::exception& e) {  // e.g. a parameter driven to infinity
      throw turgor::Error(std::string("calibrate_transport: the fit diverged: ") + e.what());
    }
    // Eigen's LevenbergMarquardtSpace::Status: 1-4 and 6-8 are its convergence criteria; 0
    // (improper input), 5 (too many evaluations) and 9 are not.
    namespace lms = Eigen::LevenbergMarquardtSpace;
    const bool converged = (status >= lms::RelativeReductionTooSmall && status <= lms::CosinusTooSmall) ||
                           (status >= lms::FtolTooSmall && status <= lms::GtolTooSmall);
    if (!converged)
      throw turgor::Error("calibrate_transport: the fit did not converge (Levenberg-Marquardt status " +
                          std::to_string(status) + " after " + std::to_string(fit.evaluations) +
                          " model runs); no output written");
  }
  const std::string status_text = evaluate_only ? std::string("none") : std::to_string(status);

  Eigen::VectorXd r(fit.values());
  fit(q, r);
  Eigen::MatrixXd j(fit.values(), np);
  fit.df(q, j);
  const int mres = fit.values();
  const double rss = r.squaredNorm();
  const double rmse = std::sqrt(rss / mres);
  const Eigen::MatrixXd cov = (rss / (mres - np)) * (j.transpose() * j).inverse();
  const double lp = std::pow(10.0, q(0)), hm = fit.mass_transfer(q);
  const double ln10 = std::log(10.0);
  const double lp_rel = ln10 * std::sqrt(cov(0, 0));
  const double hm_rel = fit_surface ? ln10 * std::sqrt(cov(1, 1)) : std::nan("");  // NaN: held
  const double correlation = fit_surface ? cov(0, 1) / std::sqrt(cov(0, 0) * cov(1, 1)) : 0.0;

  // Biot number of the column at the fresh state: the surface's conductance in water-potential
  // terms, S e'(psi0), against the conductance of the whole half-thickness, 2 G / (n - 1).
  const tt::WaterNetwork net = column_network(column, lp, hm);
  const double surface_conductance = net.surface[0] * air.drive(0.0).derivative;
  const double column_conductance = net.edges.empty() ? 0.0 : net.edges[0].conductance / (column.cells - 1);
  const double biot = surface_conductance / column_conductance;
  // The model's own diffusivity near one state X/X0 of every cell, D = g pitch^2 dpsi/dW (g the
  // wall's conductance there, with the membranes' factor): fresh (turgid) and at X/X0 0.5
  // (slack). A linearisation only: a drying front spans potentials far beyond either (§8).
  const double w0 = column.law.fresh_water(), pitch = 1.5 * side;
  const auto model_diffusivity = [&](double x) {
    const double f = net.membranes.active() ? net.membranes.factor(0, x * w0).first : 1.0;
    return net.edges[0].conductance * f * pitch * pitch * column.law.potential(0, x * w0).derivative;
  };

  std::filesystem::create_directories(out);
  std::vector<std::vector<double>> profiles;
  const std::vector<double> best = model_curve(column, air, lp, hm, times, &profiles);
  const std::filesystem::path dir(out);
  turgor::io::CsvTable calibration({"time_s", "mr_target", "mr_model", "residual"});
  turgor::io::CsvTable profile({"time_s", "mr_model", "cell", "depth_um", "x_over_x0"});
  for (std::size_t k = 0; k < times.size(); ++k) {
    calibration.add_row({times[k], target[k], best[k], best[k] - target[k]});
    for (std::size_t i = 0; i < profiles[k].size(); ++i)
      profile.add_row({times[k], best[k], static_cast<double>(i), (static_cast<double>(i) + 0.5) * pitch * 1e6,
                       profiles[k][i]});
  }
  calibration.write(dir / "calibration.csv");
  profile.write(dir / "profile.csv");
  char hm_note[64] = "held";
  if (fit_surface) std::snprintf(hm_note, sizeof hm_note, "+-%.2g %% from the fit", 100.0 * hm_rel);
  char text[2048];
  std::snprintf(text, sizeof text,
                "target: %s, D_eff %.4g m^2/s, half-thickness %.4g mm, %d samples to MR %.3g (%.4g h)\n"
                "model: %d round cells in a column, hexagon side %.4g um, 50 degC, RH %.2f, membrane b %.4g kg/kg\n"
                "fit: %s, Levenberg-Marquardt status %s, %d model runs\n"
                "L_p = %.3e m/(s Pa)  (+-%.2g %% from the fit)\n"
                "h_m = %.3e m/s  (%s)\n"
                "correlation(log L_p, log h_m) = %.3f\n"
                "RMSE = %.4f (MR), largest |residual| = %.4f\n"
                "Biot number (surface / column conductance, fresh) = %.3g\n"
                "model diffusivity: turgid X/X0 1 %.3g m^2/s, flaccid X/X0 0.5 %.3g m^2/s\n",
                synthetic.empty() ? "Fick slab" : "the model's own curve (--synthetic), sampled as Fick slab", diffusivity, half * 1e3, points, until_mr, times.back() / 3600.0, column.cells, side * 1e6,
                conditions.relative_humidity, moisture_scale, evaluate_only ? "none (--evaluate-only)" : fit_surface ? "L_p and h_m" : "L_p (h_m held)", status_text.c_str(),
                fit.evaluations, lp, 100.0 * lp_rel, hm,
                hm_note,
                correlation, rmse, r.cwiseAbs().maxCoeff(), biot, model_diffusivity(1.0), model_diffusivity(0.5));
  turgor::io::write_atomically(dir / "fit.txt", [&](std::ostream& o) { o << text; });
  turgor::io::CsvTable quantities({"quantity", "value"});
  const std::pair<const char*, double> rows[] = {
      {"permeability_m_per_s_pa", lp}, {"permeability_relative_sd", lp_rel}, {"mass_transfer_m_per_s", hm},
      {"mass_transfer_relative_sd", hm_rel}, {"correlation", correlation}, {"rmse", rmse},
      {"max_abs_residual", r.cwiseAbs().maxCoeff()}, {"biot", biot},
      {"permeability_moisture_scale", moisture_scale}, {"cells", static_cast<double>(column.cells)},
      {"model_runs", static_cast<double>(fit.evaluations)},
      {"lm_status", evaluate_only ? std::nan("") : static_cast<double>(status)}};
  for (const auto& [name, v] : rows) quantities.add_row({name, v});
  quantities.write(dir / "fit.csv");
  std::fputs(text, stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fits the transport's L_p and h_m to the drying curve of an apple slice (docs/transport.md §8)"};
  double diffusivity = 3.36e-10, thickness = 5.0, until_mr = 0.3, start_lp = 9e-14, start_hm = 0.030;
  double moisture_scale = 0.0;
  int points = 24;
  bool hold_surface = false;
  std::vector<double> synthetic;
  bool evaluate_only = false;
  std::string out = "calibration_out";
  app.add_option("--diffusivity", diffusivity, "D_eff of the target curve [m^2/s]")->capture_default_str();
  app.add_option("--thickness-mm", thickness, "slice thickness, dried from both faces [mm]")->capture_default_str();
  app.add_option("--until-mr", until_mr, "last moisture ratio of the target, (0.05, 1)")->capture_default_str();
  app.add_option("--points", points, "sample times of the target")->capture_default_str();
  app.add_option("--start-permeability", start_lp, "first guess of L_p [m/(s Pa)]")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--start-mass-transfer", start_hm, "first guess (or, with --hold-surface, the value) of h_m [m/s]")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--permeability-moisture-scale", moisture_scale,
                 "b [kg/kg] of membranes that close as their cell dries (MembraneDrying); 0 = constant L_p")
      ->capture_default_str();
  app.add_flag("--evaluate-only", evaluate_only, "no fit: the model's curve and profile at the first guess");
  app.add_flag("--hold-surface", hold_surface, "fit L_p alone, h_m held at --start-mass-transfer");
  app.add_option("--synthetic", synthetic, "L_p h_m: fit the model's own curve at these values (a check of the fit)")
      ->expected(2);
  app.add_option("--out", out, "output directory")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    return run(diffusivity, thickness, until_mr, points, !hold_surface, start_lp, start_hm, moisture_scale, synthetic, evaluate_only, out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "calibrate_transport: error: %s\n", e.what());
    return 1;
  }
}
