// Engine mechanics: determinism across threads and runs, history across rebuilds and re-sorting,
// the broad phase against brute force, the critical time step, density scaling, walls.

#include "grainlab/base/errors.hpp"
#include "grainlab/math/random.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>
#include <omp.h>
#include <sstream>

using namespace grainlab::test;

namespace {
/// 600 polydisperse spheres poured into a cylinder: contacts form, break, lists are rebuilt and
/// re-sorted. Returns the state hash after `steps`. `lin`: the grains' model; `two_materials`:
/// every other sphere is of a second grain material with the same model and density.
World pouring_world(
    LinearParams lin =
        [] {
            LinearParams p = LinearParams::from_modulus(1e7, 1.5, 0.5);
            p.damp_normal = 0.1;
            return p;
        }(),
    bool two_materials = false) {
    World w = make_world(lin, 0.001);
    if (two_materials) {
        auto& t = w.contact_models();
        t.add_material("grain2", 2650.0);
        for (const char* other : {"grain", "grain2", "wall"}) t.assign("grain2", other, lin);
    }
    w.settings().gravity = {0, 0, -9.81};
    w.settings().local_damping = 0.2;
    w.settings().reorder_interval = 2;           // re-sort often, to exercise it
    w.settings().parallel_min_particles = 0;     // threads even for this small set
    w.settings().timestep.steps_per_contact = 0; // a pour: the stability step will do
    w.add_wall(Wall("floor", DiscWall{{0, 0, 0}, {0, 0, 1}, 0.03}, 1));
    w.add_wall(Wall("side", CylinderWall{{0, 0, 0}, {0, 0, 1}, 0.03, 0.3}, 1));
    grainlab::math::Random rng(11);
    int placed = 0;
    for (int k = 0; placed < 600; ++k)
        for (int i = -5; i <= 5; ++i)
            for (int j = -5; j <= 5 && placed < 600; ++j) {
                if (i * i + j * j > 25) continue;
                // Drawn in a fixed order (the order of a call's arguments is the compiler's).
                const Vec3 at{i * 0.0052 + rng.uniform(-1e-4, 1e-4),
                              j * 0.0052 + rng.uniform(-1e-4, 1e-4), 0.003 + k * 0.0052};
                w.add_sphere(at, rng.uniform(0.001, 0.0025), two_materials ? placed % 2 * 2 : 0);
                ++placed;
            }
    return w;
}

std::uint64_t pour(int threads, int steps) {
    omp_set_num_threads(threads);
    World w = pouring_world();
    w.prepare();
    w.run(static_cast<std::uint64_t>(steps));
    EXPECT_GT(w.rebuild_count(), 5u);
    EXPECT_GT(w.contact_count(), 20u);
    return w.state_hash();
}
} // namespace

TEST(Determinism, BitwiseIdenticalForOneAndTwoThreadsAndRepeatedRuns) {
    const std::uint64_t one = pour(1, 6000);
    EXPECT_EQ(one, pour(2, 6000));
    EXPECT_EQ(one, pour(1, 6000));
    omp_set_num_threads(1);
}

TEST(Determinism, ThePlainLinearKernelGivesTheGeneralKernelsBits) {
    // One linear model without critical-damping ratios: the batch loop takes the constants every
    // pair shares as scalars and computes kn, ks from the radii lanes (ForcePass::plain_lanes).
    // A second grain material of the same model sends the same pour through the general kernel,
    // which resolves each pair's constants as it gathers it: the same bits.
    omp_set_num_threads(1);
    LinearParams lin = LinearParams::from_modulus(1e7, 1.5, 0.5);
    lin.visc_normal = 0.05, lin.visc_shear = 0.02; // absolute dashpots are shared constants too
    for (const LinearParams& model : {lin, LinearParams::from_stiffness(3e4, 2e4, 0.5)}) {
        World plain = pouring_world(model), general = pouring_world(model, true);
        plain.prepare(), general.prepare();
        plain.run(12000), general.run(12000);
        EXPECT_GT(plain.contact_count(), 20u);
        EXPECT_EQ(plain.state_hash(), general.state_hash());
    }
}

TEST(Checkpoint, RestoredWorldContinuesBitForBitOnAnyThreadCount) {
    omp_set_num_threads(1);
    World a = pouring_world();
    a.prepare();
    a.run(3000); // mid-pour: moving, touching, re-sorted several times
    std::stringstream saved;
    a.save_state(saved);
    a.run(3000);
    World b = pouring_world(); // built the same way, not prepared
    b.load_state(saved, "test checkpoint");
    omp_set_num_threads(2);
    b.run(3000);
    omp_set_num_threads(1);
    EXPECT_EQ(a.step_count(), b.step_count());
    EXPECT_EQ(a.state_hash(), b.state_hash());
    EXPECT_EQ(a.state_hash(), pour(1, 6000));
    std::stringstream wrong("not a checkpoint at all");
    World c = pouring_world();
    EXPECT_THROW(c.load_state(wrong, "x"), grainlab::SetupError);
}

namespace {
/// The pour with parallel bonds installed mid-way on pairs up to 0.5 mm apart (weak: many break
/// as the pile settles),
/// rolling resistance against the walls and the energy budget tracked.
World bonded_pouring_world() {
    World w = pouring_world();
    use_bonded_models(w);
    return w;
}

World bonded_pour(int threads, int steps, std::stringstream* save_at_half = nullptr) {
    omp_set_num_threads(threads);
    World w = bonded_pouring_world();
    w.prepare();
    w.run(3500);
    EXPECT_GT(w.install_bonds("", "", 5e-4), 100u);
    w.start_energy_tracking();
    for (int k = 0; k < steps; ++k) {
        if (save_at_half && k == steps / 2) w.save_state(*save_at_half);
        w.step();
    }
    return w;
}
} // namespace

TEST(Determinism, BondsCracksAndEnergyAreIdenticalForOneAndTwoThreadsAndAfterRestore) {
    std::stringstream saved;
    const World one = bonded_pour(1, 2000, &saved);
    const World two = bonded_pour(2, 2000);
    EXPECT_GT(one.cracks().size(), 10u);
    EXPECT_EQ(one.state_hash(), two.state_hash());
    EXPECT_EQ(one.cracks().size(), two.cracks().size());
    EXPECT_EQ(one.energy().broken, two.energy().broken);
    EXPECT_EQ(one.energy().slip, two.energy().slip);
    EXPECT_EQ(one.energy().rolling_slip, two.energy().rolling_slip);
    EXPECT_EQ(one.energy().bond_strain, two.energy().bond_strain);

    // Restored at half-way into a world built the same way, on 2 threads.
    omp_set_num_threads(2);
    World r = bonded_pouring_world();
    r.load_state(saved, "bonded checkpoint");
    r.run(1000);
    omp_set_num_threads(1);
    EXPECT_EQ(one.state_hash(), r.state_hash());
    EXPECT_EQ(one.cracks().size(), r.cracks().size());
    EXPECT_EQ(one.intact_bond_count(), r.intact_bond_count());
    EXPECT_EQ(one.energy().imbalance(), r.energy().imbalance());
}

TEST(Checkpoint, AnotherContactModelIsRefusedNamingBoth) {
    omp_set_num_threads(1);
    World a = pouring_world();
    a.prepare();
    a.run(200);
    std::stringstream saved;
    a.save_state(saved);
    World b = bonded_pouring_world(); // parallel bonds between the grains, rrlinear at the walls
    try {
        b.load_state(saved, "run/checkpoint/state.bin");
        FAIL() << "a checkpoint of other contact models was accepted";
    } catch (const grainlab::SetupError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("run/checkpoint/state.bin"), std::string::npos) << m;
        EXPECT_NE(m.find("grain–grain: linear"), std::string::npos) << m;
        EXPECT_NE(m.find("grain–grain: linearpbond"), std::string::npos) << m;
        EXPECT_NE(m.find("grain–wall: rrlinear"), std::string::npos) << m;
    }
}

TEST(History, ShearForceSurvivesRebuildAndReSorting) {
    // Heavy spheres, so that the pair stays in contact while it is sheared.
    World w = make_world(LinearParams::from_stiffness(1e5, 1e5, 10.0), 0.001, 1e12);
    use_fixed_step(w, 1e-6);
    grainlab::math::Random rng(5);
    for (int i = 0; i < 200; ++i) // bystanders scattered on a lattice, in scrambled ID order
        w.add_sphere(static_cast<ParticleId>(1000 - i),
                     {0.005 * (i % 20) + rng.uniform(-1e-3, 1e-3), 0.005 * (i / 20), 0.0}, 0.001,
                     0);
    w.add_sphere(7, {0.0, 0.0, 0.5}, 0.001, 0);
    w.add_sphere(8, {0.0019, 0.0, 0.5}, 0.001, 0);
    w.prepare();
    auto& p = w.particles();
    for (int k = 0; k < 20; ++k) {
        p.vel[p.index_of(8)] = {0, 0.01, 0};
        w.step();
    }
    const Vec3 before = w.shear_force(7, 8);
    ASSERT_GT(grainlab::math::norm(before), 0.0);
    EXPECT_EQ(w.shear_force(8, 7), -before); // seen from the other side
    const std::size_t index_before = p.index_of(7);
    for (ParticleId id : {7, 8}) p.pos[p.index_of(id)].z -= 0.8; // rigidly, below the others
    w.rebuild_contacts(true);                                    // re-sorts the arrays
    EXPECT_NE(p.index_of(7), index_before);                      // the arrays really moved
    EXPECT_EQ(w.shear_force(7, 8), before);
    w.rebuild_contacts(false);
    EXPECT_EQ(w.shear_force(7, 8), before);
    // Spheres added to the running world (a membrane placed on a test) keep the others'
    // history: the pair's shear force survives the preparation that lists the newcomers.
    for (int i = 0; i < 5; ++i) w.add_sphere({0.1 + 0.01 * i, 0.1, 0.0}, 0.001, 0);
    w.prepare();
    EXPECT_EQ(w.shear_force(7, 8), before);
}

TEST(Detection, APairFromBeyondTheNearMarginTouchesAtTheStepItsGapCloses) {
    // Two 1 mm spheres 0.80005 mm apart closing at 2 m/s, skin 1 mm: the pair is in the Verlet
    // list but beyond the near margin (a twentieth of the skin), so the force pass does not read
    // it at first. It must still touch at step 4001, the first whose gap 0.80005 mm − 2 m/s × n
    // × 0.1 µs is negative, with no rebuild of the Verlet list, and rebound elastically.
    World w = make_world(LinearParams::from_stiffness(1e5, 1e5, 0.5), 0.001);
    use_fixed_step(w, 1e-7);
    w.add_sphere(1, {0.0, 0.0, 0.0}, 0.001, 0);
    w.add_sphere(2, {0.00280005, 0.0, 0.0}, 0.001, 0);
    w.prepare();
    auto& p = w.particles();
    p.vel[p.index_of(1)] = {1.0, 0.0, 0.0};
    p.vel[p.index_of(2)] = {-1.0, 0.0, 0.0};
    ASSERT_EQ(w.candidate_pair_count(), 1u);
    EXPECT_EQ(w.near_pair_count(), 0u);
    const std::uint64_t rebuilds = w.rebuild_count();
    const std::size_t draws = w.near_pair_draws();
    std::uint64_t first_touch = 0;
    while (first_touch == 0 && w.step_count() < 5000) {
        w.step();
        if (w.contact_count() != 0) first_touch = w.step_count();
    }
    EXPECT_EQ(first_touch, 4001u);
    EXPECT_EQ(w.rebuild_count(), rebuilds);
    EXPECT_GT(w.near_pair_draws(), draws + 10); // drawn again as the spheres moved
    EXPECT_EQ(w.near_pair_count(), 1u);
    // Half a period of the spring on the reduced mass is 23 µs: 400 steps see them apart again.
    for (int k = 0; k < 400; ++k) w.step();
    EXPECT_EQ(w.contact_count(), 0u);
    EXPECT_NEAR(p.vel[p.index_of(1)].x, -1.0, 1e-3);
    EXPECT_NEAR(p.vel[p.index_of(2)].x, 1.0, 1e-3);
}

TEST(Detection, HierarchicalGridKeepsItsCellsWithinMemory) {
    // A size a billion times below the others would need 10^27 cells on its own level: it shares
    // a coarser one, and the touching pair is still found.
    const std::vector<Vec3> pos{{0, 0, 0}, {0.1, 0.1, 0.1}, {0.1, 0.1, 0.1009}};
    const std::vector<double> rad{1e-3, 1e-3, 1e-12};
    HierarchicalGrid g;
    ASSERT_NO_THROW(g.build(pos, rad, 1e-4));
    EXPECT_LE(static_cast<double>(g.cell_count()), 4.0 * 67108864.0);
    bool found = false;
    g.for_each_candidate(2, pos[2], rad[2], [&](std::uint32_t j) { found = found || j == 1; });
    g.for_each_candidate(1, pos[1], rad[1], [&](std::uint32_t j) { found = found || j == 2; });
    EXPECT_TRUE(found);
    // A particle a kilometre from the rest: refused with a message, not a failed allocation.
    const std::vector<Vec3> far{{0, 0, 0}, {1e3, 1e3, 1e3}};
    const std::vector<double> two{1e-3, 1e-3};
    try {
        g.build(far, two, 1e-4);
        ADD_FAILURE() << "a grid of 10^18 cells was built";
    } catch (const grainlab::SimulationError& e) {
        EXPECT_NE(std::string(e.what()).find("a particle has left the others"), std::string::npos)
            << e.what();
    }
}

TEST(Detection, HierarchicalGridFindsEveryPairOnceForSizeRatio40) {
    grainlab::math::Random rng(9);
    std::vector<Vec3> pos;
    std::vector<double> rad;
    for (int i = 0; i < 3000; ++i) {
        pos.push_back({rng.uniform(0, 0.3), rng.uniform(0, 0.3), rng.uniform(0, 0.3)});
        rad.push_back(i % 100 == 0 ? 0.02 : (i % 10 == 0 ? 0.004 : 0.0005)); // ratio 40
    }
    const double skin = 0.0005;
    HierarchicalGrid g;
    g.build(pos, rad, skin);
    EXPECT_GE(g.level_count(), 5);
    std::vector<std::vector<int>> found(pos.size());
    for (std::uint32_t i = 0; i < pos.size(); ++i)
        g.for_each_candidate(i, pos[i], rad[i], [&](std::uint32_t j) {
            const double reach = rad[i] + rad[j] + skin;
            if (grainlab::math::norm2(pos[j] - pos[i]) < reach * reach)
                found[std::min(i, j)].push_back(static_cast<int>(std::max(i, j)));
        });
    std::size_t brute = 0, got = 0;
    for (std::size_t i = 0; i < pos.size(); ++i) {
        std::sort(found[i].begin(), found[i].end());
        EXPECT_TRUE(std::adjacent_find(found[i].begin(), found[i].end()) == found[i].end())
            << "pair found twice";
        got += found[i].size();
        for (std::size_t j = i + 1; j < pos.size(); ++j) {
            const double reach = rad[i] + rad[j] + skin;
            if (grainlab::math::norm2(pos[j] - pos[i]) < reach * reach) {
                ++brute;
                EXPECT_TRUE(
                    std::binary_search(found[i].begin(), found[i].end(), static_cast<int>(j)));
            }
        }
    }
    EXPECT_EQ(got, brute);
    EXPECT_GT(brute, 100u);
}

TEST(Timestep, AutomaticStepFollowsTheStiffestDegreeOfFreedom) {
    // One sphere resting on a plane: K_z = kn; rotation about x, y: ks R² against I = 0.4 m R²,
    // so Δt = 0.8 · √2 · √(min(m/kn, 0.4 m/ks)) (docs/contact-models.md).
    const double r = 0.002, kn = 1e5, ks = 1e5 / 1.5;
    World w = make_world(LinearParams::from_stiffness(kn, ks, 0.5), 0.001);
    w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, 1));
    w.add_sphere({0, 0, r * 0.999}, r, 0);
    w.prepare();
    const double m = sphere_mass(r, 2650.0);
    const double expected = 0.8 * std::sqrt(2.0) * std::sqrt(std::min(m / kn, 0.4 * m / ks));
    EXPECT_NEAR(w.timestep() / expected, 1.0, 1e-12);
}

TEST(Timestep, DensityScalingKeepsTheRealWeight) {
    // A step ten times the critical one is stable with scaled inertia, and the floor still
    // carries the real weight.
    const double r = 0.002, kn = 1e5, g = 9.81;
    LinearParams lin = LinearParams::from_stiffness(kn, kn, 0.5);
    lin.damp_normal = 0.5;
    World w = make_world(lin, 0.001);
    w.settings().gravity = {0, 0, -g};
    const double m = sphere_mass(r, 2650.0);
    w.settings().timestep.mode = TimestepMode::density_scaled;
    w.settings().timestep.fixed = 10.0 * std::sqrt(m / kn);
    w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, 1));
    w.add_sphere({0, 0, r - m * g / kn}, r, 0);
    w.prepare();
    w.run(5000);
    EXPECT_GT(1.0 / w.particles().inv_mass[0], 10.0 * m); // inertia was scaled
    EXPECT_NEAR(w.wall("floor").force().z / -(m * g), 1.0, 1e-6);
}

TEST(Walls, PlatenStressAndCylinderGeometry) {
    const double r = 0.002, g = 9.81;
    LinearParams lin = LinearParams::from_stiffness(1e5, 1e5, 0.5);
    lin.damp_normal = 0.5;
    World w = make_world(lin, 0.001);
    w.settings().gravity = {0, 0, -g};
    w.add_wall(Wall("disc", DiscWall{{0, 0, 0}, {0, 0, 1}, 0.01}, 1));
    w.add_wall(Wall("rect", RectangleWall{{0.05, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0.01, 0.02}, 1));
    w.add_sphere({0, 0, r}, r, 0);
    w.add_sphere({0.05, 0, r}, r, 0);
    w.prepare();
    w.run(20000);
    const double weight = sphere_mass(r, 2650.0) * g;
    EXPECT_NEAR(w.wall("disc").normal_stress() * std::numbers::pi * 1e-4 / weight, 1.0, 1e-6);
    EXPECT_NEAR(w.wall("rect").normal_stress() * 8e-4 / weight, 1.0, 1e-6);
    EXPECT_EQ(w.wall("disc").contact_count(), 1);

    // Inside of a cylinder: distance to the surface and inward normal.
    CylinderWall c{{0, 0, 0}, {0, 0, 1}, 0.05, 0.1};
    const WallHit h = c.hit({0.03, 0.0, 0.05});
    EXPECT_DOUBLE_EQ(h.distance, 0.02);
    EXPECT_DOUBLE_EQ(h.normal.x, -1.0);
    EXPECT_TRUE(std::isinf(c.hit({0.03, 0.0, 0.2}).distance)); // above its height
    // A growing cylinder's surface moves outward, against its inward normal.
    Wall cyl("c", c, 1);
    cyl.set_radial_velocity(0.1);
    EXPECT_DOUBLE_EQ(cyl.surface_velocity(h, 0).x, 0.1);
    cyl.advance(0.5);
    EXPECT_DOUBLE_EQ(std::get<CylinderWall>(cyl.shape()).radius, 0.1);
}

TEST(Loads, AppliedForceAndMomentAccelerateAFreeSphere) {
    // Newton's second law for a free sphere: a = F/m, α = M/I with I = (2/5) m R².
    const double r = 0.002, rho = 2650.0, dt = 1e-5;
    World w = make_world(LinearParams::from_stiffness(1e5, 1e5, 0.5), 0.001, rho);
    w.settings().domain = Box{{-1, -1, -1}, {1, 1, 1}};
    use_fixed_step(w, dt);
    w.add_sphere({0, 0, 0}, r, 0);
    const Vec3 f{1e-4, -2e-4, 3e-4}, m{1e-7, 0, -2e-7};
    w.particles().set_external_load(0, f, m);
    w.prepare();
    w.run(1000);
    const double mass = sphere_mass(r, rho), inertia = 0.4 * mass * r * r, t = 1000 * dt;
    const auto& p = w.particles();
    EXPECT_NEAR(p.vel[0].y / (f.y / mass * t), 1.0, 1e-12);
    EXPECT_NEAR(p.angvel[0].z / (m.z / inertia * t), 1.0, 1e-12);
    // Leapfrog positions: x = a Δt² (1 + 2 + … + N) = a Δt² N(N+1)/2.
    EXPECT_NEAR(p.pos[0].x / (f.x / mass * dt * dt * 1000.0 * 1001.0 / 2.0), 1.0, 1e-12);
}

namespace {
/// Two spheres on a frictionless floor under gravity, each released from 1.5 times its resting
/// overlap: linear oscillators about the rest, of amplitude half the resting overlap, that never
/// leave the floor. The first sphere is of the grains' material, the second of a third material.
World two_oscillators(double r, double kn, std::vector<double> material_damping) {
    World w = make_world(LinearParams::from_stiffness(kn, kn, 0.0), 0.5 * r);
    auto& t = w.contact_models();
    t.add_material("membrane", 2650.0);
    for (const char* other : {"grain", "membrane", "wall"})
        t.assign("membrane", other, LinearParams::from_stiffness(kn, kn, 0.0));
    w.settings().gravity = {0, 0, -9.81};
    w.settings().material_local_damping = std::move(material_damping);
    w.settings().domain = Box{{-1, -1, -1}, {1, 1, 1}};
    w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, 1));
    const double rest = sphere_mass(r, 2650.0) * 9.81 / kn;
    w.add_sphere({0.0, 0, r - 1.5 * rest}, r, 0);
    w.add_sphere({0.1, 0, r - 1.5 * rest}, r, 2);
    return w;
}
} // namespace

TEST(LocalDamping, EachMaterialLosesItsOwnShareOfTheAmplitudePerHalfCycle) {
    // Local damping α scales the force by (1 − α) while it speeds the sphere up and by (1 + α)
    // while it slows it down, so a linear oscillator's amplitude falls by √((1 − α)/(1 + α)) per
    // half cycle (Cundall 1987; PFC's local damping): 0.5774 at α = 0.5, 1 undamped.
    const double r = 0.005, kn = 1e4, alpha = 0.5;
    World w = two_oscillators(r, kn, {-1.0, -1.0, alpha}); // the grains: local_damping, 0
    const double mass = sphere_mass(r, 2650.0), rest = mass * 9.81 / kn;
    const double period = 2.0 * std::numbers::pi * std::sqrt(mass / kn);
    use_fixed_step(w, period / 2000.0);
    w.prepare();
    // Half a period later each sphere is at its highest: the amplitude above the rest.
    double top[2] = {-1.0, -1.0};
    for (int step = 0; step < 1500; ++step) {
        w.run(1);
        for (int i = 0; i < 2; ++i)
            top[i] = std::max(top[i], w.particles().pos[w.particles().index_of(i)].z);
    }
    const double start = 0.5 * rest, equilibrium = r - rest;
    EXPECT_NEAR((top[0] - equilibrium) / start, 1.0, 1e-3);
    EXPECT_NEAR((top[1] - equilibrium) / start, std::sqrt((1.0 - alpha) / (1.0 + alpha)), 1e-3);
}

namespace {
/// The first oscillator of two_oscillators on a floor that rises at `lift`, the sphere rising
/// with it, damped by α relative to the mean motion `mean`: its highest point above the floor
/// between 2 and 3 undamped periods T0, about its equilibrium, over the start's amplitude (half
/// the resting overlap, below the equilibrium). Local damping makes the quarter cycles towards
/// the equilibrium last T0/(4√(1 − α)) and those away from it T0/(4√(1 + α)), so the third
/// highest point comes at 2.79 T0 for α = 0.5.
double rising_oscillator_top(double lift, const MeanMotion& mean, double alpha) {
    const double r = 0.005, kn = 1e4;
    World w = two_oscillators(r, kn, {-1.0, -1.0, -1.0});
    w.settings().local_damping = alpha;
    w.wall("floor").set_velocity({0, 0, lift});
    w.set_mean_motion(mean);
    const double mass = sphere_mass(r, 2650.0), rest = mass * 9.81 / kn;
    const double period = 2.0 * std::numbers::pi * std::sqrt(mass / kn), dt = period / 2000.0;
    use_fixed_step(w, dt);
    w.prepare();
    for (ParticleId id : {0, 1}) w.set_velocity_on_step(id, {0, 0, lift});
    double top = -1.0;
    for (int step = 1; step <= 6000; ++step) {
        w.run(1);
        if (step > 4000)
            top = std::max(top, w.particles().pos[w.particles().index_of(0)].z -
                                    w.wall("floor").reference_point().z);
    }
    return (top - (r - rest)) / (0.5 * rest);
}
} // namespace

TEST(LocalDamping, ActsOnTheVelocityRelativeToTheMeanMotion) {
    // Galilean invariance: the oscillator of the test above, carried at a steady 5 cm/s (25
    // times its own velocity amplitude) with a mean motion of that velocity, oscillates as the
    // one at rest, which loses √((1 − α)/(1 + α)) per half cycle: its fifth power at the third
    // highest point. Damping the absolute velocity instead, whose sign the carrying
    // fixes, makes the contact a stiffer spring above the equilibrium than below and dissipates
    // nothing: the oscillation keeps its first highest point, √((1 − α)/(1 + α)), and the
    // damping brakes the carrying instead (the drag a boundary's imposed deformation met,
    // docs/contact-models.md).
    const double alpha = 0.5, lift = 0.05, ratio = std::sqrt((1.0 - alpha) / (1.0 + alpha));
    const double at_rest = rising_oscillator_top(0.0, MeanMotion{}, alpha);
    EXPECT_NEAR(at_rest / std::pow(ratio, 5), 1.0, 1e-3);
    MeanMotion carried;
    carried.velocity = {0, 0, lift};
    EXPECT_NEAR(rising_oscillator_top(lift, carried, alpha) / at_rest, 1.0, 1e-3);
    EXPECT_NEAR(rising_oscillator_top(lift, MeanMotion{}, alpha) / ratio, 1.0, 1e-3);
}

TEST(LocalDamping, MaterialEntriesOfTheWorldsDampingChangeNoBit) {
    World none = two_oscillators(0.005, 1e4, {});
    World all = two_oscillators(0.005, 1e4, {-1.0, -1.0, -1.0});
    none.settings().local_damping = all.settings().local_damping = 0.3;
    none.run(500), all.run(500);
    EXPECT_EQ(none.state_hash(), all.state_hash());
    World other = two_oscillators(0.005, 1e4, {-1.0, -1.0, 0.6});
    other.settings().local_damping = 0.3;
    other.run(500);
    EXPECT_NE(other.state_hash(), none.state_hash());
}
