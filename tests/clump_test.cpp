// Rigid clumps (docs/clumps.md): mass properties of the union against exact values, torque-free
// rotation of an asymmetric body, a clump resting on a plane, contact exclusion, determinism.

#include "grainlab/base/errors.hpp"
#include "grainlab/math/random.hpp"
#include "grainlab/shapes/union_properties.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>
#include <numbers>
#include <omp.h>
#include <sstream>

using namespace grainlab;
using namespace grainlab::test;
using shapes::clump_geometry;
using shapes::union_properties;

namespace {
constexpr double pi = std::numbers::pi;

/// Exact volume and moments of two equal spheres (radius r, centres at z = ±d/2): every slice
/// across the axis is a disc of radius max(ρ1, ρ2), integrated here by Simpson's rule on 2e5
/// intervals (error far below the tolerances).
struct Exact {
    double volume, axial, transverse;
};
Exact two_spheres(double r, double d) {
    const double a = -0.5 * d - r, b = 0.5 * d + r;
    const int n = 200000;
    const double h = (b - a) / n;
    Exact e{0, 0, 0};
    for (int k = 0; k <= n; ++k) {
        const double z = a + k * h;
        auto disc2 = [&](double zc) { return std::max(0.0, r * r - (z - zc) * (z - zc)); };
        const double rho2 = std::max(disc2(-0.5 * d), disc2(0.5 * d));
        const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
        e.volume += w * pi * rho2;
        e.axial += w * 0.5 * pi * rho2 * rho2;
        e.transverse += w * (0.25 * pi * rho2 * rho2 + pi * rho2 * z * z);
    }
    e.volume *= h / 3, e.axial *= h / 3, e.transverse *= h / 3;
    return e;
}

ContactModel stiff_linear(double kn) {
    LinearParams p = LinearParams::from_stiffness(kn, kn / 1.5, 0.5);
    return p;
}
} // namespace

TEST(ClumpMass, TwoOverlappingSpheresMatchTheExactUnion) {
    const double r = 0.01, d = 0.012; // overlapping by 8 mm
    const Exact e = two_spheres(r, d);
    // The lens formula as a check of the exact values themselves (docs/triaxial.md).
    const double lens = pi * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12.0;
    ASSERT_NEAR(e.volume, 2 * 4.0 / 3.0 * pi * r * r * r - lens, 1e-12 * e.volume);

    const auto u = union_properties({{0, 0, -0.5 * d}, {0, 0, 0.5 * d}}, {r, r});
    EXPECT_NEAR(u.volume, e.volume, 1e-3 * e.volume);
    EXPECT_NEAR(u.centroid.z, 0.0, 1e-4 * r);
    EXPECT_NEAR(u.inertia[8], e.axial, 2e-3 * e.axial);
    EXPECT_NEAR(u.inertia[0], e.transverse, 2e-3 * e.transverse);
    EXPECT_NEAR(u.inertia[4], e.transverse, 2e-3 * e.transverse);
    EXPECT_NEAR(u.inertia[1], 0.0, 1e-4 * e.transverse);
    // Summing the pebbles would overstate the volume by the lens: 12 % here.
    EXPECT_GT(2 * 4.0 / 3.0 * pi * r * r * r / u.volume, 1.1);
}

TEST(ClumpMass, EightSpheresAtTheCornersOfACubeMatchTheSumOfSpheres) {
    const double r = 0.004, a = 0.005; // centres at (±a, ±a, ±a), apart by 2a > 2r
    std::vector<Vec3> c;
    for (int k = 0; k < 8; ++k) c.push_back({k & 1 ? a : -a, k & 2 ? a : -a, k & 4 ? a : -a});
    const std::vector<double> radius(8, r);
    const double v1 = 4.0 / 3.0 * pi * r * r * r;
    const double i_exact = 8 * (0.4 * v1 * r * r + v1 * 2 * a * a); // per unit density
    const auto u = union_properties(c, radius);
    EXPECT_NEAR(u.volume, 8 * v1, 1e-3 * 8 * v1);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(u.inertia[4 * i], i_exact, 2e-3 * i_exact);
    EXPECT_NEAR(u.inertia[1], 0.0, 1e-4 * i_exact);

    // In the clump geometry the pebbles sit about the centroid and the moments are principal.
    const ClumpGeometry g = clump_geometry(c, radius);
    EXPECT_NEAR(g.inertia_per_density.x, i_exact, 2e-3 * i_exact);
    for (const Vec3& p : g.centre) EXPECT_NEAR(math::norm(p), std::sqrt(3.0) * a, 1e-6 * a);
    // The exact sum for pebbles that do not overlap.
    const shapes::PlacedClump exact = shapes::disjoint_clump(c, radius);
    EXPECT_NEAR(exact.geometry.volume, 8 * v1, 1e-15);
    EXPECT_NEAR(exact.geometry.inertia_per_density.z, i_exact, 1e-12 * i_exact);
    EXPECT_THROW(shapes::disjoint_clump({{0, 0, 0}, {0.001, 0, 0}}, {r, r}), SetupError);
    // Its pose puts the pebbles back where they were given.
    for (std::size_t k = 0; k < 8; ++k) {
        const Vec3 x = exact.centroid + math::rotate(exact.orientation, exact.geometry.centre[k]);
        EXPECT_NEAR(math::norm(x - c[k]), 0.0, 1e-15);
    }
}

TEST(ClumpMass, PrincipalFrameOfAnAsymmetricBody) {
    // Three pebbles off any axis: the body-frame moments ascend, the pebbles keep their
    // distances, and turning them back reproduces the tensor's invariants.
    const std::vector<Vec3> c{{0.001, 0.002, 0.0}, {0.011, 0.004, 0.003}, {0.004, 0.012, -0.002}};
    const std::vector<double> r{0.004, 0.003, 0.0025};
    const auto u = union_properties(c, r);
    const ClumpGeometry g = clump_geometry(c, r);
    EXPECT_LT(g.inertia_per_density.x, g.inertia_per_density.y);
    EXPECT_LT(g.inertia_per_density.y, g.inertia_per_density.z);
    const double trace = u.inertia[0] + u.inertia[4] + u.inertia[8];
    EXPECT_NEAR(g.inertia_per_density.x + g.inertia_per_density.y + g.inertia_per_density.z, trace,
                1e-9 * trace);
    for (std::size_t k = 0; k < 3; ++k)
        EXPECT_NEAR(math::norm(g.centre[k]), math::norm(c[k] - u.centroid), 1e-12);
}

namespace {
/// An asymmetric clump of three pebbles, free of contacts and gravity.
World spinning_clump(const Vec3& w0) {
    World w = make_world(stiff_linear(1e5), 1e-3);
    const ClumpGeometry g =
        clump_geometry({{0, 0, 0}, {0.012, 0, 0}, {0.002, 0.007, 0}}, {0.005, 0.004, 0.003});
    w.add_clump(g, {0, 0, 0}, math::from_axis_angle({0.6, 0, 0.8}, 0.3), 0);
    w.clumps().angvel[0] = w0;
    const Vec3 I = w.clumps().inertia[0];
    const Quat q = w.clumps().orientation[0];
    const Vec3 wb = math::rotate_inverse(q, w0);
    w.clumps().angmom[0] = math::rotate(q, {I.x * wb.x, I.y * wb.y, I.z * wb.z});
    use_fixed_step(w, 1e-5);
    w.prepare();
    return w;
}
/// Euler's equations of the torque-free body in its principal frame, I ω̇ = (I ω) × ω, by
/// classical Runge–Kutta with a step far below the engine's: the reference motion.
Vec3 euler_reference(Vec3 w, const Vec3& I, double t, double h) {
    auto rate = [&](const Vec3& v) {
        return Vec3{(I.y - I.z) * v.y * v.z / I.x, (I.z - I.x) * v.z * v.x / I.y,
                    (I.x - I.y) * v.x * v.y / I.z};
    };
    const int n = static_cast<int>(std::lround(t / h));
    for (int k = 0; k < n; ++k) {
        const Vec3 k1 = rate(w), k2 = rate(w + 0.5 * h * k1), k3 = rate(w + 0.5 * h * k2);
        const Vec3 k4 = rate(w + h * k3);
        w += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    return w;
}
} // namespace

TEST(ClumpMotion, TorqueFreeRotationConservesEnergyAndAngularMomentum) {
    // ω off every principal axis: the body tumbles (the intermediate axis is unstable), so
    // ω changes a lot while L and the energy must not.
    World w = spinning_clump({3.0, 20.0, 1.0});
    const double e0 = w.kinetic_energy();
    const auto& c = w.clumps();
    const Vec3 l0 = c.angmom[0], I = c.inertia[0];
    const Vec3 wb0 = math::rotate_inverse(c.orientation[0], c.angvel[0]);
    double w_change = 0.0;
    for (int k = 0; k < 100; ++k) {
        w.run(1000);
        w_change =
            std::max(w_change, math::norm(c.angvel[0] - math::rotate(c.orientation[0], wb0)));
    }
    EXPECT_GT(w_change, 5.0); // it did tumble
    // The scheme carries L itself: without torque it cannot change at all.
    EXPECT_EQ(c.angmom[0], l0);
    EXPECT_NEAR(w.kinetic_energy(), e0, 1e-6 * e0);
    // The body-frame ω at the last half step against Euler's equations: the orientation was
    // integrated right (a wrong q would turn L into the wrong body components).
    const Vec3 wb = math::rotate_inverse(c.orientation[0], c.angvel[0]);
    const Vec3 ref = euler_reference(wb0, I, 1.0 - 0.5e-5, 1e-6);
    EXPECT_LT(math::norm(wb - ref), 1e-4 * math::norm(ref));
    EXPECT_EQ(w.contact_count(), 0u); // its own pebbles overlap but never touch
}

TEST(ClumpMotion, PebblesFollowTheBodyRigidly) {
    World w = spinning_clump({3.0, 20.0, 1.0});
    const auto& p = w.particles();
    // By ID: the engine re-sorts its arrays.
    auto at = [&](ParticleId id) { return p.index_of(id); };
    auto dist = [&](int a, int b) { return math::norm(p.pos[at(a)] - p.pos[at(b)]); };
    const double d01 = dist(0, 1), d02 = dist(0, 2);
    w.run(20000);
    EXPECT_NEAR(dist(0, 1), d01, 1e-12);
    EXPECT_NEAR(dist(0, 2), d02, 1e-12);
    // v_k = v_c + ω × (x_k − x_c)
    const auto& c = w.clumps();
    for (int k = 0; k < 3; ++k) {
        const Vec3 v = c.vel[0] + math::cross(c.angvel[0], p.pos[at(k)] - c.pos[0]);
        EXPECT_NEAR(math::norm(p.vel[at(k)] - v), 0.0, 1e-12);
    }
}

TEST(ClumpMotion, ClumpAtRestOnAPlaneLoadsItWithItsWeight) {
    World w = make_world(stiff_linear(2e5), 5e-4);
    w.settings().gravity = {0, 0, -9.81};
    w.settings().local_damping = 0.7;
    const ClumpGeometry g =
        clump_geometry({{-0.004, 0, 0}, {0.004, 0, 0}, {0, 0.004, 0.003}}, {0.005, 0.005, 0.004});
    w.add_clump(g, {0, 0, 0.0062}, math::from_axis_angle({1, 0, 0}, 0.2), 0);
    w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, 1));
    w.prepare();
    w.run(60000);
    const double weight = w.clumps().mass[0] * 9.81;
    EXPECT_NEAR(w.clumps().mass[0], 2650.0 * g.volume, 1e-12);
    EXPECT_NEAR(w.wall("floor").force().z, -weight, 1e-4 * weight);
    EXPECT_NEAR(std::fabs(w.wall("floor").force().x), 0.0, 1e-4 * weight);
    EXPECT_LT(math::norm(w.clumps().vel[0]), 1e-6);
    EXPECT_GE(w.wall_contact_count(), 1u);
}

TEST(ClumpMotion, SameBitsOnOneAndTwoThreads) {
    auto run = [](int threads) {
        omp_set_num_threads(threads);
        World w = make_world(stiff_linear(2e5), 5e-4);
        w.settings().gravity = {0, 0, -9.81};
        w.settings().parallel_min_particles = 1;
        const ClumpGeometry g = clump_geometry({{-0.004, 0, 0}, {0.004, 0, 0}}, {0.005, 0.005});
        math::Random rng(3);
        for (int k = 0; k < 40; ++k) {
            const Vec3 x{0.03 * (k % 4), 0.03 * ((k / 4) % 4), 0.01 + 0.012 * (k / 16)};
            w.add_clump(g, x, math::from_axis_angle({0, 0, 1}, rng.uniform() * 3), 0);
            w.add_sphere(x + Vec3{0.015, 0.015, 0.0}, 0.004, 0);
        }
        w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, 1));
        w.prepare();
        w.run(3000);
        return w.state_hash();
    };
    const auto one = run(1), two = run(2);
    omp_set_num_threads(1);
    EXPECT_EQ(one, two);
}

TEST(ClumpMotion, SettlingClumpsAndSpheresBalanceTheirEnergy) {
    // Clumps and spheres fall into a box with friction, dashpots and local damping: gravity's
    // work equals what is held plus what was dissipated (docs/contact-models.md), the clumps'
    // rotation included.
    const double r = 0.002, side = 0.02;
    World w = damped_box(r, side);
    const ClumpGeometry g = clump_geometry({{-0.8 * r, 0, 0}, {0.8 * r, 0, 0}}, {r, 0.8 * r});
    math::Random rng(5);
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                const Vec3 x{(i + 0.5) * side / 3, (j + 0.5) * side / 3, 1.5 * r + k * 3 * r};
                if ((i + j + k) % 2)
                    w.add_clump(g, x, math::from_axis_angle({0, 0, 1}, rng.uniform() * 3), 0);
                else
                    w.add_sphere(x, r * rng.uniform(0.8, 1.0), 0);
            }
    w.settings().domain = Box{{-side, -side, -side}, {2 * side, 2 * side, 2 * side}};
    use_fixed_step(w, 0.1 * std::sqrt(sphere_mass(0.8 * r, 2650.0) / 1e5));
    w.prepare();
    w.start_energy_tracking();
    w.run(100000);
    const EnergyBudget e = w.energy();
    EXPECT_GT(e.body, 0.0);
    EXPECT_GT(e.slip + e.dashpot + e.damping, 0.5 * e.body);
    EXPECT_LT(e.kinetic, 1e-2 * e.body); // nearly at rest
    EXPECT_LT(std::fabs(e.imbalance()), 5e-3 * (e.body + e.initial));
}

TEST(ClumpMotion, CheckpointContinuesBitForBit) {
    auto build = [] {
        World w = make_world(stiff_linear(2e5), 5e-4);
        w.settings().gravity = {0, 0, -9.81};
        w.settings().reorder_interval = 1; // re-sort (and renumber the clumps) at every rebuild
        const ClumpGeometry g = clump_geometry({{-0.004, 0, 0}, {0.004, 0, 0}}, {0.005, 0.004});
        for (int k = 0; k < 12; ++k)
            w.add_clump(g, {0.02 * (k % 3), 0.02 * ((k / 3) % 2), 0.006 + 0.011 * (k / 6)},
                        math::from_axis_angle({0, 0, 1}, 0.5 * k), 0);
        w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, 1));
        w.prepare();
        return w;
    };
    World a = build();
    a.run(2000);
    std::stringstream state;
    a.save_state(state);
    a.run(2000);
    World b = build();
    b.load_state(state, "clump checkpoint");
    b.run(2000);
    EXPECT_EQ(a.state_hash(), b.state_hash());
    EXPECT_GT(a.rebuild_count(), 2u);
    for (std::size_t k = 0; k < a.clumps().size(); ++k) {
        EXPECT_EQ(a.clumps().orientation[k], b.clumps().orientation[k]);
        EXPECT_EQ(a.clumps().id[k], b.clumps().id[k]);
    }
}

TEST(ClumpMotion, GrowingAClumpKeepsItsAngularVelocity) {
    // Radius expansion scales a clump about its centroid: V ∝ s³, I ∝ s⁵, and ω is kept (as
    // for a sphere), so the angular momentum grows by s⁵.
    World w = spinning_clump({3.0, 20.0, 1.0});
    const auto& c = w.clumps();
    const Vec3 w0 = c.angvel[0], l0 = c.angmom[0], i0 = c.inertia[0];
    const double v0 = c.volume[0];
    w.scale_radii(1.1);
    EXPECT_NEAR(c.volume[0], v0 * std::pow(1.1, 3), 1e-12 * v0);
    EXPECT_NEAR(c.inertia[0].x, i0.x * std::pow(1.1, 5), 1e-12 * i0.x);
    EXPECT_NEAR(math::norm(c.angvel[0] - w0), 0.0, 1e-12);
    EXPECT_NEAR(math::norm(c.angmom[0] - std::pow(1.1, 5) * l0), 0.0, 1e-9 * math::norm(l0));
    // The pebbles moved out with their radii: each centre's distance from the centroid grew 10 %.
    EXPECT_NEAR(math::norm(c.offset[0]) / math::norm(spinning_clump({}).clumps().offset[0]), 1.1,
                1e-12);
}

TEST(ClumpMotion, StableAtTheEstimatedCriticalStep) {
    // An elongated clump rocking on a stiff plane without damping, stepped at 0.95 of the
    // clump's critical-step estimate: the energy stays bounded (a step above the true limit
    // grows it exponentially within a few hundred steps).
    WorldSettings s;
    s.skin = 5e-4;
    s.gravity = {0, 0, -9.81};
    World w(s);
    w.contact_models().add_material("grain", 2650.0);
    w.contact_models().add_material("wall", 7800.0);
    w.contact_models().assign("grain", "grain", LinearParams::from_stiffness(1e7, 1e7, 0.0));
    w.contact_models().assign("grain", "wall", LinearParams::from_stiffness(1e7, 1e7, 0.0));
    const ClumpGeometry g =
        clump_geometry({{-0.006, 0, 0}, {0, 0, 0}, {0.006, 0, 0}}, {0.003, 0.003, 0.003});
    w.add_clump(g, {0, 0, 0.003001}, {}, 0); // resting on its three pebbles, 1 µm above
    w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, 1));
    w.clumps().angvel[0] = {0, 3.0, 0};
    const Vec3 I = w.clumps().inertia[0];
    w.clumps().angmom[0] = {0, I.y * 3.0, 0}; // body axes = global at q = 1
    w.prepare();
    const double critical = w.critical_timestep();
    w.settings().timestep.mode = TimestepMode::fixed;
    w.settings().timestep.fixed = 0.95 * critical;
    w.prepare();
    auto energy = [&] { return w.kinetic_energy() + w.strain_energy() + w.gravitational_energy(); };
    const double e0 = energy(), k0 = w.kinetic_energy();
    double e_max = e0;
    int contacts = 0;
    for (int k = 0; k < 20000; ++k) {
        w.step();
        if (k % 10 == 0) e_max = std::max(e_max, energy());
        contacts += w.wall_contact_count() > 0 ? 1 : 0;
    }
    EXPECT_GT(contacts, 100); // steps in contact: some twenty impacts of about ten steps each
    EXPECT_LT(e_max - e0, 0.1 * k0);
}
