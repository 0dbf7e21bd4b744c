#pragma once
// report.html of a calibration folder (docs/calibration.md): the page of
// web/report/calibration.js with the calibration's data — its summary, the parameters, the targets
// with the best run's values, every run of the journal.

#include "candidates.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

namespace grainlab::app {

/// Writes `folder`/report.html atomically; `best`: the best run (none for a sensitivity study).
void write_calibration_report(const calibrate::Calibration& c, const Candidates& runs,
                              const std::filesystem::path& folder, const nlohmann::json& summary,
                              const calibrate::Evaluation* best);

} // namespace grainlab::app
