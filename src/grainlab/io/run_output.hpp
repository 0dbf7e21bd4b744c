#pragma once
// The files of a run folder (docs/triaxial.md): history.csv (a header naming every quantity
// and its unit, one row per recording), cracks.csv, summary.json, and atomic writes: a file is
// written beside its final name and renamed over it, so a reader (or a killed run) never leaves
// half a file.

#include "grainlab/lab/summary.hpp"
#include "grainlab/lab/triaxial.hpp"

#include <string>
#include <vector>

namespace grainlab::io {

std::string history_csv(const std::vector<lab::HistoryRow>& rows);

/// cracks.csv: one row per bond failure (physics.md §4), with the axial strain at its step
/// interpolated from the history rows; a particle–wall bond's row names the wall.
std::string cracks_csv(const std::vector<engine::Crack>& cracks,
                       const std::vector<lab::HistoryRow>& rows,
                       const std::vector<engine::Wall>& walls);

/// One test's summary as JSON (SI units, angles in degrees), with its warnings and whether it
/// was interrupted.
std::string summary_json(const lab::TriaxialSummary& s, const std::vector<std::string>& warnings,
                         bool interrupted);

/// Several confining pressures: each test's summary and the Mohr–Coulomb envelope.
std::string combined_json(const std::vector<lab::TriaxialSummary>& tests,
                          const lab::MohrCoulomb& peak);

} // namespace grainlab::io
