#pragma once
// The world a lab test runs in, made from a saved specimen: its settings (skin, domain, no
// contact-resolution limit on the step), then, once prepared, the bonds of a bond model and
// density scaling.

#include "grainlab/engine/world.hpp"
#include "grainlab/io/run_settings.hpp"
#include "grainlab/io/specimen_file.hpp"
#include "grainlab/lab/test_settings.hpp"

#include <functional>
#include <string>

namespace grainlab::lab {

/// Skin and domain for a specimen: half the smallest sphere radius (pebble radius in a specimen
/// of clumps only); the container with room to bulge (and, with `shear_length`, to slide along
/// x by that much). Throws SetupError for a specimen without particles.
engine::WorldSettings test_world_settings(const io::SpecimenData& s, double local_damping,
                                          double shear_length = 0.0);

/// After world.prepare(): bonds the specimen as it stands when the run's model is a bond model
/// and `install_bonds` (not when a checkpoint will restore them), and applies the test's
/// density scaling. Says what it did through `say`.
void set_up_test_world(engine::World& world, const io::RunSettings& run, const TestSettings& test,
                       const io::SpecimenData& specimen, bool install_bonds,
                       const std::function<void(const std::string&)>& say);

} // namespace grainlab::lab
