#pragma once
// A calibration file (`grainlab calibrate calibration.toml`, docs/calibration.md): the base run
// scenario, the keys to vary with their ranges, the laboratory curves and results to match, the
// budget of runs and how many run at once. Read and checked completely, every parameter's range
// tried on the scenario at both ends, before the first run.

#include "grainlab/calibrate/parameters.hpp"
#include "grainlab/calibrate/targets.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace grainlab::calibrate {

struct Calibration {
    std::string file;                       ///< the calibration file
    std::string scenario;                   ///< the base run scenario
    std::vector<std::string> set;           ///< its overrides for every candidate ("key=value")
    std::optional<std::string> preparation; ///< its preparation scenario, where it has one
    std::string output;                     ///< the calibration's folder
    int runs = 40;                          ///< most candidate runs in all
    int design = 0;                         ///< space-filling points before the search
    std::uint64_t seed = 1;                 ///< of the design
    int workers = 0;                        ///< candidate runs at once (0: from the cores)
    int threads = 1;                        ///< OpenMP threads of each
    int searches = 0;                       ///< side by side (0: from the workers and budget)
    /// How the noise floor is measured, from two runs at the design's centre: on a second
    /// specimen of another packing seed (`specimen`, where the scenario prepares its specimen),
    /// or on the same specimen with every parameter moved by 1e-6 of its range (`perturbation`:
    /// the chaos of one packing, the floor of a twin experiment), or not at all (`none`).
    enum class Noise { specimen, perturbation, none } noise = Noise::specimen;
    std::vector<Parameter> parameters;
    std::vector<Tie> ties;
    std::vector<Target> targets;
    /// Each test's folder within a run folder ("" for a scenario of one test).
    std::vector<std::string> test_folders;
    std::size_t trajectories = 4; ///< of the Morris sensitivity
    int levels = 4;               ///< of its grid
    std::string fingerprint;      ///< of every input file's text (journal.hpp)

    /// Runs the calibration needs besides the design and the search: the noise's two and two
    /// probes per parameter.
    int fixed_runs() const;
    /// The searches' budget: runs − design − fixed_runs().
    int search_runs() const { return runs - design - fixed_runs(); }
    /// How many searches run side by side with `workers` at once: `searches` where given, else
    /// as many as the workers as long as each gets 6k + 2 runs (its first model of 2k + 1 and
    /// 4k + 1 steps: a search in the right basin needs about 5k to reach the noise floor), and
    /// at least one.
    int search_count(int workers) const;
};

/// Reads and checks `path`; `sensitivity`: for --sensitivity (results may omit their value).
/// Errors name the file, the key and what is accepted.
Calibration read_calibration(const std::string& path, bool sensitivity);

} // namespace grainlab::calibrate
