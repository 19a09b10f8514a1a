#pragma once
/// \file
/// The pieces of the quasi-static solver of relax() (cell/relaxation.hpp): the equilibrium
/// residuals both solvers are judged by, and FIRE, the minimiser that drives the explicit step
/// to rest.
///
/// **Residuals** (the physical convergence criterion; docs/solver.md):
///  - force residual: the root mean square over every fluid and wall particle of |m_i a_i|,
///    the net force on the particle (F m_i |a_i| for a fluid particle made F times heavier
///    while relaxing, BasicCell::set_fluid_inertia), over the turgor load of one wall segment,
///    F_ref = |P_T0| Z0 L0 (L0 = hexagon perimeter / n_w, the particle spacing). At rest every
///    velocity-dependent force (dashpots, viscosity) is zero, so a zero residual is a static
///    equilibrium of the positions and the densities as they are.
///  - pressure balance: where A.18 is open (L_p > 0), the drive of the mass transfer, the
///    cell's mean gauge pressure P minus -Pi, over |P_T0|; for the one-way valve only its
///    positive part (a slack cell below -Pi is balanced: the valve is shut). The largest over
///    the cells of a tissue.
///  - diagnostics, used by no criterion: the force residual's wall and fluid shares, and the
///    spread of the fluid particles' pressures about their cell's mean (EquilibriumResiduals).
///
/// **FIRE** (Bitzek et al., Phys. Rev. Lett. 97, 170201, 2006; the parameters of FIRE 2.0,
/// Guenole et al., Comput. Mater. Sci. 175, 109584, 2020), on the step RelaxationSettings::integrator
/// names (the system's own leapfrog, or the predictor leapfrog of the programs' dried states).
/// Before each step, with P = sum_i m_i v_i . a_i the power of the forces (with a heavier fluid,
/// FireSettings::fluid_inertia, the fluid's share of it is its power over the factor):
///  - P > 0: the velocity turns toward the force, v <- (1 - alpha) v + alpha |v| a / |a|
///    (norms weighted by the masses, i.e. FIRE in the coordinates sqrt(m) x); after N_delay
///    such steps in a row dt grows by f_inc up to dt_max and alpha shrinks by f_alpha;
///  - P <= 0 (the system climbs): every velocity is zeroed, dt shrinks by f_dec (not below
///    dt_min) and alpha returns to alpha_start.
/// With FireSettings::power_at_rest, P and the |a| of the mixing are those of the forces at
/// rest (a minus its velocity-dependent share, kept apart by the rate evaluation; the mixing
/// still turns v toward the step's own a): the equilibrium is judged at rest, and the viscous
/// drag of a settling creep would otherwise count as the system climbing.
/// **Two-way mass transfer as an equilibrium condition.** A.18 with the model's L_p moves
/// water on the time scale of the whole cell's compliance (the fresh inflation took 56,700
/// explicit steps at 48 wall particles), and its explicit rate cannot be raised past the
/// fluid's own limit (time_step.hpp, osmosis). Where A.18 is two-way (L_p > 0, not the valve)
/// the quasi-static solver can therefore also impose what A.18 tends to (`project_mass`, off by
/// default: it moved the fresh coarse cell's area by 0.8 %), after every step: each
/// fluid particle's mass and density are scaled by 1 + delta_i, delta_i = -(P_i - (-Pi)) /
/// (rho_i c_i^2), which brings its gauge pressure to -Pi at the current positions (its volume
/// m/rho unchanged); with the cell-mean drive (`osmosis_per_particle` off) one delta from the
/// mean pressure and mean rho c^2 for all. At most 1 % of a particle's mass moves per step.
/// A.18 itself keeps running in the step; both tend to the same equilibrium. The one-way valve
/// of the water-content reading is left to A.18 and its kinetic-energy gate, as in dynamics:
/// projecting it let a taut cell's transient pressure peaks out (a coarse cell at X/X0 = 0.6
/// lost 0.01 % of its water, which the valve's own gate keeps).
///
/// The backstep x <- x - dt v / 2 of FIRE 2.0 is left out: the continuity density (A.14) has
/// been integrated along the step, and moving the particles back without it would put density
/// and positions out of step. FIRE needs no energy, only forces, so the non-conservative
/// terms (the pectin rest length that follows the cells, the continuity density) are allowed;
/// what it returns is a state with zero net force, not a minimum of anything.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "turgor/core/types.hpp"
#include "turgor/protocol/guards.hpp"

namespace turgor {

/// The equilibrium residuals of a cell or tissue (file comment).
struct EquilibriumResiduals {
  double force = 0.0;             ///< rms |m a| / (|P_T0| Z0 L0) over all particles
  double max_force = 0.0;         ///< largest |m a| / (|P_T0| Z0 L0)
  double pressure_balance = 0.0;  ///< largest (P - (-Pi)) / |P_T0| where A.18 is open (valve: positive part)
  /// Where the force residual sits: the wall's and the fluid's shares of the sum of squares,
  /// each over the number of all particles, so that wall_force^2 + fluid_force^2 = force^2 to
  /// rounding (diagnostics; the criterion uses `force`).
  double wall_force = 0.0;
  double fluid_force = 0.0;
  /// Largest over the cells of the rms deviation of the fluid particles' pressures from their
  /// cell's mean, over |P_T0| (the pressures of the last rate evaluation; a diagnostic). A
  /// fluid at rest in the continuum has one pressure; the continuity density (A.14) keeps the
  /// particles' own.
  double pressure_spread = 0.0;
};

namespace detail {

/// The pressure scale of a cell's residuals: |P_T0|, or P_amb (then 1 Pa) for a cell without turgor.
template <class CellT>
[[nodiscard]] double residual_pressure_scale(const CellT& c) noexcept {
  const double pt = std::abs(c.parameters().turgor);
  if (pt > 0.0) return pt;
  return std::max(c.parameters().ambient_pressure, 1.0);
}

/// Mass-weighted sums of a system's motion: P = sum m v.a, sum m v^2, sum m a^2.
struct MotionSums {
  double power = 0.0, vv = 0.0, aa = 0.0;
  double max_v_over_l = 0.0;  ///< largest |v| / L0 [1/s]
  double max_a_over_l = 0.0;  ///< largest |a| / L0 [1/s^2]
};

/// Particle i's `a`, or with `at_rest` and a kept split (BasicCell::set_split_velocity_forces)
/// `a` minus its velocity-dependent share: its acceleration at rest.
[[nodiscard]] inline Vec2 steering_acceleration(const std::vector<Vec2>& a, const std::vector<Vec2>& a_v,
                                                std::size_t i, bool at_rest) {
  return at_rest && a_v.size() == a.size() ? Vec2(a[i] - a_v[i]) : a[i];
}

/// With `at_rest`, power and aa are those of the forces at rest (FireSettings::power_at_rest);
/// max_a_over_l is always from the accelerations the step uses.
template <class S>
[[nodiscard]] MotionSums motion_sums(const S& system, bool at_rest = false) {
  MotionSums s;
  for_each_guarded_cell(system, [&](std::size_t, const auto& c) {
    double v2 = 0.0, a2 = 0.0;
    const auto& f = c.fluid();
    for (std::size_t i = 0; i < f.size(); ++i) {
      const Vec2 a = steering_acceleration(f.acceleration, f.velocity_acceleration, i, at_rest);
      s.power += f.mass[i] * f.velocity[i].dot(a);
      s.vv += f.mass[i] * f.velocity[i].squaredNorm();
      s.aa += f.mass[i] * a.squaredNorm();
      v2 = std::max(v2, f.velocity[i].squaredNorm());
      a2 = std::max(a2, f.acceleration[i].squaredNorm());
    }
    const auto& w = c.wall();
    for (std::size_t k = 0; k < w.size(); ++k) {
      const Vec2 a = steering_acceleration(w.acceleration, w.velocity_acceleration, k, at_rest);
      s.power += w.mass * w.velocity[k].dot(a);
      s.vv += w.mass * w.velocity[k].squaredNorm();
      s.aa += w.mass * a.squaredNorm();
      v2 = std::max(v2, w.velocity[k].squaredNorm());
      a2 = std::max(a2, w.acceleration[k].squaredNorm());
    }
    const double l0 = c.numerics().segment_length;
    s.max_v_over_l = std::max(s.max_v_over_l, std::sqrt(v2) / l0);
    s.max_a_over_l = std::max(s.max_a_over_l, std::sqrt(a2) / l0);
  });
  return s;
}

/// v <- cv v + ca a for every particle; returns the largest |v| / L0 after it [1/s].
template <class S>
double mix_velocities(S& system, double cv, double ca) {
  double max_v = 0.0;
  for_each_guarded_cell(system, [&](std::size_t, auto& c) {
    double v2 = 0.0;
    auto& f = c.fluid();
    for (std::size_t i = 0; i < f.size(); ++i) {
      f.velocity[i] = cv * f.velocity[i] + ca * f.acceleration[i];
      v2 = std::max(v2, f.velocity[i].squaredNorm());
    }
    auto& w = c.wall();
    for (std::size_t k = 0; k < w.size(); ++k) {
      w.velocity[k] = cv * w.velocity[k] + ca * w.acceleration[k];
      v2 = std::max(v2, w.velocity[k].squaredNorm());
    }
    max_v = std::max(max_v, std::sqrt(v2) / c.numerics().segment_length);
  });
  return max_v;
}

}  // namespace detail

/// The residuals of `system` at its current rates (file comment).
template <class S>
[[nodiscard]] EquilibriumResiduals equilibrium_residuals(const S& system) {
  EquilibriumResiduals r;
  double sum2 = 0.0;  // in the order of versions before the split, so `force` is bitwise as it was
  double sum2_fluid = 0.0, sum2_wall = 0.0;
  std::size_t n = 0;
  detail::for_each_guarded_cell(system, [&](std::size_t, const auto& c) {
    const double p_scale = detail::residual_pressure_scale(c);
    const double f_ref = p_scale * c.parameters().height * c.numerics().segment_length;
    const auto& f = c.fluid();
    double p_sum = 0.0, p_sum2 = 0.0;
    // A cell holds a pressure per particle from its construction (P_amb + P_T0, then the last
    // rate evaluation's), so this is a guard against hand-built particle sets only.
    const bool has_pressures = f.pressure.size() == f.size();
    const double inertia = c.fluid_inertia();  // the force is inertia x m a (BasicCell::set_fluid_inertia)
    for (std::size_t i = 0; i < f.size(); ++i) {
      const double q = inertia * f.mass[i] * f.acceleration[i].norm() / f_ref;
      sum2 += q * q;
      sum2_fluid += q * q;
      r.max_force = std::max(r.max_force, q);
      if (has_pressures) p_sum += f.pressure[i];
    }
    if (has_pressures && f.size() > 0) {
      const double p_mean = p_sum / static_cast<double>(f.size());
      for (std::size_t i = 0; i < f.size(); ++i) {
        const double dp = f.pressure[i] - p_mean;
        p_sum2 += dp * dp;
      }
      const double spread = std::sqrt(p_sum2 / static_cast<double>(f.size())) / p_scale;
      r.pressure_spread = std::max(r.pressure_spread, spread);
    }
    const auto& w = c.wall();
    for (std::size_t k = 0; k < w.size(); ++k) {
      const double q = w.mass * w.acceleration[k].norm() / f_ref;
      sum2 += q * q;
      sum2_wall += q * q;
      r.max_force = std::max(r.max_force, q);
    }
    n += f.size() + w.size();
    const auto& st = c.state();
    if (st.permeability > 0.0) {
      const double drive = c.mean_pressure() + st.osmotic_potential;
      const double b = (st.outflow_only ? std::max(0.0, drive) : std::abs(drive)) / p_scale;
      r.pressure_balance = std::max(r.pressure_balance, b);
    }
  });
  if (n > 0) {
    const auto nd = static_cast<double>(n);
    r.force = std::sqrt(sum2 / nd);
    r.wall_force = std::sqrt(sum2_wall / nd);
    r.fluid_force = std::sqrt(sum2_fluid / nd);
  }
  return r;
}

/// FIRE's parameters (file comment; the defaults are FIRE 2.0's, dt in units of the stable
/// step of the explicit dynamics).
struct FireSettings {
  std::size_t delay_steps = 20;   ///< N_delay: P > 0 steps before dt may grow
  double dt_grow = 1.1;           ///< f_inc
  double dt_shrink = 0.5;         ///< f_dec
  double alpha_start = 0.25;      ///< alpha_start
  double alpha_shrink = 0.99;     ///< f_alpha
  double dt_max = 1.0;            ///< dt_max / stable dt (FIRE 2.0 uses 10; here 1.5 and 2 kept the
                                  ///< force residual near 5e-3 with resets, docs/solver.md)
  double dt_min = 0.02;           ///< dt_min / stable dt
  double dt_start = 0.2;          ///< first dt / stable dt
  /// Largest move of any particle in one step, in particle spacings L0 (with |v| dt + |a| dt^2/2,
  /// both at their largest): the stable-step limits hold for small motions, and the first steps
  /// after a state change start with the LJ contacts of the rescaled walls deeper than they allow.
  double max_move = 0.02;
  /// The two-way mass-transfer projection (file comment); off by default.
  bool project_mass = false;
  /// Factor on the velocity-dependent forces (dashpots, viscosity) while relaxing. They vanish
  /// at rest; 1 (the default) keeps them. Off (0), the undamped pectin network of a tissue
  /// kept the force residual near 3e-3 for 100k steps, and a heavier-walled cell found another
  /// equilibrium (docs/solver.md).
  double dissipation = 1.0;
  /// Factor on the fluid's viscosity (A.11) alone while relaxing, in [min_fluid_damping,
  /// max_fluid_damping]. At rest the viscosity vanishes, so the equilibrium's forces do not
  /// depend on it (the continuity density's path memory does, a little: docs/solver.md).
  /// Above 1 it damps the fluid's slow sloshing, which with the model's viscosity left the
  /// force residual of wrinkled tissue states hovering about the tolerance for 10^5 steps, but
  /// it slows the creeping flow to the equilibrium as much: judged at rest
  /// (RelaxationSettings::confirm_at_rest) it mostly costs steps instead of saving them
  /// (docs/solver.md, "Confirmed at rest"). Below 1 the fluid creeps to rest sooner: on the
  /// predictor leapfrog (RelaxationSettings::integrator) 0.1 took the coarse apple study's
  /// dried states in 4.02 times fewer steps. On the leapfrog the viscosity also holds the
  /// density's growth ("The leapfrog's density"), and 0.1 cost steps there (docs/solver.md,
  /// "The residual at rest, and the fluid's creep"). The viscous stable step follows it
  /// (0.125 h^2 rho0 / (mu factor), times the fluid inertia where that is set). 1, the model's
  /// viscosity, is FireSettings{}'s; the programs' quasi_static_settings() take 0.1 on the
  /// predictor leapfrog.
  double fluid_damping = 1.0;
  /// Factor on the wall permeability L_p of A.18 while relaxing, in [1, max_permeability_factor],
  /// or 0 for automatic: each cell's factor then makes its osmosis step limit equal to the
  /// system's smallest other limit at the start of the relaxation (it is not recomputed: as a
  /// valve lets water out the lightest particle's mass falls, and the osmosis limit may then
  /// bind). The transfer stops where its drive does
  /// (P + Pi = 0, or the valve closed), so the equilibrium's forces do not depend on the rate.
  /// The path does: a faster valve lets out more in a state's first transient, which the
  /// valve's kinetic-energy gate (terms/osmosis.hpp) only limits. Raised, it shortens the
  /// states whose wall must creep through the valve (a cell that expels water contracts only
  /// as fast as A.18 lets it out: docs/solver.md). 1, the model's L_p, is the default.
  double permeability_factor = 1.0;
  /// FIRE's own step budget: a state it has not settled within this many steps goes on from
  /// where FIRE left it, at rest, with the dynamic solver for the rest of
  /// RelaxationSettings::max_steps (its kinetic damping as
  /// RelaxationSettings::kinetic_damping_interval says), judged by the same criterion. 0 (the
  /// default): FIRE alone.
  std::size_t steps_before_fallback = 0;
  /// steps_before_fallback in a fresh inflation (fresh_inflation_settings() copies it there);
  /// 0 here (FIRE alone), 200,000 in the programs' settings (quasi_static_settings()).
  /// FIRE can stall there: where the fluid creeps, its velocity resets (P <= 0, with the
  /// viscous drag in the power) stop the flow that would settle it. Grape's coarse fresh tissue
  /// held a force residual of 4-6e-3 under FIRE over 540,000 steps; 150,000 FIRE steps and then
  /// 91,050 dynamic ones converged it. Apple's fresh states take 89,350 (coarse) and 161,850
  /// steps (96 wall particles) under FIRE, so 200,000 leaves them as they were. A dried
  /// state keeps FIRE alone: there the dynamic solver is the slower one (the coarse apple
  /// tissue at X/X0 = 0.4 ended its 400,000 dynamic steps at a force residual of 0.36 at rest;
  /// docs/solver.md). Relaxations to a tolerance far below the programs' 1e-3 take FIRE longer
  /// without a stall (the single cell of capacity_check: more than 400,000 steps at 1e-4), so
  /// it is a setting of the programs, not of FIRE.
  std::size_t fresh_steps_before_fallback = 0;
  /// FIRE's power P, and the |a| that scales its velocity mixing, from the forces at rest (the
  /// accelerations without their velocity-dependent share: viscosity, wall and pectin
  /// dashpots), not from the accelerations the step uses; the mixing still turns v toward the
  /// step's a (toward the forces at rest as well, the coarse apple study's first three dried
  /// states took 1.65 times the steps of this: docs/solver.md), so the kick is
  /// alpha |v| |a| / |a_rest|, which only the move cap (max_move) bounds where the drag is most
  /// of a. The criterion is judged at rest
  /// (RelaxationSettings::confirm_at_rest), and in a creeping fluid the viscous drag is part
  /// of P, so FIRE zeroes the velocities of a flow that may still be settling. The split
  /// costs no second rate evaluation (BasicCell::set_split_velocity_forces), but it costs
  /// 12 % more per step (bench cell_step/split_velocity_forces). An option, off by default
  /// (FireSettings{}, quasi_static_settings()): on, the dried states of the coarse apple and
  /// grape studies took 10 % and 14 % fewer steps, apple's at tissue means within 3.1e-4 in
  /// A/A0, so about as long in wall time (docs/solver.md). fresh_inflation_settings() turns it
  /// off: with the power of a copy at rest grape's coarse fresh tissue did not converge in
  /// 200,000 steps. It needs the split (QuasiStaticScope turns it on); without it P is the step's.
  bool power_at_rest = false;
  /// Factor on the fluid particles' inertia while relaxing a dried state, in [1,
  /// max_fluid_inertia] (BasicCell::set_fluid_inertia): their accelerations are divided by it,
  /// their mass and every force are not, so no state at rest depends on it (the path does, as
  /// for every lever). FIRE's sums and the kinetic energy keep the particles' masses, so the
  /// fluid counts 1/factor in FIRE's power and in every kinetic-energy test. With a factor of 3
  /// the coarse apple study's eight dried states took 655,450 steps against 1,285,350, with
  /// 6–8 times fewer velocity resets in its wrinkled states, at tissue means within 3.0e-4 in
  /// A/A0 and 6.1e-3 in solidity (docs/solver.md, "More levers"). An option, 1 (off) by default
  /// until it is measured on every material and at 96 wall particles; fresh_inflation_settings()
  /// sets it to 1.
  double fluid_inertia = 1.0;
};

namespace detail {

/// One mass-transfer projection of `cell` (file comment): two-way A.18 only.
template <class CellT>
void project_mass(CellT& cell) {
  const auto& st = cell.state();
  if (!(st.permeability > 0.0) || st.outflow_only) return;
  auto& f = cell.fluid();
  const std::size_t nf = f.size();
  if (nf == 0) return;
  const auto& eos = cell.equation_of_state();
  const double ambient = cell.parameters().ambient_pressure;
  const auto apply = [&](std::size_t i, double delta) {
    delta = std::clamp(delta, -0.01, 0.01);
    f.mass[i] *= 1.0 + delta;
    f.density[i] *= 1.0 + delta;
  };
  if (cell.parameters().osmosis_per_particle) {
    for (std::size_t i = 0; i < nf; ++i) {
      const double c = eos.sound_speed(f.density[i]);
      apply(i, -(f.pressure[i] - ambient + st.osmotic_potential) / (f.density[i] * c * c));
    }
    return;
  }
  double stiff = 0.0;
  for (std::size_t i = 0; i < nf; ++i) {
    const double c = eos.sound_speed(f.density[i]);
    stiff += f.density[i] * c * c;
  }
  const double delta = -(cell.mean_pressure() + st.osmotic_potential) / (stiff / static_cast<double>(nf));
  for (std::size_t i = 0; i < nf; ++i) apply(i, delta);
}

/// FIRE's state across steps.
class Fire {
 public:
  explicit Fire(const FireSettings& s) : s_(s), alpha_(s.alpha_start) {}

  /// The step to take now, given the stable step `dt_stable` of the dynamics: applies the
  /// FIRE velocity update to `system` (rates current) and returns dt.
  template <class S>
  double before_step(S& system, double dt_stable) {
    if (scale_ <= 0.0) scale_ = s_.dt_start;
    just_reset_ = false;
    const MotionSums m = motion_sums(system, s_.power_at_rest);
    double max_v = m.max_v_over_l;  // after the update below
    if (m.vv > 0.0) {
      if (m.power > 0.0) {
        const double ca = m.aa > 0.0 ? alpha_ * std::sqrt(m.vv / m.aa) : 0.0;
        max_v = mix_velocities(system, 1.0 - alpha_, ca);
        if (++positive_ > s_.delay_steps) {
          scale_ = std::min(scale_ * s_.dt_grow, s_.dt_max);
          alpha_ *= s_.alpha_shrink;
        }
      } else {
        positive_ = 0;
        ++resets_;
        just_reset_ = true;
        scale_ = std::max(scale_ * s_.dt_shrink, s_.dt_min);
        alpha_ = s_.alpha_start;
        system.stop_motion();
        max_v = 0.0;
      }
    }
    double dt = scale_ * dt_stable;
    // The move cap (FireSettings::max_move): |v| dt + |a| dt^2 / 2 <= max_move L0, with the
    // velocities as FIRE left them.
    const double move = max_v * dt + 0.5 * m.max_a_over_l * dt * dt;
    if (move > s_.max_move) {
      const double b = max_v, a = 0.5 * m.max_a_over_l;
      dt = a > 0.0 ? 2.0 * s_.max_move / (b + std::sqrt(b * b + 4.0 * a * s_.max_move)) : s_.max_move / b;
      ++capped_;
    }
    return dt;
  }
  [[nodiscard]] std::size_t resets() const noexcept { return resets_; }
  /// Steps whose dt the move cap shortened.
  [[nodiscard]] std::size_t capped() const noexcept { return capped_; }
  /// Whether the last before_step zeroed the velocities (P <= 0).
  [[nodiscard]] bool just_reset() const noexcept { return just_reset_; }
  /// Halves the step and restarts the velocity mixing (the kinetic-energy guard's remedy).
  void halve() noexcept {
    scale_ = std::max(0.5 * scale_, s_.dt_min);
    alpha_ = s_.alpha_start;
    positive_ = 0;
  }

 private:
  FireSettings s_;
  double alpha_;
  double scale_ = 0.0;
  std::size_t positive_ = 0;
  std::size_t resets_ = 0;
  std::size_t capped_ = 0;
  bool just_reset_ = false;
};

}  // namespace detail

}  // namespace turgor
