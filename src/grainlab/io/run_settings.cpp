#include "grainlab/io/run_settings.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/io/text_format.hpp"
#include "grainlab/io/toml_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>

namespace grainlab::io {

namespace fs = std::filesystem;

RunSettings read_run_settings(const TomlReader& root, const std::string& path,
                              const std::vector<std::string>& overrides) {
    RunSettings s;
    s.file = path;
    s.overrides = overrides;

    // The specimen: a saved folder, or a preparation scenario that makes it.
    const TomlReader sp = root.table("specimen");
    std::string folder, prepare;
    KeyReader::read(sp, [&](KeyReader& k) { specimen_keys(k, folder, prepare); });
    if (!prepare.empty()) {
        const fs::path prep = fs::path(path).parent_path() / prepare;
        if (!fs::exists(prep))
            sp.fail("prepare", fmt::format("no such file: {} (paths are relative to {})",
                                           prep.string(), path));
        s.prepare_file = prep.lexically_normal().string();
        const PrepareScenario ps = read_prepare_scenario(*s.prepare_file);
        s.specimen_folder = ps.output;
        s.material = ps.material;
    } else {
        s.specimen_folder = folder;
        if (!fs::exists(fs::path(s.specimen_folder) / "specimen.toml"))
            sp.fail("folder", fmt::format("no specimen in {} (make one with grainlab prepare, or "
                                          "give specimen.prepare instead)",
                                          s.specimen_folder));
    }
    if (fs::exists(fs::path(s.specimen_folder) / "specimen.toml"))
        s.material = load_specimen(s.specimen_folder).material;

    // The test's material: the specimen's unless overridden.
    const TomlReader mt = root.table("material");
    KeyReader linear = KeyReader::names_of(mt); // the linear part's keys (model_keys.hpp)
    linear_contact_keys(linear, s.material.particle_contact);
    std::vector<std::string> material_keys = linear.names(), model_keys = model_key_names();
    material_keys.push_back("wall");
    material_keys.insert(material_keys.end(), model_keys.begin(), model_keys.end());
    mt.only(material_keys);
    const TomlReader wt = mt.table("wall");
    wt.only(linear.names());
    const prep::ParticleMaterial before = s.material;
    s.material.particle_contact = read_contact(mt, before.particle_contact);
    s.material.wall_contact = read_contact(wt, before.wall_contact);
    s.particle_model = read_model(mt, s.material.particle_contact);
    if (s.particle_model.is_bond()) s.bond_gap = read_bond_gap(mt);
    auto contact_given = [&](const TomlReader& t) {
        return std::any_of(linear.names().begin(), linear.names().end(),
                           [&](const std::string& k) { return t.has(k); });
    };
    s.material_changed = contact_given(mt) || mt.has("model") || contact_given(wt);

    return s;
}

std::string default_output(const std::string& path) {
    return (fs::path("runs") / fs::path(path).stem()).string();
}

std::string run_settings_toml(const RunSettings& s) {
    std::string overrides;
    for (const auto& o : s.overrides) overrides += fmt::format("\n#   --set {}", escaped(o));
    return fmt::format(
        "# The resolved scenario of this run: {}{}{}\n\n[specimen]\nfolder = {}\n\n"
        "[material]  # {}\n{}{}\n[material.wall]\n{}",
        s.file, s.overrides.empty() ? "" : "\n# with", overrides, quoted(s.specimen_folder),
        s.material.name, contact_toml(s.material.particle_contact),
        model_toml(s.particle_model, s.bond_gap), contact_toml(s.material.wall_contact));
}

} // namespace grainlab::io
