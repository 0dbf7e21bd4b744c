#pragma once
// Specimen generation (docs/specimens.md): sizes drawn from the scaled gradation to fill the solid
// volume of the target porosity, random non-overlapping insertion at a fraction of their size,
// then one of
//   expansion — radii grow back to full size (and are corrected to the target porosity) while
//               the packing is cycled, then cycled to equilibrium (seeds 002 and 004);
//   servo     — grow to full size in an enlarged vessel, then compress isotropically with
//               servo-controlled walls to a target stress, lowering the inter-particle friction
//               step by step until the target porosity is reached, restore the friction and
//               cycle to equilibrium (the usual dense/medium/loose recipe).
// Equilibrium is declared by the stated criteria (unbalanced-force ratio, wall stress error).

#include "grainlab/control/servo.hpp"
#include "grainlab/engine/world.hpp"
#include "grainlab/prep/clump_mix.hpp"
#include "grainlab/prep/container.hpp"
#include "grainlab/prep/gradation.hpp"

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace grainlab::prep {

enum class PrepMethod { expansion, servo };

struct EquilibriumCriteria {
    double unbalanced_force_ratio = 1e-3; ///< mean |resultant| / mean |contact force|
    /// servo: the looser ratio that ends each intermediate friction stage (only the porosity it
    /// reached is needed there; the final stage uses unbalanced_force_ratio)
    double stage_unbalanced_force_ratio = 1e-2;
    /// servo: |σ − σ_target| / σ_target on every wall, σ averaged over the check interval
    double stress_tolerance = 0.01;
    std::uint64_t max_steps = 500000; ///< per stage; reaching it is reported, not hidden
    int check_interval = 100;         ///< steps between checks
};

struct PrepSpec {
    PrepMethod method = PrepMethod::expansion;
    std::uint64_t seed = 1;
    double porosity = 0.0;               ///< target; servo: also sizes the particle count
    bool porosity_is_target = true;      ///< servo only: false = whatever the friction gives
    double insert_radius_fraction = 0.5; ///< insertion at this fraction of the final radii
    /// Radius growth per step while expanding, of the smallest radius, for the largest particle
    double growth_per_step = 2e-4;
    double local_damping = 0.7; ///< PFC local damping during preparation
    // servo
    double stress = 0.0;            ///< [Pa] isotropic target stress
    double friction = 0.0;          ///< inter-particle friction while compressing (start)
    double friction_factor = 0.8;   ///< friction is multiplied by this while too loose
    double friction_min = 1e-3;     ///< below this it is set to zero (the last try)
    double initial_porosity = 0.55; ///< of the enlarged vessel the particles grow in
    /// servo: contact stiffnesses while compressing, as a fraction of the test's (≤ 1). The
    /// time to rearrange is physical, the step ∝ 1/√k: softer contacts take far fewer steps.
    /// The test's stiffness is restored (and the servo unloads the specimen elastically) before
    /// the final equilibrium.
    double stiffness_factor = 1.0;
    control::ServoSettings servo{}; ///< max_speed 0: derived from the smallest radius
    EquilibriumCriteria equilibrium;
};

struct ParticleMaterial {
    std::string name = "soil";
    double density = 2650.0;
    engine::LinearParams particle_contact; ///< particle–particle (its friction is restored)
    engine::LinearParams wall_contact;     ///< particle–wall
};

struct PrepReport {
    std::string method;
    std::uint64_t seed = 0;
    std::size_t particles = 0; ///< bodies: spheres and clumps
    std::size_t clumps = 0, pebbles = 0;
    std::size_t deleted_spheres = 0; ///< ClumpMix::delete_overlapped_spheres
    double porosity = 0.0, void_ratio = 0.0, coordination = 0.0;
    double unbalanced_force_ratio = 0.0;
    double wall_stress_error = 0.0; ///< servo: largest relative error at the end
    double final_friction_prep = 0.0;
    bool equilibrium = false;
    std::uint64_t steps = 0;
    double simulated_time = 0.0;
    std::vector<std::string> warnings;
};

/// Progress messages (one line each) and a flag that stops the run between steps.
struct Progress {
    std::function<void(const std::string&)> message;
    /// A line the next one replaces on a terminal; `message` when not set.
    std::function<void(const std::string&)> update = {};
    const std::atomic<bool>* stop = nullptr;
};

/// Thrown when Progress::stop became true.
struct Interrupted : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct GeneratedSpecimen {
    engine::World world;
    Container container; ///< its current geometry (servo walls moved)
    PrepReport report;
};

/// Diameters drawn range by range until each range's share of the solid volume is filled, then
/// all scaled by one factor so the total is exact; largest first.
std::vector<double> draw_diameters(const Gradation& g, double solid_volume, math::Random& rng);

/// Sizes from `clumps.from_size` up become clumps when `clumps` is active (clump_mix.hpp).
GeneratedSpecimen generate(const Gradation& g, const Container& container,
                           const ParticleMaterial& material, const PrepSpec& spec,
                           const Progress& progress = {}, const ClumpMix& clumps = {});

const char* to_string(PrepMethod m);

} // namespace grainlab::prep
