#pragma once
/// \file
/// A tissue: cells on a hexagonal lattice glued by pectin springs (paper §8.3, A.21-A.22).
///
/// Each cell keeps its own fluid and its own per-cell neighbour search: fluid only ever sees
/// its own cell. Cells meet only through wall particles:
///   A.21  pectin: a linear spring F = -k_pectin (|x_km| - g_km) x_km/|x_km| between each pair
///         of initially adjacent wall particles of two neighbouring cells (tissue/layout.hpp
///         pairs them), g_km their initial distance times the mean length scale of the two
///         cells (terms/pectin.hpp);
///   A.22  contact: LJ repulsion (the A.6 law) between a wall particle and the wall segments
///         of other cells, found by one tissue-level neighbour search, with r0 = the pectin
///         thickness g times the same mean scale, so the fresh tissue (walls g apart) is not
///         pre-stressed (terms/cell_contact.hpp).
/// The terms come from the second bundle, `TissuePolicies` (turgor/fwd.hpp).
/// The tissue is a KickDriftSystem: the integrator sequences it like a single cell.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <exception>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "turgor/cell/cell.hpp"
#include "turgor/cell/drying.hpp"
#include "turgor/cell/relaxation.hpp"
#include "turgor/core/error.hpp"
#include "turgor/detail/tissue_loops.hpp"
#include "turgor/fwd.hpp"
#include "turgor/neighbors/cell_list.hpp"
#include "turgor/terms/cell_contact.hpp"
#include "turgor/terms/pectin.hpp"
#include "turgor/terms/term_list.hpp"
#include "turgor/tissue/case_hardening.hpp"
#include "turgor/tissue/layout.hpp"
#include "turgor/tissue/parameters.hpp"
#include "turgor/wall/lennard_jones.hpp"

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace turgor {

template <CellPolicies Policies, TissuePolicies TP>
class BasicTissue {
 public:
  using CellType = BasicCell<Policies>;
  /// Both bundles: a checkpoint records this type, so a tissue of other terms refuses it.
  using policies = std::pair<Policies, TP>;
  using cell_policies = Policies;
  using Integrator = typename Policies::integrator;

  /// Builds every cell of `layout` as the initial hexagon of `cell` at its lattice centre.
  /// The layout's pitch must leave the gap g (build it with lattice_pitch(perimeter, g)).
  /// `search` is every cell's neighbour search with its run-time settings (copied per cell).
  BasicTissue(const CellParameters& cell, const TissueLayout& layout, const TissueParameters& tp = {},
              const typename Policies::neighbor_search& search = {})
      : params_(cell), tissue_(tp), layout_(layout) {
    tp.validate();
    cells_.reserve(layout.centres.size());
    for (const Vec2& c : layout.centres) cells_.emplace_back(cell, c, search);
    bonds_ = pectin_bonds(layout, cell.hexagon_perimeter, cell.wall_particles, tp.pectin_thickness);
    const DerivedNumerics& d = cells_.front().numerics();
    pectin_stiffness_ = tp.pectin_stiffness_ratio * d.wall_stiffness;
    contact_strength_ = tp.contact_strength_ratio * d.contact_strength;
    const std::size_t nw = cells_.front().wall().size();
    wall_points_.resize(cells_.size() * nw);
    scale_.assign(cells_.size(), 1.0);
    wall_mass_.assign(cells_.size(), 0.0);
    compute_rates();
  }

  // ---- KickDriftSystem ---------------------------------------------------------------
  // Per-cell work runs in parallel over cells when OpenMP is available. Each cell's update is
  // serial and touches only that cell, so the result does not depend on the thread count.
  void kick(double dt) {
    for_each_cell([dt](CellType& c) { c.kick(dt); });
  }
  void drift(double dt) {
    for_each_cell([dt](CellType& c) { c.drift(dt); });
  }
  void store_rates() {
    for_each_cell([](CellType& c) { c.store_rates(); });
  }
  void kick_rate_change(double dt) {
    for_each_cell([dt](CellType& c) { c.kick_rate_change(dt); });
  }
  void compute_rates();
  void step(double dt) {
    Integrator{}.step(*this, dt);
    ++steps_;
  }
  /// One step with another integrator than the policy's (relax() with
  /// RelaxationSettings::integrator), counted like step().
  template <class I>
  void step_with(const I& integrator, double dt) {
    integrator.step(*this, dt);
    ++steps_;
  }

  // ---- access ------------------------------------------------------------------------
  [[nodiscard]] std::size_t size() const noexcept { return cells_.size(); }
  [[nodiscard]] const CellType& cell(std::size_t id) const { return cells_.at(id); }
  [[nodiscard]] CellType& cell(std::size_t id) { return cells_.at(id); }
  [[nodiscard]] const std::vector<CellType>& cells() const noexcept { return cells_; }
  [[nodiscard]] const TissueLayout& layout() const noexcept { return layout_; }
  [[nodiscard]] const std::vector<PectinBond>& bonds() const noexcept { return bonds_; }
  [[nodiscard]] const CellParameters& parameters() const noexcept { return params_; }
  [[nodiscard]] const TissueParameters& tissue_parameters() const noexcept { return tissue_; }
  [[nodiscard]] std::size_t steps() const noexcept { return steps_; }
  [[nodiscard]] double pectin_stiffness() const noexcept { return pectin_stiffness_; }

  /// Sum of the cells' wall-polygon areas [m^2] (the relaxation's area criterion).
  [[nodiscard]] double polygon_area() const noexcept {
    double a = 0.0;
    for (const CellType& c : cells_) a += std::abs(c.polygon_area());
    return a;
  }
  [[nodiscard]] double kinetic_energy() const noexcept {
    double e = 0.0;
    for (const CellType& c : cells_) e += c.kinetic_energy();
    return e;
  }
  /// Zeroes every particle velocity of every cell (kinetic damping in relax()).
  void stop_motion() noexcept {
    for (CellType& c : cells_) c.stop_motion();
  }
  /// Scales every velocity-dependent force of the tissue, the pectin dashpots and every cell's
  /// (BasicCell::set_dissipation), by `factor` in [0, 1].
  void set_dissipation(double factor) {
    detail::require_in_closed("dissipation factor", factor, 0.0, 1.0);
    dissipation_ = factor;
    for (CellType& c : cells_) c.set_dissipation(factor);
  }
  [[nodiscard]] double dissipation() const noexcept { return dissipation_; }
  /// Keeps the velocity-dependent forces' share of every cell's accelerations apart, the
  /// pectin dashpots' included (BasicCell::set_split_velocity_forces).
  void set_split_velocity_forces(bool on) {
    for (CellType& c : cells_) c.set_split_velocity_forces(on);
  }
  [[nodiscard]] bool split_velocity_forces() const noexcept {
    return !cells_.empty() && cells_.front().split_velocity_forces();
  }
  /// Current length of every pectin bond [m], in bond order.
  [[nodiscard]] std::vector<double> bond_lengths() const {
    std::vector<double> l;
    l.reserve(bonds_.size());
    for (const PectinBond& b : bonds_) l.push_back((wall_x(b.cell_a, b.particle_a) - wall_x(b.cell_b, b.particle_b)).norm());
    return l;
  }
  /// Number of wall particles of any cell that lie inside another cell's wall polygon.
  [[nodiscard]] std::size_t interpenetrations() const {
    std::size_t n = 0;
    for (std::size_t a = 0; a < cells_.size(); ++a) {
      const std::span<const Vec2> poly(cells_[a].wall().position);
      for (std::size_t b : neighbours_of(a)) {
        for (const Vec2& x : cells_[b].wall().position)
          if (geometry::contains(poly, x)) ++n;
      }
    }
    return n;
  }

  /// Stable-step limits: the most restrictive over cells, plus the pectin spring (folded into
  /// wall_spring) and the cell-cell contact.
  [[nodiscard]] TimeStepLimits time_step_limits() const {
    TimeStepLimits t = cells_.front().time_step_limits();
    double m_min = cells_.front().wall().mass;
    for (const CellType& c : cells_) {
      t.take_smaller(c.time_step_limits());
      m_min = std::min(m_min, c.wall().mass);
    }
    // Dashpots: a corner particle carries two wall dashpots and up to two pectin dashpots;
    // m / (2 sum gamma) keeps the cell's safety factor (m_w / (4 gamma) for two).
    // Without bonds (a 1-cell tissue) neither the pectin spring nor its dashpot acts, and
    // neither may limit dt: the 1-cell tissue then steps exactly like a single cell.
    double gamma_p = 0.0;
    if (!bonds_.empty())
      for (const CellType& c : cells_) gamma_p = std::max(gamma_p, pectin_damping(c, c));
    if (gamma_p > 0.0) {
      for (const CellType& c : cells_)
        t.dashpot = std::min(t.dashpot, c.wall().mass / (2.0 * (2.0 * c.damping() + 2.0 * gamma_p)));
    }
    if (pectin_stiffness_ > 0.0 && !bonds_.empty())
      t.wall_spring = std::min(t.wall_spring, TimeStepLimits::spring_factor * std::sqrt(m_min / (pectin_stiffness_ + reference_wall_stiffness())));
    if (contact_strength_ > 0.0 && cells_.size() > 1) {
      const double min_scale = *std::min_element(scale_.begin(), scale_.end());
      const LennardJonesRepulsion lj(contact_strength_, tissue_.pectin_thickness * min_scale);
      t.contact = std::min(t.contact, TimeStepLimits::spring_factor * std::sqrt(m_min / lj.stiffness(0.9)));
    }
    return t;
  }

  /// Records every cell's relaxed fresh state (see BasicCell::set_fresh_reference).
  void set_fresh_reference() {
    fresh_area_.clear();
    for (CellType& c : cells_) {
      c.set_fresh_reference();
      fresh_area_.push_back(std::abs(c.polygon_area()));
    }
  }

  /// Prepares every cell for the boundary state X/X0 = x under `profile` (each cell dries the
  /// fraction of its layer) with drying method `method`. Each cell's particles move affinely
  /// about its own centroid (cell/drying.hpp); where that rescales, the cell centres also move
  /// toward the tissue centroid by the largest factor, so that no two rescaled cells overlap
  /// (centre distance s_max p >= (s_i + s_j) p / 2) and the pectin springs close the gaps.
  /// With the mean factor instead, case-hardened fixed-mass states started with the moister
  /// interior cells overlapping their neighbours, and two coarse runs blew up.
  template <DryingMethod M>
  void prepare_dried_state(double x, const CaseHardeningProfile& profile, const M& method) {
    prepare_cell_states(cell_moistures(profile, layout_.layer, x), method);
    boundary_x_ = x;
  }

  /// Prepares cell i for X/X0 = xs[i] with drying method `method` (one value per cell, e.g.
  /// from water transport, turgor/transport/), moving the cells as prepare_dried_state does.
  /// A non-empty `reference_turgor` replaces each cell's P_T (the reference of its equation of
  /// state) by reference_turgor[i] [Pa]. Throws ParameterError unless xs (and a non-empty
  /// reference_turgor) has one value per cell, each x in (0, 1].
  template <DryingMethod M>
  void prepare_cell_states(std::span<const double> xs, const M& method,
                           std::span<const double> reference_turgor = {}) {
    if (xs.size() != cells_.size())
      throw ParameterError("cell moisture count", static_cast<double>(xs.size()),
                           "the tissue's cell count " + std::to_string(cells_.size()));
    if (!reference_turgor.empty() && reference_turgor.size() != cells_.size())
      throw ParameterError("reference turgor count", static_cast<double>(reference_turgor.size()),
                           "the tissue's cell count " + std::to_string(cells_.size()));
    for (std::size_t i = 0; i < xs.size(); ++i)
      detail::require_in_half_open("X/X0 of cell " + std::to_string(i), xs[i], 0.0, 1.0);
    Vec2 tissue_centre = Vec2::Zero();
    std::vector<Vec2> before(cells_.size());
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      before[i] = geometry::centroid(std::span<const Vec2>(cells_[i].wall().position));
      tissue_centre += before[i];
    }
    tissue_centre /= static_cast<double>(cells_.size());
    double max_scale = 0.0;
    std::vector<double> scale(cells_.size());
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      const double a0 = std::abs(cells_[i].polygon_area());
      turgor::prepare_dried_state(cells_[i], xs[i], method);
      if (!reference_turgor.empty()) {
        CellState st = cells_[i].state();
        st.turgor = reference_turgor[i];
        cells_[i].set_state(st);
      }
      scale[i] = std::sqrt(std::abs(cells_[i].polygon_area()) / a0);
      max_scale = std::max(max_scale, scale[i]);
    }
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      const Vec2 shift = (tissue_centre + max_scale * (before[i] - tissue_centre)) - before[i];
      if (shift.squaredNorm() > 0.0) cells_[i].translate(shift);
    }
    compute_rates();
  }

  // ---- checkpoint (io/checkpoint.hpp) ----------------------------------------------------
  [[nodiscard]] static constexpr const char* checkpoint_kind() noexcept { return "tissue"; }
  /// Passes the tissue's parameters, layout, every cell and the pectin bonds to `ar` (writing
  /// only; reading goes through from_checkpoint).
  template <class Archive>
  void visit_checkpoint(Archive& ar) {
    static_assert(!Archive::loading, "load a tissue with from_checkpoint");
    visit_header(ar, tissue_, layout_);
    std::size_t n = cells_.size();
    ar("tissue.cells", n);
    for (CellType& c : cells_) c.visit_checkpoint(ar);
    visit_state(ar);
  }
  template <class Reader>
  [[nodiscard]] static BasicTissue from_checkpoint(Reader& r) {
    TissueParameters tp;
    TissueLayout layout;
    visit_header(r, tp, layout);
    std::size_t n = 0;
    r("tissue.cells", n);
    if (n == 0 || n != layout.centres.size())
      r.fail("cell count " + std::to_string(n) + " does not match the layout's " +
             std::to_string(layout.centres.size()));
    std::vector<CellType> cells;
    cells.reserve(n);
    for (std::size_t i = 0; i < n; ++i) cells.push_back(CellType::from_checkpoint(r));
    try {
      tp.validate();
    } catch (const ParameterError& e) {
      r.fail(std::string("invalid tissue parameter: ") + e.what());
    }
    BasicTissue t(cells.front().parameters(), layout, tp);
    t.cells_ = std::move(cells);
    t.visit_state(r);
    if (!t.fresh_area_.empty() && t.fresh_area_.size() != n) r.fail("fresh areas do not match the cell count");
    if (t.scale_.size() != n) r.fail("length scales do not match the cell count");
    return t;
  }

  /// X/X0 of the boundary state last prepared (1 for the fresh tissue).
  [[nodiscard]] double boundary_moisture() const noexcept { return boundary_x_; }

 private:
  /// Applies f to every cell, in parallel over cells under OpenMP. An exception thrown for one
  /// cell is rethrown here after the loop (none may leave an OpenMP region).
  template <class F>
  void for_each_cell(F&& f) {
    const auto n = static_cast<std::ptrdiff_t>(cells_.size());
    cell_errors_.assign(cells_.size(), nullptr);  // reused: no allocation per step
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      guarded(cell_errors_[k], [&] { f(cells_[k]); });
    }
    rethrow_first(cell_errors_);
  }
  /// g(), its exception (if any) kept in `error` instead of thrown: for loops inside OpenMP regions.
  template <class G>
  static void guarded(std::exception_ptr& error, G&& g) noexcept {
    try {
      g();
    } catch (...) {
      error = std::current_exception();
    }
  }
  /// Rethrows the first exception `errors` holds (clearing it), if any.
  static void rethrow_first(std::vector<std::exception_ptr>& errors) {
    for (std::exception_ptr& e : errors)
      if (e) std::rethrow_exception(std::exchange(e, nullptr));
  }

  /// Whether every wall position and length scale is finite (compute_rates' row path).
  [[nodiscard]] bool walls_finite() const noexcept {
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      if (!std::isfinite(scale_[i])) return false;
      for (const Vec2& x : cells_[i].wall().position)
        if (!std::isfinite(x.x()) || !std::isfinite(x.y())) return false;
    }
    return true;
  }
  [[nodiscard]] const Vec2& wall_x(int cell_id, int particle) const {
    return cells_[static_cast<std::size_t>(cell_id)].wall().position[static_cast<std::size_t>(particle)];
  }
  [[nodiscard]] std::vector<std::size_t> neighbours_of(std::size_t id) const {
    std::vector<std::size_t> out;
    for (int n : layout_.neighbours[id]) out.push_back(static_cast<std::size_t>(n));
    return out;
  }
  /// gamma_p of the pectin dashpot between a particle of `a` and one of `b` [N s/m].
  [[nodiscard]] double pectin_damping(const CellType& a, const CellType& b) const noexcept {
    return PectinDashpot::damping(dissipation_ * tissue_.pectin_damping_ratio, pectin_stiffness_, a.wall().mass,
                                  b.wall().mass);
  }
  [[nodiscard]] double reference_wall_stiffness() const noexcept {
    return cells_.front().numerics().wall_stiffness;
  }

  template <class Archive>
  static void visit_header(Archive& ar, TissueParameters& tp, TissueLayout& layout);
  template <class Archive>
  void visit_state(Archive& ar);

  CellParameters params_;
  TissueParameters tissue_;
  TissueLayout layout_;
  std::vector<CellType> cells_;
  std::vector<PectinBond> bonds_;
  CellList wall_search_;
  std::vector<detail::ContactRow> contact_rows_;  // compute_rates: contacts found per grid row
  std::vector<Vec2> wall_points_;
  std::vector<double> fresh_area_;  // per cell [m^2], empty until set_fresh_reference
  std::vector<double> scale_;       // per cell: sqrt(A / A_fresh), 1 before the fresh state
  std::vector<double> wall_mass_;   // per cell: wall particle mass [kg], as of compute_rates
  std::vector<std::exception_ptr> cell_errors_;  // scratch of for_each_cell
  double pectin_stiffness_ = 0.0;
  double contact_strength_ = 0.0;
  double boundary_x_ = 1.0;
  double dissipation_ = 1.0;
  std::size_t steps_ = 0;
};

template <CellPolicies Policies, TissuePolicies TP>
void BasicTissue<Policies, TP>::compute_rates() {
  // Length scale of each cell against its relaxed fresh state (1 until that is recorded): the
  // pectin rest length and the contact length of a pair follow the mean of its two cells. It
  // depends on the wall positions alone, so the contacts can be found while the cells'
  // own rates are computed.
  for (std::size_t i = 0; i < cells_.size(); ++i)
    scale_[i] = fresh_area_.empty() ? 1.0
                                    : std::sqrt(std::abs(cells_[i].polygon_area()) / fresh_area_[i]);
  const TissueTermContext ctx{bonds_, scale_, wall_mass_, pectin_stiffness_, dissipation_ * tissue_.pectin_damping_ratio,
                              contact_strength_, tissue_.pectin_thickness};
  const auto update_wall_masses = [&] {
    for (std::size_t i = 0; i < cells_.size(); ++i) wall_mass_[i] = cells_[i].wall().mass;
  };
  const bool contact = TP::contact_terms::size > 0 && contact_strength_ > 0.0;
  const auto max_scale = [&] { return *std::max_element(scale_.begin(), scale_.end()); };
#if defined(_OPENMP)
  // One contact term: the rows of its cell list are evaluated in the same parallel region as
  // the cells (a thread done with its cells takes rows, in chunks of 8: single rows cost the
  // coarse tissue more to hand out than they saved), and applied after the tissue bonds in the
  // serial pass's order (detail::evaluate_contact_row), so the result is bitwise the serial
  // pass's for any thread count. The cells keep for_each_cell's static schedule, so each
  // thread works on the cells its kick and drift touched. One thread takes the serial pass
  // below, which is the same without the records; so does a wall that is not finite, so that
  // its cell reports it (InstabilityError, naming the cell) before the contact search would.
  if constexpr (TP::contact_terms::size == 1) {
    if (contact && omp_get_max_threads() > 1 && walls_finite()) {
      const auto term = std::get<0>(make_terms<typename TP::contact_terms>(ctx));
      const std::span<const Vec2> pts =
          detail::build_contact_search(cells_, term, max_scale(), wall_search_, wall_points_);
      const int rows = wall_search_.rows();
      std::vector<detail::ContactRow>& buffers = contact_rows_;
      if (buffers.size() < static_cast<std::size_t>(rows)) buffers.resize(static_cast<std::size_t>(rows));
      std::vector<std::exception_ptr>& errors = cell_errors_;
      errors.assign(cells_.size() + static_cast<std::size_t>(rows), nullptr);  // cells', then rows'
      const auto n = static_cast<std::ptrdiff_t>(cells_.size());
#pragma omp parallel
      {
#pragma omp for schedule(static) nowait
        for (std::ptrdiff_t i = 0; i < n; ++i) {
          const auto k = static_cast<std::size_t>(i);
          guarded(errors[k], [&] { cells_[k].compute_rates(); });
        }
#pragma omp for schedule(dynamic, 8) nowait
        for (int row = 0; row < rows; ++row) {
          const auto k = static_cast<std::size_t>(row);
          guarded(errors[cells_.size() + k], [&] {
            detail::evaluate_contact_row(cells_, term, wall_search_, pts, row, buffers[k].records);
          });
        }
      }
      rethrow_first(errors);
      update_wall_masses();
      detail::tissue_bond_pass(cells_, std::span<const PectinBond>(bonds_), make_terms<typename TP::bond_terms>(ctx));
      for (int row = 0; row < rows; ++row)
        for (const detail::ContactRecord& c : buffers[static_cast<std::size_t>(row)].records) detail::apply_contact(cells_, c);
      return;
    }
  }
#endif
  for_each_cell([](CellType& c) { c.compute_rates(); });
  update_wall_masses();
  detail::tissue_bond_pass(cells_, std::span<const PectinBond>(bonds_), make_terms<typename TP::bond_terms>(ctx));
  if constexpr (TP::contact_terms::size > 0) {
    if (!contact) return;
    const double m = max_scale();
    for_each_term(make_terms<typename TP::contact_terms>(ctx), [&](const auto& term) {
      detail::cell_contact_pass(cells_, term, m, wall_search_, wall_points_);
    });
  }
}


/// E_ref of a tissue: the sum of its cells' (relaxation.hpp).
template <CellPolicies Policies, TissuePolicies TP>
[[nodiscard]] double reference_energy(const BasicTissue<Policies, TP>& t) {
  double e = 0.0;
  for (const auto& c : t.cells()) e += reference_energy(c);
  return e;
}

}  // namespace turgor

#include "turgor/tissue/tissue_checkpoint.hpp"  // IWYU pragma: export
