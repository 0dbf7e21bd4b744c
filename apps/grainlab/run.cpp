#include "run.hpp"

#include "grainlab/base/atomic_file.hpp"
#include "grainlab/base/binary_io.hpp"
#include "grainlab/base/errors.hpp"
#include "grainlab/io/run_output.hpp"
#include "grainlab/io/run_scenario.hpp"
#include "grainlab/io/specimen_file.hpp"
#include "grainlab/lab/summary.hpp"
#include "grainlab/lab/triaxial.hpp"
#include "grainlab/output/snapshot.hpp"
#include "grainlab/report/report.hpp"
#include "interrupt.hpp"
#include "prepare.hpp"
#include "run_support.hpp"
#include "shear_run.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>

namespace grainlab::app {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

using TriaxialDone = Completed<lab::HistoryRow, lab::TriaxialOutcome>;

/// Runs every confining pressure of the scenario into the run folder `out`, from the start or
/// from the checkpoint found there.
int execute(const io::RunScenario& s, const RunOptions& o, const fs::path& out, bool resume) {
    if (s.kind == io::TestKind::direct_shear) return execute_shear(s, o, out, resume);
    io::SpecimenData specimen = io::load_specimen(s.specimen_folder);
    specimen.material.particle_contact = s.material.particle_contact;
    specimen.material.wall_contact = s.material.wall_contact;
    Log log(out / "log.txt", resume);
    const std::atomic<bool>& stop = catch_interrupts();

    TriaxialDone done;
    std::istringstream saved;
    const fs::path ckpt = out / "checkpoint" / "state.bin";
    if (resume) {
        read_checkpoint(out, s.confining.size(), saved, done);
        log.line(fmt::format("resuming {} from its checkpoint: {} of {} test(s) done", out.string(),
                             done.history.size(), s.confining.size()));
    }

    // The test the checkpoint holds (the first one not done when it was written); later tests
    // of this process start afresh.
    const std::size_t restore_at = resume ? done.history.size() : s.confining.size();
    const bool several = s.confining.size() > 1;
    std::vector<lab::TriaxialSummary> summaries;
    for (std::size_t i = 0; i < s.confining.size(); ++i) {
        lab::TriaxialSpec spec = s.test;
        spec.confining = s.confining[i];
        if (i < done.history.size()) {
            summaries.push_back(lab::summarise(done.history[i], spec, done.outcome[i]));
            continue;
        }
        const fs::path dir = several ? out / fmt::format("{:g}kPa", spec.confining / 1e3) : out;
        fs::create_directories(dir);

        engine::World world = io::make_world(specimen, world_settings(specimen, spec.local_damping),
                                             &s.particle_model);
        world.prepare();
        const bool restoring = i == restore_at;
        set_up_test_world(world, s, specimen, !restoring, log);
        const double shear_steps = spec.final_strain / spec.strain_rate / world.timestep();
        const double particle_steps = static_cast<double>(world.particles().size()) * shear_steps;
        log.line(fmt::format(
            "triaxial test, {}, σ3 = {:.4g} kPa: {} particles of {} from {}{}; time step "
            "{:.3g} s; shearing to {:.3g} % at {:.3g} %/s takes about {:.3g} steps (roughly {:.0f} "
            "s on {} thread(s) at 3 million particle-steps per second per thread), consolidation "
            "comes first",
            lab::to_string(spec.drainage), spec.confining / 1e3, world.particles().size(),
            specimen.material.name, s.specimen_folder,
            s.material_changed ? " (material changed for the test)" : "", world.timestep(),
            100 * spec.final_strain, 100 * spec.strain_rate, shear_steps,
            particle_steps / (3e6 * o.threads), o.threads));

        std::optional<output::SnapshotSeries> snapshots;
        if (s.snapshot_every > 0) snapshots.emplace(dir / "snapshots");
        // Snapshots while shearing, labelled with the axial strain in %: the first, at the start,
        // is the reference of the displacements (and starts the rotations).
        auto snapshot_due = [&](const lab::HistoryRow& r) {
            if (!snapshots || r.stage != "shear") return false;
            if (snapshots->count() == 0) {
                world.start_rotation_tracking();
                snapshots->set_reference(world);
                return true;
            }
            return 100 * r.axial_strain >=
                   snapshots->last_label() + 100 * s.snapshot_every * (1 - 1e-9);
        };
        double snapshot_seconds = 0.0;
        auto snapshot = [&](double strain) {
            const auto t = Clock::now();
            snapshots->write(world, 100 * strain);
            snapshot_seconds += std::chrono::duration<double>(Clock::now() - t).count();
        };

        const lab::TriaxialTest* running = nullptr;
        auto last_write = Clock::now();
        const auto t0 = Clock::now();
        auto flush = [&] {
            write_atomic((dir / "history.csv").string(), io::history_csv(running->history()));
            if (s.particle_model.is_bond())
                write_atomic((dir / "cracks.csv").string(),
                             io::cracks_csv(world.cracks(), running->history(), world.walls()));
            last_write = Clock::now();
        };
        lab::TriaxialObserver obs;
        obs.row = [&](const lab::HistoryRow& r) {
            if (snapshot_due(r)) snapshot(r.axial_strain);
            if (Clock::now() - last_write > std::chrono::seconds(10)) flush();
        };
        connect_observer(obs, log, o, stop, out, done, world, running, t0);
        lab::TriaxialTest test(world, specimen.container, spec, obs);
        running = &test;
        const bool interrupted = restore_and_run(test, world, saved, ckpt.string(), restoring, log);
        if (!interrupted && snapshots && !test.history().empty() &&
            100 * test.history().back().axial_strain > snapshots->last_label() + 1e-9)
            snapshot(test.history().back().axial_strain); // the end of shearing
        flush();
        if (snapshots && snapshot_seconds > 0)
            log.line(fmt::format(
                "  {} snapshots in {}/ (open the .pvd files in ParaView); writing them took "
                "{:.1f} s, {:.1f} % of the test's {:.0f} s",
                snapshots->count(), snapshots->folder().string(), snapshot_seconds,
                100 * snapshot_seconds / std::chrono::duration<double>(Clock::now() - t0).count(),
                std::chrono::duration<double>(Clock::now() - t0).count()));
        const lab::TriaxialSummary sum = lab::summarise(test.history(), spec, test.outcome());
        write_atomic((dir / "summary.json").string(),
                     io::summary_json(sum, test.outcome().warnings, interrupted));
        if (interrupted) {
            log.line(fmt::format("interrupted at step {}: the history so far, its summary and a "
                                 "checkpoint are in {}/; continue with: grainlab resume {}",
                                 world.step_count(), out.string(), out.string()));
            return 130;
        }
        log.line(fmt::format(
            "  result: porosity after consolidation {:.4f}; peak q {:.4g} kPa at {:.3g} % axial "
            "strain (φ_peak {:.1f}°), residual q {:.4g} kPa (φ_res {:.1f}°), E50 {:.4g} MPa, "
            "max dilatancy angle {:.1f}°{}; confining stress within {:.2f} % of its target",
            sum.porosity_consolidated, sum.peak_q / 1e3, 100 * sum.strain_at_peak,
            sum.friction_peak_deg, sum.residual_q / 1e3, sum.friction_residual_deg, sum.e50 / 1e6,
            sum.max_dilatancy_deg,
            spec.drainage == lab::Drainage::undrained
                ? fmt::format(", final Δu {:.4g} kPa", sum.final_excess_pore_pressure / 1e3)
                : std::string(),
            100 * sum.worst_confining_error));
        for (const auto& w : test.outcome().warnings) log.line("  warning: " + w);
        summaries.push_back(sum);
        done.history.push_back(test.history());
        done.outcome.push_back(test.outcome());
    }
    if (several) {
        const lab::MohrCoulomb mc = lab::fit_mohr_coulomb(summaries);
        write_atomic((out / "summary.json").string(), io::combined_json(summaries, mc));
        log.line(fmt::format("Mohr–Coulomb envelope of the peaks: φ′ = {:.2f}°, c′ = {:.4g} kPa "
                             "(R² = {:.4f})",
                             mc.friction_deg, mc.cohesion / 1e3, mc.r2));
    }
    fs::remove_all(out / "checkpoint"); // finished: nothing to resume
    if (s.report && !o.no_report)
        log.line(fmt::format("report: {} (open it in a browser; grainlab report {} remakes it)",
                             report::write_report(out).string(), out.string()));
    log.line(several ? fmt::format("results in {}/ (summary.json with the Mohr–Coulomb envelope, "
                                   "scenario.toml, log.txt, and a folder per pressure with its "
                                   "history.csv, summary.json{})",
                                   out.string(), s.snapshot_every > 0 ? ", snapshots/" : "")
                     : fmt::format("results in {}/ (history.csv, summary.json, scenario.toml, "
                                   "log.txt{})",
                                   out.string(), s.snapshot_every > 0 ? ", snapshots/" : ""));
    return 0;
}

/// The --quick preset: sizes × quick_coarsen (about 8 times fewer particles), loading
/// quick_speed-up times faster, a specimen and a run folder of their own.
constexpr double quick_coarsen = 2.0, quick_speed_up = 4.0;

io::RunScenario read_scenario(const RunOptions& o) {
    io::RunScenario s = io::read_run_scenario(o.scenario, o.set);
    if (o.quick) {
        if (!s.prepare_file)
            throw SetupError(fmt::format(
                "{}: --quick makes its own, coarser specimen and needs specimen.prepare (a "
                "preparation scenario), not specimen.folder",
                o.scenario));
        s.specimen_folder += "-quick";
        s.test.strain_rate *= quick_speed_up;
        s.shear.speed *= quick_speed_up;
        s.output += "-quick";
    }
    if (!o.out.empty()) s.output = o.out;
    return s;
}
} // namespace

int run_test(const RunOptions& o) {
    io::RunScenario s = read_scenario(o);
    const fs::path out(s.output);
    if (fs::exists(out) && !o.overwrite)
        throw SetupError(fmt::format(
            "{}: the run folder {} exists; give --overwrite to replace it, --out DIR, or "
            "continue an interrupted run with grainlab resume {}",
            o.scenario, s.output, s.output));

    fmt::print("grainlab run {}\n", o.scenario);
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
                   "times fewer), loading {:g} times faster ({:.3g} %/s), specimen {}, results "
                   "in {}\n",
                   quick_coarsen, quick_coarsen * quick_coarsen * quick_coarsen, quick_speed_up,
                   100 * s.test.strain_rate, s.specimen_folder, s.output);
    if (fs::exists(out)) fs::remove_all(out);
    fs::create_directories(out);
    write_atomic((out / "scenario.toml").string(), io::resolved_toml(s));
    return execute(s, o, out, false);
}

int resume_test(const RunOptions& o) {
    const fs::path out(o.scenario);
    const fs::path scenario = out / "scenario.toml";
    if (!fs::exists(scenario))
        throw SetupError(
            fmt::format("{}: not a run folder (no scenario.toml in it)", out.string()));
    io::RunScenario s = io::read_run_scenario(scenario.string(), {});
    fmt::print("grainlab resume {}\n", out.string());
    return execute(s, o, out, true);
}

} // namespace grainlab::app
