#pragma once
// What `grainlab run --overwrite` may replace, and the checks `prepare` makes on its output
// before generating anything.

#include <filesystem>
#include <vector>

namespace grainlab::app {

/// Refuses (SetupError) to replace `out` unless it is a run folder grainlab wrote (scenario.toml
/// and log.txt in it) that no process is writing, and neither the working folder nor one above
/// it, nor one holding any of `inputs` (the scenario, the specimen, its preparation).
void check_replaceable(const std::filesystem::path& out,
                       const std::vector<std::filesystem::path>& inputs);

/// Refuses (SetupError) a specimen output that exists (without `overwrite`), whose folder cannot
/// be written, or whose disk has less free space than `bytes`.
void check_specimen_output(const std::filesystem::path& output, bool overwrite, double bytes);

} // namespace grainlab::app
