#pragma once
#include "grainlab/io/run_scenario.hpp"
#include "run.hpp"

#include <filesystem>

namespace grainlab::app {

/// Runs every normal stress of a direct shear scenario into the run folder `out`, from the
/// start or from the checkpoint found there (run_test's counterpart for docs/direct-shear.md).
int execute_shear(const io::RunScenario& s, const RunOptions& o, const std::filesystem::path& out,
                  bool resume);

} // namespace grainlab::app
