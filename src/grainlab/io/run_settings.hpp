#pragma once
// What every scenario file of `grainlab run` has, whatever its test (docs/scenario-keys.md):
// which specimen, the material of the test, and where the results go. The test's own keys
// ([test], output.snapshot_every) are its own (lab/registry.hpp reads the whole file). Errors
// name the file, the key and the range.

#include "grainlab/io/keys.hpp"
#include "grainlab/io/specimen_file.hpp"
#include "grainlab/io/toml_reader.hpp"

#include <optional>
#include <string>
#include <vector>

namespace grainlab::io {

struct RunSettings {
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
    std::string output;                 ///< run folder
    bool report = true;                 ///< write report.html at the end
    std::vector<std::string> overrides; ///< --set, as given
};

/// The keys of a run's [specimen] (keys.hpp): the saved specimen's folder, or the preparation
/// scenario that makes it.
template <class K>
void specimen_keys(K& k, std::string& folder, std::string& prepare) {
    k.one_of("folder", "prepare",
             "give exactly one of specimen.folder (a saved specimen) and specimen.prepare (a "
             "preparation scenario)");
    k.text("folder", folder, "a saved specimen's folder (grainlab prepare writes one)");
    k.text("prepare", prepare,
           "a preparation scenario, relative to this file; its specimen is made first when "
           "missing");
}

/// Reads and checks [specimen] and [material] of the scenario `path` (its root table `root`).
/// The defaults of [material] are the material the specimen was made with (read from its
/// folder, or from its preparation scenario when the folder does not exist yet).
RunSettings read_run_settings(const TomlReader& root, const std::string& path,
                              const std::vector<std::string>& overrides);

/// The resolved scenario's head: its origin as a comment, [specimen] and [material] with every
/// default spelled out.
std::string run_settings_toml(const RunSettings& s);

/// The default run folder of a scenario file: runs/<its name without extension>.
std::string default_output(const std::string& path);

} // namespace grainlab::io
