#pragma once
/// \file
/// BasicCell's rate evaluation (the passes described in cell/cell.hpp) and its stable-step
/// limits. Part of cell/cell.hpp.
#include <algorithm>
#include <cmath>
#include <span>
#include <type_traits>

#include "turgor/cell/cell.hpp"

namespace turgor {

template <CellPolicies Policies>
void BasicCell<Policies>::compute_rates() {
  const std::size_t nf = fluid_.size();
  const std::size_t nw = wall_.size();

  // Geometry of the wall: area, diameter, smoothing length (A.12), height (A.17), dZ/dt (A.16).
  const double area = polygon_area();
  const double perimeter = wall_perimeter();
  const double diameter = std::sqrt(4.0 * std::abs(area) / pi);
  if (!std::isfinite(diameter) || !(diameter > 0.0)) throw_instability();
  length_scale_ = turgor::length_scale(diameter, initial_diameter_);
  h_ = length_scale_ * numerics_.smoothing_length;  // A.12
  const double lambda_mean = perimeter / (static_cast<double>(nw) * numerics_.segment_length);
  height_ = typename Policies::height_law{}.height(lambda_mean, params_.height);
  const double z = height_;
  const double z_rate = height_rate(height_, previous_height_, last_dt_);
  previous_height_ = height_;

  // Particle pass: absolute pressures (A.13 about P_amb + P_T) and the per-particle factors of
  // the pair terms.
  const double reference_pressure = params_.ambient_pressure + state_.turgor;
  if (pressure_term_.size() != nf) {
    pressure_term_.resize(nf);
    inverse_density_.resize(nf);
  }
  for (std::size_t i = 0; i < nf; ++i) {
    fluid_.pressure[i] = eos_.pressure(fluid_.density[i], reference_pressure);
    pressure_term_[i] = pressure_force_scale_ * sph::pressure_term(fluid_.pressure[i], fluid_.density[i]);
    inverse_density_[i] = 1.0 / fluid_.density[i];
    fluid_.acceleration[i].setZero();
    fluid_.density_rate[i] = 0.0;  // accumulates d rho*/dt first
  }
  for (std::size_t k = 0; k < nw; ++k) {
    wall_.virtual_position[k] = 0.5 * (wall_.position[k] + wall_.position[(k + 1) % nw]);
    force_wall_[k].setZero();
  }
  const bool split = split_velocity_forces_;  // set_split_velocity_forces
  if (split) {
    fluid_.velocity_acceleration.assign(nf, Vec2::Zero());
    wall_.velocity_acceleration.assign(nw, Vec2::Zero());
    velocity_force_wall_.assign(nw, Vec2::Zero());
  }

  // The terms of this evaluation, and one search over fluid, wall and virtual particles.
  const CellTermContext ctx = term_context(perimeter, area);
  const auto fluid_pair = make_terms<typename Policies::fluid_pair_terms>(ctx);
  const auto fluid_wall = make_terms<typename Policies::fluid_wall_terms>(ctx);
  const auto wall_pair = make_terms<typename Policies::wall_pair_terms>(ctx);
  std::copy(fluid_.position.begin(), fluid_.position.end(), points_.begin());
  std::copy(wall_.position.begin(), wall_.position.end(), points_.begin() + static_cast<std::ptrdiff_t>(nf));
  std::copy(wall_.virtual_position.begin(), wall_.virtual_position.end(),
            points_.begin() + static_cast<std::ptrdiff_t>(nf + nw));
  const double cutoff =
      std::max({Kernel::support_radius * h_, detail::largest_range(fluid_wall), detail::largest_range(wall_pair)});
  const std::span<const Vec2> points(points_);
  neighbors_.build(points, cutoff);
  detail::cell_pair_pass<Kernel>(neighbors_, points, static_cast<int>(nf), static_cast<int>(nw), h_,
                                 fluid_.mass.data(), fluid_.velocity.data(), fluid_pair, fluid_wall, wall_pair,
                                 {fluid_.acceleration.data(), fluid_.density_rate.data(), force_wall_,
                                  split ? fluid_.velocity_acceleration.data() : nullptr});

  // Bonded wall terms (A.2, A.8, A.4) and vertex terms (A.7); A.1 sums them per wall particle.
  const std::span<const Vec2> wx(wall_.position);
  detail::wall_bond_pass(wx, std::span<const Vec2>(wall_.velocity),
                         make_terms<typename Policies::bond_terms>(ctx), force_wall_,
                         split ? &velocity_force_wall_ : nullptr);
  detail::wall_vertex_pass(wx, make_terms<typename Policies::vertex_terms>(ctx), force_wall_);
  for (std::size_t k = 0; k < nw; ++k) wall_.acceleration[k] = force_wall_[k] / wall_.mass;
  if (split)
    for (std::size_t k = 0; k < nw; ++k) wall_.velocity_acceleration[k] = velocity_force_wall_[k] / wall_.mass;

  // Per-particle rates: mass transfer (A.18) and the density rate (A.14).
  const auto particle = make_terms<typename Policies::particle_terms>(ctx);
  for (std::size_t i = 0; i < nf; ++i) {
    double dm = 0.0;
    if constexpr (transfers_mass) {
      dm = sum_terms<AnyTerm>(particle, 0.0, [&](const auto& t) { return t.mass_rate(i); });
      fluid_.mass_rate[i] = dm;
    }
    fluid_.density_rate[i] =
        sph::density_rate(fluid_.density[i], fluid_.mass[i], z, fluid_.density_rate[i], z_rate, dm);
  }
  if (fluid_inertia_ != 1.0) {  // set_fluid_inertia: the forces as they are, a heavier fluid
    for (std::size_t i = 0; i < nf; ++i) fluid_.acceleration[i] /= fluid_inertia_;
    if (split)
      for (std::size_t i = 0; i < nf; ++i) fluid_.velocity_acceleration[i] /= fluid_inertia_;
  }
}

template <CellPolicies Policies>
TimeStepLimits BasicCell<Policies>::time_step_limits() const {
  TimeStepLimits t;
  double rho_max = 0.0, v2_max = 0.0, m_f_min = INFINITY, a2_max = 0.0;
  for (std::size_t i = 0; i < fluid_.size(); ++i) {
    rho_max = std::max(rho_max, fluid_.density[i]);
    v2_max = std::max(v2_max, fluid_.velocity[i].squaredNorm());
    m_f_min = std::min(m_f_min, fluid_.mass[i]);
    a2_max = std::max(a2_max, fluid_.acceleration[i].squaredNorm());
  }
  if (a2_max > 0.0) t.force = TimeStepLimits::force_factor * std::sqrt(h_ / std::sqrt(a2_max));
  const double c = eos_.sound_speed(std::max(rho_max, eos_.reference_density()));
  // A heavier fluid (set_fluid_inertia) carries sound at c / sqrt(factor), diffuses momentum
  // factor times more slowly and rings more slowly on the wall contact.
  t.acoustic = TimeStepLimits::cfl * h_ / (c / std::sqrt(fluid_inertia_) + std::sqrt(v2_max));
  if (params_.viscosity > 0.0)
    t.viscous = TimeStepLimits::viscous_factor * h_ * h_ * eos_.reference_density() * fluid_inertia_ /
                (params_.viscosity * fluid_damping_);
  double k_max = 0.0, len_min = INFINITY;
  const std::size_t nw = wall_.size();
  for (std::size_t k = 0; k < nw; ++k) {
    const double len = (wall_.position[(k + 1) % nw] - wall_.position[k]).norm();
    len_min = std::min(len_min, len);
    k_max = std::max(k_max, wall_law_.stiffness(len / numerics_.segment_length, numerics_.segment_length));
  }
  // Every other bond term that states its axial stiffness (AxialStiffness) adds it; the
  // Neo-Hookean spring's, which depends on the stretch, is the maximum over segments above.
  for_each_term(make_terms<typename Policies::bond_terms>(term_context(wall_perimeter(), polygon_area())),
                [&](const auto& term) {
                  if constexpr (AxialStiffness<std::remove_cvref_t<decltype(term)>>) k_max += term.axial_stiffness();
                });
  if constexpr (has_term<typename Policies::vertex_terms, WallBending>)
    k_max += 8.0 * numerics_.bending_stiffness / (len_min * len_min);
  t.wall_spring = TimeStepLimits::spring_factor * std::sqrt(wall_.mass / k_max);
  if (damping_ > 0.0) t.dashpot = wall_.mass / (4.0 * damping_);
  const LennardJonesRepulsion contact(numerics_.contact_strength,
                                      length_scale_ * numerics_.fluid_wall_length);
  double k_contact = contact.stiffness(0.9);
  k_contact *= std::max(1.0, state_.attraction_strength_ratio);
  t.contact = TimeStepLimits::spring_factor * std::sqrt(std::min(m_f_min * fluid_inertia_, wall_.mass) / k_contact);
  if constexpr (has_term<typename Policies::particle_terms, Osmosis>) {
    if (state_.permeability > 0.0 && !fluid_.position.empty()) {
      const double area = std::abs(polygon_area());
      const double surface = cylinder_surface_area(wall_perimeter(), height_, area);
      const double rho = std::max(rho_max, eos_.reference_density());
      const double lambda = surface * state_.permeability * permeability_factor_ * rho * rho * c * c /
                            (static_cast<double>(fluid_.size()) * m_f_min);
      if (lambda > 0.0) t.osmosis = 1.0 / lambda;
    }
  }
  return t;
}

}  // namespace turgor
