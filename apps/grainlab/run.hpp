#pragma once
#include <string>
#include <vector>

namespace grainlab::app {

struct RunOptions {
    std::string scenario;
    std::vector<std::string> set; ///< key=value overrides
    int threads = 1;
    std::string out; ///< run folder; empty: the scenario's output.folder
    bool overwrite = false;
    bool quick = false;          ///< the --quick preset (run_test says what it changes)
    int checkpoint_minutes = 10; ///< between periodic checkpoints (and one on Ctrl-C/SIGTERM)
    bool no_report = false;      ///< skip report.html at the end (--no-report)
    bool dry_run = false;        ///< check and print the plan, run nothing (--dry-run)
    bool quiet = false;          ///< progress lines to log.txt only (--quiet)
};

/// `grainlab run scenario.toml`: checks the scenario, prepares the specimen if needed, runs the
/// triaxial test at each confining pressure and writes the run folder. Returns the exit code.
int run_test(const RunOptions& o);

/// `grainlab resume DIR` (DIR in RunOptions::scenario): continues an interrupted run from the
/// checkpoint in its folder; the results equal those of an uninterrupted run bit for bit.
int resume_test(const RunOptions& o);

} // namespace grainlab::app
