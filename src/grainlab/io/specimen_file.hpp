#pragma once
// Saved specimens: a folder with specimen.toml (container, materials, preparation report) and
// particles.csv (id, x, y, z, radius, material; SI units). Numbers are written in their shortest
// exact form, so a specimen loads back bit for bit. The folder is written beside its final
// place and renamed into it, so a reader never sees half a specimen.

#include "grainlab/engine/world.hpp"
#include "grainlab/prep/container.hpp"
#include "grainlab/prep/generator.hpp"
#include "grainlab/prep/gradation.hpp"

#include <string>
#include <vector>

namespace grainlab::io {

struct GradingColumns {
    prep::GradingStats input, scaled, generated;
};

struct SpecimenData {
    prep::Container container;
    prep::ParticleMaterial material;
    std::vector<engine::ParticleId> id;
    std::vector<engine::Vec3> pos;
    std::vector<double> radius;
    prep::PrepReport report;
    GradingColumns grading;
};

/// Collects the particles of a generated specimen (in ID order).
SpecimenData specimen_from(const prep::GeneratedSpecimen& g, const prep::ParticleMaterial& m,
                           const GradingColumns& grading);

/// Writes the folder; refuses to replace an existing one unless `overwrite`.
void save_specimen(const SpecimenData& s, const std::string& folder, bool overwrite);
/// Reads a folder written by save_specimen; errors name the file and line.
SpecimenData load_specimen(const std::string& folder);

/// A World holding the specimen's particles, walls and contact models, ready to prepare();
/// `particle_model`, if given, acts between the particles instead of the specimen's linear one.
engine::World make_world(const SpecimenData& s, engine::WorldSettings settings,
                         const engine::ContactModel* particle_model = nullptr);

} // namespace grainlab::io
