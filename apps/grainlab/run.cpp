#include "run.hpp"

#include "grainlab/base/atomic_file.hpp"
#include "grainlab/base/errors.hpp"
#include "grainlab/base/folder_lock.hpp"
#include "grainlab/lab/registry.hpp"
#include "lab_run.hpp"
#include "prepare.hpp"
#include "run_folder.hpp"

#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <thread>

namespace grainlab::app {

namespace fs = std::filesystem;

namespace {

/// Runs the scenario's tests with the driver of its test type.
int execute(const lab::RunScenario& s, const RunOptions& o, const fs::path& out, bool resume) {
    return lab::visit_test(s, [&]<class Kind>(const typename Kind::Scenario& t) {
        return run_tests<Kind>(s, t, o, out, resume);
    });
}

/// The --quick preset: sizes × quick_coarsen (about 8 times fewer particles), loading
/// quick_speed-up times faster, a specimen and a run folder of their own.
constexpr double quick_coarsen = 2.0, quick_speed_up = 4.0;

lab::RunScenario read_scenario(const RunOptions& o) {
    lab::RunScenario s = lab::read_run_scenario(o.scenario, o.set);
    if (o.quick) {
        if (!s.prepare_file)
            throw SetupError(fmt::format(
                "{}: --quick makes its own, coarser specimen and needs specimen.prepare (a "
                "preparation scenario), not specimen.folder",
                o.scenario));
        s.specimen_folder += "-quick";
        s.speed_up(quick_speed_up);
        s.output += "-quick";
    }
    if (!o.out.empty()) s.output = o.out;
    return s;
}

/// --dry-run: what the run would do, test by test, and its specimen, checked (a preparation's
/// own dry run where the specimen does not exist yet); nothing is generated or run.
int dry_run(const lab::RunScenario& s, const RunOptions& o) {
    fmt::print("grainlab run {} --dry-run: the scenario is valid; nothing is run\n", o.scenario);
    lab::visit_test(s, [&]<class Kind>(const typename Kind::Scenario& t) {
        const std::size_t n = t.count();
        for (std::size_t i = 0; i < n; ++i) {
            const typename Kind::Spec spec = t.spec(i);
            fmt::print("  test {} of {}: {}; {}, results in {}/\n", i + 1, n, Kind::title(spec),
                       Kind::shearing(spec),
                       (n > 1 ? fs::path(s.output) / t.folder(i) : fs::path(s.output)).string());
            for (const std::string& w : implausible_input<Kind>(spec))
                fmt::print("  warning: {}\n", w);
        }
        return 0;
    });
    if (fs::exists(fs::path(s.specimen_folder) / "specimen.toml")) {
        fmt::print("  specimen {}: exists\n", s.specimen_folder);
        return 0;
    }
    fmt::print("  the specimen {} does not exist yet: it would be prepared from {}\n",
               s.specimen_folder, *s.prepare_file);
    PrepareOptions po;
    po.scenario = *s.prepare_file;
    po.dry_run = true;
    if (o.quick) po.coarsen = quick_coarsen, po.output_suffix = "-quick";
    return run_prepare(po);
}
} // namespace

int run_test(const RunOptions& o) {
    lab::RunScenario s = read_scenario(o);
    const fs::path out(s.output);
    if (fs::exists(out) && !o.overwrite)
        throw SetupError(fmt::format(
            "{}: the run folder {} exists; give --overwrite to replace it, --out DIR, or "
            "continue an interrupted run with grainlab resume {}",
            o.scenario, s.output, s.output));
    const std::vector<fs::path> inputs{o.scenario, s.specimen_folder, s.prepare_file.value_or("")};
    check_replaceable(out, inputs);
    if (o.dry_run) return dry_run(s, o);

    fmt::print("grainlab run {}\n", o.scenario);
    // Runs of one study started side by side share the specimen the first of them prepares.
    if (prepared_elsewhere(s.specimen_folder)) {
        fmt::print("  the specimen {} is being prepared by another grainlab process: waiting for "
                   "it\n",
                   s.specimen_folder);
        std::fflush(stdout);
        while (prepared_elsewhere(s.specimen_folder))
            std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    if (!fs::exists(fs::path(s.specimen_folder) / "specimen.toml")) {
        fmt::print("  the specimen {} does not exist yet: preparing it from {}\n",
                   s.specimen_folder, *s.prepare_file);
        PrepareOptions po;
        po.scenario = *s.prepare_file;
        po.threads = o.threads;
        if (o.quick) po.coarsen = quick_coarsen, po.output_suffix = "-quick";
        if (const int rc = run_prepare(po); rc != 0) return rc;
        s = read_scenario(o); // the specimen's material is known now
    }
    if (o.quick)
        fmt::print("  QUICK PRESET, not for results: particles {:g} times larger (about {:g} "
                   "times fewer), loading {:g} times faster ({}), specimen {}, results in {}\n",
                   quick_coarsen, quick_coarsen * quick_coarsen * quick_coarsen, quick_speed_up,
                   s.loading(), s.specimen_folder, s.output);
    check_replaceable(out, inputs); // again: the preparation took time
    if (fs::exists(out)) fs::remove_all(out);
    fs::create_directories(out);
    const FolderLock lock(out); // until this process ends: no second run or resume writes here
    write_atomic((out / "scenario.toml").string(), lab::resolved_toml(s));
    return execute(s, o, out, false);
}

int resume_test(const RunOptions& o) {
    const fs::path out(o.scenario);
    const fs::path scenario = out / "scenario.toml";
    if (!fs::exists(scenario))
        throw SetupError(
            fmt::format("{}: not a run folder (no scenario.toml in it)", out.string()));
    const lab::RunScenario s = lab::read_run_scenario(scenario.string(), {});
    const FolderLock lock(out);
    if (const std::size_t n = remove_stale_temporaries(out); n > 0)
        fmt::print("  removed {} temporary file(s) an interrupted process left\n", n);
    fmt::print("grainlab resume {}\n", out.string());
    return execute(s, o, out, true);
}

} // namespace grainlab::app
