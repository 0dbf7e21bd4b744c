#pragma once
#include <string>

namespace grainlab::app {

struct CalibrateOptions {
    std::string file;       ///< the calibration file (TOML)
    std::string out;        ///< its folder; empty: calibration.output
    int workers = 0;        ///< candidate runs at once; 0: the file's
    int threads = 0;        ///< OpenMP threads of each; 0: the file's
    bool overwrite = false; ///< begin again, discarding the journal
    bool sensitivity = false;
    bool quiet = false; ///< no line per run
};

/// `grainlab calibrate calibration.toml`: a space-filling design, then NLopt's BOBYQA from its
/// best point, the noise between two specimens as the stopping floor, probes around the best
/// point for each parameter's uncertainty; calibration/summary.json and the best run's report.
/// With `sensitivity`: Morris's elementary effects instead (sensitivity.json). Returns the exit
/// code (130 when interrupted: the same command continues from the journal).
int run_calibration(const CalibrateOptions& o);

} // namespace grainlab::app
