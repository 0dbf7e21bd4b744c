#include "grainlab/io/run_scenario.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/io/text_format.hpp"
#include "grainlab/io/toml_reader.hpp"

#include <filesystem>
#include <fmt/format.h>

namespace grainlab::io {

namespace fs = std::filesystem;

namespace {
/// A stress or a list of stresses under `name`, each in [1 Pa, 1 GPa].
std::vector<double> read_stresses(const TomlReader& t, const char* name) {
    const std::string key = name;
    const char* range = "[1 Pa, 1 GPa]";
    if (!t.has(key)) t.fail(key, fmt::format("is required; accepted: {}", range));
    std::vector<double> out;
    auto check = [&](double v, const std::string& key) {
        if (!(v >= 1.0 && v <= 1e9))
            t.fail(key, fmt::format("= {:.6g} Pa; accepted: {}", v, range));
        out.push_back(v);
    };
    if (const auto* a = t.node(key).as_array()) {
        if (a->empty()) t.fail(key, "is an empty list");
        for (std::size_t i = 0; i < a->size(); ++i) {
            const std::string k = fmt::format("{}[{}]", key, i);
            check(t.quantity(*a->get(i), Dimension::stress, k), k);
        }
    } else {
        check(t.quantity(t.node(key), Dimension::stress, key), key);
    }
    return out;
}

void read_consolidation(const TomlReader& tt, lab::ConsolidationCriteria& c) {
    const TomlReader ct = tt.table("consolidation");
    ct.only({"stress_tolerance", "unbalanced_force_ratio", "check_interval", "max_steps"});
    c.stress_tolerance =
        ct.number("stress_tolerance", Dimension::fraction, 0.005, 1e-6, 0.5, "[1e-4 %, 50 %]");
    c.unbalanced_force_ratio =
        ct.number("unbalanced_force_ratio", Dimension::none, 1e-3, 1e-9, 1.0, "[1e-9, 1]");
    c.check_interval = static_cast<int>(ct.integer("check_interval", 100, 1, 1'000'000));
    c.max_steps = static_cast<std::uint64_t>(ct.integer("max_steps", 500000, 100, 1'000'000'000));
}

void read_servo(const TomlReader& tt, control::ServoSettings& s) {
    const TomlReader st = tt.table("servo");
    st.only({"gain", "integral_steps"});
    s.gain = st.number("gain", Dimension::none, 0.5, 1e-3, 0.99, "[0.001, 0.99]");
    s.integral_steps =
        st.number("integral_steps", Dimension::none, 200, 0.0, 1e9, "0 (off) or [1, 1e9]");
}

/// [test] of a direct shear test (docs/direct-shear.md).
void read_direct_shear(const TomlReader& tt, RunScenario& s) {
    tt.only({"type", "normal_stress", "control", "speed", "max_displacement", "record_every",
             "record_steps", "ramp_displacement", "gap", "baffle", "measure_radius",
             "local_damping", "normal_tolerance", "inertial_limit", "density_scaling", "energy",
             "consolidation", "servo"});
    auto& t = s.shear;
    s.normal_stresses = read_stresses(tt, "normal_stress");
    t.normal_stress = s.normal_stresses.front();
    const std::string c = tt.choice("control", {"load", "stress", "volume"}, "load");
    t.control = c == "load"     ? lab::NormalControl::load
                : c == "stress" ? lab::NormalControl::stress
                                : lab::NormalControl::volume;
    t.speed = tt.number("speed", Dimension::speed, 1e-3, 1e-7, 10.0, "[1e-4 mm/s, 10 m/s]");
    t.max_displacement =
        tt.number("max_displacement", Dimension::length, 0.02, 1e-5, 10.0, "[0.01 mm, 10 m]");
    t.record_displacement = tt.number(
        "record_every", Dimension::length, 2e-4, 1e-7, t.max_displacement,
        fmt::format("[1e-4 mm, max_displacement = {:.4g} mm]", 1e3 * t.max_displacement).c_str());
    t.record_steps = static_cast<int>(tt.integer("record_steps", 1000, 1, 100'000'000));
    t.ramp_displacement = tt.number("ramp_displacement", Dimension::length, 5e-4, 0.0,
                                    t.max_displacement, "[0, max_displacement]");
    s.gap = tt.number("gap", Dimension::length, 0.0, 0.0, 1.0, "[0, 1 m]");
    s.baffle = tt.number("baffle", Dimension::length, 0.06, 0.0, 10.0, "[0, 10 m]");
    if (t.max_displacement > s.baffle)
        tt.fail("max_displacement",
                fmt::format("= {:.4g} mm exceeds baffle = {:.4g} mm: the baffles close the "
                            "box's openings only up to their length",
                            1e3 * t.max_displacement, 1e3 * s.baffle));
    t.measure_radius = tt.number("measure_radius", Dimension::length, 0.0, 0.0, 10.0,
                                 "0 (a fifth of the box's smallest side) or (0, 10 m]");
    t.local_damping = tt.number("local_damping", Dimension::none, 0.7, 0.0, 0.99, "[0, 0.99]");
    t.normal_tolerance =
        tt.number("normal_tolerance", Dimension::fraction, 0.02, 1e-6, 0.5, "[1e-4 %, 50 %]");
    t.inertial_limit = tt.number("inertial_limit", Dimension::none, 1e-3, 1e-8, 1.0, "[1e-8, 1]");
    s.density_scaling =
        tt.number("density_scaling", Dimension::none, 1.0, 1.0, 1e6, "[1 (none), 1e6]");
    t.energy = tt.boolean("energy", false);
    read_consolidation(tt, t.consolidation);
    read_servo(tt, t.servo);
}
} // namespace

RunScenario read_run_scenario(const std::string& path, const std::vector<std::string>& overrides) {
    if (!fs::exists(path)) throw SetupError(fmt::format("{}: no such file", path));
    const TomlReader root(path, overrides);
    root.only({"specimen", "material", "test", "output"});
    RunScenario s;
    s.file = path;
    s.overrides = overrides;

    // The specimen: a saved folder, or a preparation scenario that makes it.
    const TomlReader sp = root.table("specimen");
    sp.only({"folder", "prepare"});
    if (sp.has("folder") == sp.has("prepare"))
        sp.fail("folder", "give exactly one of specimen.folder (a saved specimen) and "
                          "specimen.prepare (a preparation scenario)");
    if (sp.has("prepare")) {
        const fs::path prep = fs::path(path).parent_path() / sp.string("prepare", {});
        if (!fs::exists(prep))
            sp.fail("prepare", fmt::format("no such file: {} (paths are relative to {})",
                                           prep.string(), path));
        s.prepare_file = prep.lexically_normal().string();
        const PrepareScenario ps = read_prepare_scenario(*s.prepare_file);
        s.specimen_folder = ps.output;
        s.material = ps.material;
    } else {
        s.specimen_folder = sp.string("folder", {});
        if (!fs::exists(fs::path(s.specimen_folder) / "specimen.toml"))
            sp.fail("folder", fmt::format("no specimen in {} (make one with grainlab prepare, or "
                                          "give specimen.prepare instead)",
                                          s.specimen_folder));
    }
    if (fs::exists(fs::path(s.specimen_folder) / "specimen.toml"))
        s.material = load_specimen(s.specimen_folder).material;

    // The test's material: the specimen's unless overridden.
    const TomlReader mt = root.table("material");
    mt.only({"emod", "kratio", "friction", "damp_normal", "damp_shear", "dashpot_mode", "wall",
             "model", "rolling_friction", "rolling_damping", "hertz", "bond"});
    const TomlReader wt = mt.table("wall");
    wt.only({"emod", "kratio", "friction", "damp_normal", "damp_shear", "dashpot_mode"});
    const prep::ParticleMaterial before = s.material;
    s.material.particle_contact = read_contact(mt, before.particle_contact);
    s.material.wall_contact = read_contact(wt, before.wall_contact);
    s.particle_model = read_model(mt, s.material.particle_contact);
    if (s.particle_model.is_bond()) s.bond_gap = read_bond_gap(mt);
    auto contact_given = [](const TomlReader& t) {
        for (const char* k :
             {"emod", "kratio", "friction", "damp_normal", "damp_shear", "dashpot_mode"})
            if (t.has(k)) return true;
        return false;
    };
    s.material_changed = contact_given(mt) || mt.has("model") || contact_given(wt);

    const TomlReader tt = root.table("test");
    s.kind = tt.choice("type", {"triaxial", "direct_shear"}, "triaxial") == "direct_shear"
                 ? TestKind::direct_shear
                 : TestKind::triaxial;
    const TomlReader ot = root.table("output");
    ot.only({"folder", "snapshot_every", "report"});
    s.output = ot.string("folder", (fs::path("runs") / fs::path(path).stem()).string());
    s.report = ot.boolean("report", true);
    if (s.kind == TestKind::direct_shear) {
        read_direct_shear(tt, s);
        s.snapshot_every = ot.number("snapshot_every", Dimension::fraction, 0.5, 0.0, 1.0,
                                     "0 (none) or (0, 100 %] of max_displacement");
        return s;
    }
    tt.only({"type", "drainage", "confining", "strain_rate", "final_strain", "record_every",
             "record_steps", "ramp_strain", "local_damping", "confining_tolerance",
             "inertial_limit", "density_scaling", "energy", "consolidation", "servo",
             "measure_spheres"});
    auto& t = s.test;
    t.drainage = tt.choice("drainage", {"drained", "undrained"}, "drained") == "undrained"
                     ? lab::Drainage::undrained
                     : lab::Drainage::drained;
    s.confining = read_stresses(tt, "confining");
    t.confining = s.confining.front();
    t.strain_rate = tt.number("strain_rate", Dimension::rate, 0.5, 1e-6, 100.0, "[1e-6, 100] 1/s");
    t.final_strain =
        tt.number("final_strain", Dimension::fraction, 0.2, 1e-4, 0.5, "[0.01 %, 50 %]");
    t.record_strain =
        tt.number("record_every", Dimension::fraction, 0.001, 1e-6, t.final_strain,
                  fmt::format("[1e-4 %, final_strain = {:.4g} %]", 100 * t.final_strain).c_str());
    t.record_steps = static_cast<int>(tt.integer("record_steps", 1000, 1, 100'000'000));
    t.ramp_strain = tt.number("ramp_strain", Dimension::fraction, 0.005, 0.0, t.final_strain,
                              "[0, final_strain]");
    t.local_damping = tt.number("local_damping", Dimension::none, 0.7, 0.0, 0.99, "[0, 0.99]");
    t.confining_tolerance =
        tt.number("confining_tolerance", Dimension::fraction, 0.01, 1e-6, 0.5, "[1e-4 %, 50 %]");
    t.inertial_limit = tt.number("inertial_limit", Dimension::none, 1e-3, 1e-8, 1.0, "[1e-8, 1]");
    s.density_scaling =
        tt.number("density_scaling", Dimension::none, 1.0, 1.0, 1e6, "[1 (none), 1e6]");
    t.energy = tt.boolean("energy", true);
    // [x, y, z, radius] from the specimen's centre (inside it: checked against the specimen).
    if (tt.has("measure_spheres"))
        for (const auto& row : tt.rows("measure_spheres", {Dimension::length, Dimension::length,
                                                           Dimension::length, Dimension::length}))
            t.measure_spheres.push_back({{row[0], row[1], row[2]}, row[3]});
    read_consolidation(tt, t.consolidation);
    read_servo(tt, t.servo);
    s.snapshot_every = ot.number(
        "snapshot_every", Dimension::fraction, 0.02, 0.0, t.final_strain,
        fmt::format("0 (none) or (0, final_strain = {:.4g} %]", 100 * t.final_strain).c_str());
    return s;
}

namespace {
std::string list_of(const std::vector<double>& v) {
    std::string out;
    for (double c : v) out += fmt::format("{}{}", out.empty() ? "" : ", ", c);
    return out;
}

std::string consolidation_and_servo(const lab::ConsolidationCriteria& c,
                                    const control::ServoSettings& s) {
    return fmt::format("[test.consolidation]\nstress_tolerance = {}\nunbalanced_force_ratio = {}\n"
                       "check_interval = {}\nmax_steps = {}\n\n[test.servo]\ngain = {}\n"
                       "integral_steps = {}\n\n",
                       c.stress_tolerance, c.unbalanced_force_ratio, c.check_interval, c.max_steps,
                       s.gain, s.integral_steps);
}

std::string measure_spheres_toml(const std::vector<measure::SphereRegion>& spheres) {
    if (spheres.empty()) return {};
    std::string rows;
    for (const auto& m : spheres)
        rows += fmt::format("{}[{}, {}, {}, {}]", rows.empty() ? "" : ", ", m.centre.x, m.centre.y,
                            m.centre.z, m.radius);
    return fmt::format("measure_spheres = [{}]  # [x, y, z, radius] in m\n", rows);
}

std::string triaxial_toml(const RunScenario& s) {
    const auto& t = s.test;
    return fmt::format(
        "[test]\ntype = \"triaxial\"\ndrainage = \"{}\"\nconfining = [{}]  # Pa\n"
        "strain_rate = {}  # 1/s\nfinal_strain = {}\nrecord_every = {}\nrecord_steps = {}\n"
        "ramp_strain = {}\nlocal_damping = {}\nconfining_tolerance = {}\ninertial_limit = {}\n"
        "density_scaling = {}\nenergy = {}\n{}\n{}",
        lab::to_string(t.drainage), list_of(s.confining), t.strain_rate, t.final_strain,
        t.record_strain, t.record_steps, t.ramp_strain, t.local_damping, t.confining_tolerance,
        t.inertial_limit, s.density_scaling, t.energy, measure_spheres_toml(t.measure_spheres),
        consolidation_and_servo(t.consolidation, t.servo));
}

std::string direct_shear_toml(const RunScenario& s) {
    const auto& t = s.shear;
    const char* control = t.control == lab::NormalControl::load     ? "load"
                          : t.control == lab::NormalControl::stress ? "stress"
                                                                    : "volume";
    return fmt::format(
        "[test]\ntype = \"direct_shear\"\nnormal_stress = [{}]  # Pa\ncontrol = \"{}\"\n"
        "speed = {}  # m/s\nmax_displacement = {}  # m\nrecord_every = {}  # m\n"
        "record_steps = {}\nramp_displacement = {}  # m\ngap = {}  # m\nbaffle = {}  # m\n"
        "measure_radius = {}  # m (0: a fifth of the box's smallest side)\nlocal_damping = {}\n"
        "normal_tolerance = {}\ninertial_limit = {}\ndensity_scaling = {}\nenergy = {}\n\n{}",
        list_of(s.normal_stresses), control, t.speed, t.max_displacement, t.record_displacement,
        t.record_steps, t.ramp_displacement, s.gap, s.baffle, t.measure_radius, t.local_damping,
        t.normal_tolerance, t.inertial_limit, s.density_scaling, t.energy,
        consolidation_and_servo(t.consolidation, t.servo));
}
} // namespace

std::string resolved_toml(const RunScenario& s) {
    std::string overrides;
    for (const auto& o : s.overrides) overrides += fmt::format("\n#   --set {}", o);
    return fmt::format(
        "# The resolved scenario of this run: {}{}{}\n\n[specimen]\nfolder = \"{}\"\n\n"
        "[material]  # {}\n{}{}\n[material.wall]\n{}\n{}"
        "[output]\nfolder = \"{}\"\nsnapshot_every = {}\nreport = {}\n",
        s.file, s.overrides.empty() ? "" : "\n# with", overrides, s.specimen_folder,
        s.material.name, contact_toml(s.material.particle_contact),
        model_toml(s.particle_model, s.bond_gap), contact_toml(s.material.wall_contact),
        s.kind == TestKind::triaxial ? triaxial_toml(s) : direct_shear_toml(s), s.output,
        s.snapshot_every, s.report);
}

} // namespace grainlab::io
