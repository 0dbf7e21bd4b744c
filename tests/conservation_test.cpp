// Conservation laws and equilibrium: energy of undamped collisions, a column's weight on its
// floor, the magnitude of a shear force under rigid rotation, local damping bringing rest.

#include "grainlab/math/random.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

using namespace grainlab::test;

TEST(Conservation, UndampedCollisionsKeepEnergy) {
    const double r = 0.002, kn = 1e5, side = 0.02;
    World w = make_world(LinearParams::from_stiffness(kn, 0.0, 0.0), 0.5 * r);
    for (auto [p, n] : {std::pair{Vec3{0, 0, 0}, Vec3{1, 0, 0}},
                        {Vec3{side, 0, 0}, Vec3{-1, 0, 0}},
                        {Vec3{0, 0, 0}, Vec3{0, 1, 0}},
                        {Vec3{0, side, 0}, Vec3{0, -1, 0}},
                        {Vec3{0, 0, 0}, Vec3{0, 0, 1}},
                        {Vec3{0, 0, side}, Vec3{0, 0, -1}}}) {
        w.add_wall(Wall("wall" + std::to_string(w.walls().size()), PlaneWall{p, n}, 1));
    }
    grainlab::math::Random rng(7);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) {
                w.add_sphere({(i + 1) * side / 4, (j + 1) * side / 4, (k + 1) * side / 4}, r, 0);
                w.particles().vel.back() = {rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5),
                                            rng.uniform(-0.5, 0.5)};
            }
    const double m = sphere_mass(r, 2650.0);
    use_fixed_step(w, 0.02 * std::sqrt(m / kn));
    w.prepare();
    const double e0 = w.kinetic_energy() + w.strain_energy();
    std::size_t collisions = 0;
    for (int s = 0; s < 100000; ++s) {
        w.step();
        collisions += w.contact_count() + w.wall_contact_count();
    }
    const double e1 = w.kinetic_energy() + w.strain_energy();
    EXPECT_GT(collisions, 1000u); // the spheres really did collide
    EXPECT_LT(std::fabs(e1 - e0) / e0, 1e-4);
}

TEST(Equilibrium, ColumnLoadsTheFloorWithItsWeight) {
    const double r = 0.005, g = 9.81;
    LinearParams lin = LinearParams::from_stiffness(1e6, 1e6, 0.5);
    lin.damp_normal = 0.3;
    World w = make_world(lin, 0.5 * r);
    w.settings().gravity = {0, 0, -g};
    w.settings().local_damping = 0.7;
    w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, 1));
    double weight = 0.0;
    for (int k = 0; k < 10; ++k) {
        w.add_sphere({0, 0, r + 2.0 * r * k}, r, 0);
        weight += sphere_mass(r, 2650.0) * g;
    }
    w.prepare();
    w.run(40000);
    EXPECT_NEAR(w.wall("floor").force().z / -weight, 1.0, 1e-3);
    EXPECT_NEAR(w.wall("floor").normal_force() / weight, 1.0, 1e-3);
}

namespace {
/// Two touching spheres with a shear force built up by a tangential slide, then turned rigidly
/// about `axis` through their midpoint by a quarter turn. Returns initial and final shear force.
std::pair<Vec3, Vec3> rotate_sheared_pair(const Vec3& axis) {
    const double r = 0.001, kn = 1e4;
    // So heavy that the contact forces do not disturb the prescribed rigid motion measurably.
    World w = make_world(LinearParams::from_stiffness(kn, kn, 10.0), 0.5 * r, 1e15);
    use_fixed_step(w, 1e-5);
    w.add_sphere({-r + 1e-6, 0, 0}, r, 0);
    w.add_sphere({r - 1e-6, 0, 0}, r, 0);
    w.prepare();
    auto& p = w.particles();
    const std::size_t a = p.index_of(0), b = p.index_of(1);
    for (int k = 0; k < 10; ++k) { // slide b along y
        p.vel[a] = {}, p.vel[b] = {0, 1e-3, 0};
        w.step();
    }
    const Vec3 before = w.shear_force(0, 1);
    const double omega = 1.0, turn = std::numbers::pi / 2;
    const int steps = static_cast<int>(turn / (omega * 1e-5));
    for (int k = 0; k < steps; ++k) {
        const Vec3 centre = 0.5 * (p.pos[a] + p.pos[b]);
        for (std::size_t i : {a, b}) {
            p.vel[i] = grainlab::math::cross(omega * axis, p.pos[i] - centre);
            p.angvel[i] = omega * axis;
        }
        w.step();
    }
    return {before, w.shear_force(0, 1)};
}
} // namespace

TEST(Conservation, RigidlyRotatedPairKeepsItsShearForce) {
    // Turning about z carries the pair's normal from x to y: the shear force (along y) must turn
    // with it, to −x, keeping its magnitude.
    auto [before, after] = rotate_sheared_pair({0, 0, 1});
    ASSERT_GT(grainlab::math::norm(before), 0.0);
    EXPECT_NEAR(grainlab::math::norm(after) / grainlab::math::norm(before), 1.0, 2e-5);
    EXPECT_NEAR(after.x / grainlab::math::norm(before), 1.0, 1e-3); // −y turned to +x
    // Twisting about the normal itself (x) carries −y to −z.
    auto [b2, a2] = rotate_sheared_pair({1, 0, 0});
    EXPECT_NEAR(grainlab::math::norm(a2) / grainlab::math::norm(b2), 1.0, 2e-5);
    EXPECT_NEAR(a2.z / grainlab::math::norm(b2), -1.0, 1e-3);
}

namespace {
/// Two layers of frictionless spheres without dashpots dropped into a box: only local damping
/// can dissipate. Returns (peak, final) kinetic energy after `steps`.
std::pair<double, double> settle(double alpha, int steps) {
    const double r = 0.002, g = 9.81, side = 0.02;
    World w = make_world(LinearParams::from_stiffness(1e5, 1e5 / 1.5, 0.0), 0.5 * r);
    w.settings().gravity = {0, 0, -g};
    w.settings().local_damping = alpha;
    w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, 1));
    w.add_wall(Wall("x0", PlaneWall{{0, 0, 0}, {1, 0, 0}}, 1));
    w.add_wall(Wall("x1", PlaneWall{{side, 0, 0}, {-1, 0, 0}}, 1));
    w.add_wall(Wall("y0", PlaneWall{{0, 0, 0}, {0, 1, 0}}, 1));
    w.add_wall(Wall("y1", PlaneWall{{0, side, 0}, {0, -1, 0}}, 1));
    grainlab::math::Random rng(3);
    for (int k = 0; k < 2; ++k)
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                // Drawn in a fixed order (the order of a call's arguments is the compiler's).
                const Vec3 at{(i + 0.5) * side / 4 + rng.uniform(-1e-4, 1e-4),
                              (j + 0.5) * side / 4 + rng.uniform(-1e-4, 1e-4), r + k * 2.4 * r};
                w.add_sphere(at, r * rng.uniform(0.8, 1.0), 0);
            }
    w.prepare();
    double peak = 0.0;
    for (int s = 0; s < steps; ++s) {
        w.step();
        peak = std::max(peak, w.kinetic_energy());
    }
    return {peak, w.kinetic_energy()};
}
} // namespace

// The frictionless packing rearranges in bursts for a while after it lands (grains sliding into
// a denser place); once none is left it is at rest: its kinetic energy a millionth of the fall's.
TEST(Damping, LocalDampingBringsASettlingPackingToRest) {
    const auto [peak, last] = settle(0.7, 150000);
    EXPECT_GT(peak, 1e-6);        // it really fell (J)
    EXPECT_LT(last, 1e-6 * peak); // and came to rest
    const auto [peak0, last0] = settle(0.0, 80000);
    EXPECT_GT(last0, 0.1 * peak0); // without damping nothing dissipates
}

namespace {
/// A frictionless cubic block of 4 × 4 × 4 spheres squeezed by 1 % of their radius between
/// neighbours and against six fixed walls, moved randomly by 0.1 % of the radius, with normal
/// dashpots of critical-damping ratio `zeta`, no local damping, on the automatic time step.
/// Returns the largest kinetic-plus-strain energy over `steps` relative to the first, and the
/// last kinetic energy relative to the largest.
std::pair<double, double> squeezed_block(double zeta, int steps) {
    const double r = 0.002, s = 2.0 * r * 0.99, side = 4.0 * s;
    LinearParams p = LinearParams::from_stiffness(1e5, 1e5 / 1.5, 0.5);
    p.damp_normal = zeta;
    World w = make_world(p, 0.5 * r);
    for (auto [at, n] : {std::pair{Vec3{0, 0, 0}, Vec3{1, 0, 0}},
                         {Vec3{side, 0, 0}, Vec3{-1, 0, 0}},
                         {Vec3{0, 0, 0}, Vec3{0, 1, 0}},
                         {Vec3{0, side, 0}, Vec3{0, -1, 0}},
                         {Vec3{0, 0, 0}, Vec3{0, 0, 1}},
                         {Vec3{0, 0, side}, Vec3{0, 0, -1}}})
        w.add_wall(Wall("wall" + std::to_string(w.walls().size()), PlaneWall{at, n}, 1));
    grainlab::math::Random rng(11);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k) {
                const double dx = rng.uniform(-1e-3, 1e-3) * r, dy = rng.uniform(-1e-3, 1e-3) * r,
                             dz = rng.uniform(-1e-3, 1e-3) * r;
                w.add_sphere({(i + 0.5) * s + dx, (j + 0.5) * s + dy, (k + 0.5) * s + dz}, r, 0);
            }
    w.prepare();
    const double e0 = w.kinetic_energy() + w.strain_energy();
    double most = e0, most_kinetic = 0.0;
    for (int n = 0; n < steps; ++n) {
        w.step();
        most = std::max(most, w.kinetic_energy() + w.strain_energy());
        most_kinetic = std::max(most_kinetic, w.kinetic_energy());
    }
    return {most / e0, w.kinetic_energy() / most_kinetic};
}
} // namespace

// A passive packing's energy can only fall: a time step beyond the stability limit of its
// dashpots would make the mode that alternates every step grow instead. Each of the 64 spheres
// has up to six contacts, whose dashpots act on it together: on the automatic step the energy
// must not rise (beyond the leapfrog's measure of it, 1e-4 here) and the motion must die out for
// critical-damping ratios up to 1 (contact-models.md, "Stability with dashpots"; the lab sand's
// consolidation in tests/triaxial_test.cpp is the case that the limit taken per contact failed).
TEST(Damping, DashpotsOfAnyRatioStayStableOnTheAutomaticStep) {
    for (const double zeta : {0.1, 0.3, 0.6, 1.0}) {
        const auto [most, last] = squeezed_block(zeta, 20000);
        EXPECT_LE(most, 1.0 + 1e-4) << "ζ = " << zeta;
        EXPECT_LT(last, 1e-3) << "ζ = " << zeta;
    }
}
