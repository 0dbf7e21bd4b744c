#pragma once
// Saved specimens: a folder with specimen.toml (container, materials, preparation report) and
// particles.csv (id, x, y, z, radius, material; SI units) of the free spheres; with clumps also
// clumps.csv (clump, centroid, orientation quaternion, union volume, principal moments per unit
// density) and pebbles.csv (clump, id, body-frame centre, radius). specimen.toml also keeps the
// grading curves (input, scaled, generated) and their statistics. Numbers are written in their
// shortest exact form, so a specimen loads back bit for bit. The folder is written beside its final
// place and renamed into it, so a reader never sees half a specimen.

#include "grainlab/engine/world.hpp"
#include "grainlab/prep/container.hpp"
#include "grainlab/prep/generator.hpp"
#include "grainlab/prep/gradation.hpp"

#include <array>
#include <string>
#include <vector>

namespace grainlab::io {

/// A cumulative grading curve: [size m, mass fraction passing 0–1] points, fine to coarse.
using GradingCurve = std::vector<std::array<double, 2>>;

struct GradingColumns {
    prep::GradingStats input, scaled, generated;
    /// The curves themselves (empty in a specimen saved before they were kept).
    GradingCurve input_curve, scaled_curve, generated_curve;
};

/// The curve of a gradation: its passing at each range's edges and at six sizes inside each
/// (evenly on a logarithmic scale).
GradingCurve curve_of(const prep::Gradation& g);
/// The curve of bodies of these diameters (a clump's: its equivalent sphere's), each weighing
/// its volume, at most `points` points: the mass passing each chosen size.
GradingCurve curve_of_sizes(std::vector<double> diameters, std::size_t points = 200);
/// A run's grading.csv: "curve,size [m],passing [-]" with rows of the input, scaled and
/// generated curves; empty when the specimen kept none.
std::string grading_csv(const GradingColumns& g);

struct SpecimenClump {
    engine::Vec3 pos;
    engine::Quat orientation;
    double volume = 0.0;
    engine::Vec3 inertia_per_density;
    std::vector<engine::ParticleId> ids; ///< of the pebbles
    std::vector<engine::Vec3> offset;    ///< pebble centres in the body frame
    std::vector<double> radius;
};

struct SpecimenData {
    prep::Container container;
    prep::ParticleMaterial material;
    std::vector<engine::ParticleId> id;
    std::vector<engine::Vec3> pos;
    std::vector<double> radius;
    std::vector<SpecimenClump> clumps;
    prep::PrepReport report;
    GradingColumns grading;
    std::string folder; ///< where it was loaded from ("" if generated): errors name its files
};

/// Collects the particles of a generated specimen (in ID order).
SpecimenData specimen_from(const prep::GeneratedSpecimen& g, const prep::ParticleMaterial& m,
                           const GradingColumns& grading);

/// Writes the folder; refuses to replace an existing one unless `overwrite`.
void save_specimen(const SpecimenData& s, const std::string& folder, bool overwrite);
/// Reads a folder written by save_specimen; errors name the file and line.
SpecimenData load_specimen(const std::string& folder);

/// A World holding the specimen's particles, its container's walls (unless not
/// `container_walls`: a test that brings its own) and contact models, ready to prepare();
/// `particle_model`, if given, acts between the particles instead of the specimen's linear one.
/// The walls' material is "wall".
engine::World make_world(const SpecimenData& s, engine::WorldSettings settings,
                         const engine::ContactModel* particle_model = nullptr,
                         bool container_walls = true);

} // namespace grainlab::io
