#pragma once
// What the parts of a World (its contact network, time stepper and bonds) work on: the settings,
// the contact models, the bodies and the walls. The World hands it to them on every call and they
// keep no reference to it, so that a World can be moved.

#include "grainlab/engine/clumps.hpp"
#include "grainlab/engine/materials.hpp"
#include "grainlab/engine/particles.hpp"
#include "grainlab/engine/walls.hpp"
#include "grainlab/engine/world_settings.hpp"

#include <vector>

namespace grainlab::engine {

struct Scene {
    const WorldSettings& settings;
    const ContactModelTable& table;
    ParticleStore& particles;
    ClumpStore& clumps;
    std::vector<Wall>& walls;
};

} // namespace grainlab::engine
