// Contact bonds and parallel bonds against their analytic strengths and stiffnesses
// (docs/contact-models.md). The spheres are made so heavy that contact forces do not change their
// prescribed motion: the bond then sees an exactly known displacement history.

#include "grainlab/base/errors.hpp"
#include "grainlab/engine/contact_laws.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

using namespace grainlab::test;

namespace {

constexpr double r = 0.005;
constexpr double heavy = 1e15; // density [kg/m³]: the motion is prescribed
constexpr double kn = 1e6, ks = 5e5;

/// Two touching spheres along x with prescribed velocities and angular velocities, bonded.
World bonded_pair(const ContactModel& model, double overlap, const Vec3& v2, const Vec3& w1,
                  const Vec3& w2, double dt) {
    World w = make_world(model, 0.5 * r, heavy);
    use_fixed_step(w, dt);
    w.settings().domain = Box{{-1, -1, -1}, {1, 1, 1}};
    w.add_sphere({0, 0, 0}, r, 0);
    w.add_sphere({2 * r - overlap, 0, 0}, r, 0);
    w.particles().vel[1] = v2;
    w.particles().angvel[0] = w1;
    w.particles().angvel[1] = w2;
    w.prepare();
    EXPECT_EQ(w.install_bonds("grain", "grain", 0.0), 1u);
    return w;
}

/// Steps until the first crack; returns the number of steps taken.
int run_to_crack(World& w, int max_steps) {
    for (int k = 1; k <= max_steps; ++k) {
        w.step();
        if (!w.cracks().empty()) return k;
    }
    return -1;
}

ContactModel contact_bond(double tensile, double shear, double friction = 0.5) {
    return ContactModel::linear_contact_bond(LinearParams::from_stiffness(kn, ks, friction),
                                             {tensile, shear, ContactBondParams::Unit::force});
}

ParallelBondParams parallel_bond_params() {
    ParallelBondParams pb;
    pb.stiffness = StiffnessMethod::direct;
    pb.kn = 1e10, pb.ks = 5e9; // [Pa/m]
    pb.tensile = 2e6, pb.cohesion = 3e6, pb.friction_angle = 30.0;
    return pb;
}

} // namespace

TEST(ContactBond, BreaksInTensionAtItsTensileStrength) {
    const double tensile = 10.0, v = 1e-3, dt = 1e-6; // one step adds kn v dt = 1e-3 N
    World w = bonded_pair(contact_bond(tensile, 1e9), 0.0, {v, 0, 0}, {}, {}, dt);
    const int steps = run_to_crack(w, 100000);
    ASSERT_GT(steps, 0);
    // The pull at the breaking step: the spring stretched by v t.
    const double gap = v * steps * dt;
    EXPECT_GE(kn * gap, tensile * (1 - 1e-12));
    EXPECT_NEAR(kn * gap / tensile, 1.0, 1e-3);
    const Crack& c = w.cracks().front();
    EXPECT_TRUE(c.tensile);
    EXPECT_FALSE(c.parallel);
    EXPECT_NEAR(c.normal.x, 1.0, 1e-12);
    EXPECT_NEAR(c.size, r, 1e-15);
    EXPECT_EQ(w.bonds().front().state, BondState::failed_tension);
    // docs/contact-models.md: a tensile failure leaves no force; the pair is an open linear contact
    // now.
    EXPECT_EQ(w.contact_force(1), Vec3{});
    w.step();
    EXPECT_EQ(w.contact_count(), 0u);
}

TEST(ContactBond, BreaksInShearAtItsShearStrengthWithoutSlippingFirst) {
    // A compressed pair (Fn = kn δ = 1 N, so μFn = 0.5 N) sheared tangentially: while bonded
    // the shear force grows past μFn up to the shear strength S_F = 5 N.
    const double shear = 5.0, overlap = 1e-6, v = 1e-3, dt = 1e-6;
    World w = bonded_pair(contact_bond(1e9, shear), overlap, {0, v, 0}, {}, {}, dt);
    const int steps = run_to_crack(w, 100000);
    ASSERT_GT(steps, 0);
    const double fs = ks * v * steps * dt;
    EXPECT_NEAR(fs / shear, 1.0, 1e-3);
    EXPECT_FALSE(w.cracks().front().tensile);
    EXPECT_EQ(w.bonds().front().state, BondState::failed_shear);
    // Unbonded, the next evaluation clips the shear force to μFn (docs/contact-models.md).
    w.step();
    const auto& p = w.particles();
    const double fn = kn * (2 * r - grainlab::math::norm(p.pos[1] - p.pos[0]));
    EXPECT_NEAR(grainlab::math::norm(w.shear_force(0, 1)), 0.5 * fn, 1e-9);
}

TEST(ContactBond, StrengthsGivenAsStressesUseTheSmallerRadiusArea) {
    ContactModel m = contact_bond(1e5, 2e5);
    m.contact_bond.unit = ContactBondParams::Unit::stress;
    World w = bonded_pair(m, 0.0, {}, {}, {}, 1e-5);
    const double area = std::numbers::pi * r * r;
    EXPECT_DOUBLE_EQ(w.bonds().front().tensile_force, 1e5 * area);
    EXPECT_DOUBLE_EQ(w.bonds().front().shear_force, 2e5 * area);
}

TEST(ContactBond, BondedPairStaysInTheListFarBeyondTheSkin) {
    const double v = 1e-2, dt = 1e-4;
    World w = bonded_pair(contact_bond(1e9, 1e9), 0.0, {v, 0, 0}, {}, {}, dt);
    w.run(10000); // gap 1 cm = 4 skins; many rebuilds
    EXPECT_GT(w.rebuild_count(), 2u);
    w.rebuild_contacts(true);
    EXPECT_EQ(w.intact_bond_count(), 1u);
    EXPECT_EQ(w.contact_count(), 1u);
    const auto& p = w.particles();
    const double gap = grainlab::math::norm(p.pos[1] - p.pos[0]) - 2 * r;
    EXPECT_GT(gap, 3 * w.settings().skin);
    EXPECT_NEAR(w.contact_force(1).x, -kn * gap, 1e-6 * kn * gap);
}

TEST(ContactBond, InstallationSelectsByGapAndMaterial) {
    World w = make_world(contact_bond(1e9, 1e9), 0.5 * r);
    w.settings().domain = Box{{-1, -1, -1}, {1, 1, 1}};
    w.add_sphere({0, 0, 0}, r, 0);
    w.add_sphere({2 * r - 1e-6, 0, 0}, r, 0);  // touching
    w.add_sphere({0, 2 * r + 1e-4, 0}, r, 0);  // 0.1 mm apart
    w.add_sphere({0, -2 * r - 2e-3, 0}, r, 0); // 2 mm apart, within the skin
    w.prepare();
    EXPECT_EQ(w.install_bonds("grain", "grain", 0.0), 1u);
    EXPECT_EQ(w.install_bonds("", "", 5e-4), 1u); // the 0.1 mm pair; the first is bonded already
    EXPECT_EQ(w.intact_bond_count(), 2u);
    EXPECT_THROW(w.install_bonds("grain", "grain", r), SetupError); // beyond the skin
    EXPECT_THROW(w.install_bonds("gravel", "grain", 0.0), SetupError);
}

TEST(ParallelBond, PullsWithItsAreaStiffnessAndBreaksAtTheTensileStrength) {
    const ParallelBondParams pb = parallel_bond_params();
    const double v = 1e-2, dt = 1e-6;
    World w = bonded_pair(
        ContactModel::linear_parallel_bond(LinearParams::from_stiffness(kn, ks, 0.5), pb), 0.0,
        {v, 0, 0}, {}, {}, dt);
    const double area = std::numbers::pi * r * r; // λ̄ = 1
    w.run(100);
    EXPECT_NEAR(w.contact_force(1).x / (-pb.kn * area * v * w.time()), 1.0, 1e-9);
    const int steps = run_to_crack(w, 1000000) + 100;
    // σ̄ = −F̄n/Ā = k̄n · gap reaches σ̄c.
    EXPECT_NEAR(pb.kn * v * steps * dt / pb.tensile, 1.0, 1e-3);
    EXPECT_TRUE(w.cracks().front().tensile);
    EXPECT_TRUE(w.cracks().front().parallel);
}

namespace {
struct Spin {
    double moment_ratio;  ///< bond moment on piece 2 / expected, after 200 steps
    double failure_ratio; ///< relative rotation at failure / expected
    bool tensile;
};
/// Spins the pieces of a parallel-bonded pair oppositely about `axis` at ω = 1 rad/s (the contact
/// point stays put): the moment should be −k Δθ about the axis, Δθ = 2ωt, and the bond should
/// fail at Δθ = `theta_fail`.
Spin opposite_spins(const Vec3& axis, double k, double theta_fail) {
    const ParallelBondParams pb = parallel_bond_params();
    const double omega = 1.0, dt = 1e-6;
    World w = bonded_pair(
        ContactModel::linear_parallel_bond(LinearParams::from_stiffness(kn, ks, 0.5), pb), 0.0, {},
        -omega * axis, omega * axis, dt);
    w.run(200);
    const double expected = -k * 2 * omega * w.time();
    Spin s;
    s.moment_ratio = grainlab::math::dot(w.particles().torque[1], axis) / expected;
    EXPECT_NEAR(grainlab::math::dot(w.particles().torque[0], axis) / -expected, 1.0, 1e-9);
    const int steps = run_to_crack(w, 1000000) + 200;
    s.failure_ratio = 2 * omega * steps * dt / theta_fail;
    s.tensile = w.cracks().front().tensile;
    return s;
}
} // namespace

TEST(ParallelBond, ResistsBendingWithKnIAndBreaksAtTheBendingStress) {
    // Spins about z (across the normal x) bend it: M̄b = −k̄n Ī Δθ; σ̄ = β̄|M̄b|R̄/Ī reaches σ̄c at
    // Δθ = σ̄c/(β̄ R̄ k̄n).
    const ParallelBondParams pb = parallel_bond_params();
    const double inertia = 0.25 * std::numbers::pi * std::pow(r, 4);
    const Spin s = opposite_spins({0, 0, 1}, pb.kn * inertia, pb.tensile / (r * pb.kn));
    EXPECT_NEAR(s.moment_ratio, 1.0, 1e-9);
    EXPECT_NEAR(s.failure_ratio, 1.0, 1e-3);
    EXPECT_TRUE(s.tensile);
}

TEST(ParallelBond, ResistsTwistingWithKsJAndBreaksAtTheCohesion) {
    // Spins about the normal twist it: M̄t = −k̄s J̄ Δθ; with no normal stress the shear strength
    // is c̄, reached when β̄|M̄t|R̄/J̄ = c̄, at Δθ = c̄/(R̄ k̄s).
    const ParallelBondParams pb = parallel_bond_params();
    const double polar = 0.5 * std::numbers::pi * std::pow(r, 4);
    const Spin s = opposite_spins({1, 0, 0}, pb.ks * polar, pb.cohesion / (r * pb.ks));
    EXPECT_NEAR(s.moment_ratio, 1.0, 1e-9);
    EXPECT_NEAR(s.failure_ratio, 1.0, 1e-3);
    EXPECT_FALSE(s.tensile);
}

TEST(ParallelBond, CompressionRaisesTheShearStrength) {
    // Mohr–Coulomb: τ̄c = c̄ − σn tan φ̄ with σn = −F̄n/Ā < 0 in compression (docs/contact-models.md).
    const ParallelBondParams pb = parallel_bond_params();
    const double area = std::numbers::pi * r * r, inertia = 0.25 * area * r * r;
    const ParallelBondProps props{pb.kn * area,
                                  pb.ks * area,
                                  pb.kn * inertia,
                                  2 * pb.ks * inertia,
                                  area,
                                  inertia,
                                  r,
                                  1.0,
                                  pb.tensile,
                                  pb.cohesion,
                                  std::tan(pb.friction_angle * std::numbers::pi / 180.0)};
    const Vec3 n{1, 0, 0};
    // τ = 3.4 MPa < c̄ + 1 MPa tan 30° = 3.577 MPa: holds; without the compression it fails.
    double fn = 1e6 * area; // σn = −1 MPa
    Vec3 fs{0, 3.4e6 * area, 0}, moment{};
    EXPECT_EQ(parallel_bond_update(fn, fs, moment, props, n, {}, {}), bond_holds);
    fn = 0.0;
    EXPECT_EQ(parallel_bond_update(fn, fs, moment, props, n, {}, {}), bond_fails_in_shear);
}

namespace {
/// A heavy sphere resting on a floor (just touching), bonded to it, with a prescribed velocity
/// and spin.
World bonded_to_floor(const ContactModel& model, const Vec3& v, const Vec3& w0, double dt) {
    World w = make_world(model, 0.5 * r, heavy);
    use_fixed_step(w, dt);
    w.settings().domain = Box{{-1, -1, -1}, {1, 1, 1}};
    w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, 1));
    w.add_sphere(7, {0, 0, r}, r, 0);
    w.particles().vel[0] = v;
    w.particles().angvel[0] = w0;
    w.prepare();
    EXPECT_EQ(w.install_bonds("grain", "wall", 0.0), 1u);
    return w;
}
} // namespace

TEST(WallBond, ContactBondToAPlaneBreaksAtItsTensileStrength) {
    const double tensile = 10.0, v = 1e-3, dt = 1e-6;
    World w = bonded_to_floor(contact_bond(tensile, 1e9), {0, 0, v}, {}, dt);
    EXPECT_EQ(w.bonds().front().wall, 0);
    w.run(1000);
    EXPECT_NEAR(w.wall("floor").force().z / (kn * v * w.time()), 1.0, 1e-9); // pulled up
    const int steps = run_to_crack(w, 100000) + 1000;
    EXPECT_NEAR(kn * v * steps * dt / tensile, 1.0, 1e-3);
    const Crack& c = w.cracks().front();
    EXPECT_TRUE(c.tensile);
    EXPECT_EQ(c.wall, 0);
    EXPECT_EQ(c.id1, 7u);
    EXPECT_NEAR(c.normal.z, 1.0, 1e-12);
}

TEST(WallBond, ParallelBondToAPlaneResistsBendingWithKnIAndFails) {
    // Spinning about x bends it: M̄b = −k̄n Ī θ, θ = ωt (the wall does not turn); ball–wall
    // R̄ = λ̄R1.
    const ParallelBondParams pb = parallel_bond_params();
    const double omega = 1.0, dt = 1e-6, inertia = 0.25 * std::numbers::pi * std::pow(r, 4);
    World w = bonded_to_floor(
        ContactModel::linear_parallel_bond(LinearParams::from_stiffness(kn, ks, 0.5), pb), {},
        {omega, 0, 0}, dt);
    w.run(200);
    EXPECT_NEAR(w.bonds().front().moment.x / (-pb.kn * inertia * omega * w.time()), 1.0, 1e-6);
    run_to_crack(w, 1000000);
    EXPECT_EQ(w.cracks().front().wall, 0);
    EXPECT_TRUE(w.cracks().front().parallel);
    EXPECT_EQ(w.intact_bond_count(), 0u);
}
