#include "run.hpp"

#include "grainlab/engine/errors.hpp"
#include "grainlab/io/run_output.hpp"
#include "grainlab/io/run_scenario.hpp"
#include "grainlab/io/specimen_file.hpp"
#include "grainlab/lab/summary.hpp"
#include "grainlab/lab/triaxial.hpp"
#include "interrupt.hpp"
#include "prepare.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fmt/format.h>

namespace grainlab::app {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

/// Skin and domain for a specimen: half the smallest radius; the container with room to bulge.
engine::WorldSettings world_settings(const io::SpecimenData& s, double local_damping) {
    const auto [lo, hi] = std::minmax_element(s.radius.begin(), s.radius.end());
    engine::WorldSettings ws;
    ws.local_damping = local_damping;
    ws.skin = 0.5 * *lo;
    const prep::Container& c = s.container;
    const double half = 0.5 * std::max(c.diameter, std::max(c.size.x, c.size.y));
    const double reach = c.smallest_dimension() + 2.0 * *hi;
    ws.domain = engine::Box{{-half - reach, -half - reach, c.bottom - reach},
                            {half + reach, half + reach, c.bottom + c.height + reach}};
    return ws;
}

/// The log: every line to the terminal and to log.txt.
class Log {
  public:
    explicit Log(const fs::path& file) : f_(std::fopen(file.c_str(), "w")) {}
    ~Log() {
        if (f_) std::fclose(f_);
    }
    Log(const Log&) = delete;
    Log& operator=(const Log&) = delete;
    void line(const std::string& s) {
        fmt::print("{}\n", s);
        std::fflush(stdout);
        if (f_) fmt::print(f_, "{}\n", s), std::fflush(f_);
    }

  private:
    std::FILE* f_;
};
} // namespace

int run_test(const RunOptions& o) {
    io::RunScenario s = io::read_run_scenario(o.scenario, o.set);
    if (!o.out.empty()) s.output = o.out;
    const fs::path out(s.output);
    if (fs::exists(out) && !o.overwrite)
        throw engine::SetupError(fmt::format(
            "{}: the run folder {} exists; give --overwrite to replace it (or --out DIR)",
            o.scenario, s.output));

    fmt::print("grainlab run {}\n", o.scenario);
    if (!fs::exists(fs::path(s.specimen_folder) / "specimen.toml")) {
        fmt::print("  the specimen {} does not exist yet: preparing it from {}\n",
                   s.specimen_folder, *s.prepare_file);
        PrepareOptions po;
        po.scenario = *s.prepare_file;
        po.threads = o.threads;
        if (const int rc = run_prepare(po); rc != 0) return rc;
        s = io::read_run_scenario(o.scenario, o.set); // the specimen's material is known now
        if (!o.out.empty()) s.output = o.out;
    }
    io::SpecimenData specimen = io::load_specimen(s.specimen_folder);
    specimen.material.particle_contact = s.material.particle_contact;
    specimen.material.wall_contact = s.material.wall_contact;

    if (fs::exists(out)) fs::remove_all(out);
    fs::create_directories(out);
    io::write_atomic((out / "scenario.toml").string(), io::resolved_toml(s));
    Log log(out / "log.txt");
    const std::atomic<bool>& stop_requested = catch_interrupts();

    const bool several = s.confining.size() > 1;
    std::vector<lab::TriaxialSummary> summaries;
    for (double confining : s.confining) {
        lab::TriaxialSpec spec = s.test;
        spec.confining = confining;
        const fs::path dir = several ? out / fmt::format("{:g}kPa", confining / 1e3) : out;
        fs::create_directories(dir);

        engine::World world =
            io::make_world(specimen, world_settings(specimen, spec.local_damping));
        world.prepare();
        const double shear_steps = spec.final_strain / spec.strain_rate / world.timestep();
        const double particle_steps = static_cast<double>(world.particles().size()) * shear_steps;
        log.line(fmt::format(
            "triaxial test, {}, σ3 = {:.4g} kPa: {} particles of {} from {}{}; time step "
            "{:.3g} s; shearing to {:.3g} % at {:.3g} %/s takes about {:.3g} steps (roughly {:.0f} "
            "s on {} thread(s) at 3 million particle-steps per second per thread), consolidation "
            "comes first",
            lab::to_string(spec.drainage), confining / 1e3, world.particles().size(),
            specimen.material.name, s.specimen_folder,
            s.material_changed ? " (material changed for the test)" : "", world.timestep(),
            100 * spec.final_strain, 100 * spec.strain_rate, shear_steps,
            particle_steps / (3e6 * o.threads), o.threads));

        std::vector<lab::HistoryRow> rows;
        auto last_write = Clock::now();
        const auto t0 = Clock::now();
        auto flush = [&] {
            io::write_atomic((dir / "history.csv").string(), io::history_csv(rows));
            last_write = Clock::now();
        };
        lab::TriaxialObserver obs{[&](const std::string& m) {
                                      const double el =
                                          std::chrono::duration<double>(Clock::now() - t0).count();
                                      log.line(fmt::format("  [{:6.0f} s] {}", el, m));
                                  },
                                  [&](const lab::HistoryRow& r) {
                                      rows.push_back(r);
                                      if (Clock::now() - last_write > std::chrono::seconds(10))
                                          flush();
                                  },
                                  &stop_requested};
        lab::TriaxialTest test(world, specimen.container, spec, obs);
        bool interrupted = false;
        try {
            test.run();
        } catch (const lab::TestInterrupted&) {
            interrupted = true;
        }
        flush();
        const lab::TriaxialSummary sum = lab::summarise(rows, spec, test.outcome());
        io::write_atomic((dir / "summary.json").string(),
                         io::summary_json(sum, test.outcome().warnings, interrupted));
        if (interrupted) {
            log.line(fmt::format("interrupted: the history so far and its summary are in {}/ "
                                 "(resuming is not available yet: run again to repeat the test)",
                                 dir.string()));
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
    }
    if (several) {
        const lab::MohrCoulomb mc = lab::fit_mohr_coulomb(summaries);
        io::write_atomic((out / "summary.json").string(), io::combined_json(summaries, mc));
        log.line(fmt::format("Mohr–Coulomb envelope of the peaks: φ′ = {:.2f}°, c′ = {:.4g} kPa "
                             "(R² = {:.4f})",
                             mc.friction_deg, mc.cohesion / 1e3, mc.r2));
    }
    log.line(fmt::format("results in {}/ (history.csv, summary.json, scenario.toml, log.txt)",
                         s.output));
    return 0;
}

} // namespace grainlab::app
