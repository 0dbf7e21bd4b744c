// Specimen preparation: gradation fidelity, porosity targets, dense vs loose (issue: specimens).
#include "grainlab/engine/errors.hpp"
#include "grainlab/io/specimen_file.hpp"
#include "grainlab/measure/porosity.hpp"
#include "grainlab/prep/generator.hpp"
#include "grainlab/prep/scaling.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <omp.h>

using namespace grainlab;
using namespace grainlab::prep;

namespace {
ParticleMaterial sand(double friction) {
    ParticleMaterial m;
    m.name = "sand";
    m.density = 2650;
    m.particle_contact = engine::LinearParams::from_modulus(1e8, 1.5, friction);
    m.wall_contact = engine::LinearParams::from_modulus(1e8, 1.5, 0.0);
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
    const auto out =
        generate(narrow(), c, sand(0.5), s, {[](const std::string& m) { std::puts(m.c_str()); }});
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
    const auto dense = generate(narrow(), c, sand(0.5), s, {log});
    EXPECT_NEAR(dense.report.porosity, 0.425, 0.005);
    EXPECT_LE(dense.report.wall_stress_error, s.equilibrium.stress_tolerance);
    PrepSpec loose = s;
    loose.porosity = 0.42; // only sizes the particle count
    loose.porosity_is_target = false;
    loose.friction = 0.8;
    const auto l = generate(narrow(), c, sand(0.5), loose, {log});
    std::printf("dense %.4f loose %.4f\n", dense.report.porosity, l.report.porosity);
    EXPECT_GT(l.report.porosity, dense.report.porosity + 0.03);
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

    const io::GradingColumns cols{narrow().stats(), narrow().stats(), narrow().stats()};
    const auto data = io::specimen_from(one, sand(0.5), cols);
    const std::string dir = ::testing::TempDir() + "grainlab-specimen-test";
    std::filesystem::remove_all(dir);
    io::save_specimen(data, dir, false);
    EXPECT_THROW(io::save_specimen(data, dir, false), engine::SetupError); // no silent overwrite
    const auto back = io::load_specimen(dir);
    ASSERT_EQ(back.id.size(), data.id.size());
    for (std::size_t i = 0; i < data.id.size(); ++i) {
        EXPECT_EQ(back.id[i], data.id[i]);
        EXPECT_EQ(back.pos[i], data.pos[i]); // bit for bit
        EXPECT_EQ(back.radius[i], data.radius[i]);
    }
    EXPECT_EQ(back.report.porosity, data.report.porosity);
    EXPECT_EQ(back.container.diameter, c.diameter);
    EXPECT_EQ(back.material.particle_contact.emod, 1e8);
    // The loaded specimen has the same porosity when measured again.
    engine::WorldSettings ws;
    ws.skin = 1e-3;
    engine::World w = io::make_world(back, ws);
    w.prepare();
    EXPECT_NEAR(measure::porosity(w, back.container.region()).porosity, data.report.porosity,
                1e-12);
    std::filesystem::remove_all(dir);
}
