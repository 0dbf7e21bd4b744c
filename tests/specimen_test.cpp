// Specimen preparation: gradation fidelity, porosity targets, dense vs loose; saved specimens and
// their grading curves.
#include "grainlab/base/errors.hpp"
#include "grainlab/io/specimen_file.hpp"
#include "grainlab/measure/porosity.hpp"
#include "grainlab/prep/generator.hpp"
#include "grainlab/prep/scaling.hpp"
#include "helpers.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <numbers>
#include <omp.h>

using namespace grainlab;
using namespace grainlab::prep;

namespace {
ParticleMaterial sand(double friction, double emod = 1e8) {
    ParticleMaterial m;
    m.name = "sand";
    m.density = 2650;
    m.particle_contact = engine::LinearParams::from_modulus(emod, 1.5, friction);
    m.wall_contact = engine::LinearParams::from_modulus(emod, 1.5, 0.0);
    return m;
}
Gradation narrow() {
    return Gradation({{4e-3, 6e-3, 1.0}}, WithinRange::uniform_diameter);
}
} // namespace

TEST(Specimen, ExpansionMeetsAReachablePorosityTarget) {
    const Container c = Container::cylinder(0.06, 0.06);
    PrepSpec s;
    s.porosity = 0.40;
    s.seed = 3;
    const auto out = generate(narrow(), c, sand(0.5), s,
                              {.message = [](const std::string& m) { std::puts(m.c_str()); }});
    EXPECT_NEAR(out.report.porosity, 0.40, 0.005);
    EXPECT_GT(out.report.particles, 1000u);
}

TEST(Specimen, ServoCompressionDenseAndLooseDiffer) {
    // One gradation, one stress; friction lowered to reach a dense target vs kept high.
    const Container c = Container::cylinder(0.05, 0.05);
    PrepSpec s;
    s.method = PrepMethod::servo;
    s.stress = 100e3;
    s.seed = 5;
    s.porosity = 0.425;
    s.friction = 0.3;
    auto log = [](const std::string& m) { std::puts(m.c_str()); };
    const auto dense = generate(narrow(), c, sand(0.5), s, {.message = log});
    EXPECT_NEAR(dense.report.porosity, 0.425, 0.005);
    EXPECT_LE(dense.report.wall_stress_error, s.equilibrium.stress_tolerance);
    PrepSpec loose = s;
    loose.porosity = 0.42; // only sizes the particle count
    loose.porosity_is_target = false;
    loose.friction = 0.8;
    const auto l = generate(narrow(), c, sand(0.5), loose, {.message = log});
    std::printf("dense %.4f loose %.4f\n", dense.report.porosity, l.report.porosity);
    EXPECT_GT(l.report.porosity, dense.report.porosity + 0.03);
}

TEST(Specimen, StiffGrainsCompressedWithSofterContactsEndAtTheTestStiffnessAndTarget) {
    // Lu, Zhang & Jian's grains (E* = 30 GPa) at 100 kPa: compressed with contacts 100 times
    // softer, then restored and unloaded by the servo.
    const Container c = Container::cylinder(0.04, 0.04);
    PrepSpec s;
    s.method = PrepMethod::servo;
    s.stress = 100e3;
    s.seed = 7;
    s.porosity = 0.44; // walls loosen so small a container
    s.friction = 0.3;
    s.stiffness_factor = 0.01;
    const auto out = generate(narrow(), c, sand(0.5, 30e9), s,
                              {.message = [](const std::string& m) { std::puts(m.c_str()); }});
    EXPECT_NEAR(out.report.porosity, 0.44, 0.005);
    EXPECT_TRUE(out.report.equilibrium);
    EXPECT_LE(out.report.wall_stress_error, s.equilibrium.stress_tolerance);
    // The step is that of the test's stiffness again: √(m/k) with k = π r E*/2
    // (docs/contact-models.md)
    const auto& p = out.world.particles();
    const double r = 2e-3, m = 2650 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    EXPECT_LT(out.world.timestep(), std::sqrt(m / (std::numbers::pi * r * 30e9 / 2.0)));
    EXPECT_GT(p.size(), 300u);
}

TEST(Specimen, SavedSpecimenLoadsBackBitwiseAndSeedGivesSameSpecimenOnAnyThreadCount) {
    const Container c = Container::cylinder(0.06, 0.06);
    PrepSpec s;
    s.porosity = 0.42;
    s.seed = 9;
    omp_set_num_threads(1);
    const auto one = generate(narrow(), c, sand(0.5), s);
    omp_set_num_threads(2);
    auto big = s;
    const auto two = generate(narrow(), c, sand(0.5), big);
    omp_set_num_threads(1);
    EXPECT_EQ(one.world.state_hash(), two.world.state_hash());

    io::GradingColumns cols;
    cols.input = cols.scaled = cols.generated = narrow().stats();
    cols.input_curve = cols.scaled_curve = io::curve_of(narrow());
    cols.generated_curve = io::curve_of_sizes(measure::body_diameters(one.world));
    const auto data = io::specimen_from(one, sand(0.5), cols);
    const std::string dir = ::testing::TempDir() + "grainlab-specimen-test";
    std::filesystem::remove_all(dir);
    io::save_specimen(data, dir, false);
    EXPECT_THROW(io::save_specimen(data, dir, false), grainlab::SetupError); // no silent overwrite
    const auto back = io::load_specimen(dir);
    ASSERT_EQ(back.id.size(), data.id.size());
    for (std::size_t i = 0; i < data.id.size(); ++i) {
        EXPECT_EQ(back.id[i], data.id[i]);
        EXPECT_EQ(back.pos[i], data.pos[i]); // bit for bit
        EXPECT_EQ(back.radius[i], data.radius[i]);
    }
    EXPECT_EQ(back.report.porosity, data.report.porosity);
    EXPECT_EQ(back.grading.input_curve, cols.input_curve); // the grading curves, bit for bit
    EXPECT_EQ(back.grading.generated_curve, cols.generated_curve);
    EXPECT_EQ(back.container.diameter, c.diameter);
    EXPECT_EQ(back.material.particle_contact.emod, 1e8);
    // The loaded specimen has the same porosity when measured again.
    engine::WorldSettings ws;
    ws.skin = 1e-3;
    engine::World w = io::make_world(back, ws);
    w.prepare();
    EXPECT_NEAR(measure::porosity(w, back.container.region()).porosity, data.report.porosity,
                1e-12);
    // A particle the engine refuses is named with its file.
    {
        io::SpecimenData bad = back;
        bad.radius[0] = -1e-3;
        try {
            io::make_world(bad, ws);
            ADD_FAILURE() << "a negative radius was accepted";
        } catch (const grainlab::SetupError& e) {
            EXPECT_NE(std::string(e.what()).find(dir + "/particles.csv: particle "),
                      std::string::npos)
                << e.what();
        }
    }
    // A specimen.toml that promises more particles than its files hold is refused.
    std::string toml;
    {
        std::ifstream in(dir + "/specimen.toml");
        toml.assign(std::istreambuf_iterator<char>(in), {});
    }
    const std::string count = fmt::format("\nparticles = {}\n", data.id.size());
    ASSERT_NE(toml.find(count), std::string::npos);
    toml.replace(toml.find(count), count.size(), "\nparticles = 5000\n");
    std::ofstream(dir + "/specimen.toml") << toml;
    try {
        io::load_specimen(dir);
        ADD_FAILURE() << "a specimen of 5000 particles in the toml and fewer in its files loaded";
    } catch (const grainlab::SetupError& e) {
        EXPECT_NE(std::string(e.what()).find(fmt::format(
                      "report.particles = 5000 but the specimen's files hold {}", data.id.size())),
                  std::string::npos)
            << e.what();
    }
    // A folder in the place of particles.csv is refused as one.
    std::filesystem::remove(dir + "/particles.csv");
    std::filesystem::create_directories(dir + "/particles.csv");
    try {
        io::load_specimen(dir);
        ADD_FAILURE() << "a folder was read as particles.csv";
    } catch (const grainlab::SetupError& e) {
        EXPECT_NE(std::string(e.what()).find("particles.csv: a folder, not a regular file"),
                  std::string::npos)
            << e.what();
    }
    std::filesystem::remove_all(dir);
}

TEST(Specimen, GradingCurvesPassTheirMassInOrder) {
    // A gradation's curve: 0 at its finest size, 1 at its coarsest, rising; bodies of 1 and
    // 2 mm weigh 1 : 8, so 1/9 of the mass passes 1 mm.
    const io::GradingCurve c = io::curve_of(narrow());
    ASSERT_GE(c.size(), 8u);
    EXPECT_NEAR(c.front()[1], 0.0, 1e-12);
    EXPECT_NEAR(c.back()[1], 1.0, 1e-12);
    for (std::size_t k = 1; k < c.size(); ++k) {
        EXPECT_GT(c[k][0], c[k - 1][0]);
        EXPECT_GE(c[k][1], c[k - 1][1]);
    }
    const io::GradingCurve b = io::curve_of_sizes({2e-3, 1e-3});
    ASSERT_EQ(b.size(), 2u);
    EXPECT_EQ(b[0][0], 1e-3);
    EXPECT_NEAR(b[0][1], 1.0 / 9.0, 1e-15);
    EXPECT_EQ(b[1][1], 1.0);
    EXPECT_EQ(io::grading_csv({}), ""); // a specimen saved without its curves
}

TEST(Specimen, ABoxWithoutItsSizeIsRefusedNamingTheKey) {
    const std::string dir = ::testing::TempDir() + "grainlab-specimen-no-size";
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/specimen.toml")
        << "format = \"grainlab-specimen 1\"\n[container]\nshape = \"box\"\nbottom = 0\n";
    try {
        io::load_specimen(dir);
        ADD_FAILURE() << "a box without a size was loaded";
    } catch (const grainlab::SetupError& e) {
        EXPECT_NE(std::string(e.what()).find("container.size: is required for a box"),
                  std::string::npos)
            << e.what();
    }
    std::filesystem::remove_all(dir);
}

TEST(Specimen, ABoxSpecimenIsHandedOverWhereItsWallsAreBuiltAgain) {
    // The side walls follow their own servos and the packing drifts off the axis; a specimen
    // file keeps the box's size only, and its walls are built about the axis, so the packing
    // must be handed over centred, with its walls at ±size/2 exactly as they stood.
    auto sp = grainlab::test::servo_box_sand({0.03, 0.03, 0.03}, 3);
    const Vec3 size = sp.container.size;
    auto x = [&](const char* wall) {
        return std::get<engine::PlaneWall>(sp.world.wall(wall).shape()).point;
    };
    EXPECT_NEAR(x("x-").x, -0.5 * size.x, 1e-15);
    EXPECT_NEAR(x("x+").x, 0.5 * size.x, 1e-15);
    EXPECT_NEAR(x("y-").y, -0.5 * size.y, 1e-15);
    EXPECT_NEAR(x("y+").y, 0.5 * size.y, 1e-15);
    // A step later they still carry the servo's 100 kPa on their faces: the packing moved with
    // them (a wall moved alone would gain or lose its overlaps).
    sp.world.run(1);
    const double face_x = size.y * size.z, face_y = size.x * size.z;
    EXPECT_NEAR(-sp.world.wall("x-").force().x / face_x / 100e3, 1.0, 0.02);
    EXPECT_NEAR(sp.world.wall("x+").force().x / face_x / 100e3, 1.0, 0.02);
    EXPECT_NEAR(-sp.world.wall("y-").force().y / face_y / 100e3, 1.0, 0.02);
    EXPECT_NEAR(sp.world.wall("y+").force().y / face_y / 100e3, 1.0, 0.02);
}
