#include "shear_run.hpp"

#include "grainlab/base/atomic_file.hpp"
#include "grainlab/base/errors.hpp"
#include "grainlab/io/shear_output.hpp"
#include "grainlab/lab/direct_shear.hpp"
#include "grainlab/output/snapshot.hpp"
#include "grainlab/report/report.hpp"
#include "interrupt.hpp"
#include "run_support.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <optional>

namespace grainlab::app {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {
using ShearDone = Completed<lab::ShearRow, lab::ShearOutcome>;

/// The box fitting the specimen (checked before any work).
lab::ShearBox box_for(const io::RunScenario& s, const io::SpecimenData& specimen,
                      const engine::World& world) {
    const prep::Container& c = specimen.container;
    if (c.shape != prep::ContainerShape::box)
        throw SetupError(fmt::format(
            "{}: the direct shear test needs a specimen made in a box (container.shape = "
            "\"box\"), and {} was made in a cylinder",
            s.file, s.specimen_folder));
    lab::ShearBox b = lab::ShearBox::around(world, c.bottom, c.height);
    b.gap = s.gap, b.baffle = s.baffle;
    const auto smallest = std::min_element(specimen.radius.begin(), specimen.radius.end());
    double d_min = 2.0 * *smallest;
    for (const auto& cl : specimen.clumps)
        for (double r : cl.radius) d_min = std::min(d_min, 2.0 * r);
    b.validate(d_min);
    return b;
}
} // namespace

int execute_shear(const io::RunScenario& s, const RunOptions& o, const fs::path& out, bool resume) {
    io::SpecimenData specimen = io::load_specimen(s.specimen_folder);
    specimen.material.particle_contact = s.material.particle_contact;
    specimen.material.wall_contact = s.material.wall_contact;
    const lab::ShearBox box = box_for(
        s, specimen, io::make_world(specimen, world_settings(specimen, 0.0), nullptr, false));
    Log log(out / "log.txt", resume);
    const std::atomic<bool>& stop = catch_interrupts();

    ShearDone done;
    std::istringstream saved;
    const fs::path ckpt = out / "checkpoint" / "state.bin";
    const std::size_t tests = s.normal_stresses.size();
    if (resume) {
        read_checkpoint(out, tests, saved, done);
        log.line(fmt::format("resuming {} from its checkpoint: {} of {} test(s) done", out.string(),
                             done.history.size(), tests));
    }

    // The test the checkpoint holds (the first one not done when it was written); later tests
    // of this process start afresh.
    const std::size_t restore_at = resume ? done.history.size() : tests;
    const bool several = tests > 1;
    std::vector<lab::ShearSummary> summaries;
    for (std::size_t i = 0; i < tests; ++i) {
        lab::DirectShearSpec spec = s.shear;
        spec.normal_stress = s.normal_stresses[i];
        if (i < done.history.size()) {
            summaries.push_back(lab::summarise(done.history[i], spec, done.outcome[i]));
            continue;
        }
        const fs::path dir = several ? out / fmt::format("{:g}kPa", spec.normal_stress / 1e3) : out;
        fs::create_directories(dir);
        engine::World world = io::make_world(
            specimen,
            world_settings(specimen, spec.local_damping, spec.max_displacement + box.baffle),
            &s.particle_model, false);
        box.add_walls(world, world.contact_models().material_index("wall"));
        world.prepare();
        const bool restoring = i == restore_at;
        set_up_test_world(world, s, specimen, !restoring, log);
        const double steps = spec.max_displacement / spec.speed / world.timestep();
        log.line(fmt::format(
            "direct shear test, σ_n = {:.4g} kPa, {}: {} particles of {} from {}{} in a {:g} × "
            "{:g} × {:g} mm box (gap {:g} mm, baffles {:g} mm); time step {:.3g} s; shearing to "
            "{:g} mm at {:g} mm/s takes about {:.3g} steps (roughly {:.0f} s on {} thread(s) at "
            "3 million particle-steps per second per thread), consolidation comes first",
            spec.normal_stress / 1e3, lab::to_string(spec.control), world.particles().size(),
            specimen.material.name, s.specimen_folder,
            s.material_changed ? " (material changed for the test)" : "", 1e3 * box.length,
            1e3 * box.width, 1e3 * box.height, 1e3 * box.gap, 1e3 * box.baffle, world.timestep(),
            1e3 * spec.max_displacement, 1e3 * spec.speed, steps,
            static_cast<double>(world.particles().size()) * steps / (3e6 * o.threads), o.threads));

        // Snapshots labelled with the shear displacement in % of the maximum: the first, at the
        // end of consolidation, is the displacements' reference.
        std::optional<output::SnapshotSeries> snapshots;
        if (s.snapshot_every > 0) snapshots.emplace(dir / "snapshots");
        auto label = [&](const lab::ShearRow& r) {
            return 100 * r.displacement / spec.max_displacement;
        };
        auto snapshot_due = [&](const lab::ShearRow& r) {
            if (!snapshots || r.stage != "shear") return false;
            if (snapshots->count() == 0) {
                world.start_rotation_tracking();
                snapshots->set_reference(world);
                return true;
            }
            return label(r) >= snapshots->last_label() + 100 * s.snapshot_every * (1 - 1e-9);
        };

        const lab::DirectShearTest* running = nullptr;
        auto last_write = Clock::now();
        const auto t0 = Clock::now();
        auto flush = [&] {
            write_atomic((dir / "history.csv").string(), io::shear_history_csv(running->history()));
            last_write = Clock::now();
        };
        lab::TestObserver<lab::ShearRow> obs;
        obs.row = [&](const lab::ShearRow& r) {
            if (snapshot_due(r)) snapshots->write(world, label(r));
            if (Clock::now() - last_write > std::chrono::seconds(10)) flush();
        };
        connect_observer(obs, log, o, stop, out, done, world, running, t0);
        lab::DirectShearTest test(world, box, spec, obs);
        running = &test;
        const bool interrupted = restore_and_run(test, world, saved, ckpt.string(), restoring, log);
        if (!interrupted && snapshots && !test.history().empty() &&
            label(test.history().back()) > snapshots->last_label() + 1e-9)
            snapshots->write(world, label(test.history().back())); // the end of shearing
        flush();
        const lab::ShearSummary sum = lab::summarise(test.history(), spec, test.outcome());
        write_atomic((dir / "summary.json").string(),
                     io::shear_summary_json(sum, test.outcome().warnings, interrupted));
        if (interrupted) {
            log.line(fmt::format("interrupted at step {}: the history so far, its summary and a "
                                 "checkpoint are in {}/; continue with: grainlab resume {}",
                                 world.step_count(), out.string(), out.string()));
            return 130;
        }
        log.line(fmt::format(
            "  result: peak τ {:.4g} kPa at {:.3g} mm (φ_peak {:.1f}°), residual τ {:.4g} kPa "
            "(φ_res {:.1f}°), max dilatancy rate {:.3f} ({:.1f}°), final δv {:+.3f} mm, "
            "contacts {} → {} (α = {:+.2f} %), measurement-sphere porosity {:.4f} after "
            "consolidation; normal stress within {:.2f} % of its target",
            sum.peak_shear_stress / 1e3, 1e3 * sum.displacement_at_peak, sum.friction_peak_deg,
            sum.residual_shear_stress / 1e3, sum.friction_residual_deg, sum.max_dilatancy_rate,
            sum.max_dilatancy_deg, 1e3 * sum.final_vertical_displacement, sum.contacts_consolidated,
            sum.contacts_final, 100 * sum.contact_change, sum.sphere_porosity_consolidated,
            100 * sum.worst_normal_error));
        for (const auto& w : test.outcome().warnings) log.line("  warning: " + w);
        summaries.push_back(sum);
        done.history.push_back(test.history());
        done.outcome.push_back(test.outcome());
    }
    if (several) {
        const lab::MohrCoulomb peak = lab::fit_shear_envelope(summaries, false);
        const lab::MohrCoulomb res = lab::fit_shear_envelope(summaries, true);
        write_atomic((out / "summary.json").string(),
                     io::shear_combined_json(summaries, peak, res));
        log.line(
            fmt::format("Mohr–Coulomb lines τ = c + σ_n tan φ: peak φ = {:.2f}°, c = {:.4g} "
                        "kPa (R² = {:.4f}); residual φ = {:.2f}°, c = {:.4g} kPa (R² = {:.4f})",
                        peak.friction_deg, peak.cohesion / 1e3, peak.r2, res.friction_deg,
                        res.cohesion / 1e3, res.r2));
    }
    fs::remove_all(out / "checkpoint"); // finished: nothing to resume
    if (s.report && !o.no_report)
        log.line(fmt::format("report: {} (open it in a browser; grainlab report {} remakes it)",
                             report::write_report(out).string(), out.string()));
    log.line(fmt::format("results in {}/ ({}history.csv, summary.json{}, scenario.toml, log.txt)",
                         out.string(), several ? "a folder per normal stress with its " : "",
                         s.snapshot_every > 0 ? ", snapshots/" : ""));
    return 0;
}

} // namespace grainlab::app
