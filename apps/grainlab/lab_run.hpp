#pragma once
// The one driver of every lab test (lab/lab_test.hpp): runs each test of a scenario (one per
// confining pressure, normal stress or cyclic amplitude) into the run folder, with its log and
// progress lines, a checkpoint every few minutes and on Ctrl-C or SIGTERM (`grainlab resume`
// continues it bit for bit), history.csv and summary.json written atomically, snapshots while
// shearing, the combined summary with the curves through the tests (Mohr–Coulomb lines, cyclic
// resistance), and the report.

#include "grainlab/base/atomic_file.hpp"
#include "grainlab/lab/columns.hpp"
#include "grainlab/lab/lab_test.hpp"
#include "grainlab/lab/registry.hpp"
#include "grainlab/lab/test_world.hpp"
#include "grainlab/output/snapshot.hpp"
#include "grainlab/report/report.hpp"
#include "interrupt.hpp"
#include "run.hpp"
#include "run_support.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <optional>
#include <sstream>

namespace grainlab::app {

/// Snapshots while shearing (docs/output.md), labelled by the test's snapshot label (in %):
/// the first, at the start of shearing, is the reference of the displacements (and starts the
/// rotations). Keeps the time spent writing them.
class ShearSnapshots {
  public:
    /// `every`: the labels between snapshots (0: none); `at`: labels that get one too.
    ShearSnapshots(const std::filesystem::path& dir, double every, std::vector<double> at)
        : every_(every), at_(std::move(at)) {
        if (every > 0 || !at_.empty()) series_.emplace(dir / "snapshots");
    }
    /// After a row with that label (none: not shearing).
    void row(engine::World& world, std::optional<double> label) {
        if (!series_ || !label) return;
        if (series_->count() == 0) {
            world.start_rotation_tracking();
            series_->set_reference(world);
        } else if (!chosen(*label) &&
                   (every_ <= 0 || *label < series_->last_label() + every_ * (1 - 1e-9))) {
            return;
        }
        write(world, *label);
    }
    /// The end of shearing, unless the last snapshot was there.
    void end(const engine::World& world, std::optional<double> label) {
        if (series_ && label && *label > series_->last_label() + 1e-9) write(world, *label);
    }
    /// "  N snapshots in …" for the log, or nothing.
    std::string summary(double test_seconds) const {
        if (!series_ || seconds_ <= 0) return {};
        return fmt::format("  {} snapshots in {}/ (open the .pvd files in ParaView); writing "
                           "them took {:.1f} s, {:.1f} % of the test's {:.0f} s",
                           series_->count(), series_->folder().string(), seconds_,
                           100 * seconds_ / test_seconds, test_seconds);
    }

  private:
    bool chosen(double label) const {
        return std::any_of(at_.begin(), at_.end(),
                           [&](double a) { return std::fabs(label - a) <= 1e-9 * a; });
    }
    void write(const engine::World& world, double label) {
        const auto t = std::chrono::steady_clock::now();
        series_->write(world, label);
        seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    }
    double every_;
    std::vector<double> at_;
    std::optional<output::SnapshotSeries> series_;
    double seconds_ = 0.0;
};

/// The spacing of the snapshots in the unit of the kind's labels: its own, or the scenario's
/// snapshot_every as a percentage (of strain or of the largest displacement).
template <lab::LabTestKind K>
double snapshot_spacing(const typename K::Scenario& t) {
    if constexpr (requires { K::snapshot_spacing(t); })
        return K::snapshot_spacing(t);
    else
        return 100 * t.snapshot_every;
}

/// The labels chosen for a snapshot of their own: the kind's, or none.
template <lab::LabTestKind K>
std::vector<double> snapshot_labels(const typename K::Scenario& t) {
    if constexpr (requires { K::snapshot_labels(t); })
        return K::snapshot_labels(t);
    else
        return {};
}

/// The label of the snapshot at the test's end: the kind's end label, or its usual one.
template <lab::LabTestKind K>
std::optional<double> end_label(const typename K::Row& row, const typename K::Spec& spec) {
    if constexpr (requires { K::end_label(row, spec); })
        return K::end_label(row, spec);
    else
        return K::snapshot_label(row, spec);
}

/// Warnings on a test's input no laboratory would use: the kind's, or none.
template <lab::LabTestKind K>
std::vector<std::string> implausible_input(const typename K::Spec& spec) {
    if constexpr (requires { K::implausible_input(spec); })
        return K::implausible_input(spec);
    else
        return {};
}

/// Runs every test of the scenario `s` (its test's keys `t`) into the run folder `out`, from
/// the start or from the checkpoint found there. Returns the exit code (130: interrupted).
template <lab::LabTestKind K>
int run_tests(const lab::RunScenario& s, const typename K::Scenario& t, const RunOptions& o,
              const std::filesystem::path& out, bool resume) {
    namespace fs = std::filesystem;
    using Clock = std::chrono::steady_clock;
    io::SpecimenData specimen = io::load_specimen(s.specimen_folder);
    specimen.material.particle_contact = s.material.particle_contact;
    specimen.material.wall_contact = s.material.wall_contact;
    const typename K::Setup setup = K::setup(s, t, specimen);
    Log log(out / "log.txt", resume, o.quiet);
    // The specimen's grading curves beside the results, for the report (after log.txt: with it
    // and scenario.toml the folder is a run folder that --overwrite may replace).
    const std::string grading = io::grading_csv(specimen.grading);
    if (!grading.empty() && !resume) write_atomic((out / "grading.csv").string(), grading);
    const std::atomic<bool>& stop = catch_interrupts();

    Completed<typename K::Row, typename K::Outcome> done;
    std::istringstream saved;
    const fs::path ckpt = out / "checkpoint" / "state.bin";
    const std::size_t tests = t.count();
    if (resume) {
        read_checkpoint(out, tests, saved, done);
        log.line(fmt::format("resuming {} from its checkpoint: {} of {} test(s) done", out.string(),
                             done.history.size(), tests));
    }

    // The test the checkpoint holds (the first one not done when it was written); later tests
    // of this process start afresh.
    const std::size_t restore_at = resume ? done.history.size() : tests;
    const bool several = tests > 1;
    std::vector<typename K::Summary> summaries;
    for (std::size_t i = 0; i < tests; ++i) {
        const typename K::Spec spec = t.spec(i);
        if (i < done.history.size()) {
            summaries.push_back(summarise(done.history[i], spec, done.outcome[i]));
            continue;
        }
        const fs::path dir = several ? out / t.folder(i) : out;
        fs::create_directories(dir);
        engine::World world = K::world(setup, spec, specimen, s);
        world.prepare();
        const bool restoring = i == restore_at;
        lab::set_up_test_world(world, s, spec, specimen, !restoring,
                               [&log](const std::string& m) { log.detail(m); });
        const double steps = K::shear_steps(spec, world.timestep());
        log.detail(fmt::format(
            "{}: {} particles of {} from {}{}{}; time step {:.3g} s; {} takes about {:.3g} steps "
            "(roughly {:.0f} s on {} thread(s) at 3 million particle-steps per second per "
            "thread), consolidation comes first",
            K::title(spec), world.particles().size(), specimen.material.name, s.specimen_folder,
            s.material_changed ? " (material changed for the test)" : "", K::apparatus(setup),
            world.timestep(), K::shearing(spec), steps,
            static_cast<double>(world.particles().size()) * steps / (3e6 * o.threads), o.threads));

        const std::vector<std::string> input_warnings = implausible_input<K>(spec);
        for (const auto& w : input_warnings) log.line("  warning: " + w);
        ShearSnapshots snapshots(dir, snapshot_spacing<K>(t), snapshot_labels<K>(t));
        const typename K::Test* running = nullptr;
        auto last_write = Clock::now();
        const auto t0 = Clock::now();
        auto flush = [&] {
            write_atomic((dir / "history.csv").string(), lab::history_csv(running->history()));
            if constexpr (requires { K::write_files(dir, *running, world, s); })
                K::write_files(dir, *running, world, s);
            last_write = Clock::now();
        };
        lab::TestObserver<typename K::Row> obs;
        obs.row = [&](const typename K::Row& r) {
            snapshots.row(world, K::snapshot_label(r, spec));
            if (Clock::now() - last_write > std::chrono::seconds(10)) flush();
        };
        connect_observer(obs, log, o, stop, out, done, world, running, t0);
        typename K::Test test(world, setup, spec, obs);
        running = &test;
        const bool interrupted = restore_and_run(test, world, saved, ckpt.string(), restoring, log);
        if (!interrupted && !test.history().empty())
            snapshots.end(world, end_label<K>(test.history().back(), spec));
        flush();
        if (const std::string line =
                snapshots.summary(std::chrono::duration<double>(Clock::now() - t0).count());
            !line.empty())
            log.detail(line);
        const typename K::Summary sum = summarise(test.history(), spec, test.outcome());
        std::vector<std::string> warnings = input_warnings;
        warnings.insert(warnings.end(), test.outcome().warnings.begin(),
                        test.outcome().warnings.end());
        if constexpr (requires { K::implausible(sum); })
            if (!interrupted) // a test cut short has no peak yet
                for (std::string& w : K::implausible(sum)) warnings.push_back(std::move(w));
        write_atomic((dir / "summary.json").string(), summary_json(sum, warnings, interrupted));
        if (interrupted) {
            log.line(fmt::format("interrupted at step {}: the history so far, its summary and a "
                                 "checkpoint are in {}/; continue with: grainlab resume {}",
                                 world.step_count(), out.string(), out.string()));
            return 130;
        }
        log.line("  result: " + K::result(sum, spec));
        for (const auto& w : warnings) log.line("  warning: " + w);
        summaries.push_back(sum);
        done.history.push_back(test.history());
        done.outcome.push_back(test.outcome());
    }
    if (several) {
        const lab::Combined c = K::combine(summaries);
        write_atomic((out / "summary.json").string(), c.json);
        log.line(c.line);
    }
    fs::remove_all(out / "checkpoint"); // finished: nothing to resume
    if (s.report && !o.no_report)
        log.line(fmt::format("report: {} (open it in a browser; grainlab report {} remakes it)",
                             report::write_report(out).string(), out.string()));
    const char* shots =
        t.snapshot_every > 0 || !snapshot_labels<K>(t).empty() ? ", snapshots/" : "";
    log.line(several
                 ? fmt::format(
                       "results in {}/ (summary.json of every test with the curves through them, "
                       "scenario.toml, log.txt{}, and a folder per {} with its "
                       "history.csv, summary.json{})",
                       out.string(), grading.empty() ? "" : ", grading.csv", K::level_noun, shots)
                 : fmt::format("results in {}/ (history.csv, summary.json, scenario.toml, "
                               "log.txt{}{})",
                               out.string(), grading.empty() ? "" : ", grading.csv", shots));
    return 0;
}

} // namespace grainlab::app
