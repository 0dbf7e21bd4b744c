#pragma once
// The scenario file of `grainlab prepare` (TOML, SI units or unit strings). Everything is read
// and checked here, before any computation: a bad value names the file, the key and the
// accepted range. docs/specimens.md lists every key with its default.

#include "grainlab/io/clump_scenario.hpp"
#include "grainlab/io/model_keys.hpp"
#include "grainlab/io/toml_reader.hpp"
#include "grainlab/prep/container.hpp"
#include "grainlab/prep/generator.hpp"
#include "grainlab/prep/gradation.hpp"
#include "grainlab/prep/packing_limits.hpp"
#include "grainlab/prep/scaling.hpp"

#include <optional>
#include <string>
#include <vector>

namespace grainlab::io {

struct PrepareScenario {
    std::string file;
    std::string output;         ///< folder the specimen is written to
    double memory_budget = 0.0; ///< [B]
    prep::Container container;
    prep::Gradation gradation; ///< as given
    prep::ScalingSpec scaling;
    double max_size_ratio = 5.0; ///< largest particle ≤ smallest dimension / this
    prep::ParticleMaterial material;
    prep::PrepSpec prep;
    ClumpScenario clumps; ///< [clumps]; inactive when absent
    bool check_reachable = true;
    std::optional<double> e_min, e_max;
    std::vector<std::string> notes; ///< adjustments made while reading, for the report
    /// Every size of the scaled gradation times this (the run's --quick preset: larger, fewer
    /// particles; 1 otherwise).
    double coarsen = 1.0;
};

PrepareScenario read_prepare_scenario(const std::string& path);

/// The keys of a linear contact (emod, kratio, friction, damp_normal, damp_shear, dashpot_mode)
/// of a [material] table,
/// each defaulting to `defaults`.
engine::LinearParams read_contact(const TomlReader& t, const engine::LinearParams& defaults);

/// What a scenario will make, worked out before any simulation.
struct PreparePlan {
    prep::ScalingResult scaling;
    prep::PorosityLimits limits;
    double expected_particles = 0.0; ///< spheres, each clump's pebbles counted (at most)
    double expected_clumps = 0.0;
    double expected_bytes = 0.0;
};

/// Memory per particle of the engine with its contact lists: 0.90 kB measured on the 80k
/// benchmark packing (docs/performance.md), with a margin for wider gradations.
inline constexpr double bytes_per_particle = 1200.0;

/// Scales the gradation and checks the targets; throws SetupError naming the key when the
/// porosity is out of reach, a particle is larger than the container, or the memory budget is
/// exceeded.
PreparePlan plan_prepare(const PrepareScenario& s);

} // namespace grainlab::io
