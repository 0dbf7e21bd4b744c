#include "prepare.hpp"

#include "grainlab/base/atomic_file.hpp"
#include "grainlab/base/errors.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/io/specimen_file.hpp"
#include "grainlab/measure/porosity.hpp"
#include "interrupt.hpp"
#include "run_folder.hpp"
#include "terminal.hpp"

#include <atomic>
#include <chrono>
#include <fmt/format.h>

namespace grainlab::app {

using namespace grainlab::prep;

namespace {

void print_stats_table(const GradingStats& in, const GradingStats& sc, const GradingStats* gen) {
    fmt::print("  {:<10}{:>12}{:>12}{:>12}\n", "", "input", "scaled", gen ? "generated" : "");
    auto row = [&](const char* name, double a, double b, double c, double unit) {
        fmt::print("  {:<10}{:>12.4g}{:>12.4g}", name, a * unit, b * unit);
        if (gen) fmt::print("{:>12.4g}", c * unit);
        fmt::print("\n");
    };
    const GradingStats z{};
    const GradingStats& g = gen ? *gen : z;
    row("D10 [mm]", in.d10, sc.d10, g.d10, 1e3);
    row("D30 [mm]", in.d30, sc.d30, g.d30, 1e3);
    row("D50 [mm]", in.d50, sc.d50, g.d50, 1e3);
    row("D60 [mm]", in.d60, sc.d60, g.d60, 1e3);
    row("Cu", in.cu(), sc.cu(), gen ? g.cu() : 0, 1);
    row("Cc", in.cc(), sc.cc(), gen ? g.cc() : 0, 1);
}
} // namespace

int run_prepare(const PrepareOptions& o) {
    io::PrepareScenario s = io::read_prepare_scenario(o.scenario, o.set);
    s.coarsen = o.coarsen;
    s.output += o.output_suffix;
    const Container& c = s.container;
    fmt::print("grainlab prepare {}\n", o.scenario);
    for (const std::string& set : o.set) fmt::print("  --set {}\n", set);
    fmt::print("  container: {} {}, volume {:.4g} m³\n", to_string(c.shape),
               c.shape == ContainerShape::cylinder
                   ? fmt::format("φ{:.4g} × {:.4g} mm", c.diameter * 1e3, c.height * 1e3)
                   : fmt::format("{:.4g} × {:.4g} × {:.4g} mm", c.size.x * 1e3, c.size.y * 1e3,
                                 c.size.z * 1e3),
               c.volume());

    for (const auto& n : s.notes) fmt::print("  note: {}\n", n);

    // 1. Scaling, honest targets and the size of the job, before any work.
    const io::PreparePlan plan = io::plan_prepare(s);
    const ScalingResult& sc = plan.scaling;
    for (const auto& n : sc.notes) fmt::print("  {}\n", n);
    for (const auto& w : sc.warnings) fmt::print("  warning: {}\n", w);
    const Gradation& g = sc.gradation;
    fmt::print("  scaled gradation: {:.4g}–{:.4g} mm in {} range(s), within each: {}\n",
               g.d_min() * 1e3, g.d_max() * 1e3, g.ranges().size(), to_string(g.within()));
    print_stats_table(s.gradation.stats(), g.stats(), nullptr);
    const PorosityLimits& lim = plan.limits;
    const double n_t = s.prep.porosity;
    fmt::print("  porosity: target {:.3f}; random packings of this scaled gradation reach about "
               "{:.3f} (densest) to {:.3f} (loosest stable); polydispersity {:.3f}, skewness "
               "{:.3f}\n",
               n_t, lim.densest, lim.loosest, lim.polydispersity, lim.skewness);
    if (n_t > lim.loosest)
        fmt::print("  warning: porosity {:.3f} is above the loosest stable packing ({:.3f}): the "
                   "particles will not all touch\n",
                   n_t, lim.loosest);
    fmt::print("  expected: {:.0f} particles{}, about {:.0f} MiB\n", plan.expected_particles,
               plan.expected_clumps > 0.0
                   ? fmt::format(" (at most, with {:.0f} clumps' pebbles)", plan.expected_clumps)
                   : std::string(),
               plan.expected_bytes / 1048576.0);
    // The output is checked before anything is generated: a row of particles.csv takes about
    // 110 bytes (twice that for the margin).
    std::vector<std::filesystem::path> inputs{o.scenario};
    for (const io::TemplateSpec& t : s.clumps.templates) inputs.emplace_back(t.stl);
    check_specimen_output(s.output, o.overwrite, 220.0 * plan.expected_particles + 1048576.0,
                          inputs);
    remove_stale_temporaries(std::filesystem::path(s.output).parent_path());
    auto say = [](const std::string& m) { fmt::print("  {}\n", m), std::fflush(stdout); };
    if (o.dry_run) {
        io::check_clump_shapes(s.clumps, say); // read and checked, not filled
        return 0;
    }

    // 4. Generation, with the output held against another prepare of it.
    const auto held = hold_specimen_output(s.output);
    const std::atomic<bool>& stop_requested = catch_interrupts();
    fmt::print("  generating by {} with seed {} on {} thread(s)\n", to_string(s.prep.method),
               s.prep.seed, o.threads);
    std::fflush(stdout);
    const auto t0 = std::chrono::steady_clock::now();
    Progress progress{[](const std::string& m) { Terminal::out().line("    " + m); },
                      [](const std::string& m) { Terminal::out().progress("    " + m); },
                      &stop_requested};
    const ClumpMix mix = io::build_clump_mix(s.clumps, say);
    GeneratedSpecimen out;
    try {
        out = generate(g, c, s.material, s.prep, progress, mix);
    } catch (const Interrupted&) {
        Terminal::out().end_progress();
        fmt::print(stderr, "grainlab: interrupted; no specimen was written ({} is unchanged)\n",
                   s.output);
        std::filesystem::remove_all(temporary_name(s.output, "writing"));
        return 130;
    }
    Terminal::out().end_progress();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    // Sizes of bodies: a clump's is the diameter of the sphere of its volume.
    const std::vector<double> sizes = measure::body_diameters(out.world);
    io::GradingColumns cols;
    cols.input = s.gradation.stats(), cols.scaled = g.stats(),
    cols.generated = stats_of_sizes(sizes);
    cols.input_curve = io::curve_of(s.gradation);
    cols.scaled_curve = io::curve_of(g);
    cols.generated_curve = io::curve_of_sizes(sizes);
    const GradingStats& gen = cols.generated;
    const auto& r = out.report;
    fmt::print("\nspecimen\n");
    fmt::print("  particles            {}\n", r.particles);
    if (r.clumps)
        fmt::print("  clumps               {} ({} pebbles){}\n", r.clumps, r.pebbles,
                   r.deleted_spheres
                       ? fmt::format("; {} spheres deleted where they overlapped a clump",
                                     r.deleted_spheres)
                       : std::string());
    fmt::print("  porosity             {:.4f} (target {:.4f}), void ratio {:.4f}\n", r.porosity,
               n_t, r.void_ratio);
    if (s.e_min)
        fmt::print("  relative density     {:.3f} (emin {}, emax {})\n",
                   (*s.e_max - r.void_ratio) / (*s.e_max - *s.e_min), *s.e_min, *s.e_max);
    fmt::print("  coordination number  {:.3f}\n", r.coordination);
    fmt::print("  equilibrium          {} (unbalanced-force ratio {:.2e}{})\n",
               r.equilibrium ? "reached" : "NOT reached", r.unbalanced_force_ratio,
               s.prep.method == PrepMethod::servo
                   ? fmt::format(", wall stress error {:.2f} %", 100 * r.wall_stress_error)
                   : std::string());
    fmt::print("  final container      {}\n",
               out.container.shape == ContainerShape::cylinder
                   ? fmt::format("φ{:.4g} × {:.4g} mm", out.container.diameter * 1e3,
                                 out.container.height * 1e3)
                   : fmt::format("{:.4g} × {:.4g} × {:.4g} mm", out.container.size.x * 1e3,
                                 out.container.size.y * 1e3, out.container.height * 1e3));
    fmt::print("  steps                {} ({:.4g} s simulated) in {:.1f} s\n", r.steps,
               r.simulated_time, seconds);
    print_stats_table(cols.input, cols.scaled, &gen);
    for (const auto& w : r.warnings) fmt::print("  warning: {}\n", w);

    io::save_specimen(io::specimen_from(out, s.material, cols), s.output, o.overwrite);
    fmt::print("  written to {}/\n", s.output);
    return 0;
}

} // namespace grainlab::app
