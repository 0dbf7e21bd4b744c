#pragma once
#include <string>
#include <vector>

namespace grainlab::app {

struct PrepareOptions {
    std::string scenario;
    std::vector<std::string> set; ///< key=value overrides (--set)
    int threads = 1;
    bool overwrite = false;
    bool dry_run = false;      ///< check and estimate only
    double coarsen = 1.0;      ///< every size × this (grainlab run --quick)
    std::string output_suffix; ///< appended to the specimen folder (grainlab run --quick)
};

/// `grainlab prepare scenario.toml`: checks the scenario, reports the gradation and the expected
/// size of the specimen, generates it and saves it. Returns the exit code.
int run_prepare(const PrepareOptions& o);

} // namespace grainlab::app
