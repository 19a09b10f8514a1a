#pragma once
/// \file
/// The guards of relax() (cell/relaxation.hpp, whose file comment says when each runs and what
/// it does): checks of a cell, or of every cell of a tissue, that either pass silently or throw
/// an InstabilityError naming the step, the cell and particle where known, the quantity, its
/// value and the bound.
///  - guard_finite: every position, velocity, density and mass finite;
///  - guard_density: max |rho/rho0 - 1| within the bound (returns the largest);
///  - guard_escape: every fluid particle inside its own wall polygon;
///  - rethrow_with_step: an InstabilityError raised inside a step, rethrown with the step, dt
///    and the first non-finite quantity.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <sstream>
#include <string>
#include <type_traits>

#include "turgor/core/error.hpp"
#include "turgor/core/types.hpp"
#include "turgor/geometry/polygon.hpp"

namespace turgor::detail {

/// A type with cells() (a Tissue); a single cell is guarded as itself.
template <class T>
concept HasCells = requires(const T& t) { t.cells(); };

/// Calls f(index, cell) for every cell of `system` (the system itself when it is one cell);
/// the cells are as const as `system`.
template <class S, class F>
void for_each_guarded_cell(S& system, F&& f) {
  if constexpr (HasCells<std::remove_const_t<S>>) {
    for (std::size_t i = 0; i < system.size(); ++i) f(i, system.cell(i));
  } else {
    f(std::size_t{0}, system);
  }
}

/// "cell 3 " in a tissue, nothing for a single cell.
template <class CellT>
[[nodiscard]] std::string guard_cell_name(std::size_t index) {
  if constexpr (HasCells<CellT>) return "cell " + std::to_string(index) + " ";
  else return {};
}

/// The guard's InstabilityError: step, where, quantity, value, bound.
[[noreturn]] inline void throw_guard(std::size_t step, double dt, const std::string& where,
                                     const std::string& quantity, double value,
                                     const std::string& bound, const std::string& advice) {
  std::ostringstream msg;
  msg.precision(6);
  msg << "turgor: guard stopped the relaxation at step " << step << " (dt = " << dt
      << " s): " << where << quantity << " = " << value << " (allowed: " << bound << "); "
      << advice;
  throw InstabilityError(msg.str());
}

/// Non-finite guard: throws naming the first non-finite particle quantity of any cell.
template <class CellT>
void guard_finite(const CellT& system, std::size_t step, double dt) {
  const auto bad = [](const Vec2& v) { return !std::isfinite(v.x()) || !std::isfinite(v.y()); };
  for_each_guarded_cell(system, [&](std::size_t ci, const auto& c) {
    const auto where = [&](const char* kind, std::size_t i) {
      return guard_cell_name<CellT>(ci) + kind + " particle " + std::to_string(i) + " ";
    };
    const auto& w = c.wall();
    for (std::size_t k = 0; k < w.size(); ++k) {
      if (bad(w.position[k]))
        throw_guard(step, dt, where("wall", k), "position x", w.position[k].x(), "finite", "the state is lost");
      if (bad(w.velocity[k]))
        throw_guard(step, dt, where("wall", k), "speed", w.velocity[k].norm(), "finite", "the state is lost");
    }
    const auto& f = c.fluid();
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (bad(f.position[i]))
        throw_guard(step, dt, where("fluid", i), "position x", f.position[i].x(), "finite", "the state is lost");
      if (bad(f.velocity[i]))
        throw_guard(step, dt, where("fluid", i), "speed", f.velocity[i].norm(), "finite", "the state is lost");
      if (!std::isfinite(f.density[i]))
        throw_guard(step, dt, where("fluid", i), "density [kg/m^3]", f.density[i], "finite", "the state is lost");
      if (!std::isfinite(f.mass[i]))
        throw_guard(step, dt, where("fluid", i), "mass [kg]", f.mass[i], "finite", "the state is lost");
    }
  });
}

/// An InstabilityError raised inside a step (the cell's own non-finite check, a neighbour
/// search refusing a NaN position) rethrown with the relaxation step and dt, and with the first
/// non-finite particle quantity named where there is one.
template <class CellT>
[[noreturn]] void rethrow_with_step(const CellT& system, std::size_t step, double dt,
                                    const InstabilityError& e) {
  try {
    guard_finite(system, step, dt);
  } catch (const InstabilityError& named) {
    throw InstabilityError(std::string(named.what()) + " [raised in the step as: " + e.what() + "]");
  }
  std::ostringstream msg;
  msg.precision(6);
  msg << "turgor: relaxation failed at step " << step << " (dt = " << dt << " s): " << e.what();
  throw InstabilityError(msg.str());
}

/// Density guard: throws naming the particle with the largest |rho/rho0 - 1| above `bound`;
/// returns the largest error of any cell.
template <class CellT>
double guard_density(const CellT& system, std::size_t step, double dt, double bound) {
  double largest = 0.0;
  for_each_guarded_cell(system, [&](std::size_t ci, const auto& c) {
    const double rho0 = c.equation_of_state().reference_density();
    const auto& f = c.fluid();
    double worst = 0.0;
    std::size_t at = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const double e = std::abs(f.density[i] / rho0 - 1.0);
      if (e > worst) {
        worst = e;
        at = i;
      }
    }
    if (worst > bound) {
      std::ostringstream range;
      range << "[0, " << bound << "], max_density_error";
      throw_guard(step, dt, guard_cell_name<CellT>(ci) + "fluid particle " + std::to_string(at) + " ",
                  "density error |rho/rho0 - 1|", worst, range.str(),
                  "the fluid is compressed past the weakly compressible range: check K, the wall "
                  "stiffness and the state");
    }
    largest = std::max(largest, worst);
  });
  return largest;
}

/// Escape guard: throws naming the first fluid particle outside its own wall polygon.
template <class CellT>
void guard_escape(const CellT& system, std::size_t step, double dt) {
  for_each_guarded_cell(system, [&](std::size_t ci, const auto& c) {
    const std::span<const Vec2> poly(c.wall().position);
    const auto& f = c.fluid();
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (!geometry::contains(poly, f.position[i])) {
        std::ostringstream q;
        q.precision(6);
        q << "at (" << f.position[i].x() << ", " << f.position[i].y()
          << ") m is outside its wall polygon; escaped fluid particles in the cell";
        throw_guard(step, dt, guard_cell_name<CellT>(ci) + "fluid particle " + std::to_string(i) + " ",
                    q.str(), static_cast<double>(c.escaped_fluid_count()), "0",
                    "a fluid particle left its wall polygon: reduce dt_factor or strengthen the "
                    "fluid-wall contact");
      }
    }
  });
}

}  // namespace turgor::detail
