// grainlab-bench: whole-program timings of the engine, never a unit test.
//
//   grainlab-bench --packing FILE.xyzr[.gz] --steps N [--warmup 500] [--threads T]
//                  [--model linear|rrlinear|hertz|linearcbond|linearpbond] [--energy]
//       the dense-packing problem of the peer comparison; last line: one JSON object. --model
//       measures another contact model's cost (bond models bond every touching pair first);
//       --energy tracks the energy budget; --clumps K groups the spheres into rigid clumps of K
//       pebbles (neighbours that do not touch), to compare a clump's cost with its pebbles'.
//   grainlab-bench --size-ratio R [--particles N] [--rebuilds K] [--threads T]
//       cost of one contact-list rebuild per particle for a polydisperse packing.
//   grainlab-bench --specimen FOLDER [--rebuilds K] [--threads T]
//       the same in a saved (dense, consolidated) specimen.
//   grainlab-bench --make-packing FILE.xyzr.gz --particles N [--seed S] [--threads T]
//       makes the dense-packing problem's packing: N spheres settled under gravity in its own
//       set-up (packings.hpp, settled_packing); the same N and S give the same file anywhere.

#include "grainlab/base/barrier_waits.hpp"
#include "grainlab/io/packing.hpp"
#include "grainlab/io/specimen_file.hpp"
#include "packings.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <fmt/format.h>
#include <omp.h>
#include <sys/resource.h>

using namespace grainlab;

namespace {
long peak_rss_bytes() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss * 1024L; // Linux reports kilobytes
}
double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int run_dense(const std::string& path, std::uint64_t steps, std::uint64_t warmup, int threads,
              const std::string& model, bool energy, int clumps, int facet_grid,
              bool on_step_dashpots) {
    const io::Packing packing = io::read_packing(path);
    engine::World world;
    bench::setup_dense_packing(world, packing, model, clumps, facet_grid);
    if (on_step_dashpots) world.settings().dashpot_velocity = engine::DashpotVelocity::on_step;
    world.prepare();
    const std::size_t bonds = world.contact_models().model(0, 0).is_bond()
                                  ? world.install_bonds("grain", "grain", 0.0)
                                  : 0;
    if (energy) world.start_energy_tracking();
    fmt::print(stderr,
               "grainlab-bench: {} spheres, {} candidate pairs, {} contacts, dt {:.3g} s "
               "(critical {:.3g} s), {} threads\n",
               world.particles().size(), world.candidate_pair_count(), world.contact_count(),
               world.timestep(), world.critical_timestep(), threads);
    world.run(warmup);
    const auto rebuilds0 = world.rebuild_count();
    const auto draws0 = world.near_pair_draws();
    const auto t0 = std::chrono::steady_clock::now();
    world.run(steps);
    const double secs = seconds_since(t0);
    const double n = static_cast<double>(world.particles().size());
    const engine::KineticEnergy ke = world.kinetic_energy_parts();
    fmt::print(
        "{{\"benchmark\": \"dense-packing\", \"packing\": \"{}\", \"model\": \"{}\", "
        "\"bonds\": {}, \"energy\": {}, \"clumps\": {}, \"pebbles\": {}, \"wall_facets\": {}, "
        "\"dashpots\": \"{}\", \"particles\": {}, "
        "\"steps\": {}, \"seconds\": {:.6f}, \"particle_steps_per_s\": {:.6e}, "
        "\"contacts\": {}, \"wall_contacts\": {}, \"rebuilds\": {}, \"near_pairs\": {}, "
        "\"near_pair_draws\": {}, \"threads\": {}, \"barrier_waits\": \"{}\", "
        "\"kinetic_energy_J\": {:.6e}, \"rotational_energy_J\": {:.6e}, "
        "\"peak_rss_bytes\": {}, \"bytes_per_particle\": {:.0f}, \"state_hash\": \"{:016x}\"}}\n",
        path, model, bonds, energy, world.clumps().size(), world.clumps().member.size(),
        facet_grid > 0 ? 10 * facet_grid * facet_grid : 0,
        on_step_dashpots ? "on_step" : "half_step", world.particles().size(), steps, secs,
        n * static_cast<double>(steps) / secs, world.contact_count(), world.wall_contact_count(),
        world.rebuild_count() - rebuilds0, world.near_pair_count(),
        world.near_pair_draws() - draws0, threads, barrier_waits(), ke.translational, ke.rotational,
        peak_rss_bytes(), static_cast<double>(peak_rss_bytes()) / n, world.state_hash());
    return 0;
}

/// Times `rebuilds` full contact-list rebuilds of a prepared world and prints one JSON line
/// (radius_ratio: the largest radius over the smallest, as placed).
int time_rebuilds(engine::World& world, const std::string& what, int rebuilds, int threads) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < rebuilds; ++k) world.rebuild_contacts(false);
    const double secs = seconds_since(t0) / rebuilds;
    const auto& p = world.particles();
    const double n = static_cast<double>(p.size());
    const auto [lo, hi] = std::minmax_element(p.radius.begin(), p.radius.end());
    fmt::print("{{\"benchmark\": \"detection\", {}, \"radius_ratio\": {:.4g}, \"particles\": {}, "
               "\"levels\": {}, \"cells\": {}, \"candidate_pairs_per_particle\": {:.2f}, "
               "\"contacts_per_particle\": {:.2f}, \"seconds_per_rebuild\": {:.6f}, "
               "\"ns_per_particle\": {:.1f}, \"threads\": {}, \"peak_rss_bytes\": {}}}\n",
               what, *hi / *lo, p.size(), world.grid().level_count(), world.grid().cell_count(),
               static_cast<double>(world.candidate_pair_count()) / n,
               static_cast<double>(world.contact_count()) / n, secs, secs / n * 1e9, threads,
               peak_rss_bytes());
    return 0;
}

int make_packing(const std::string& path, std::size_t count, std::uint64_t seed) {
    const auto t0 = std::chrono::steady_clock::now();
    const io::Packing packing = bench::settled_packing(count, seed, [&](const std::string& m) {
        fmt::print(stderr, "grainlab-bench: [{:5.0f} s] {}\n", seconds_since(t0), m);
    });
    io::write_packing(
        path, packing,
        fmt::format("made by grainlab-bench --make-packing --particles {} --seed {}", count, seed));
    fmt::print("{}: {} spheres settled in {:.0f} s, box {:.4g} × {:.4g} × {:.4g} m\n", path,
               packing.spheres.size(), seconds_since(t0), packing.box->second.x,
               packing.box->second.y, packing.box->second.z);
    return 0;
}

int run_size_ratio(double ratio, std::size_t count, int rebuilds, int threads) {
    const io::Packing packing = bench::polydisperse_packing(count, ratio, 12345);
    engine::World world;
    auto& s = world.settings();
    s.skin = 0.2; // a tenth of the smallest diameter
    world.contact_models().add_material("grain", 2650.0);
    world.contact_models().assign("grain", "grain",
                                  engine::LinearParams::from_stiffness(1e5, 6e4, 0.5));
    for (const auto& sp : packing.spheres) world.add_sphere(sp.centre, sp.radius, 0);
    world.prepare();
    return time_rebuilds(world,
                         fmt::format("\"packing\": \"random addition\", \"size_ratio\": {}", ratio),
                         rebuilds, threads);
}

/// Detection in a saved specimen (dense, consolidated), with its walls and a skin of a tenth of
/// the smallest diameter, as for the random packings.
int run_specimen(const std::string& folder, int rebuilds, int threads) {
    const io::SpecimenData specimen = io::load_specimen(folder);
    engine::WorldSettings ws;
    ws.skin = 0.2 * *std::min_element(specimen.radius.begin(), specimen.radius.end());
    engine::World world = io::make_world(specimen, ws, nullptr);
    world.prepare();
    return time_rebuilds(world, fmt::format("\"specimen\": \"{}\"", folder), rebuilds, threads);
}
} // namespace

int main(int argc, char** argv) {
    CLI::App app{"grainlab-bench: timings of the grainlab engine"};
    std::string packing;
    std::uint64_t steps = 3000, warmup = 500;
    int threads = 1, rebuilds = 5;
    double ratio = 0.0;
    std::size_t particles = 50000;
    std::string model = "linear";
    bool energy = false;
    int clumps = 0, facet_grid = 0;
    bool on_step_dashpots = false;
    app.add_option("--packing", packing, "sphere packing (x y z r per line, .gz allowed)")
        ->check(CLI::ExistingFile);
    app.add_option("--steps", steps, "timed steps")->check(CLI::PositiveNumber);
    app.add_option("--warmup", warmup, "untimed steps before timing");
    app.add_option("--threads", threads, "OpenMP threads")->check(CLI::PositiveNumber);
    app.add_option("--size-ratio", ratio, "measure detection for radii from r to ratio·r")
        ->check(CLI::Range(1.0, 1000.0));
    app.add_option("--particles", particles, "spheres for --size-ratio and --make-packing")
        ->check(CLI::PositiveNumber);
    std::string make;
    app.add_option("--make-packing", make,
                   "write the benchmark's packing of --particles spheres settled under gravity "
                   "(x y z r per line; .gz compresses)");
    std::uint64_t seed = 1;
    app.add_option("--seed", seed, "random seed of --make-packing");
    app.add_option("--rebuilds", rebuilds, "timed rebuilds for --size-ratio")
        ->check(CLI::PositiveNumber);
    std::string specimen;
    app.add_option("--specimen", specimen,
                   "measure detection in a saved specimen folder (grainlab prepare)")
        ->check(CLI::ExistingDirectory);
    app.add_option("--model", model, "contact model between the spheres")
        ->check(CLI::IsMember({"linear", "rrlinear", "hertz", "linearcbond", "linearpbond"}));
    app.add_flag("--energy", energy, "track the energy budget");
    app.add_flag("--on-step-dashpots", on_step_dashpots,
                 "the dashpots of grainlab's default (second order) instead of the peers' "
                 "half-step ones");
    app.add_option("--clumps", clumps, "group the spheres into rigid clumps of this many pebbles")
        ->check(CLI::Range(2, 64));
    app.add_option("--facet-walls", facet_grid,
                   "the five walls as facet meshes of N × N squares (2 N² facets each)")
        ->check(CLI::Range(1, 1024));
    CLI11_PARSE(app, argc, argv);
    grainlab::restart_with_short_barrier_spins(argv, threads);
    omp_set_num_threads(threads);
    try {
        if (!make.empty()) return make_packing(make, particles, seed);
        if (ratio > 0.0) return run_size_ratio(ratio, particles, rebuilds, threads);
        if (!specimen.empty()) return run_specimen(specimen, rebuilds, threads);
        if (packing.empty()) {
            fmt::print(stderr, "grainlab-bench: give --packing FILE or --size-ratio R\n");
            return 2;
        }
        return run_dense(packing, steps, warmup, threads, model, energy, clumps, facet_grid,
                         on_step_dashpots);
    } catch (const std::exception& e) {
        fmt::print(stderr, "grainlab-bench: error: {}\n", e.what());
        return 1;
    }
}
