#pragma once
/// \file
/// The extreme cases of docs/extremes.md, run by the `extremes` example (paper resolution)
/// and by tests/cell/extremes_physics.cpp (coarse resolution, step caps).
///
/// Each case changes one thing against the fresh apple cell of materials/apple.hpp and ends
/// in one documented way: equilibrium (relax() converged, every quantity finite, no fluid
/// particle outside its wall polygon), an InstabilityError (a guard or the cell named the
/// step, particle, quantity and value), the step cap (relax() reported step_cap, with the
/// residuals; the table calls this outcome "ConvergenceError", its name in docs/extremes.md),
/// or a ParameterError refusing the input before anything runs.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "turgor/cell/cell.hpp"
#include "turgor/cell/drying.hpp"
#include "turgor/cell/relaxation.hpp"
#include "turgor/core/error.hpp"
#include "turgor/materials/apple.hpp"
#include "turgor/materials/materials.hpp"
#include "turgor/tissue/tissue.hpp"

namespace turgor::protocol::extremes {

enum class Outcome { equilibrium, instability, convergence, refused, violation };

[[nodiscard]] inline std::string_view name(Outcome o) {
  switch (o) {
    case Outcome::equilibrium: return "equilibrium";
    case Outcome::instability: return "InstabilityError";
    case Outcome::convergence: return "ConvergenceError";  // the step cap (file comment)
    case Outcome::refused: return "ParameterError";
    case Outcome::violation: return "VIOLATION";  // converged with NaN or escaped fluid: a bug
  }
  return "?";
}

/// Resolution and step caps of one run of the cases.
struct Resolution {
  int wall_particles = 96;             ///< per cell
  std::size_t max_steps = 400000;      ///< per relaxation
  int tissue_rows = 20;                ///< the large tissue is rows x columns cells
  int tissue_columns = 20;
  std::size_t tissue_max_steps = 2000; ///< the large tissue's cap (a ConvergenceError by design)
  /// The material every case changes one thing of, at n wall particles: the apple preset
  /// unless a scene file says otherwise (extremes --scene). The two size cases keep apple's
  /// own derivation.
  std::function<turgor::CellParameters(int)> base = [](int n) { return turgor::materials::apple(n); };
};

struct Result {
  std::string name;
  Outcome outcome = Outcome::violation;
  std::size_t steps = 0;          ///< all steps of the case (every relaxation)
  double area_over_hexagon = NAN; ///< final wall area / the initial hexagon's (sum over a tissue)
  double area_over_fresh = NAN;   ///< final / relaxed fresh area (drying and zero-turgor cases)
  double density_error = NAN;     ///< max |rho/rho0 - 1| at the end
  std::size_t escaped = 0;        ///< fluid particles outside their own wall at the end
  bool finite = true;             ///< every position, velocity, density and mass finite
  std::size_t dt_reductions = 0;  ///< by the kinetic-energy guard (last relaxation)
  std::size_t relaxation_steps = 0;  ///< steps of the last relaxation
  std::string limiting;           ///< the term that set dt at the end
  double dt = NAN;                ///< last dt [s]
  std::string message;            ///< the exception's text, if any
  double seconds = 0.0;
};

struct Case {
  std::string name;
  std::string change;  ///< what the case changes against the fresh apple cell
  std::function<Result(const Resolution&)> run;
};

namespace detail {

template <class System>
bool all_finite(const System& s) {
  bool ok = true;
  turgor::detail::for_each_guarded_cell(s, [&](std::size_t, const auto& c) {
    const auto fin = [](const turgor::Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); };
    for (std::size_t k = 0; k < c.wall().size(); ++k)
      ok = ok && fin(c.wall().position[k]) && fin(c.wall().velocity[k]);
    for (std::size_t i = 0; i < c.fluid().size(); ++i)
      ok = ok && fin(c.fluid().position[i]) && fin(c.fluid().velocity[i]) &&
           std::isfinite(c.fluid().density[i]) && std::isfinite(c.fluid().mass[i]);
  });
  return ok;
}

/// Measures the system into a Result when the case body ends, by return or by exception (its
/// destructor runs while the stack unwinds, before classify's handler, with the system alive).
template <class System>
class Watch {
 public:
  Watch(Result& r, const System& s, const double* fresh_area = nullptr)
      : r_(r), s_(s), fresh_area_(fresh_area), hexagon_area_(total_area()) {}
  Watch(const Watch&) = delete;
  Watch& operator=(const Watch&) = delete;
  ~Watch() {
    try {
      r_.steps = s_.steps();
      r_.finite = all_finite(s_);
      double rho = 0.0;
      std::size_t escaped = 0;
      turgor::detail::for_each_guarded_cell(s_, [&](std::size_t, const auto& c) {
        rho = std::max(rho, c.density_error());
        escaped += c.escaped_fluid_count();
      });
      r_.area_over_hexagon = total_area() / hexagon_area_;
      if (fresh_area_ != nullptr && *fresh_area_ > 0.0) r_.area_over_fresh = total_area() / *fresh_area_;
      r_.density_error = rho;
      r_.escaped = escaped;
      r_.limiting = std::string(s_.time_step_limits().limiting());
    } catch (...) {  // a measurement must not end the program; the fields keep their defaults
    }
  }

 private:
  [[nodiscard]] double total_area() const {
    double a = 0.0;
    turgor::detail::for_each_guarded_cell(s_, [&](std::size_t, const auto& c) { a += std::abs(c.polygon_area()); });
    return a;
  }
  Result& r_;
  const System& s_;
  const double* fresh_area_;
  double hexagon_area_;
};

/// Runs `body(result)` and classifies how it ended: the body returns early, with the outcome
/// set, at a step cap (capped()); an exception is an instability or a refusal.
template <class Body>
Result classify(std::string name, Body&& body) {
  Result r;
  r.name = std::move(name);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    body(r);
    if (r.outcome != Outcome::convergence) r.outcome = Outcome::equilibrium;
  } catch (const turgor::InstabilityError& e) {
    r.outcome = Outcome::instability;
    r.message = e.what();
  } catch (const turgor::ParameterError& e) {
    r.outcome = Outcome::refused;
    r.message = e.what();
  }
  if (r.outcome == Outcome::equilibrium && (!r.finite || r.escaped > 0)) r.outcome = Outcome::violation;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

/// The cases' outcomes (docs/extremes.md) are those of the dynamic solver on the leapfrog, the
/// dynamic solver's step until version 0.14, and they stay on it; the predictor leapfrog, its
/// step since, halves the osmosis limit that sets dt in "K x 10" (docs/solver.md).
inline turgor::RelaxationSettings settings(std::size_t max_steps, double dt_factor = 1.0) {
  turgor::RelaxationSettings s;
  s.max_steps = max_steps;
  s.dt_factor = dt_factor;
  s.integrator = turgor::TimeIntegrator::leapfrog;
  return s;
}

/// True when `rep` (relaxed with `s`) ended at the step cap: the case ends there, its outcome
/// and message set.
inline bool capped(Result& r, const turgor::RelaxationReport& rep, const turgor::RelaxationSettings& s) {
  if (rep.status != turgor::RelaxationStatus::step_cap) return false;
  r.outcome = Outcome::convergence;
  r.message = turgor::outcome_message(rep, s);
  return true;
}

inline void note(Result& r, const turgor::RelaxationReport& rep) {
  r.dt_reductions = rep.dt_reductions;
  r.relaxation_steps = rep.steps;
  r.dt = rep.dt;
}

/// The fresh relaxation of one cell with parameters p.
inline Case fresh_case(std::string name, std::string change,
                       std::function<turgor::CellParameters(const Resolution&)> params, double dt_factor = 1.0,
                       std::size_t guard_interval = turgor::RelaxationSettings{}.guard_interval) {
  return {name, std::move(change), [=](const Resolution& res) {
            return classify(name, [&](Result& r) {
              turgor::Cell cell(params(res));
              const Watch watch(r, cell);
              turgor::RelaxationSettings s = settings(res.max_steps, dt_factor);
              s.guard_interval = guard_interval;
              const auto rep = turgor::relax(cell, s);
              if (!capped(r, rep, s)) note(r, rep);
            });
          }};
}

/// The fresh apple cell relaxed, then dried through `states` with `method`.
template <class Method>
Case drying_case(std::string name, std::string change, std::vector<double> states, Method method) {
  return {name, std::move(change), [=](const Resolution& res) {
            return classify(name, [&](Result& r) {
              turgor::Cell cell(res.base(res.wall_particles));
              double fresh_area = 0.0;
              const Watch watch(r, cell, &fresh_area);
              const turgor::RelaxationSettings s = settings(res.max_steps);
              if (capped(r, turgor::relax(cell, s), s)) return;
              cell.set_fresh_reference();
              fresh_area = std::abs(cell.polygon_area());
              for (double x : states) {
                turgor::prepare_dried_state(cell, x, method);
                const auto rep = turgor::relax(cell, s);
                if (capped(r, rep, s)) return;
                note(r, rep);
              }
            });
          }};
}

}  // namespace detail

/// The base material (Resolution::base, apple by default) with one change.
template <class F>
std::function<turgor::CellParameters(const Resolution&)> base_with(F change) {
  return [change](const Resolution& res) {
    turgor::CellParameters p = res.base(res.wall_particles);
    change(p);
    return p;
  };
}

/// A cell of fresh diameter d0 [m] by apple's own derivation (materials/apple.hpp): hexagon
/// perimeter pi d0 / lambda0, height 2 d0 / 3, T0 = 2 um and G from the Laplace relation so
/// the relaxed cell has diameter d0; every derived number (dx, masses, f0, gamma, k_b, dt)
/// then follows from these.
inline turgor::CellParameters sized_apple(int n, double d0) {
  const double turgor0 = 200.0e3, t0 = 2.0e-6;
  return turgor::materials::detail::sized_cell(
      n, d0, turgor0, turgor::materials::detail::laplace_modulus(turgor0, d0, t0), t0, 0.5);
}

/// Every case of docs/extremes.md, in its table's order.
inline std::vector<Case> cases() {
  using turgor::CellParameters;
  std::vector<Case> c;
  c.push_back(detail::fresh_case("reference", "fresh apple cell, dt = 1.0 x stable limit",
                                 base_with([](CellParameters&) {})));
  c.push_back(detail::drying_case("X/X0 = 0.05 fixed_mass", "dried 0.6, 0.3, 0.1, 0.05 (fixed mass)",
                                  {0.6, 0.3, 0.1, 0.05}, turgor::FixedMassDrying{}));
  c.push_back(detail::drying_case("X/X0 = 0.05 osmotic", "dried 0.6, 0.3, 0.1, 0.05 (osmotic)",
                                  {0.6, 0.3, 0.1, 0.05}, turgor::OsmoticDrying{}));
  c.push_back(detail::fresh_case("zero turgor, fresh P_T0 = 0", "CellParameters::turgor = 0",
                                 base_with([](CellParameters& p) { p.turgor = 0.0; p.osmotic_potential = 0.0; })));
  // Without the ambient pressure: with it, the slack cell at P_T = Pi = 0 and open osmosis is in
  // neutral equilibrium below the rest wall (any area, zero gauge pressure), and the residual
  // bias of the ambient load (0.2 % of the fresh area at 48 wall particles) drained it to 0.35 of
  // the fresh area in 125,000 steps (docs/extremes.md).
  c.push_back({"zero turgor state", "relaxed fresh cell (P_amb = 0), then P_T = 0 and Pi = 0 (L_p kept)",
               [](const Resolution& res) {
                 return detail::classify("zero turgor state", [&](Result& r) {
                   CellParameters base = res.base(res.wall_particles);
                   base.ambient_pressure = 0.0;
                   turgor::Cell cell(base);
                   double fresh_area = 0.0;
                   const detail::Watch watch(r, cell, &fresh_area);
                   const turgor::RelaxationSettings set = detail::settings(res.max_steps);
                   if (detail::capped(r, turgor::relax(cell, set), set)) return;
                   cell.set_fresh_reference();
                   fresh_area = std::abs(cell.polygon_area());
                   turgor::CellState s = cell.state();
                   s.turgor = 0.0;
                   s.osmotic_potential = 0.0;
                   cell.set_state(s);
                   const auto rep = turgor::relax(cell, set);
                   if (!detail::capped(r, rep, set)) detail::note(r, rep);
                 });
               }});
  c.push_back(detail::fresh_case("K x 10", "compression_modulus 60 MPa -> 600 MPa",
                                 base_with([](CellParameters& p) { p.compression_modulus *= 10.0; })));
  c.push_back(detail::fresh_case("G x 100", "shear_modulus 22.3 MPa -> 2.23 GPa",
                                 base_with([](CellParameters& p) { p.shear_modulus *= 100.0; })));
  c.push_back(detail::fresh_case("G x 0.01", "shear_modulus 22.3 MPa -> 223 kPa",
                                 base_with([](CellParameters& p) { p.shear_modulus *= 0.01; })));
  c.push_back(detail::fresh_case("D = 20 um", "cell of 20 um (apple's derivation)",
                                 [](const Resolution& res) { return sized_apple(res.wall_particles, 20.0e-6); }));
  c.push_back(detail::fresh_case("D = 500 um", "cell of 500 um (apple's derivation)",
                                 [](const Resolution& res) { return sized_apple(res.wall_particles, 500.0e-6); }));
  c.push_back(detail::fresh_case("mu x 1000", "viscosity 0.05 -> 50 Pa s",
                                 base_with([](CellParameters& p) { p.viscosity *= 1000.0; })));
  c.push_back(detail::fresh_case("dt = 1.5 x limit", "dt_factor 1.5",
                                 base_with([](CellParameters&) {}), 1.5));
  c.push_back(detail::fresh_case("dt = 1.5 x limit, no guards", "dt_factor 1.5, guard_interval 0",
                                 base_with([](CellParameters&) {}), 1.5, 0));
  c.push_back(detail::fresh_case("dt = 2 x limit", "dt_factor 2: past the explicit limit of the term that sets dt",
                                 base_with([](CellParameters&) {}), 2.0));
  c.push_back(detail::fresh_case("dt = 3 x limit", "dt_factor 3",
                                 base_with([](CellParameters&) {}), 3.0));
  c.push_back({"tissue of 1 cell", "Tissue of block_layout(1, 1): must relax like the cell",
               [](const Resolution& res) {
                 return detail::classify("tissue of 1 cell", [&](Result& r) {
                   const turgor::CellParameters p = res.base(res.wall_particles);
                   const turgor::TissueParameters tp{};
                   turgor::Tissue t(p, turgor::block_layout(1, 1, turgor::lattice_pitch(p.hexagon_perimeter, tp.pectin_thickness)), tp);
                   const detail::Watch watch(r, t);
                   const turgor::RelaxationSettings s = detail::settings(res.max_steps);
                   const auto rep = turgor::relax(t, s);
                   if (!detail::capped(r, rep, s)) detail::note(r, rep);
                 });
               }});
  c.push_back({"tissue of rows x columns cells", "Tissue of block_layout(rows, columns), capped",
               [](const Resolution& res) {
                 const std::string nm = "tissue of " + std::to_string(res.tissue_rows * res.tissue_columns) + " cells";
                 return detail::classify(nm, [&](Result& r) {
                   const turgor::CellParameters p = res.base(res.wall_particles);
                   const turgor::TissueParameters tp{};
                   turgor::Tissue t(p, turgor::block_layout(res.tissue_rows, res.tissue_columns,
                                                            turgor::lattice_pitch(p.hexagon_perimeter, tp.pectin_thickness)), tp);
                   const detail::Watch watch(r, t);
                   turgor::RelaxationSettings s = detail::settings(res.tissue_max_steps);
                   s.check_interval = std::min<std::size_t>(s.check_interval, res.tissue_max_steps);
                   s.window_steps = std::max(s.check_interval, std::min<std::size_t>(s.window_steps, res.tissue_max_steps));
                   const auto rep = turgor::relax(t, s);
                   if (!detail::capped(r, rep, s)) detail::note(r, rep);
                 });
               }});
  return c;
}

}  // namespace turgor::protocol::extremes
