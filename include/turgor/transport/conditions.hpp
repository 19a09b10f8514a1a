#pragma once
/// \file
/// The conditions of a drying run in time (docs/transport.md): the air, the transport
/// coefficients, how long to dry and how often to write. Defaults and their sources are in
/// docs/transport.md §5; each is a parameter of the `[drying]` section of a scene file.
#include <array>
#include <string_view>

#include "turgor/core/field.hpp"
#include "turgor/transport/network.hpp"
#include "turgor/transport/water_potential.hpp"

namespace turgor::transport {

struct DryingConditions {
  /// Air (and surface) temperature [degC]: 50 degC, the upper end of the apple-slice drying
  /// runs of Royen, Noori and Haydary (Processes 8 (2020) 1562; 40-50 degC).
  double air_temperature_c = 50.0;
  /// Air relative humidity: 0.25, the lower end of the same runs (25-45 %).
  double relative_humidity = 0.25;
  /// Surface mass-transfer coefficient h_m [m/s]: 0.030, derived for air at 50 degC and
  /// 1.1 m/s over a 20 mm slice (laminar flat plate, Sh = 0.664 Re^1/2 Sc^1/3;
  /// docs/transport.md §5). No measured value for apple slices was found.
  double mass_transfer_coefficient = 0.030;
  /// Hydraulic conductivity L_p [m s^-1 Pa^-1] of one membrane; the cell-to-cell path crosses
  /// two in series (network.hpp): 9e-14, the geometric middle of the 2e-14 to 4e-13 measured on
  /// storage tissue (the paper's range).
  double membrane_permeability = 9e-14;
  /// b [kg water / kg solids] of membranes that close as their cell dries, L_p exp(-b (1/X -
  /// 1/X0)) (MembraneDrying, network.hpp: the form of Chemkhi et al. 2004 for potato, whose
  /// b = 0.0725); 0, the default, keeps L_p constant. No value for apple was found.
  double permeability_moisture_scale = 0.0;
  double hours = 48.0;            ///< drying time [h]; the run also ends at until_x
  double until_x = 0.3;           ///< stop when the tissue-average X/X0 falls to this
  double output_interval = 600.0; ///< model time between outputs [s]
  /// Largest change of any cell's X/X0 between two mechanical equilibria (the transport step
  /// is cut to it).
  double max_water_step = 0.02;
  /// Outputs come every output_interval of model time and also whenever the tissue-average
  /// X/X0 has fallen by this much since the last one (the outer cells dry in seconds, the
  /// interior in hours).
  double output_every_x = 0.025;
  /// The driest X/X0 at which a cell's mechanics is run: a cell whose water falls below it keeps
  /// the geometry and pressure of this state while its water goes on falling (drying.csv's
  /// mechanics_x says which). Below about 0.1 the coarse cells' fluid escaped through their
  /// walls (docs/transport.md §2); the study's and the calibration's driest states are 0.3 and
  /// 0.2.
  double mechanics_floor = 0.15;
  EvaporatingFaces faces = EvaporatingFaces::all;

  [[nodiscard]] double air_temperature_k() const noexcept { return air_temperature_c + constants::celsius_zero; }
  void validate() const;
  friend bool operator==(const DryingConditions&, const DryingConditions&) = default;
};

[[nodiscard]] constexpr std::string_view name(EvaporatingFaces f) noexcept {
  return f == EvaporatingFaces::all ? "all" : "top";
}
[[nodiscard]] constexpr bool faces_from_name(std::string_view s, EvaporatingFaces& out) noexcept {
  if (s == "all") out = EvaporatingFaces::all;
  else if (s == "top") out = EvaporatingFaces::top;
  else return false;
  return true;
}

inline constexpr std::array<Field<DryingConditions>, 11> drying_fields{{
    {.name = "air_temperature_c", .member = &DryingConditions::air_temperature_c, .symbol = "T",
     .unit = "degC", .range = range::closed(0.0, 80.0),
     .meaning = "air and surface temperature (isothermal drying)", .scene = {"air_temperature_c"}},
    {.name = "relative_humidity", .member = &DryingConditions::relative_humidity, .symbol = "RH",
     .range = range::half_open(0.0, 1.0), .meaning = "relative humidity of the air",
     .scene = {"relative_humidity"}},
    {.name = "mass_transfer_coefficient", .member = &DryingConditions::mass_transfer_coefficient,
     .symbol = "h_m", .unit = "m/s", .range = range::non_negative(),
     .meaning = "surface mass-transfer coefficient of water vapour",
     .scene = {"mass_transfer_coefficient_m_per_s"}},
    {.name = "membrane_permeability", .member = &DryingConditions::membrane_permeability,
     .symbol = "L_p", .unit = "m/(s Pa)", .range = range::non_negative(),
     .meaning = "hydraulic conductivity of one membrane; the cell-to-cell path crosses two in series",
     .scene = {"membrane_permeability_m_per_s_pa"}},
    {.name = "permeability_moisture_scale", .member = &DryingConditions::permeability_moisture_scale,
     .symbol = "b", .unit = "kg/kg", .range = range::non_negative(),
     .meaning = "membranes close as their cell dries, L_p exp(-b (1/X - 1/X0)), X dry basis; 0 = constant L_p",
     .scene = {"permeability_moisture_scale"}},
    {.name = "hours", .member = &DryingConditions::hours, .unit = "h", .range = range::positive(),
     .meaning = "drying time (the run also ends at until_x)", .scene = {"hours"}},
    {.name = "until_x", .member = &DryingConditions::until_x, .symbol = "X/X0",
     .range = range::half_open(0.0, 1.0), .meaning = "stop at this tissue-average X/X0",
     .scene = {"until_x"}},
    {.name = "output_interval", .member = &DryingConditions::output_interval, .unit = "s",
     .range = range::positive(), .meaning = "model time between outputs", .scene = {"output_interval_s"}},
    {.name = "max_water_step", .member = &DryingConditions::max_water_step, .symbol = "dX/X0",
     .range = range::half_open(0.0, 0.5),
     .meaning = "largest change of a cell's X/X0 between two mechanical equilibria",
     .scene = {"max_water_step"}},
    {.name = "output_every_x", .member = &DryingConditions::output_every_x, .symbol = "dX/X0",
     .range = range::half_open(0.0, 1.0),
     .meaning = "also write an output whenever the tissue-average X/X0 has fallen by this much",
     .scene = {"output_every_x"}},
    {.name = "mechanics_floor", .member = &DryingConditions::mechanics_floor, .symbol = "X/X0",
     .range = range::half_open(0.0, 1.0),
     .meaning = "driest X/X0 at which a cell's mechanics is run; drier cells keep that state's geometry",
     .scene = {"mechanics_floor"}},
}};

inline void DryingConditions::validate() const { validate_fields(drying_fields, *this); }

}  // namespace turgor::transport
