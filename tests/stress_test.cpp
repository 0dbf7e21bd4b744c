// Love–Weber average stress and fabric (measure/stress.hpp) against exact lattices, a clump
// between plates and the wall stresses of a specimen in equilibrium; the contact queries.

#include "grainlab/measure/stress.hpp"
#include "grainlab/shapes/union_properties.hpp"
#include "helpers.hpp"

#include <cstdio>
#include <gtest/gtest.h>

using namespace grainlab::test;
using grainlab::measure::Tensor3;
namespace math = grainlab::math;
namespace prep = grainlab::prep;

namespace {
constexpr double kn = 1e5;

/// A simple cubic lattice of n³ equal spheres at spacing a < 2r, forces evaluated once.
World cubic_lattice(int n, double r, double a) {
    World w = make_world(LinearParams::from_stiffness(kn, kn, 0.5), 0.5 * r);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k) w.add_sphere({i * a, j * a, k * a}, r, 0);
    use_fixed_step(w, 1e-12);
    w.prepare();
    w.step();
    return w;
}
} // namespace

TEST(AverageStress, CubicLatticeRegionHasTheCellStress) {
    // Each contact carries F = k_n δ along an axis; a cell of volume a³ holds one per axis, so
    // σ = F a/a³ on the diagonal, 0 off it; the fabric is 𝟙/3. A box of 3³ cells shifted by a/4
    // holds 27 contacts per axis.
    const double r = 0.005, a = 0.0099, delta = 2 * r - a;
    World w = cubic_lattice(6, r, a);
    const grainlab::measure::BoxRegion box{{1.25 * a, 1.25 * a, 1.25 * a},
                                           {4.25 * a, 4.25 * a, 4.25 * a}};
    const Tensor3 s = grainlab::measure::average_stress(w, box);
    const double expected = kn * delta / (a * a);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(s(i, i) / expected, 1.0, 1e-6) << i;
        for (int j = 0; j < 3; ++j)
            if (i != j) {
                EXPECT_NEAR(s(i, j) / expected, 0.0, 1e-9);
            }
    }
    EXPECT_NEAR(s.von_mises() / expected, 0.0, 1e-6);
    const Tensor3 f = grainlab::measure::fabric(w, box);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(f(i, i), 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(grainlab::measure::fabric_anisotropy(f), 0.0, 1e-11);
    // Normals all along the axis, and all across it: a = 5 and −5/2.
    Tensor3 along, across;
    along.m[2][2] = 1.0;
    across.m[0][0] = across.m[1][1] = 0.5;
    EXPECT_NEAR(grainlab::measure::fabric_anisotropy(along), 5.0, 1e-12);
    EXPECT_NEAR(grainlab::measure::fabric_anisotropy(across), -2.5, 1e-12);
    // The contact queries: every pair has its overlap, normal, point and force.
    const auto reports = w.contact_reports();
    ASSERT_EQ(reports.size(), 3u * 6 * 6 * 5);
    for (const ContactReport& c : reports) {
        EXPECT_NEAR(c.overlap, delta, 1e-12);
        EXPECT_NEAR(c.normal_force(), kn * delta, 1e-9 * kn * delta);
        EXPECT_NEAR(math::norm(c.shear_force()), 0.0, 1e-12);
        const auto& p = w.particles();
        EXPECT_NEAR(math::norm(c.point - 0.5 * (p.pos[c.i] + p.pos[c.j])), 0.0, 1e-15);
    }
}

TEST(AverageStress, ClumpBranchRunsFromItsCentroid) {
    // A two-pebble clump squeezed between two plates along its axis: in equilibrium
    // σ_xx V = F h, h the plates' distance (the branch from the clump's centroid; from a pebble's
    // centre it would be F·2(r − δ)). The body frame is principal: the long axis is x.
    const double r = 0.004, l = 0.006, delta = 1e-5, h = l + 2 * (r - delta);
    World w = make_world(LinearParams::from_stiffness(kn, kn, 0.5), 0.5 * r);
    w.add_wall(Wall("left", PlaneWall{{-0.5 * h, 0, 0}, {1, 0, 0}}, 1));
    w.add_wall(Wall("right", PlaneWall{{0.5 * h, 0, 0}, {-1, 0, 0}}, 1));
    w.settings().domain = Box{{-1, -1, -1}, {1, 1, 1}};
    w.add_clump(grainlab::shapes::clump_geometry({{0, 0, -0.5 * l}, {0, 0, 0.5 * l}}, {r, r}),
                {0, 0, 0}, math::Quat{}, 0);
    for (std::size_t i = 0; i < 2; ++i)
        ASSERT_NEAR(std::fabs(w.particles().pos[i].x), 0.5 * l, 1e-15);
    use_fixed_step(w, 1e-12);
    w.prepare();
    w.step();
    const double volume = 1e-6;
    const Tensor3 s = grainlab::measure::average_stress(w, volume);
    EXPECT_NEAR(s(0, 0) / (kn * delta * h / volume), 1.0, 1e-6);
    const auto walls = w.wall_contact_reports();
    ASSERT_EQ(walls.size(), 2u);
    for (const WallContactReport& c : walls) {
        EXPECT_NEAR(c.overlap, delta, 1e-12);
        EXPECT_NEAR(c.normal_force(), kn * delta, 1e-6 * kn * delta);
        EXPECT_NEAR(std::fabs(c.point.x), 0.5 * h, 1e-15);
    }
}

TEST(AverageStress, SpecimenTensorAgreesWithItsWallsInEquilibrium) {
    // A servo-consolidated box specimen at 100 kPa: the Love–Weber tensor over the box equals
    // the walls' traction average −(1/V)Σ f ⊗ x_c up to the unbalanced forces, and its diagonal
    // the servo's 100 kPa.
    auto sp = servo_box_sand({0.03, 0.03, 0.03}, 3);
    ASSERT_TRUE(sp.report.equilibrium);
    const double volume = sp.container.volume();
    const Tensor3 love = grainlab::measure::average_stress(sp.world, volume);
    Tensor3 traction;
    for (const WallContactReport& c : sp.world.wall_contact_reports()) {
        const double f[3] = {c.force.x, c.force.y, c.force.z};
        const double x[3] = {c.point.x, c.point.y, c.point.z};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) traction.m[i][j] -= f[i] * x[j] / volume;
    }
    std::printf("Love–Weber diagonal %.2f %.2f %.2f kPa, off-diagonal %.3f %.3f %.3f kPa\n",
                love(0, 0) / 1e3, love(1, 1) / 1e3, love(2, 2) / 1e3, love(0, 1) / 1e3,
                love(0, 2) / 1e3, love(1, 2) / 1e3);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(love(i, i) / 100e3, 1.0, 0.03) << i;
        for (int j = 0; j < 3; ++j)
            EXPECT_NEAR((love(i, j) - 0.5 * (traction(i, j) + traction(j, i))) / 100e3, 0.0, 5e-3)
                << i << j;
    }
}
