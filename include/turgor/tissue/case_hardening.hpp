#pragma once
/// \file
/// Case hardening as a per-layer moisture rule (paper §2.4, docs/model.md §4: the 23-cell
/// tissue and case hardening).
///
/// A dried tissue state is named by the normalised moisture content x = X/X0 of its boundary
/// cells (layer 0, see tissue/layout.hpp). A cell in layer L dries the fraction
/// f_L = fractions[min(L, size - 1)] of the boundary cells' moisture loss 1 - x, so its own
/// normalised moisture content is
///
///     X/X0 (L) = 1 - f_L (1 - x).
///
/// The paper's profile is {1.0, 0.875, 0.75}: the boundary layer dries 100 %, the next layer
/// 87.5 %, the innermost cell of the 23-cell tissue 75 %. Layers deeper than the profile take its
/// last fraction, so the rule applies to a tissue of any size. Uniform drying (paper §2.3) is the
/// profile {1.0}. The fresh state (x = 1) is the same for every profile: X/X0 = 1 in every cell.
///
/// The tissue-average X/X0, the abscissa of the paper's Figs. 11, 16, 20 and 24, is the plain
/// mean over the cells (every cell counts once, whatever its size).
#include <algorithm>
#include <cstddef>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "turgor/core/error.hpp"

namespace turgor {

/// Fraction of the boundary cells' moisture loss dried by each layer (index = layer, the last
/// entry also for every deeper layer). Each fraction is dimensionless, in [0, 1].
struct CaseHardeningProfile {
  std::vector<double> fractions{1.0, 0.875, 0.75};

  /// The paper's case-hardening profile {1.0, 0.875, 0.75}.
  [[nodiscard]] static CaseHardeningProfile paper() { return {}; }
  /// Uniform drying: every layer at the boundary state, profile {1.0}.
  [[nodiscard]] static CaseHardeningProfile uniform() { return CaseHardeningProfile{{1.0}}; }
};

/// Throws `ParameterError` unless the profile is non-empty and every fraction lies in [0, 1]
/// (the message names the offending index and value).
inline void validate(const CaseHardeningProfile& profile) {
  if (profile.fractions.empty()) {
    throw ParameterError("case-hardening fractions (count)", 0.0, "[1, inf)");
  }
  for (std::size_t i = 0; i < profile.fractions.size(); ++i) {
    const double f = profile.fractions[i];
    if (!(f >= 0.0 && f <= 1.0)) {
      std::ostringstream name;
      name << "case-hardening fractions[" << i << "]";
      throw ParameterError(name.str(), f, "[0, 1]");
    }
  }
}

/// Fraction f_L of the boundary moisture loss dried by layer L >= 0 (dimensionless).
[[nodiscard]] inline double layer_fraction(const CaseHardeningProfile& profile, int layer) {
  validate(profile);
  if (layer < 0) throw ParameterError("layer", layer, "[0, inf)");
  const std::size_t last = profile.fractions.size() - 1;
  return profile.fractions[std::min(static_cast<std::size_t>(layer), last)];
}

/// X/X0 of a cell in layer L >= 0 when the boundary cells are at X/X0 = x in (0, 1]:
/// 1 - f_L (1 - x), dimensionless.
[[nodiscard]] inline double cell_moisture(const CaseHardeningProfile& profile, int layer,
                                          double boundary_x) {
  detail::require_in_half_open("boundary X/X0", boundary_x, 0.0, 1.0);
  return 1.0 - layer_fraction(profile, layer) * (1.0 - boundary_x);
}

/// X/X0 of every cell, given each cell's layer (e.g. `TissueLayout::layer`), for the boundary
/// state x in (0, 1]. Element i belongs to the cell whose layer is layers[i].
[[nodiscard]] inline std::vector<double> cell_moistures(const CaseHardeningProfile& profile,
                                                        std::span<const int> layers,
                                                        double boundary_x) {
  validate(profile);
  detail::require_in_half_open("boundary X/X0", boundary_x, 0.0, 1.0);
  std::vector<double> x;
  x.reserve(layers.size());
  for (int layer : layers) x.push_back(cell_moisture(profile, layer, boundary_x));
  return x;
}

/// Mean of per-cell X/X0 values (dimensionless); refuses an empty list.
[[nodiscard]] inline double tissue_average_moisture(std::span<const double> cell_x) {
  if (cell_x.empty()) throw ParameterError("cell count", 0.0, "[1, inf)");
  double sum = 0.0;
  for (double x : cell_x) sum += x;
  return sum / static_cast<double>(cell_x.size());
}

/// Tissue-average X/X0 (mean over cells) for the boundary state x in (0, 1].
[[nodiscard]] inline double tissue_average_moisture(const CaseHardeningProfile& profile,
                                                    std::span<const int> layers,
                                                    double boundary_x) {
  if (layers.empty()) throw ParameterError("cell count (layers)", 0.0, "[1, inf)");
  const std::vector<double> x = cell_moistures(profile, layers, boundary_x);
  return tissue_average_moisture(std::span<const double>(x));
}

/// Inverse of `tissue_average_moisture`: the boundary X/X0 that gives the tissue-average X/X0
/// `average`. The average is linear in x, mean = 1 - F (1 - x) with F the mean fraction over the
/// cells, so x = 1 - (1 - mean)/F. Refused: an empty tissue, F = 0 (no cell dries, only the
/// fresh average 1 is reachable: then x = 1 is returned for average = 1), an average outside
/// (0, 1], and an average below 1 - F, which would need a boundary X/X0 <= 0.
[[nodiscard]] inline double boundary_moisture_for_average(const CaseHardeningProfile& profile,
                                                          std::span<const int> layers,
                                                          double average) {
  validate(profile);
  if (layers.empty()) throw ParameterError("cell count (layers)", 0.0, "[1, inf)");
  detail::require_in_half_open("tissue-average X/X0", average, 0.0, 1.0);
  double mean_fraction = 0.0;
  for (int layer : layers) mean_fraction += layer_fraction(profile, layer);
  mean_fraction /= static_cast<double>(layers.size());
  if (average == 1.0) return 1.0;
  if (!(mean_fraction > 0.0)) {
    throw ParameterError("tissue-average X/X0", average,
                         "[1, 1]: this profile dries no cell of this tissue");
  }
  const double lowest = 1.0 - mean_fraction;
  if (!(average > lowest)) {
    std::ostringstream range;
    range.precision(10);
    range << "(" << lowest << ", 1] (a boundary X/X0 in (0, 1] for this profile and tissue)";
    throw ParameterError("tissue-average X/X0", average, range.str());
  }
  return 1.0 - (1.0 - average) / mean_fraction;
}

}  // namespace turgor
