#pragma once
// The direct shear test's own files of a run folder (docs/direct-shear.md): summary.json, and
// the combined summary of several normal stresses with their Mohr–Coulomb lines (history.csv
// is columns.hpp's, from ShearRow::columns).

#include "grainlab/lab/direct_shear/summary.hpp"

#include <string>
#include <vector>

namespace grainlab::lab {

std::string summary_json(const ShearSummary& s, const std::vector<std::string>& warnings,
                         bool interrupted);

/// Each test's summary and the envelopes τ = c + σ_n tan φ of the peaks and the residuals.
std::string combined_json(const std::vector<ShearSummary>& tests, const MohrCoulomb& peak,
                          const MohrCoulomb& residual);

} // namespace grainlab::lab
