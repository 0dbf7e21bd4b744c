// Every error of a run scenario names the file, the key and the accepted range, before any
// computation; --set overrides are checked like the file.
#include "grainlab/base/errors.hpp"
#include "grainlab/io/specimen_file.hpp"
#include "grainlab/lab/registry.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using namespace grainlab;

namespace {
/// One folder per test: ctest runs the tests of this file side by side.
std::string test_dir() {
    return ::testing::TempDir() + "grainlab-run-scenario-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "/";
}

/// A preparation scenario beside the run scenario (its specimen need not exist).
const char* prepare = R"(
[specimen]
output = "specimens/never-made"
[container]
shape = "cylinder"
diameter = "50 mm"
height = "100 mm"
[gradation]
ranges = [["6 mm", "4 mm", 100]]
[material]
friction = 0.5
[preparation]
porosity = 0.42
)";

const char* base = R"(
[specimen]
prepare = "prep.toml"
[test]
confining = "100 kPa"
strain_rate = "50 %/s"
final_strain = "15 %"
)";

std::string write(const std::string& text) {
    const std::string dir = test_dir();
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "prep.toml") << prepare;
    std::ofstream(dir + "run.toml") << text;
    return dir + "run.toml";
}

const lab::TriaxialScenario& triaxial(const lab::RunScenario& s) {
    return s.as<lab::TriaxialScenario>();
}
const lab::DirectShearScenario& shear_of(const lab::RunScenario& s) {
    return s.as<lab::DirectShearScenario>();
}

std::string error_of(const std::string& text, const std::vector<std::string>& set = {}) {
    try {
        lab::read_run_scenario(write(text), set);
    } catch (const grainlab::SetupError& e) {
        return e.what();
    }
    return "(no error)";
}

/// The error message `msg` holds `part`.
void has(const std::string& msg, const std::string& part) {
    EXPECT_NE(msg.find(part), std::string::npos) << msg;
}
} // namespace

TEST(RunScenario, ValidFileIsReadWithUnitsAndTheSpecimensMaterial) {
    const lab::RunScenario s = lab::read_run_scenario(write(base), {});
    EXPECT_DOUBLE_EQ(triaxial(s).confining.at(0), 100e3);
    EXPECT_DOUBLE_EQ(triaxial(s).test.strain_rate, 0.5);
    EXPECT_DOUBLE_EQ(triaxial(s).test.final_strain, 0.15);
    EXPECT_EQ(s.specimen_folder, "specimens/never-made");
    EXPECT_DOUBLE_EQ(s.material.particle_contact.friction, 0.5);
    EXPECT_FALSE(s.material_changed);
    EXPECT_EQ(s.output, "runs/run");
}

TEST(RunScenario, SetOverridesAreAppliedAndChecked) {
    const lab::RunScenario s = lab::read_run_scenario(
        write(base), {"test.confining=[\"100 kPa\", \"200 kPa\"]", "material.friction=0.3",
                      "test.drainage=undrained", "test.strain_rate=0.5 %/min"});
    ASSERT_EQ(triaxial(s).confining.size(), 2u);
    EXPECT_DOUBLE_EQ(triaxial(s).confining[1], 200e3);
    EXPECT_DOUBLE_EQ(s.material.particle_contact.friction, 0.3);
    EXPECT_TRUE(s.material_changed);
    EXPECT_EQ(triaxial(s).test.drainage, lab::Drainage::undrained);
    EXPECT_NEAR(triaxial(s).test.strain_rate, 0.005 / 60, 1e-15);
    EXPECT_NE(error_of(base, {"test.final_strain=80 %"}).find("test.final_strain"),
              std::string::npos);
    EXPECT_NE(error_of(base, {"confining"}).find("expected key=value"), std::string::npos);
}

TEST(RunScenario, ErrorsNameTheKeyAndTheRange) {
    const std::string f = test_dir() + "run.toml";
    has(error_of(std::string(base) + "strain_rat = 1\n"),
        f + ": test.strain_rat: unknown key; did you mean 'strain_rate'?");
    has(error_of(std::string(base) + "drainage = \"wet\"\n"), "test.drainage");
    has(error_of(R"(
[specimen]
prepare = "prep.toml"
[test]
strain_rate = 1
)"),
        "test.confining: is required; accepted: [1 Pa, 1 GPa]");
    has(error_of(R"(
[specimen]
prepare = "prep.toml"
[test]
confining = ["100 kPa", "-5 kPa"]
)"),
        "test.confining[1]: = -5 kPa; accepted: [1 Pa, 1 GPa]");
    has(error_of(R"(
[specimen]
prepare = "prep.toml"
[test]
confining = ["100 kPa", "200 kPa", "100.0001 kPa"]
)"),
        "test.confining[2]: = 100.0001 kPa is within 1 % of value [0] = 100 kPa");
    has(error_of(R"(
[specimen]
prepare = "prep.toml"
[test]
confining = "100 mm"
)"),
        "test.confining: unit \"mm\" is not accepted here; accepted: Pa, kPa, MPa, GPa");
    has(error_of(R"(
[specimen]
prepare = "prep.toml"
[test]
confining = "100 kPa"
final_strain = "70 %"
)"),
        "test.final_strain: = 70 %; accepted range: [0.01 %, 50 %]");
    has(error_of(R"(
[specimen]
folder = "nowhere"
prepare = "prep.toml"
[test]
confining = "100 kPa"
)"),
        "give exactly one of specimen.folder");
    has(error_of(R"(
[specimen]
folder = "nowhere"
[test]
confining = "100 kPa"
)"),
        "specimen.folder: no specimen in nowhere");
    has(error_of(R"(
[specimen]
prepare = "missing.toml"
[test]
confining = "100 kPa"
)"),
        "specimen.prepare: no such file");
    // Numbers are decimal: no hexadecimal, a clear word for one beyond a double's range or a
    // no-break space before the unit.
    const std::string prep_and_test = "[specimen]\nprepare = \"prep.toml\"\n[test]\n";
    has(error_of(prep_and_test + "confining = \"100 kPa\"\nfinal_strain = \"0x5 %\"\n"),
        "test.final_strain: unit \"x5 %\" is not accepted here");
    has(error_of(prep_and_test + "confining = \"1e400 kPa\"\n"),
        "test.confining: \"1e400 kPa\" is beyond the range of a number");
    has(error_of(prep_and_test + "confining = \"100\u00a0kPa\"\n"),
        "a no-break space before the unit; write a plain space");
    has(error_of(std::string(base) + "[material]\nfriction = -1\n"),
        "material.friction: = -1; accepted range: [0, 10]");
    has(error_of(std::string(base) + "[output]\nsnapshot_every = \"20 %\"\n"),
        "output.snapshot_every: = 20 %; accepted range: 0 (none) or (0, final_strain = 15 %]");
    has(error_of(std::string(base) + "[output]\nreport = \"yes\"\n"), "output.report");
    has(error_of(std::string(base) + "[output]\nsnapshot_evry = 1\n"),
        "output.snapshot_evry: unknown key; did you mean 'snapshot_every'?");
}

TEST(RunScenario, OutputKeysHaveDefaultsAndAreRead) {
    const lab::RunScenario d = lab::read_run_scenario(write(base), {});
    EXPECT_DOUBLE_EQ(d.snapshot_every(), 0.02);
    EXPECT_TRUE(d.report);
    const lab::RunScenario s =
        lab::read_run_scenario(write(base), {"output.snapshot_every=0.5 %", "output.report=false"});
    EXPECT_DOUBLE_EQ(s.snapshot_every(), 0.005);
    EXPECT_FALSE(s.report);
    EXPECT_NE(lab::resolved_toml(s).find("snapshot_every = 0.005\nreport = false"),
              std::string::npos);
}

TEST(RunScenario, ContactModelsAndBondsAreRead) {
    const std::string cb = std::string(base) + R"(
[material]
model = "linearcbond"
bond = { tensile = "150 kPa", shear = "500 kPa", gap = "0.1 mm" }
)";
    const lab::RunScenario s = lab::read_run_scenario(write(cb), {});
    EXPECT_EQ(s.particle_model.kind, engine::ModelKind::contact_bond);
    EXPECT_DOUBLE_EQ(s.particle_model.contact_bond.tensile, 150e3);
    EXPECT_EQ(s.particle_model.contact_bond.unit, engine::ContactBondParams::Unit::stress);
    EXPECT_DOUBLE_EQ(s.bond_gap, 1e-4);
    EXPECT_TRUE(s.material_changed);

    const lab::RunScenario f = lab::read_run_scenario(
        write(std::string(base) + "[material]\nmodel = \"linearcbond\"\n"
                                  "bond = { tensile = \"10 N\", shear = \"2 kN\" }\n"),
        {});
    EXPECT_EQ(f.particle_model.contact_bond.unit, engine::ContactBondParams::Unit::force);
    EXPECT_DOUBLE_EQ(f.particle_model.contact_bond.shear, 2e3);

    const lab::RunScenario pb = lab::read_run_scenario(
        write(std::string(base) + "[material]\nmodel = \"linearpbond\"\n"
                                  "bond = { tensile = \"1 MPa\", cohesion = \"2 MPa\", "
                                  "friction_angle = 30 }\n"),
        {});
    EXPECT_EQ(pb.particle_model.kind, engine::ModelKind::parallel_bond);
    EXPECT_DOUBLE_EQ(pb.particle_model.parallel_bond.emod, s.material.particle_contact.emod);
    EXPECT_DOUBLE_EQ(pb.particle_model.parallel_bond.cohesion, 2e6);

    const lab::RunScenario rr = lab::read_run_scenario(
        write(std::string(base) + "[material]\nmodel = \"rrlinear\"\nrolling_friction = 0.2\n"),
        {"material.friction=0.4"});
    EXPECT_DOUBLE_EQ(rr.particle_model.rolling.friction, 0.2);
    EXPECT_DOUBLE_EQ(rr.particle_model.linear.friction, 0.4);
}

TEST(RunScenario, MeasurementSpheresRollingDampingAndHertzDampingAreRead) {
    const lab::RunScenario s = lab::read_run_scenario(
        write(std::string(base) + "measure_spheres = [[0, 0, \"-25 mm\", \"5 mm\"], "
                                  "[\"10 mm\", 0, 0, \"5 mm\"]]\n"
                                  "[material]\nmodel = \"rrlinear\"\nrolling_friction = 0.2\n"
                                  "rolling_damping = 0.3\n"),
        {});
    ASSERT_EQ(triaxial(s).test.measure_spheres.size(), 2u);
    EXPECT_DOUBLE_EQ(triaxial(s).test.measure_spheres[0].centre.z, -0.025);
    EXPECT_DOUBLE_EQ(triaxial(s).test.measure_spheres[1].centre.x, 0.01);
    EXPECT_DOUBLE_EQ(triaxial(s).test.measure_spheres[1].radius, 0.005);
    EXPECT_DOUBLE_EQ(s.particle_model.rolling.damping, 0.3);
    const std::string resolved = lab::resolved_toml(s);
    EXPECT_NE(resolved.find("measure_spheres = [[0, 0, -0.025, 0.005], [0.01, 0, 0, 0.005]]"),
              std::string::npos)
        << resolved;
    EXPECT_NE(resolved.find("rolling_damping = 0.3"), std::string::npos) << resolved;

    const lab::RunScenario h = lab::read_run_scenario(
        write(std::string(base) + "[material]\nmodel = \"hertz\"\n"
                                  "hertz = { youngs_modulus = \"70 GPa\", damping_ratio = 0.2 }\n"),
        {});
    EXPECT_DOUBLE_EQ(h.particle_model.hertz.damping_ratio, 0.2);
    EXPECT_NE(lab::resolved_toml(h).find("damping_ratio = 0.2"), std::string::npos);
    EXPECT_NE(error_of(std::string(base) + "[material]\nmodel = \"hertz\"\nhertz = { "
                                           "youngs_modulus = \"70 GPa\", damping_ratio = 0.2, "
                                           "restitution = 0.5 }\n")
                  .find("material.hertz.damping_ratio"),
              std::string::npos);
    EXPECT_NE(error_of(std::string(base) + "measure_spheres = [[0, 0, 0]]\n")
                  .find("test.measure_spheres"),
              std::string::npos);

    // The shear dashpot and PFC's dp_mode, read and written back.
    const lab::RunScenario d = lab::read_run_scenario(
        write(std::string(base) +
              "[material]\ndamp_normal = 0.1\ndamp_shear = 0.2\ndashpot_mode = \"both\"\n"),
        {});
    EXPECT_DOUBLE_EQ(d.material.particle_contact.damp_shear, 0.2);
    EXPECT_EQ(d.material.particle_contact.dashpot_mode, engine::DashpotMode::both);
    EXPECT_EQ(d.material.wall_contact.dashpot_mode, engine::DashpotMode::slip_cut);
    EXPECT_TRUE(d.material_changed);
    EXPECT_NE(lab::resolved_toml(d).find("damp_shear = 0.2\ndashpot_mode = \"both\""),
              std::string::npos)
        << lab::resolved_toml(d);
    EXPECT_NE(error_of(std::string(base) + "[material]\ndashpot_mode = \"slipcut\"\n")
                  .find("material.dashpot_mode"),
              std::string::npos);
}

TEST(RunScenario, MoistureContentGivesTheContactBondStrengths) {
    // The embankment-fill study (2020): bond strength as a function of moisture content, linear
    // between the rows.
    const std::string text = std::string(base) + R"(
[material]
model = "linearcbond"
[material.bond.moisture]
content = "7.8 %"
table = [["6.9 %", "200 kPa", "400 kPa"], ["9.1 %", "90 kPa", "180 kPa"]]
)";
    const lab::RunScenario s = lab::read_run_scenario(write(text), {});
    const double f = (7.8 - 6.9) / (9.1 - 6.9);
    EXPECT_NEAR(s.particle_model.contact_bond.tensile, 200e3 + f * (90e3 - 200e3), 1e-6);
    EXPECT_NEAR(s.particle_model.contact_bond.shear, 400e3 + f * (180e3 - 400e3), 1e-6);
    EXPECT_NE(error_of(text, {"material.bond.moisture.content=\"10 %\""})
                  .find("material.bond.moisture.content"),
              std::string::npos);
}

TEST(RunScenario, SpringsGivenDirectlyAreReadAndWrittenBack) {
    // kn and ks in N/m instead of the deformability method, as PFC and YADE users give them.
    const std::string text =
        std::string(base) + "[material]\nkn = \"2 MN/m\"\nks = \"800 kN/m\"\nfriction = 0.4\n";
    const lab::RunScenario s = lab::read_run_scenario(write(text), {});
    const engine::LinearParams& l = s.material.particle_contact;
    EXPECT_EQ(l.stiffness, engine::StiffnessMethod::direct);
    EXPECT_DOUBLE_EQ(l.kn, 2e6);
    EXPECT_DOUBLE_EQ(l.ks, 8e5);
    EXPECT_DOUBLE_EQ(l.friction, 0.4);
    // The resolved scenario keeps them, and not the method it replaced.
    const std::string resolved = lab::resolved_toml(s);
    const std::string material = resolved.substr(0, resolved.find("[material.wall]"));
    has(material, "kn = 2000000");
    has(material, "ks = 800000");
    EXPECT_EQ(material.find("kratio"), std::string::npos) << material; // the walls keep theirs
    // One method at a time, kn and ks together, in a unit of stiffness.
    has(error_of(text, {"material.emod=\"1 GPa\""}), "material.emod");
    has(error_of(std::string(base) + "[material]\nkn = \"2 MN/m\"\n"), "material.ks");
    has(error_of(text, {"material.kn=\"2 MPa\""}), "accepted: N/m, kN/m, MN/m, GN/m");
    // A parallel bond has no material.emod to follow: its own is required.
    has(error_of(text + "model = \"linearpbond\"\nbond = { tensile = \"1 MPa\", cohesion = "
                        "\"1 MPa\" }\n"),
        "material.bond.emod");
}

TEST(RunScenario, ContactModelErrorsNameTheKey) {
    auto with = [](const std::string& material) {
        return error_of(std::string(base) + "[material]\n" + material);
    };
    EXPECT_NE(with("model = \"hertzian\"\n").find("one of: linear, rrlinear, hertz"),
              std::string::npos)
        << with("model = \"hertzian\"\n");
    EXPECT_NE(with("model = \"linearcbond\"\nbond = { tensile = \"10 N\", shear = \"5 kPa\" }\n")
                  .find("both as forces"),
              std::string::npos);
    EXPECT_NE(with("model = \"linearcbond\"\nbond = { shear = \"5 kPa\" }\n")
                  .find("material.bond.tensile"),
              std::string::npos);
    EXPECT_NE(with("rolling_friction = 0.1\n").find("rrlinear"), std::string::npos);
    EXPECT_NE(with("model = \"linearpbond\"\nbond = { tensile = \"1 MPa\", cohesion = \"1 MPa\", "
                   "moment_factor = 2 }\n")
                  .find("[0, 1]"),
              std::string::npos);
    EXPECT_NE(with("model = \"hertz\"\nhertz = { youngs_modulus = \"70 GPa\", poisson = 0.6 }\n")
                  .find("material.hertz.poisson"),
              std::string::npos);
}

namespace {
const char* shear = R"(
[specimen]
prepare = "prep.toml"
[test]
type = "direct_shear"
normal_stress = ["50 kPa", "100 kPa"]
speed = "2 mm/s"
max_displacement = "10 mm"
baffle = "20 mm"
)";
} // namespace

TEST(RunScenario, DirectShearKeysAreReadWithUnitsAndDefaults) {
    const lab::RunScenario s = lab::read_run_scenario(write(shear), {});
    EXPECT_TRUE(std::holds_alternative<lab::DirectShearScenario>(s.test));
    ASSERT_EQ(shear_of(s).normal_stresses.size(), 2u);
    EXPECT_DOUBLE_EQ(shear_of(s).normal_stresses[1], 100e3);
    EXPECT_EQ(s.test_count(), 2u);
    EXPECT_DOUBLE_EQ(shear_of(s).test.speed, 2e-3);
    EXPECT_DOUBLE_EQ(shear_of(s).test.max_displacement, 0.01);
    EXPECT_DOUBLE_EQ(shear_of(s).baffle, 0.02);
    EXPECT_DOUBLE_EQ(shear_of(s).gap, 0.0);
    EXPECT_EQ(shear_of(s).test.control, lab::NormalControl::load);
    EXPECT_DOUBLE_EQ(shear_of(s).test.normal_tolerance, 0.02);
    EXPECT_DOUBLE_EQ(s.snapshot_every(), 0.5);
    // The resolved scenario spells out every key of the test.
    const std::string r = lab::resolved_toml(s);
    for (const char* key : {"type = \"direct_shear\"", "normal_stress = [50000, 100000]",
                            "control = \"load\"", "speed = 0.002", "baffle = 0.02", "gap = 0",
                            "snapshot_every = 0.5", "[test.consolidation]"})
        EXPECT_NE(r.find(key), std::string::npos) << key;
}

TEST(RunScenario, DirectShearErrorsNameTheKeyAndTheRange) {
    has(error_of(std::string(shear) + "confining = \"100 kPa\"\n"), "test.confining: unknown key");
    has(error_of(std::string(shear) + "control = \"wet\"\n"), "test.control");
    has(error_of(std::string(shear), {"test.max_displacement=\"30 mm\""}),
        "test.max_displacement: = 30 mm exceeds baffle = 20 mm");
    has(error_of(std::string(shear), {"test.speed=\"-1 mm/s\""}),
        "test.speed: = -0.001 m/s; accepted range: [1e-4 mm/s, 10 m/s]");
    has(error_of(std::string(shear), {"test.normal_stress=[]"}),
        "test.normal_stress: is an empty list");
    has(error_of(std::string(shear) + "[output]\nsnapshot_every = \"150 %\"\n"),
        "output.snapshot_every");
}

namespace {
/// A saved specimen of one sphere, for scenarios that name a specimen folder (the resolved
/// scenario of a run does).
std::string one_sphere_specimen() {
    const std::string folder = test_dir() + "specimens/one";
    io::SpecimenData d;
    d.container = prep::Container::cylinder(0.05, 0.1);
    d.material.name = "sand \"fine\"";
    d.material.density = 2650.0;
    d.material.particle_contact = engine::LinearParams::from_modulus(1e8, 1.5, 0.5);
    d.material.wall_contact = d.material.particle_contact;
    d.id = {0}, d.pos = {{0.0, 0.0, 0.05}}, d.radius = {0.002};
    d.report.particles = 1;
    io::save_specimen(d, folder, true);
    return folder;
}

/// The resolved scenario of `text` with `set`, read again from its own file: what a resume does.
void expect_round_trip(const std::string& text, const std::vector<std::string>& set) {
    SCOPED_TRACE(text + (set.empty() ? "" : " --set " + set.back()));
    const lab::RunScenario first = lab::read_run_scenario(write(text), set);
    const std::string resolved = lab::resolved_toml(first);
    const std::string again = test_dir() + "resolved.toml";
    std::ofstream(again) << resolved;
    std::string back;
    try {
        back = lab::resolved_toml(lab::read_run_scenario(again, {}));
    } catch (const SetupError& e) {
        ADD_FAILURE() << "the resolved scenario does not read again: " << e.what() << "\n"
                      << resolved;
        return;
    }
    // The same keys and values; only the first comment lines (file, overrides) may differ.
    auto keys = [](const std::string& t) { return t.substr(t.find("\n[")); };
    EXPECT_EQ(keys(back), keys(resolved));
}
} // namespace

TEST(RunScenario, TheResolvedScenarioReadsBackToItself) {
    const std::string specimen = "[specimen]\nfolder = \"" + one_sphere_specimen() + "\"\n";
    const std::string triaxial = specimen + "[test]\nconfining = \"100 kPa\"\n";
    expect_round_trip(triaxial, {});
    expect_round_trip(triaxial, {"test.final_strain=\"1 %\""}); // below the 2 % of snapshots
    expect_round_trip(triaxial, {"test.final_strain=\"0.05 %\""});
    expect_round_trip(triaxial,
                      {"test.confining=[\"100 kPa\", \"200 kPa\"]", "test.boundary=\"membrane\"",
                       "test.membrane.bending=true", "test.drainage=\"undrained\""});
    expect_round_trip(triaxial, {"output.folder=\"runs/a\\n[evil] \\\"quoted\\\"\""});
    expect_round_trip(triaxial + "[material]\nmodel = \"linearcbond\"\n"
                                 "bond = { tensile = \"150 kPa\", shear = \"500 kPa\" }\n",
                      {});
    const std::string shear_test = specimen + "[test]\ntype = \"direct_shear\"\n"
                                              "normal_stress = [\"50 kPa\", \"100 kPa\"]\n"
                                              "max_displacement = \"0.2 mm\"\nbaffle = \"20 mm\"\n";
    expect_round_trip(shear_test, {});
    expect_round_trip(shear_test, {"test.control=\"volume\""});
    const std::string cyclic = specimen + "[test]\ntype = \"cyclic_triaxial\"\n"
                                          "confining = \"28 kPa\"\n";
    expect_round_trip(cyclic, {});
    expect_round_trip(cyclic, {"test.amplitude=[\"8 kPa\", \"16 kPa\"]", "test.waveform=\"sine\"",
                               "test.mean=\"4 kPa\"", "test.drainage=\"undrained\""});
    expect_round_trip(cyclic, {"test.control=\"strain\"", "test.strain_amplitude=[\"0.01 %\"]",
                               "output.snapshot_cycles=[1, 10]"});
    expect_round_trip(cyclic, {"test.waveform=\"table\"",
                               "test.table=[[\"0 s\", \"0 kPa\"], [\"0.2 s\", \"9 kPa\"], "
                               "[\"0.5 s\", \"0 kPa\"]]"});
}

TEST(RunScenario, CyclicAmplitudesAreOneTestEachInAFolderOfItsOwn) {
    const std::string head = R"(
[specimen]
prepare = "prep.toml"
[test]
type = "cyclic_triaxial"
confining = ["50 kPa", "100 kPa"]
)";
    const lab::RunScenario s = lab::read_run_scenario(
        write(head + "amplitude = [\"8 kPa\", \"16 kPa\", \"24 kPa\"]\n"), {});
    const auto& c = s.as<lab::CyclicScenario>();
    ASSERT_EQ(c.count(), 6u); // two confining pressures × three amplitudes
    EXPECT_EQ(c.spec(4).confining, 100e3);
    EXPECT_EQ(c.spec(4).load.amplitude, 16e3);
    EXPECT_EQ(c.folder(4), "100kPa-q16kPa");
    const lab::RunScenario strain = lab::read_run_scenario(
        write(head + "control = \"strain\"\nstrain_amplitude = [\"0.01 %\", \"0.1 %\"]\n"), {});
    const auto& e = strain.as<lab::CyclicScenario>();
    ASSERT_EQ(e.count(), 4u);
    EXPECT_EQ(e.spec(1).load.amplitude, 1e-3);
    EXPECT_EQ(e.folder(1), "50kPa-ea0.1%");
    // One amplitude: the folders are the confining pressures', as before.
    const lab::RunScenario one = lab::read_run_scenario(write(head), {});
    EXPECT_EQ(one.as<lab::CyclicScenario>().folder(1), "100kPa");

    has(error_of(head + "amplitude = [\"8 kPa\", \"8.01 kPa\"]\n"),
        "test.amplitude[1]: = 8.01 kPa is within 1 % of value [0] = 8 kPa");
    has(error_of(head + "strain_amplitude = \"0.1 %\"\n"),
        "test.strain_amplitude: is used with test.control = \"strain\" and test.waveform is not "
        "\"table\" only");
    has(error_of(head + "control = \"strain\"\namplitude = \"8 kPa\"\n"),
        "test.amplitude: is used with test.control = \"stress\" and test.waveform is not "
        "\"table\" only");
    has(error_of(head + "control = \"strain\"\nstrain_amplitude = \"20 %\"\n"),
        "test.strain_amplitude: = 20 %; accepted: [1e-5 %, 10 %]");

    // Snapshots at chosen cycles: an increasing list of cycle numbers.
    const lab::RunScenario shots =
        lab::read_run_scenario(write(head + "[output]\nsnapshot_cycles = [1, 10, 1000]\n"), {});
    EXPECT_EQ(shots.as<lab::CyclicScenario>().snapshot_cycles,
              (std::vector<std::int64_t>{1, 10, 1000}));
    has(error_of(head + "[output]\nsnapshot_cycles = [10, 10]\n"),
        "output.snapshot_cycles[1]: = 10 does not exceed the value before it, 10");
    has(error_of(head + "[output]\nsnapshot_cycles = [0]\n"),
        "output.snapshot_cycles[0]: = 0; accepted range: [1, 10000000]");
    has(error_of(head + "[output]\nsnapshot_cycles = [1.5]\n"),
        "output.snapshot_cycles[0]: must be an integer");
}

TEST(RunScenario, ACyclicTableIsOneLaboratoryCycleThatEndsWhereItBegins) {
    const std::string head = R"(
[specimen]
prepare = "prep.toml"
[test]
type = "cyclic_triaxial"
confining = "100 kPa"
waveform = "table"
)";
    const lab::RunScenario s = lab::read_run_scenario(
        write(head + "table = [[\"0 s\", \"0 kPa\"], [\"500 ms\", \"30 kPa\"], "
                     "[\"2 s\", \"0 kPa\"]]\n"),
        {});
    const auto& c = s.as<lab::CyclicScenario>();
    ASSERT_EQ(c.count(), 1u);
    const lab::CyclicSpec t = c.spec(0);
    EXPECT_EQ(t.frequency, 0.5); // the table's period, 2 s
    EXPECT_EQ(t.load.cyclic_amplitude(), 15e3);
    EXPECT_EQ(t.load.phases, (std::vector<double>{0.0, 0.25, 1.0}));
    has(error_of(head + "table = [[\"0 s\", \"0 kPa\"], [\"1 s\", \"30 kPa\"]]\n"),
        "test.table: ends at 30000, not where it begins (0)");
    has(error_of(head + "table = [[\"0.1 s\", \"0 kPa\"], [\"1 s\", \"0 kPa\"]]\n"),
        "test.table: starts at 0.1 s; the first row is the cycle's start, time 0");
    has(error_of(head + "table = [[\"0 s\", \"0 kPa\"], [\"1 s\", \"5 kPa\"], [\"1 s\", "
                        "\"0 kPa\"]]\n"),
        "test.table: row 2 at 1 s does not follow row 1 at 1 s: times must increase");
    has(error_of(head + "table = [[\"0 s\", \"0 kPa\"], [\"1 mm\", \"0 kPa\"]]\n"),
        "unit \"mm\" is not accepted here; accepted: s, ms, min, h");
    has(error_of(head), "test.table: is required with test.waveform = \"table\"");
    has(error_of(head + "amplitude = \"8 kPa\"\ntable = [[0, 0], [1, 5], [2, 0]]\n"),
        "test.amplitude: is used with test.control = \"stress\" and test.waveform is not");
    has(error_of(head + "frequency = \"1 Hz\"\ntable = [[0, 0], [1, 5], [2, 0]]\n"),
        "test.frequency: is used with test.waveform is not \"table\" only");
}
