#pragma once
// Snapshots of a World for ParaView (docs/output.md): four VTK series in one folder, each with
// its .pvd time series —
//   particles: ID, radius, velocity, displacement since the reference, rotation (when tracked),
//              angular velocity, material, coordination number, contact force magnitude; with
//              clumps, each pebble's clump and the clump's orientation;
//   contacts:  touching or bonded pairs as segments between the centres, with the normal force
//              (compression positive, tension negative), the shear force, the force vector, the
//              bond state, the unit normal, the overlap, the contact point and whether it slides;
//   walls:     every wall as a surface, with its index, normal stress and force; a membrane's
//              nodes and elements with their displacement, strain and stress; walls.csv beside
//              them names each index (its wall's name and shape);
//   cracks:    every bond failure so far, as points; from the first snapshot with one (none for
//              an unbonded run).
// The pvd "timestep" of a snapshot is the label its writer gives (the triaxial test gives the
// axial strain in percent). A series reopened on a folder that has one continues it (resume).

#include "grainlab/engine/world.hpp"
#include "grainlab/output/vtk.hpp"

#include <filesystem>
#include <unordered_map>
#include <vector>

namespace grainlab::output {

/// The snapshot's grids, built in memory (tests and the report use them without files).
VtkGrid particle_grid(const engine::World& w,
                      const std::unordered_map<engine::ParticleId, engine::Vec3>& reference);
VtkGrid contact_grid(const engine::World& w);
VtkGrid wall_grid(const engine::World& w);
VtkGrid crack_grid(const engine::World& w);
/// walls.csv: `wall,name,shape` and a row per wall, its index the walls grid's `wall` cells.
std::string wall_names_csv(const engine::World& w);
/// materials.csv: `material,name` and a row per material, its index the particles' `material`
/// (a membrane of bonded spheres is the material named "membrane").
std::string material_names_csv(const engine::World& w);

class SnapshotSeries {
  public:
    /// The series in `folder` (created if needed). An existing series there is continued: its
    /// entries are kept and the displacement reference is read back from its first snapshot.
    explicit SnapshotSeries(std::filesystem::path folder);

    /// Displacements are measured from the particles' positions now (by ID).
    void set_reference(const engine::World& w);
    bool has_reference() const { return !reference_.empty(); }

    /// Writes one snapshot of every series, labelled `label` in the .pvd files, atomically.
    void write(const engine::World& w, double label);

    std::size_t count() const { return entries_.size(); }
    /// Label of the last snapshot (−∞ when there is none).
    double last_label() const;
    const std::filesystem::path& folder() const { return dir_; }

  private:
    std::filesystem::path dir_;
    std::unordered_map<engine::ParticleId, engine::Vec3> reference_;
    std::vector<PvdEntry> entries_; ///< of the particles series; the others are named alike
};

/// The series names, in the order they are written.
inline constexpr const char* snapshot_kinds[] = {"particles", "contacts", "walls", "cracks"};

} // namespace grainlab::output
