#pragma once
/// \file
/// Time integration of the water network (docs/transport.md §2).
///
/// The network's equations (turgor/transport/network.hpp) are stiff: a tissue of n cells in a
/// row has time scales from C/(4G) (neighbouring cells) to n^2 C/G (the whole row), C = dW/dpsi
/// the capacity of a cell. WaterTransport integrates them with backward Euler, Newton's method
/// on each step (sparse LU of I - h dF/dW), and local extrapolation with step doubling: one step
/// of h and two of h/2 give W = 2 W_{h/2,h/2} - W_h (second order, L-stable) and the error
/// estimate |W_{h/2,h/2} - W_h|, which chooses the next step against `tolerance`.
///
/// Conservation is exact up to rounding, by construction:
///  - every step ends with the update W^{n+1} = W^n + h F(W*) from Newton's converged iterate
///    W*, so the water that leaves the cells is the flux sum itself, not a residual of Newton;
///  - each wall's flux is computed once and added to one cell and subtracted from the other, so
///    the cells' fluxes sum to zero, and the total water changes only by the evaporation, which
///    is summed from the same fluxes (totals().evaporated).
#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include "turgor/core/error.hpp"
#include "turgor/transport/network.hpp"
#include "turgor/transport/surface.hpp"

namespace turgor::transport {

/// A cell's water potential psi [Pa] and its derivative by the cell's water, dpsi/dW [Pa kg^-1]
/// (1/capacity; > 0 for a cell that takes up water as its potential rises).
struct CellPotential {
  double psi = 0.0;
  double derivative = 0.0;
};

/// psi of cell i holding water w [kg]. The derivative feeds Newton's Jacobian only: an
/// approximate one slows convergence but does not change the result.
template <class L>
concept WaterPotentialLaw = requires(const L& law, int i, double w) {
  { law.potential(i, w) } -> std::same_as<CellPotential>;
};

/// psi_i = psi_ref,i + (W - W_ref,i) / C_i: a cell of constant capacity C_i [kg Pa^-1] (for
/// analytic checks and as the linearisation of any law).
struct LinearWaterLaw {
  std::vector<double> reference_water;      ///< W_ref,i [kg]
  std::vector<double> reference_potential;  ///< psi_ref,i [Pa]
  std::vector<double> capacity;             ///< C_i [kg Pa^-1]

  [[nodiscard]] CellPotential potential(int i, double w) const {
    const auto k = static_cast<std::size_t>(i);
    return {reference_potential[k] + (w - reference_water[k]) / capacity[k], 1.0 / capacity[k]};
  }
};
static_assert(WaterPotentialLaw<LinearWaterLaw>);

/// Controls of WaterTransport.
struct TransportSettings {
  double tolerance = 1e-6;              ///< local error per step / water_scale
  double water_scale = 0.0;             ///< [kg]; 0: the largest cell water at the first call
  double initial_step = 0.0;            ///< first trial step [s]; 0: 1e-3 of the fastest wall time scale
  double max_step = std::numeric_limits<double>::infinity();  ///< [s]
  double newton_tolerance = 1e-12;      ///< Newton stops when max |dW| <= this x water_scale
  int max_newton_iterations = 30;

  void validate() const {
    detail::require_positive("transport tolerance", tolerance);
    detail::require_non_negative("transport water_scale [kg]", water_scale);
    detail::require_non_negative("transport initial_step [s]", initial_step);
    if (!(max_step > 0.0)) throw ParameterError("transport max_step [s]", max_step, "(0, inf]");
    detail::require_positive("transport newton_tolerance", newton_tolerance);
    if (max_newton_iterations < 1)
      throw ParameterError("transport max_newton_iterations", max_newton_iterations, "[1, inf)");
  }
};

/// What WaterTransport has done so far, over every advance() (a caller that discards a trial
/// advance, as DryingInTime does, keeps its own sums).
struct TransportTotals {
  double time = 0.0;          ///< [s]
  double evaporated = 0.0;    ///< time integral of the evaporation [kg]
  std::size_t steps = 0;      ///< accepted steps of advance()
  std::size_t rejected = 0;   ///< rejected trial steps (error or Newton failure)
  std::size_t newton_iterations = 0;
};

template <WaterPotentialLaw Law, SurfaceLaw Surface>
class WaterTransport {
 public:
  WaterTransport(WaterNetwork network, Law law, Surface surface, TransportSettings settings = {})
      : net_(std::move(network)), law_(std::move(law)), surface_(std::move(surface)), settings_(settings) {
    net_.validate();
    settings_.validate();
    if constexpr (requires { surface_.validate(); }) surface_.validate();
    const int n = net_.cell_count();
    // Jacobian pattern: the diagonal and both entries of every wall.
    pattern_.reserve(static_cast<std::size_t>(n) + 2 * net_.edges.size());
    for (int i = 0; i < n; ++i) pattern_.emplace_back(i, i, 0.0);
    for (const TransportEdge& e : net_.edges) {
      pattern_.emplace_back(e.a, e.b, 0.0);
      pattern_.emplace_back(e.b, e.a, 0.0);
    }
    jacobian_.resize(n, n);
    jacobian_.setFromTriplets(pattern_.begin(), pattern_.end());
    solver_.analyzePattern(jacobian_);
  }

  [[nodiscard]] const WaterNetwork& network() const noexcept { return net_; }
  [[nodiscard]] const Law& law() const noexcept { return law_; }
  [[nodiscard]] Law& law() noexcept { return law_; }
  [[nodiscard]] const Surface& surface() const noexcept { return surface_; }
  [[nodiscard]] const TransportSettings& settings() const noexcept { return settings_; }
  [[nodiscard]] const TransportTotals& totals() const noexcept { return totals_; }
  /// The step the next advance() will try first [s] (0 before the first).
  [[nodiscard]] double next_step() const noexcept { return next_step_; }
  /// Sets the step the next advance() tries first [s] (a resumed run's); 0: chosen afresh.
  void set_next_step(double h) {
    detail::require_non_negative("transport next step [s]", h);
    next_step_ = h;
  }

  /// dW/dt of every cell into `rate` [kg s^-1]; returns the total evaporation rate [kg s^-1].
  /// Throws ParameterError naming the cell if a cell's water is not positive.
  double rates(std::span<const double> w, std::span<double> rate) const {
    check_size(w.size());
    evaluate(w, rate);
    return evaporation_;
  }

  /// dF/dW at w, F the rates of rates() [s^-1], dense: the Jacobian Newton's method uses
  /// (I - h dF/dW), for checks against finite differences of rates().
  [[nodiscard]] Eigen::MatrixXd rate_jacobian(std::span<const double> w) {
    check_size(w.size());
    std::vector<double> rate(w.size());
    evaluate(w, rate);
    assemble(1.0);
    const auto n = static_cast<Eigen::Index>(w.size());
    return Eigen::MatrixXd::Identity(n, n) - Eigen::MatrixXd(jacobian_);
  }

  /// The fastest exchange time of the network at w [s]: the smallest of
  /// 1/|G (dpsi_a/dW + dpsi_b/dW)| over the walls and 1/|S_i e' dpsi_i/dW| over the surfaces
  /// (infinite without any). A negative dpsi/dW (a cell whose potential rises as it loses
  /// water) makes that exchange grow instead of decay at this rate.
  [[nodiscard]] double fastest_time_scale(std::span<const double> w) const {
    check_size(w.size());
    std::vector<double> rate(w.size());
    evaluate(w, rate);
    double fastest = 0.0;  // largest |rate constant| [1/s]
    for (std::size_t k = 0; k < net_.edges.size(); ++k) {
      const TransportEdge& e = net_.edges[k];
      fastest = std::max(fastest, std::abs(edge_conductance_[k] * (dpsi_[static_cast<std::size_t>(e.a)] +
                                                                   dpsi_[static_cast<std::size_t>(e.b)])));
    }
    for (std::size_t i = 0; i < w.size(); ++i) fastest = std::max(fastest, std::abs(surface_slope_[i] * dpsi_[i]));
    return fastest > 0.0 ? 1.0 / fastest : std::numeric_limits<double>::infinity();
  }

  /// Per-cell evaporation rate [kg s^-1] at water w (0 for interior cells).
  [[nodiscard]] std::vector<double> evaporation(std::span<const double> w) const {
    check_size(w.size());
    std::vector<double> rate(w.size());
    evaluate(w, rate);
    return surface_rate_;
  }

  /// One backward-Euler step of h [s] from w (updated in place); returns the water evaporated
  /// in it [kg]. Throws Error if Newton does not converge (advance() halves the step instead).
  double backward_euler(std::vector<double>& w, double h) {
    check_size(w.size());
    detail::require_positive("transport step h [s]", h);
    std::vector<double> out;
    double evaporated = 0.0;
    if (!try_backward_euler(w, h, out, evaporated))
      throw Error("turgor: water transport: Newton's method did not converge in a backward-Euler step of " +
                  std::to_string(h) + " s (max_newton_iterations " +
                  std::to_string(settings_.max_newton_iterations) + ")");
    w = std::move(out);
    return evaporated;
  }

  /// Advances w (in place) by `duration` [s] with error control; returns the water evaporated
  /// [kg]. Throws Error if the step falls below 1e-12 of the duration.
  double advance(std::vector<double>& w, double duration) {
    check_size(w.size());
    detail::require_non_negative("transport duration [s]", duration);
    if (settings_.water_scale == 0.0) settings_.water_scale = *std::max_element(w.begin(), w.end());
    detail::require_positive("transport water_scale [kg]", settings_.water_scale);
    if (next_step_ == 0.0) next_step_ = first_step(w);
    double done = 0.0, evaporated = 0.0;
    std::vector<double> full, half, twice;
    while (done < duration) {
      const double left = duration - done;
      if (left <= 1e-12 * duration) break;  // rounding of the accumulated steps
      double h = std::min({next_step_, settings_.max_step, left});
      if (!(h > 1e-12 * duration))
        throw Error("turgor: water transport: the step fell to " + std::to_string(h) + " s (error control or " +
                    "Newton failures); the law or the network is likely inconsistent");
      double e_full = 0.0, e_half = 0.0, e_twice = 0.0;
      const bool ok = try_backward_euler(w, h, full, e_full) && try_backward_euler(w, 0.5 * h, half, e_half) &&
                      try_backward_euler(half, 0.5 * h, twice, e_twice);
      if (!ok) {
        ++totals_.rejected;
        next_step_ = 0.25 * h;
        continue;
      }
      double err = 0.0;
      for (std::size_t i = 0; i < w.size(); ++i) err = std::max(err, std::abs(twice[i] - full[i]));
      err /= settings_.water_scale;
      const double factor = err > 0.0 ? 0.9 * std::sqrt(settings_.tolerance / err) : 4.0;
      if (err > settings_.tolerance) {
        ++totals_.rejected;
        next_step_ = h * std::max(0.1, factor);
        continue;
      }
      bool positive = true;
      for (std::size_t i = 0; i < w.size(); ++i) positive = positive && 2.0 * twice[i] - full[i] > 0.0;
      if (!positive) {  // the extrapolation overshot an emptying cell: a smaller step
        ++totals_.rejected;
        next_step_ = 0.25 * h;
        continue;
      }
      for (std::size_t i = 0; i < w.size(); ++i) w[i] = 2.0 * twice[i] - full[i];
      const double e = 2.0 * (e_half + e_twice) - e_full;
      evaporated += e;
      totals_.evaporated += e;
      totals_.time += h;
      ++totals_.steps;
      done = h == left ? duration : done + h;
      // Grow at most 4x per step; a step clipped by `left` does not shrink the suggestion.
      if (h < left || factor < 1.0) next_step_ = h * std::min(4.0, factor);
    }
    return evaporated;
  }

 private:
  void check_size(std::size_t size) const {
    if (size != static_cast<std::size_t>(net_.cell_count()))
      throw ParameterError("water vector size", static_cast<double>(size),
                           "the network's cell count " + std::to_string(net_.cell_count()));
  }

  // rate = F(w); fills psi_, dpsi_, drive_ and evaporation_.
  void evaluate(std::span<const double> w, std::span<double> rate) const {
    const std::size_t n = w.size();
    psi_.resize(n);
    dpsi_.resize(n);
    surface_rate_.assign(n, 0.0);
    surface_slope_.assign(n, 0.0);
    evaporation_ = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!(w[i] > 0.0) || !std::isfinite(w[i]))
        throw ParameterError("water of cell " + std::to_string(i) + " [kg]", w[i], "(0, inf)");
      const CellPotential c = law_.potential(static_cast<int>(i), w[i]);
      psi_[i] = c.psi;
      dpsi_[i] = c.derivative;
      rate[i] = 0.0;
    }
    // Each wall's flux q = g (psi_b - psi_a) into a, out of b, with g its conductance at w
    // (constant, or closing with the membranes' moisture: MembraneDrying), and dq/dW_a,
    // dq/dW_b for the Jacobian.
    const MembraneDrying& m = net_.membranes;
    if (m.active()) {
      membrane_.resize(n);
      for (std::size_t i = 0; i < n; ++i) membrane_[i] = m.factor(i, w[i]);
    }
    edge_conductance_.resize(net_.edges.size());
    edge_slope_a_.resize(net_.edges.size());
    edge_slope_b_.resize(net_.edges.size());
    for (std::size_t k = 0; k < net_.edges.size(); ++k) {
      const TransportEdge& e = net_.edges[k];
      const auto a = static_cast<std::size_t>(e.a), b = static_cast<std::size_t>(e.b);
      const double dpsi = psi_[b] - psi_[a];
      double g = e.conductance, dg_a = 0.0, dg_b = 0.0;
      if (m.active()) {
        const auto [fa, dfa] = membrane_[a];
        const auto [fb, dfb] = membrane_[b];
        const double sum = fa + fb;
        if (sum > 0.0) {  // both membranes shut (f underflows for a cell dried to nothing): no flow
          // In the ratios r = f / (f_a + f_b), which stay in [0, 1] where f_a and f_b are
          // tiny (their squares would underflow to 0/0).
          const double ra = fa / sum, rb = fb / sum;
          g = e.conductance * 2.0 * fa * rb;
          dg_a = e.conductance * 2.0 * rb * rb * dfa;
          dg_b = e.conductance * 2.0 * ra * ra * dfb;
        } else {
          g = 0.0;
        }
      }
      edge_conductance_[k] = g;
      edge_slope_a_[k] = dg_a * dpsi - g * dpsi_[a];
      edge_slope_b_[k] = dg_b * dpsi + g * dpsi_[b];
      const double q = g * dpsi;
      rate[a] += q;
      rate[b] -= q;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (net_.surface[i] == 0.0) continue;
      const SurfaceDrive d = surface_.drive(psi_[i]);
      surface_rate_[i] = net_.surface[i] * d.value;
      surface_slope_[i] = net_.surface[i] * d.derivative;
      rate[i] -= surface_rate_[i];
      evaporation_ += surface_rate_[i];
    }
  }

  // Backward Euler from w over h into out; false if Newton fails or leaves the law's domain.
  bool try_backward_euler(const std::vector<double>& w, double h, std::vector<double>& out, double& evaporated) {
    const std::size_t n = w.size();
    out = w;
    std::vector<double> rate(n);
    Eigen::VectorXd residual(static_cast<Eigen::Index>(n));
    const double stop = settings_.newton_tolerance * scale(w);
    for (int it = 0; it < settings_.max_newton_iterations; ++it) {
      ++totals_.newton_iterations;
      if (!safe_evaluate(out, rate)) return false;
      for (std::size_t i = 0; i < n; ++i)
        residual[static_cast<Eigen::Index>(i)] = out[i] - w[i] - h * rate[i];
      assemble(h);
      solver_.factorize(jacobian_);
      if (solver_.info() != Eigen::Success) return false;
      const Eigen::VectorXd delta = solver_.solve(residual);
      // Damped where the full update would empty a cell: no iterate goes below a tenth of the
      // last one's water (a law or membrane that is steep near W = 0 would otherwise throw
      // Newton out of its domain and the step would be rejected).
      double damping = 1.0;
      for (std::size_t i = 0; i < n; ++i) {
        const double d = delta[static_cast<Eigen::Index>(i)];
        if (d > 0.9 * out[i]) damping = std::min(damping, 0.9 * out[i] / d);
      }
      double largest = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        out[i] -= damping * delta[static_cast<Eigen::Index>(i)];
        largest = std::max(largest, std::abs(delta[static_cast<Eigen::Index>(i)]));
      }
      if (!std::isfinite(largest)) return false;
      if (largest <= stop) {
        // The flux-form update from the converged iterate (see the file comment).
        if (!safe_evaluate(out, rate)) return false;
        const double e = evaporation_;
        for (std::size_t i = 0; i < n; ++i) out[i] = w[i] + h * rate[i];
        for (double x : out)
          if (!(x > 0.0)) return false;
        evaporated = h * e;
        return true;
      }
    }
    return false;
  }

  bool safe_evaluate(std::span<const double> w, std::span<double> rate) const {
    for (double x : w)
      if (!(x > 0.0) || !std::isfinite(x)) return false;
    evaluate(w, rate);
    return true;
  }

  // J = I - h dF/dW at the last evaluate().
  void assemble(double h) {
    auto* values = jacobian_.valuePtr();
    std::fill(values, values + jacobian_.nonZeros(), 0.0);
    const std::size_t n = psi_.size();
    for (std::size_t i = 0; i < n; ++i)
      jacobian_.coeffRef(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)) =
          1.0 + h * surface_slope_[i] * dpsi_[i];
    for (std::size_t k = 0; k < net_.edges.size(); ++k) {  // rate_a += q, rate_b -= q
      const TransportEdge& e = net_.edges[k];
      const auto a = static_cast<Eigen::Index>(e.a), b = static_cast<Eigen::Index>(e.b);
      jacobian_.coeffRef(a, a) -= h * edge_slope_a_[k];
      jacobian_.coeffRef(a, b) -= h * edge_slope_b_[k];
      jacobian_.coeffRef(b, a) += h * edge_slope_a_[k];
      jacobian_.coeffRef(b, b) += h * edge_slope_b_[k];
    }
  }

  [[nodiscard]] double scale(const std::vector<double>& w) const {
    return settings_.water_scale > 0.0 ? settings_.water_scale : *std::max_element(w.begin(), w.end());
  }

  // 1e-3 of the fastest exchange time at w.
  [[nodiscard]] double first_step(const std::vector<double>& w) const {
    if (settings_.initial_step > 0.0) return settings_.initial_step;
    const double t = fastest_time_scale(w);
    return std::isfinite(t) ? 1e-3 * t : 1.0;
  }

  WaterNetwork net_;
  Law law_;
  Surface surface_;
  TransportSettings settings_;
  TransportTotals totals_;
  double next_step_ = 0.0;
  std::vector<Eigen::Triplet<double>> pattern_;
  Eigen::SparseMatrix<double> jacobian_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> solver_;
  mutable std::vector<double> psi_, dpsi_, surface_rate_, surface_slope_;
  mutable std::vector<double> edge_conductance_, edge_slope_a_, edge_slope_b_;  // g, dq/dW_a, dq/dW_b per wall
  mutable std::vector<std::pair<double, double>> membrane_;                   // f, df/dW per cell
  mutable double evaporation_ = 0.0;
};

}  // namespace turgor::transport
