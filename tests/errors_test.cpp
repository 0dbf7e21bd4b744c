// Bad input is refused at set-up with a message naming the parameter and the accepted range;
// a blow-up stops the run naming the particle, its position, the step and the likely cause.

#include "grainlab/base/errors.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

using namespace grainlab::test;

namespace {
template <class E, class F>
std::string message_of(F&& f) {
    try {
        f();
    } catch (const E& e) {
        return e.what();
    }
    return "(no error)";
}
} // namespace

TEST(SetupErrors, InvalidParametersNameTheKeyAndRange) {
    World w;
    w.contact_models().add_material("grain", 2650.0);
    auto assign = [&](LinearParams p) { w.contact_models().assign("grain", "grain", p); };
    std::string m =
        message_of<SetupError>([&] { assign(LinearParams::from_stiffness(-1.0, 1.0, 0.5)); });
    EXPECT_NE(m.find("kn = -1"), std::string::npos) << m;
    EXPECT_NE(m.find("> 0 N/m"), std::string::npos) << m;
    m = message_of<SetupError>([&] { assign(LinearParams::from_stiffness(1.0, 1.0, -0.1)); });
    EXPECT_NE(m.find("friction"), std::string::npos) << m;
    m = message_of<SetupError>([&] { w.add_sphere({0, 0, 0}, -0.001, 0); });
    EXPECT_NE(m.find("radius"), std::string::npos) << m;
    m = message_of<SetupError>([&] {
        w.contact_models().add_material("sand", -5.0), w.add_sphere({0, 0, 0}, 0.001, 1);
    });
    EXPECT_NE(m.find("density"), std::string::npos) << m;
}

TEST(SetupErrors, MissingModelAndSettingsAreRefused) {
    World w;
    w.contact_models().add_material("grain", 2650.0);
    w.contact_models().add_material("steel", 7800.0);
    w.contact_models().assign("grain", "grain", LinearParams::from_stiffness(1e5, 1e5, 0.5));
    w.add_sphere({0, 0, 0.01}, 0.001, 0);
    w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, 1));
    std::string m = message_of<SetupError>([&] { w.prepare(); });
    EXPECT_NE(m.find("skin"), std::string::npos) << m;
    w.settings().skin = 0.001;
    m = message_of<SetupError>([&] { w.prepare(); });
    EXPECT_NE(m.find("'grain' and 'steel'"), std::string::npos) << m;
    w.contact_models().assign("grain", "steel", LinearParams::from_stiffness(1e5, 1e5, 0.5));
    w.settings().local_damping = 1.5;
    m = message_of<SetupError>([&] { w.prepare(); });
    EXPECT_NE(m.find("local_damping = 1.5; accepted range: [0, 1)"), std::string::npos) << m;
}

TEST(SetupErrors, FixedStepAboveCriticalIsRefused) {
    World w = make_world(LinearParams::from_stiffness(1e5, 1e5, 0.5), 0.001);
    w.add_sphere({0, 0, 0}, 0.002, 0);
    w.add_sphere({0.0039, 0, 0}, 0.002, 0);
    use_fixed_step(w, 1e-3);
    const std::string m = message_of<SetupError>([&] { w.prepare(); });
    EXPECT_NE(m.find("timestep.fixed"), std::string::npos) << m;
    EXPECT_NE(m.find("critical"), std::string::npos) << m;
}

TEST(BlowUp, ExcessiveOverlapNamesParticlesStepAndCause) {
    // A wall driven into a sphere far faster than the contact can respond.
    World w = make_world(LinearParams::from_stiffness(1e5, 1e5, 0.5), 0.001);
    w.add_wall(Wall("piston", PlaneWall{{0, 0, 0.0}, {0, 0, 1}}, 1));
    w.add_sphere(42, {0, 0, 0.0025}, 0.002, 0);
    w.prepare();
    w.wall("piston").set_velocity({0, 0, 500.0});
    const std::string m = message_of<SimulationError>([&] { w.run(1000); });
    EXPECT_NE(m.find("particle ID 42"), std::string::npos) << m;
    EXPECT_NE(m.find("wall 'piston'"), std::string::npos) << m;
    EXPECT_NE(m.find("step "), std::string::npos) << m;
    EXPECT_NE(m.find("moves too fast"), std::string::npos) << m;
}

TEST(BlowUp, ASmallSphereCrushedBetweenLargeOnesIsNamedAsTooSoft) {
    // Deformability method, E* = 150 MPa: a 2.5 mm sphere between two 30 mm ones has
    // kn = π r_min² E*/(r1 + r2) ≈ 9e4 N/m; 200 N squeeze it by more than half its radius.
    World w = make_world(LinearParams::from_modulus(1.5e8, 1.0, 0.5), 0.001);
    w.settings().local_damping = 0.7;
    w.settings().domain = Box{{-1, -1, -1}, {1, 1, 1}};
    w.add_sphere(1, {-0.0325, 0, 0}, 0.03, 0);
    w.add_sphere(2, {0, 0, 0}, 0.0025, 0);
    w.add_sphere(3, {0.0325, 0, 0}, 0.03, 0);
    w.prepare();
    w.particles().set_external_load(w.particles().index_of(1), {200, 0, 0}, {});
    w.particles().set_external_load(w.particles().index_of(3), {-200, 0, 0}, {});
    const std::string m = message_of<SimulationError>([&] { w.run(1000000); });
    EXPECT_NE(m.find("too soft for the load it carries"), std::string::npos) << m;
    EXPECT_NE(m.find("N/m carrying"), std::string::npos) << m;
}

TEST(BlowUp, LeavingTheDomainIsReported) {
    World w = make_world(LinearParams::from_stiffness(1e5, 1e5, 0.5), 0.001);
    w.settings().domain = Box{{-0.01, -0.01, -0.01}, {0.01, 0.01, 0.01}};
    w.add_sphere(3, {0, 0, 0}, 0.002, 0);
    w.particles().vel[0] = {100.0, 0, 0};
    const std::string m = message_of<SimulationError>([&] { w.run(100000); });
    EXPECT_NE(m.find("particle ID 3 left the domain"), std::string::npos) << m;
}

TEST(SetupErrors, BadWallGeometryIsRefused) {
    World w = make_world(LinearParams::from_stiffness(1e5, 1e5, 0.5), 0.001);
    w.add_sphere({0, 0, 0.01}, 0.001, 0);
    w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 2}}, 1));
    std::string m = message_of<SetupError>([&] { w.prepare(); });
    EXPECT_NE(m.find("wall 'floor': normal"), std::string::npos) << m;
    EXPECT_NE(m.find("unit vector"), std::string::npos) << m;
    w.walls().clear();
    w.add_wall(Wall("platen", DiscWall{{0, 0, 0}, {0, 0, 1}, -0.01}, 1));
    m = message_of<SetupError>([&] { w.prepare(); });
    EXPECT_NE(m.find("wall 'platen': radius = -0.01; accepted range: > 0 m"), std::string::npos)
        << m;
}
