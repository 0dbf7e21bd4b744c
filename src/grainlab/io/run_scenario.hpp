#pragma once
// The scenario file of `grainlab run` (docs/triaxial.md lists every key): which specimen, the
// material of the test, the triaxial test and its stages, the output folder. Everything is read
// and checked here, before any computation; errors name the file, the key and the range.

#include "grainlab/io/specimen_file.hpp"
#include "grainlab/lab/direct_shear.hpp"
#include "grainlab/lab/triaxial.hpp"

#include <optional>
#include <string>
#include <vector>

namespace grainlab::io {

enum class TestKind { triaxial, direct_shear };

struct RunScenario {
    std::string file;
    /// The specimen folder; with `prepare_file`, made by that scenario first when missing.
    std::string specimen_folder;
    std::optional<std::string> prepare_file;
    prep::ParticleMaterial material; ///< of the test (the specimen's, with overrides)
    /// The model between the particles: material.particle_contact, or a model built on it;
    /// a bond model's bonds are installed on every pair within `bond_gap` before consolidation.
    engine::ContactModel particle_model;
    double bond_gap = 0.0;
    bool material_changed = false;
    TestKind kind = TestKind::triaxial;
    lab::TriaxialSpec test;        ///< confining: the first of `confining`
    std::vector<double> confining; ///< [Pa], one test each (triaxial)
    /// Direct shear (docs/direct-shear.md): normal_stress the first of `normal_stresses`.
    lab::DirectShearSpec shear;
    std::vector<double> normal_stresses; ///< [Pa], one test each
    double gap = 0.0, baffle = 0.06;     ///< of the shear box [m] (its size is the specimen's)
    std::size_t test_count() const {
        return kind == TestKind::triaxial ? confining.size() : normal_stresses.size();
    }
    /// Inertial masses raised so that the time step is √(this) times the automatic one
    /// (density scaling, physics.md §1.3); 1: real masses.
    double density_scaling = 1.0;
    std::string output; ///< run folder
    /// Between snapshots while shearing (docs/output.md): axial strain (triaxial) or fraction
    /// of the maximum displacement (direct shear, from the end of consolidation); 0: none.
    double snapshot_every = 0.02;
    bool report = true;                 ///< write report.html at the end
    std::vector<std::string> overrides; ///< --set, as given
};

/// Reads and checks the scenario with its --set overrides. The defaults of [material] are the
/// material the specimen was made with (read from its folder, or from its preparation scenario
/// when the folder does not exist yet).
RunScenario read_run_scenario(const std::string& path, const std::vector<std::string>& overrides);

/// The resolved scenario with every default spelled out (written as scenario.toml of a run).
std::string resolved_toml(const RunScenario& s);

} // namespace grainlab::io
