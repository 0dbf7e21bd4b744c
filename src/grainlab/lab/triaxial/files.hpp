#pragma once
// The triaxial test's own files of a run folder (docs/triaxial.md): cracks.csv and
// summary.json (history.csv is columns.hpp's, from HistoryRow::columns).

#include "grainlab/lab/triaxial/summary.hpp"

#include <string>
#include <vector>

namespace grainlab::lab {

/// cracks.csv: one row per bond failure (docs/contact-models.md), with the axial strain at its step
/// interpolated from the history rows; a particle–wall bond's row names the wall.
std::string cracks_csv(const std::vector<engine::Crack>& cracks,
                       const std::vector<HistoryRow>& rows, const std::vector<engine::Wall>& walls);

/// One test's summary as JSON (SI units, angles in degrees), with its warnings and whether it
/// was interrupted.
std::string summary_json(const TriaxialSummary& s, const std::vector<std::string>& warnings,
                         bool interrupted);

/// Several confining pressures: each test's summary and the Mohr–Coulomb envelope.
std::string combined_json(const std::vector<TriaxialSummary>& tests, const MohrCoulomb& peak);

} // namespace grainlab::lab
