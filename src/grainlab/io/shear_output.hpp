#pragma once
// The files of a direct shear run (docs/direct-shear.md): history.csv with a header naming
// every quantity and its unit, summary.json, and the combined summary of several normal
// stresses with their Mohr–Coulomb lines.

#include "grainlab/lab/direct_shear.hpp"

#include <string>
#include <vector>

namespace grainlab::io {

std::string shear_history_csv(const std::vector<lab::ShearRow>& rows);

std::string shear_summary_json(const lab::ShearSummary& s, const std::vector<std::string>& warnings,
                               bool interrupted);

/// Each test's summary and the envelopes τ = c + σ_n tan φ of the peaks and the residuals.
std::string shear_combined_json(const std::vector<lab::ShearSummary>& tests,
                                const lab::MohrCoulomb& peak, const lab::MohrCoulomb& residual);

} // namespace grainlab::io
