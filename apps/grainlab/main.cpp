// grainlab: the command line: `grainlab demo`, `grainlab prepare scenario.toml`,
// `grainlab run scenario.toml`, `grainlab resume DIR`, `grainlab report DIR`, `grainlab keys`,
// `grainlab columns`.

#include "calibrate.hpp"
#include "demo.hpp"
#include "grainlab/base/barrier_waits.hpp"
#include "grainlab/base/errors.hpp"
#include "grainlab/io/lab_curve.hpp"
#include "grainlab/lab/registry.hpp"
#include "grainlab/report/report.hpp"
#include "prepare.hpp"
#include "run.hpp"
#include "terminal.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <omp.h>

namespace {
/// --threads, from 1 to 1024 (more is a typing error, not a machine).
void add_threads(CLI::App* cmd, int& threads) {
    cmd->add_option("--threads", threads, "OpenMP threads")->check(CLI::Range(1, 1024));
}

/// The options `run` and `resume` share.
void add_run_options(CLI::App* cmd, grainlab::app::RunOptions& o) {
    add_threads(cmd, o.threads);
    cmd->add_option("--checkpoint-every", o.checkpoint_minutes,
                    "minutes between checkpoints (one is also written on Ctrl-C)")
        ->check(CLI::Range(1, 100000));
    cmd->add_flag("--no-report", o.no_report, "do not write report.html at the end");
    cmd->add_flag("--quiet", o.quiet,
                  "print only the results, the warnings and where the files are; log.txt keeps "
                  "the progress too");
}
} // namespace

int main(int argc, char** argv) {
    CLI::App app{"grainlab: discrete element virtual geotechnical laboratory"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "grainlab " GRAINLAB_VERSION);
    grainlab::app::DemoOptions demo;
    auto* demo_cmd = app.add_subcommand("demo", "settle spheres into a cylinder under gravity");
    demo_cmd->add_option("--particles", demo.particles, "number of spheres")
        ->check(CLI::Range(1, 2000000));
    demo_cmd->add_option("--time", demo.settle_time, "simulated seconds")
        ->check(CLI::PositiveNumber);
    add_threads(demo_cmd, demo.threads);
    demo_cmd->add_option("--seed", demo.seed, "random seed");
    grainlab::app::PrepareOptions prep;
    auto* prep_cmd =
        app.add_subcommand("prepare", "build a specimen from a scenario file and save it");
    prep_cmd->add_option("scenario", prep.scenario, "scenario file (TOML)")
        ->required()
        ->check(CLI::ExistingFile);
    prep_cmd->add_option("--set", prep.set,
                         "override a key: --set preparation.porosity=0.42 (give the specimen its "
                         "own specimen.output)");
    add_threads(prep_cmd, prep.threads);
    prep_cmd->add_flag("--overwrite", prep.overwrite, "replace an existing specimen folder");
    prep_cmd->add_flag("--dry-run", prep.dry_run,
                       "check the scenario and print the expected size, generate nothing");
    grainlab::app::RunOptions run;
    std::string types;
    for (const std::string& t : grainlab::lab::test_types())
        types += (types.empty() ? "" : ", ") + t;
    auto* run_cmd = app.add_subcommand(
        "run", fmt::format("run the test of a scenario file (test.type: {})", types));
    run_cmd->add_option("scenario", run.scenario, "scenario file (TOML)")
        ->required()
        ->check(CLI::ExistingFile);
    run_cmd->add_option("--set", run.set, "override a key: --set test.confining=\"200 kPa\"");
    add_run_options(run_cmd, run);
    run_cmd->add_option("--out", run.out, "run folder (default: the scenario's output.folder)")
        ->check(CLI::Validator(
            [](const std::string& v) { return v.empty() ? std::string("an empty path") : ""; },
            "PATH"));
    run_cmd->add_flag("--overwrite", run.overwrite, "replace an existing run folder");
    run_cmd->add_flag("--quick", run.quick,
                      "trying things out, not for results: particles 2 times larger (8 times "
                      "fewer), loading 4 times faster, specimen and run folder named *-quick");
    run_cmd->add_flag("--dry-run", run.dry_run,
                      "check the scenario and its specimen, print the tests it would run, run "
                      "nothing");
    grainlab::app::RunOptions resume;
    auto* resume_cmd =
        app.add_subcommand("resume", "continue an interrupted run from its checkpoint");
    resume_cmd->add_option("folder", resume.scenario, "run folder")
        ->required()
        ->check(CLI::ExistingDirectory);
    add_run_options(resume_cmd, resume);
    std::vector<std::string> report_folders;
    std::string comparison_page = "comparison.html";
    std::vector<std::string> lab_files;
    auto* report_cmd = app.add_subcommand(
        "report", "write report.html of a run folder (its charts and views), or a page that "
                  "compares several run folders side by side");
    report_cmd
        ->add_option("folders", report_folders,
                     "run folder; several: one page of them all (--out), one test type")
        ->required()
        ->check(CLI::ExistingDirectory);
    report_cmd->add_option("--out", comparison_page,
                           "the comparison page of several run folders (default: "
                           "comparison.html here)");
    report_cmd
        ->add_option(
            "--lab", lab_files,
            "a laboratory curve the charts overlay: a CSV whose header names history "
            "columns with their units, \"axial_strain [%],q [kPa]\" (several may be given)")
        ->check(CLI::ExistingFile);
    grainlab::app::CalibrateOptions cal;
    auto* cal_cmd = app.add_subcommand(
        "calibrate", "find the micro-parameters that reproduce laboratory curves and results "
                     "(docs/calibration.md)");
    cal_cmd->add_option("calibration", cal.file, "calibration file (TOML)")
        ->required()
        ->check(CLI::ExistingFile);
    cal_cmd->add_flag("--sensitivity", cal.sensitivity,
                      "rank the parameters by their effect on each target (Morris's elementary "
                      "effects) instead of calibrating");
    cal_cmd->add_option("--out", cal.out, "calibration folder (default: calibration.output)");
    cal_cmd
        ->add_option("--workers", cal.workers,
                     "candidate runs at once (default: the cores / "
                     "threads)")
        ->check(CLI::Range(1, 1024));
    cal_cmd->add_option("--threads", cal.threads, "OpenMP threads of each candidate run")
        ->check(CLI::Range(1, 1024));
    cal_cmd->add_flag("--overwrite", cal.overwrite,
                      "begin again: discard the journal and the runs of an earlier calibration "
                      "in the folder");
    cal_cmd->add_flag("--quiet", cal.quiet, "no line per candidate run");
    auto* keys_cmd = app.add_subcommand(
        "keys", "print the reference of every test's scenario keys (docs/scenario-keys.md)");
    auto* columns_cmd = app.add_subcommand(
        "columns", "print the reference of every test's history columns (docs/history-columns.md)");
    CLI11_PARSE(app, argc, argv);
    try {
        if (*demo_cmd) {
            grainlab::restart_with_short_barrier_spins(argv, demo.threads);
            omp_set_num_threads(demo.threads);
            return grainlab::app::run_demo(demo);
        }
        if (*resume_cmd) {
            grainlab::restart_with_short_barrier_spins(argv, resume.threads);
            omp_set_num_threads(resume.threads);
            return grainlab::app::resume_test(resume);
        }
        if (*run_cmd) {
            grainlab::restart_with_short_barrier_spins(argv, run.threads);
            omp_set_num_threads(run.threads);
            return grainlab::app::run_test(run);
        }
        if (*cal_cmd) {
            grainlab::prefer_short_barrier_spins(); // the candidate runs inherit it
            return grainlab::app::run_calibration(cal);
        }
        if (*columns_cmd) {
            fmt::print("{}", grainlab::lab::column_reference());
            return 0;
        }
        if (*keys_cmd) {
            fmt::print("{}", grainlab::lab::key_reference());
            return 0;
        }
        if (*report_cmd) {
            std::vector<grainlab::io::LabCurve> lab;
            for (const std::string& f : lab_files)
                lab.push_back(grainlab::io::read_lab_curve(f, grainlab::lab::column_names()));
            const std::string lab_json = grainlab::io::lab_curves_json(lab);
            if (report_folders.size() == 1 && report_cmd->count("--out"))
                throw grainlab::SetupError(
                    "report --out: names the page comparing several run folders; a run's own "
                    "page is its folder's report.html");
            if (report_folders.size() == 1) {
                fmt::print("report: {}\n",
                           grainlab::report::write_report(report_folders[0], lab_json).string());
                return 0;
            }
            grainlab::report::write_comparison({report_folders.begin(), report_folders.end()},
                                               comparison_page, lab_json);
            fmt::print("comparison of {} runs: {}\n", report_folders.size(), comparison_page);
            return 0;
        }
        if (*prep_cmd) {
            grainlab::restart_with_short_barrier_spins(argv, prep.threads);
            omp_set_num_threads(prep.threads);
            return grainlab::app::run_prepare(prep);
        }
    } catch (const grainlab::SetupError& e) {
        grainlab::app::Terminal::out().end_progress();
        fmt::print(stderr, "grainlab: invalid set-up: {}\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        grainlab::app::Terminal::out().end_progress();
        fmt::print(stderr, "grainlab: error: {}\n", e.what());
        return 1;
    }
    return 0;
}
