#pragma once
/// \file
/// BasicCell's checkpoint fields (every state field, by name) and its rebuild from a
/// checkpoint, and the message of a cell that became non-finite. Part of cell/cell.hpp.
#include <sstream>
#include <string>

#include "turgor/cell/cell.hpp"

namespace turgor {

template <CellPolicies Policies>
template <class Archive>
void BasicCell<Policies>::visit_state(Archive& ar) {
  visit_fields(ar, state_);  // "state.<name>", in state_fields order
  ar("fresh.segment_lengths", fresh_.segment_lengths);
  ar("fresh.fluid_mass", fresh_.fluid_mass);
  ar("fresh.wall_particle_mass", fresh_.wall_particle_mass);
  ar("fresh.area", fresh_.area);
  ar("fresh.volume", fresh_.volume);
  ar("fluid.position", fluid_.position);
  ar("fluid.velocity", fluid_.velocity);
  ar("fluid.acceleration", fluid_.acceleration);
  ar("fluid.density", fluid_.density);
  ar("fluid.density_rate", fluid_.density_rate);
  ar("fluid.mass", fluid_.mass);
  ar("fluid.mass_rate", fluid_.mass_rate);
  ar("fluid.pressure", fluid_.pressure);
  ar("wall.position", wall_.position);
  ar("wall.velocity", wall_.velocity);
  ar("wall.acceleration", wall_.acceleration);
  ar("wall.virtual_position", wall_.virtual_position);
  ar("wall.mass", wall_.mass);
  ar("damping", damping_);
  ar("initial_diameter", initial_diameter_);
  ar("height", height_);
  ar("previous_height", previous_height_);
  ar("smoothing_length", h_);
  ar("length_scale", length_scale_);
  ar("last_dt", last_dt_);
  ar("time", time_);
  ar("steps", steps_);
}

template <CellPolicies Policies>
template <class Reader>
BasicCell<Policies> BasicCell<Policies>::from_checkpoint(Reader& r) {
  CellParameters p;
  visit_fields(r, p);
  try {
    p.validate();
  } catch (const ParameterError& e) {
    r.fail(std::string("invalid parameter: ") + e.what());
  }
  BasicCell c(p);
  c.visit_state(r);
  const std::size_t nf = c.fluid_.size(), nw = c.wall_.size();
  const auto bad_size = [&](std::size_t n, std::size_t expected) { return n != expected; };
  if (nf < 3 || bad_size(c.fluid_.velocity.size(), nf) || bad_size(c.fluid_.acceleration.size(), nf) ||
      bad_size(c.fluid_.density.size(), nf) || bad_size(c.fluid_.density_rate.size(), nf) ||
      bad_size(c.fluid_.mass.size(), nf) || bad_size(c.fluid_.mass_rate.size(), nf) ||
      bad_size(c.fluid_.pressure.size(), nf))
    r.fail("fluid arrays of unequal length");
  if (nw != static_cast<std::size_t>(p.wall_particles) || bad_size(c.wall_.velocity.size(), nw) ||
      bad_size(c.wall_.acceleration.size(), nw) || bad_size(c.wall_.virtual_position.size(), nw) ||
      (!c.fresh_.segment_lengths.empty() && bad_size(c.fresh_.segment_lengths.size(), nw)))
    r.fail("wall arrays do not match wall_particles = " + std::to_string(p.wall_particles));
  c.points_.resize(nf + 2 * nw);
  return c;
}

/// Throws InstabilityError naming the step and the first non-finite particle quantity.
template <CellPolicies Policies>
void BasicCell<Policies>::throw_instability() const {
  std::ostringstream msg;
  msg.precision(6);
  msg << "turgor: cell state became non-finite at step " << steps_ << " (t = " << time_
      << " s): ";
  const auto bad = [](const Vec2& v) { return !std::isfinite(v.x()) || !std::isfinite(v.y()); };
  for (std::size_t k = 0; k < wall_.size(); ++k) {
    if (bad(wall_.position[k])) {
      msg << "wall particle " << k << " position = (" << wall_.position[k].x() << ", "
          << wall_.position[k].y() << ")";
      throw InstabilityError(msg.str());
    }
  }
  for (std::size_t i = 0; i < fluid_.size(); ++i) {
    if (bad(fluid_.position[i]) || !std::isfinite(fluid_.density[i])) {
      msg << "fluid particle " << i << " position = (" << fluid_.position[i].x() << ", "
          << fluid_.position[i].y() << "), density = " << fluid_.density[i];
      throw InstabilityError(msg.str());
    }
  }
  msg << "the wall polygon area is " << polygon_area() << " m^2 (the wall folded onto itself)";
  throw InstabilityError(msg.str());
}

}  // namespace turgor
