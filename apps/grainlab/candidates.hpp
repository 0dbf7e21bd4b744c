#pragma once
// The candidate runs of a calibration: each a `grainlab run` process of its own (so that a
// crash or an unstable candidate ends only itself), in runs/NNNN of the calibration folder, its
// console in runs/NNNN.out; at most `workers` at once. Every finished run goes to the journal,
// and a point already in it is taken from it, never run again; a point another thread is
// running is waited for.

#include "grainlab/calibrate/calibration_file.hpp"
#include "grainlab/calibrate/journal.hpp"

#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>

namespace grainlab::app {

/// Thrown by a candidate's run when Ctrl-C or SIGTERM stopped it: not journaled.
struct Interrupted : std::runtime_error {
    Interrupted() : std::runtime_error("interrupted") {}
};

class Candidates {
  public:
    Candidates(const calibrate::Calibration& c, const std::filesystem::path& folder, int workers,
               const std::atomic<bool>& stop, bool restart, bool quiet);

    /// The candidate at u on specimen 0 (the calibration's) or 1 (a repeated specimen, another
    /// packing seed), run with `threads` OpenMP threads; `role` names it in the journal.
    calibrate::Evaluation evaluate(const calibrate::Point& u, int specimen, const std::string& role,
                                   int threads);
    struct Request {
        calibrate::Point u;
        int specimen = 0;
        std::string role;
    };
    /// Runs all at once (up to `workers` side by side, each on the file's threads), in order.
    std::vector<calibrate::Evaluation> evaluate_all(const std::vector<Request>& requests);

    /// Each target's normalised error and the objective of an evaluation (a failed run: 1).
    std::vector<double> errors(const calibrate::Evaluation& e) const;
    double objective(const calibrate::Evaluation& e) const;

    /// The evaluations asked for so far (from the journal or run now), and of those run now.
    int asked() const { return asked_; }
    int ran() const { return ran_; }
    const calibrate::Journal& journal() const { return journal_; }
    std::filesystem::path run_folder(int run) const;
    int workers() const { return workers_; }

  private:
    /// Makes the specimen of the candidate's preparation keys and packing seed (once each);
    /// returns its folder.
    std::string own_specimen(const calibrate::Point& u, int specimen, int threads);
    int spawn(const std::vector<std::string>& args, const std::filesystem::path& console);
    calibrate::Evaluation run(const calibrate::Point& u, int specimen, const std::string& role,
                              int threads, int number);
    void check_results(const calibrate::Evaluation& e);

    const calibrate::Calibration& c_;
    std::filesystem::path folder_, exe_, own_scenario_;
    int workers_;
    const std::atomic<bool>& stop_;
    bool quiet_;
    calibrate::Journal journal_;
    std::mutex m_;
    std::condition_variable changed_;
    std::vector<std::pair<calibrate::Point, int>> running_;
    std::map<std::string, bool> specimens_; ///< folder → made (false: being made)
    int busy_ = 0, next_run_ = 1, asked_ = 0, ran_ = 0;
    bool checked_ = false;
    std::string base_specimen_;
    std::uint64_t base_seed_ = 1;
};

} // namespace grainlab::app
