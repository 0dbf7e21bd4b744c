#pragma once
// report.html (docs/output.md): one self-contained page per run folder that opens offline — the
// summary table, interactive charts of the history, Mohr circles for several confining
// pressures, the contact fabric, and a slider through the snapshots with the mid-section slice
// (displacement vectors) and a 3D view (force chains, walls). The run's data is embedded as JSON
// beside the page script, which is bundled from web/report at build time (chart.js, three.js) and
// compiled into grainlab.

#include <filesystem>
#include <string>
#include <vector>

namespace grainlab::report {

/// The bundled page script (generated at build time from web/report).
const std::string& page_script();
/// The calibration report's script (web/report/calibration.js, bundled the same way).
const std::string& calibration_page_script();

/// A self-contained page: `data_json` in <script id="grainlab-data"> beside `script`.
std::string page_html(const std::string& title, const std::string& data_json,
                      const std::string& script);

/// The page of a run folder: one test (history.csv in it) or several (sub-folders with one,
/// and a combined summary.json). Throws SetupError naming the folder if it is neither.
/// `lab_json`: laboratory curves the charts overlay (io::lab_curves_json), "[]" for none.
std::string report_html(const std::filesystem::path& run, const std::string& lab_json = "[]");

/// Writes run/report.html atomically; returns its path.
std::filesystem::path write_report(const std::filesystem::path& run,
                                   const std::string& lab_json = "[]");

/// The page comparing run folders of one test type side by side (`grainlab report A B …`):
/// the tests of every run, each named after its folder (and its test's sub-folder), in the
/// charts, the summary table and the snapshot views of a run's page; every run's scenario and
/// grading curves; no fit across the runs (their Mohr–Coulomb lines and cyclic curves are on
/// each run's own page). Throws SetupError naming the folder that is not a run folder, is
/// given twice or holds another test type.
std::string comparison_html(const std::vector<std::filesystem::path>& runs,
                            const std::string& lab_json = "[]");

/// Writes the comparison page to `out` atomically.
void write_comparison(const std::vector<std::filesystem::path>& runs,
                      const std::filesystem::path& out, const std::string& lab_json = "[]");

} // namespace grainlab::report
