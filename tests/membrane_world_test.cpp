// A membrane as a wall of the World (docs/membrane.md): particles touching its deforming
// facets load its nodes, its nodes move the facets they touch; statics, energy, ties,
// determinism and checkpoints.

#include "grainlab/engine/membrane/sleeve_mesh.hpp"
#include "grainlab/engine/world.hpp"
#include "helpers.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <omp.h>
#include <sstream>

using namespace grainlab::engine;
using grainlab::math::Vec3;
using grainlab::test::make_world;
using grainlab::test::sphere_mass;
using grainlab::test::square_membrane;
using grainlab::test::use_fixed_step;
namespace math = grainlab::math;

namespace {

constexpr double L = 0.1, r = 4e-3, g = 9.81;
constexpr int cells = 20;

/// A square drum of side L at z = 0, stretched 1 % beyond its reference and clamped at its
/// edge; contacts of kn 1e4 N/m; a membrane, or with `bending` a plate 1 mm thick.
World drum_world(double membrane_damping, double contact_damping, double density = 1000.0,
                 bool bending = false) {
    LinearParams lin = LinearParams::from_stiffness(1e4, 1e4 / 1.5, 0.3);
    lin.damp_normal = lin.damp_shear = contact_damping;
    World w = make_world(lin, 0.5 * r);
    w.settings().gravity = {0, 0, -g};
    MembraneMaterial material{2e6, 0.3, 1e-3, density, membrane_damping};
    material.bending = bending;
    Membrane m = square_membrane("drum", L, cells, material);
    const Vec3 c{0.5 * L, 0.5 * L, 0.0};
    for (std::size_t i = 0; i < m.node_count(); ++i) {
        const Vec3 x = m.pos[i];
        if (x.x < 1e-9 || x.y < 1e-9 || x.x > L - 1e-9 || x.y > L - 1e-9)
            m.fixed[i] = Membrane::fix_all;
        m.pos[i] = c + 1.01 * (x - c);
    }
    w.add_wall(Wall("drum", MembraneWall(std::move(m)), 1));
    return w;
}

const Membrane& membrane_of(const World& w, const char* name) {
    return w.wall(name).membrane()->membrane;
}

/// Σ of the loads on the clamped nodes: what the supports carry.
Vec3 support_load(const Membrane& m) {
    Vec3 s{};
    for (std::size_t i = 0; i < m.node_count(); ++i)
        if (m.fixed[i]) s += m.force[i];
    return s;
}

/// The drum with a ball at rest on it, held horizontally (a rolling ball in its own dimple has
/// no unique rest) and free to sink, after `steps` steps.
World ball_on_drum(bool scaled_inertia, int steps, double density = 1000.0) {
    World w = drum_world(0.01, 0.3, density);
    w.settings().local_damping = 0.7;
    w.wall("drum").membrane()->scaled_inertia = scaled_inertia;
    const double h = L / cells;
    w.add_sphere({0.5 * L + 0.3 * h, 0.6 * L + 0.2 * h, r}, r, 0);
    w.fix_velocity(w.particles().id[0], {}, {true, true, false});
    w.fix_spin(w.particles().id[0], {});
    w.prepare();
    w.run(static_cast<std::uint64_t>(steps));
    return w;
}

TEST(MembraneWorld, TheClampedEdgeOfADrumCarriesTheBallsWeight) {
    // At rest the supports carry the ball and the membrane, and the membrane's pull on the
    // ball's holder.
    const World w = ball_on_drum(false, 40000);
    const Membrane& m = membrane_of(w, "drum");
    const double weight = (sphere_mass(r, 2650.0) + m.total_mass()) * g;
    const Vec3 load = support_load(m), on_drum = w.wall("drum").force();
    EXPECT_NEAR(load.z, -weight, 1e-6 * weight);
    EXPECT_NEAR(load.x, on_drum.x, 1e-6 * weight);
    EXPECT_NEAR(load.y, on_drum.y, 1e-6 * weight);
    // The ball sits in a dimple of the drum, carried by it alone.
    EXPECT_NEAR(on_drum.z, -sphere_mass(r, 2650.0) * g, 1e-6 * weight);
    EXPECT_LT(w.particles().pos[0].z, r);
}

TEST(MembraneWorld, ScaledInertiaLetsTheParticlesSetTheStepAndKeepsTheStatics) {
    // A drum of 1 kg/m³ (1 g/m²): its nodes set a step well below the ball's. With their
    // inertia scaled they do not, and the state of rest is the same (gravity keeps the real
    // masses): the supports carry the weights within 1e-6.
    const World real = ball_on_drum(false, 2000, 1.0);
    const World scaled = ball_on_drum(true, 40000, 1.0);
    EXPECT_GT(scaled.timestep(), 2.0 * real.timestep());
    const Membrane& m = membrane_of(scaled, "drum");
    const double weight = (sphere_mass(r, 2650.0) + m.total_mass()) * g;
    EXPECT_NEAR(support_load(m).z, -weight, 1e-6 * weight);
    EXPECT_NEAR(scaled.wall("drum").force().z, -sphere_mass(r, 2650.0) * g, 1e-6 * weight);
    EXPECT_GT(m.inertia(m.node_count() / 2), 10.0 * m.mass(m.node_count() / 2));
}

/// Ball kinetic and potential energy, contact springs, membrane strain, kinetic and potential.
double total_energy(const World& w) {
    const Membrane& m = membrane_of(w, "drum");
    double membrane_potential = 0.0;
    for (std::size_t i = 0; i < m.node_count(); ++i)
        membrane_potential += m.mass(i) * g * m.pos[i].z;
    return w.kinetic_energy() + w.gravitational_energy() + w.strain_energy() + m.strain_energy() +
           m.kinetic_energy() + membrane_potential;
}

TEST(MembraneWorld, ABallBouncingOnAnUndampedDrumKeepsTheEnergy) {
    // Everything elastic and undamped: the ball's energy goes into the drum and back.
    World w = drum_world(0.0, 0.0);
    use_fixed_step(w, 2e-6);
    w.add_sphere({0.43 * L, 0.52 * L, 3.0 * r}, r, 0);
    w.set_velocity_on_step(w.particles().id[0], {0.05, 0.0, -0.5});
    w.prepare();
    const double e0 = total_energy(w);
    double worst = 0.0;
    std::uint64_t touching = 0;
    for (int n = 0; n < 20000; ++n) {
        w.step();
        touching += w.wall_contact_count();
        worst = std::max(worst, std::abs(total_energy(w) - e0));
    }
    EXPECT_GT(touching, 400u); // it did land
    EXPECT_LT(worst, 5e-4 * e0);
}

/// A drum with a heap of balls dropped on it.
World heap_on_drum(bool bending = false) {
    World w = drum_world(0.02, 0.2, 1000.0, bending);
    w.settings().local_damping = 0.1;
    for (int layer = 0; layer < 2; ++layer)
        for (int i = 0; i < 5; ++i)
            for (int j = 0; j < 5; ++j)
                w.add_sphere({0.5 * L + 2.5 * r * (i - 2) + 0.3 * r * layer,
                              0.5 * L + 2.5 * r * (j - 2) + 0.2 * r * layer,
                              1.2 * r + 2.3 * r * layer},
                             r * (0.8 + 0.04 * i + 0.01 * j), 0);
    return w;
}

std::uint64_t drum_hash(const World& w) {
    const Membrane& m = membrane_of(w, "drum");
    std::uint64_t h = w.state_hash();
    for (const Vec3& x : m.pos) h = h * 1000003u ^ std::hash<double>{}(x.x + 3 * x.y + 7 * x.z);
    for (const math::Quat& q : m.orientation)
        h = h * 1000003u ^ std::hash<double>{}(q.w + 3 * q.x + 7 * q.y + 11 * q.z);
    return h;
}

/// The budget's terms, for a failure's message.
std::string budget(const EnergyBudget& e) {
    return fmt::format("body {:.6g} pressure {:.6g} boundary {:.6g} coupling {:.6g} scaling "
                       "{:.6g} | kinetic {:.6g} strain {:.6g} membrane strain {:.6g} membrane "
                       "kinetic {:.6g} | slip {:.6g} dashpot {:.6g} damping {:.6g} membrane "
                       "damping {:.6g} broken {:.6g} | imbalance {:.3g}",
                       e.body, e.pressure, e.boundary, e.coupling, e.membrane_scaling, e.kinetic,
                       e.strain, e.membrane_strain, e.membrane_kinetic, e.slip, e.dashpot,
                       e.damping, e.membrane_damping, e.broken, e.imbalance());
}

TEST(MembraneWorld, TheEnergyBudgetOfAHeapFallingOnAPressedDrumCloses) {
    // Gravity and a pressure on the drum do work; the balls' and the drum's kinetic and strain
    // energies, slip, dashpots, local damping and the drum's dampers take it. The coupling's
    // residue is a small part of what the contacts carry, and the whole budget closes; with
    // bending, its energy and the nodes' turning are in the drum's terms.
    for (bool bending : {false, true}) {
        SCOPED_TRACE(bending ? "plate" : "membrane");
        World w = heap_on_drum(bending);
        w.wall("drum").membrane()->pressure = 50.0;
        w.prepare();
        w.start_energy_tracking();
        w.run(8000);
        const EnergyBudget e = w.energy();
        EXPECT_GT(w.wall_contact_count(), 10u);
        EXPECT_GT(e.pressure, 0.0);
        EXPECT_GT(e.membrane_strain, 0.0);
        EXPECT_GT(e.membrane_damping, 0.0);
        const double scale = e.body + e.pressure;
        EXPECT_LT(std::abs(e.coupling), 1e-3 * scale) << budget(e);
        EXPECT_LT(std::abs(e.imbalance()), 1e-3 * scale) << budget(e);
    }
}

TEST(MembraneWorld, BitwiseOnAnyThreadCountAndAcrossACheckpoint) {
    for (bool bending : {false, true}) {
        SCOPED_TRACE(bending ? "plate" : "membrane");
        omp_set_num_threads(1);
        World a = heap_on_drum(bending);
        a.prepare();
        a.run(3000);
        std::stringstream saved;
        a.save_state(saved);
        a.run(3000);
        omp_set_num_threads(2);
        World b = heap_on_drum(bending);
        b.prepare();
        b.run(6000);
        World c = heap_on_drum(bending);
        c.load_state(saved, "drum checkpoint");
        c.run(3000);
        omp_set_num_threads(1);
        EXPECT_GT(a.wall_contact_count(), 10u);
        EXPECT_EQ(drum_hash(a), drum_hash(b));
        EXPECT_EQ(drum_hash(a), drum_hash(c));
        EXPECT_EQ(a.wall("drum").force(), c.wall("drum").force());
    }
}

TEST(MembraneWorld, TiedNodesMoveWithTheirWall) {
    // A sleeve whose top ring is tied to a rising disc: the ring rises with it, exactly.
    LinearParams lin = LinearParams::from_stiffness(1e4, 1e4 / 1.5, 0.3);
    World w = make_world(lin, 1e-3);
    SleeveMesh s = sleeve_mesh({0, 0, 0}, {0, 0, 1}, 0.02, 0.04, 16, 4);
    MembraneWall sleeve(Membrane("sleeve", s.nodes, s.triangles, {1e6, 0.3, 1e-3, 1000, 0.1}));
    const std::size_t cap = w.add_wall(Wall("cap", DiscWall{{0, 0, 0.04}, {0, 0, 1}, 0.02}, 1));
    const std::size_t base = w.add_wall(Wall("base", DiscWall{{0, 0, 0}, {0, 0, 1}, 0.02}, 1));
    for (std::uint32_t i : s.top) sleeve.tie(i, {cap});
    for (std::uint32_t i : s.bottom) sleeve.tie(i, {base});
    w.add_wall(Wall("sleeve", std::move(sleeve), 1));
    w.add_sphere({0, 0, 0.02}, 0.005, 0);
    w.wall("cap").set_velocity({0, 0, 0.01});
    w.wall("sleeve").membrane()->pressure = 1e3;
    w.prepare();
    w.start_energy_tracking();
    w.run(1000);
    const Membrane& m = membrane_of(w, "sleeve");
    // The cap's work through the ring and the pressure's go into the sleeve's strain, its
    // motion and its dampers.
    const EnergyBudget e = w.energy();
    EXPECT_GT(e.boundary, 0.0);
    EXPECT_GT(e.pressure, 0.0);
    EXPECT_LT(std::abs(e.imbalance()), 1e-3 * (e.boundary + e.pressure)) << budget(e);
    const double rise = std::get<DiscWall>(w.wall("cap").shape()).centre.z - 0.04;
    EXPECT_GT(rise, 0.0);
    for (std::uint32_t i : s.top) EXPECT_NEAR(m.pos[i].z - s.nodes[i].z, rise, 1e-15);
    for (std::uint32_t i : s.bottom) EXPECT_EQ(m.pos[i], s.nodes[i]);
    // Stretched axially, the sleeve pulls the cap back.
    EXPECT_GT(m.strain_energy(), 0.0);
}

} // namespace
