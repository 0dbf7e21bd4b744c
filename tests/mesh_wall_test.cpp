// Facet walls (docs/direct-shear.md): a two-facet incline against the analytic plane, continuity
// across a shared edge, one contact per place on faces, edges and vertices, the broad phase,
// a shaken closed box, moments, and checkpoints.

#include "grainlab/base/errors.hpp"
#include "grainlab/engine/mesh_wall.hpp"
#include "grainlab/engine/world.hpp"
#include "grainlab/math/random.hpp"
#include "grainlab/math/triangle.hpp"
#include "grainlab/shapes/mesh.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>
#include <memory>
#include <omp.h>
#include <sstream>

using namespace grainlab::engine;
using grainlab::SetupError;
using grainlab::math::Vec3;
using grainlab::test::make_world;
using grainlab::test::sphere_mass;
using grainlab::test::use_fixed_step;
namespace math = grainlab::math;

namespace {

std::shared_ptr<const FacetMesh> shared(FacetMesh m) {
    return std::make_shared<const FacetMesh>(std::move(m));
}

/// The 12 facets of the cube [0, a]³ as one mesh (outward by the right-hand rule).
FacetMesh cube_mesh(double a) {
    std::vector<Vec3> v;
    for (int k = 0; k < 8; ++k) v.push_back({a * (k & 1), a * ((k >> 1) & 1), a * ((k >> 2) & 1)});
    return FacetMesh(std::move(v),
                     {{{0, 2, 1}},
                      {{1, 2, 3}},
                      {{4, 5, 6}},
                      {{5, 7, 6}},
                      {{0, 1, 4}},
                      {{1, 5, 4}},
                      {{2, 6, 3}},
                      {{3, 6, 7}},
                      {{0, 4, 2}},
                      {{2, 4, 6}},
                      {{1, 3, 5}},
                      {{3, 7, 5}}},
                     "cube");
}

constexpr double r = 0.005, rho = 2650.0, kn = 1e5, g = 9.81;

/// One sphere on a wall under gravity `gravity`, with friction 0.5 and no damping.
World one_sphere(const Wall& wall, const Vec3& x, const Vec3& gravity) {
    LinearParams lin = LinearParams::from_stiffness(kn, kn / 1.5, 0.5);
    World w = make_world(lin, 0.5 * r, rho);
    w.settings().gravity = gravity;
    w.settings().local_damping = 0.0;
    w.settings().domain = Box{{-0.3, -0.3, -0.3}, {0.3, 0.3, 0.3}};
    w.add_wall(wall);
    w.add_sphere(x, r, 0);
    return w;
}

} // namespace

TEST(MeshWall, SphereOnATiltedTwoFacetPlaneMovesAsOnTheAnalyticPlane) {
    // An incline of 20°: the ball rolls down across the diagonal between the two facets. If the
    // contact's history (the static friction that makes it roll) were lost at the edge, its path
    // would leave the analytic plane's.
    const double th = 20.0 * std::numbers::pi / 180.0, side = 0.2;
    const Vec3 up{-std::sin(th), 0.0, std::cos(th)}, down_slope{-std::cos(th), 0, -std::sin(th)};
    const Vec3 u = side * Vec3{std::cos(th), 0, std::sin(th)}, v{0, side, 0}, corner{};
    const double m = sphere_mass(r, rho);
    const double rest = r - m * g * std::cos(th) / kn; // at its equilibrium overlap
    const Vec3 x0 = corner + 0.8 * u + 0.5 * v + rest * up;
    World plane = one_sphere(Wall("incline", PlaneWall{corner, up}, 1), x0, {0, 0, -g});
    World mesh =
        one_sphere(Wall("incline", MeshWall{shared(rectangle_mesh(corner, u, v, "incline"))}, 1),
                   x0, {0, 0, -g});
    use_fixed_step(plane, 2e-5), use_fixed_step(mesh, 2e-5);
    plane.prepare(), mesh.prepare();
    const int steps = 15000; // 0.3 s: 0.22 m/s², about 10 mm down the slope, past the diagonal
    for (int k = 0; k < steps; ++k) plane.step(), mesh.step();
    const Vec3 a = plane.particles().pos[0], b = mesh.particles().pos[0];
    EXPECT_LT(math::norm(a - b), 1e-10);
    EXPECT_LT(math::norm(plane.particles().angvel[0] - mesh.particles().angvel[0]), 1e-7);
    // Crossed the diagonal (facet 0 holds the points with s_u > s_v).
    const double s_u = math::dot(b - corner, u) / (side * side);
    EXPECT_LT(s_u, 0.5 - 0.02);
    // Rolling without slip: a = (5/7) g sin θ (solid sphere).
    const double t = steps * 2e-5, travelled = math::dot(b - x0, down_slope);
    EXPECT_NEAR(travelled, 0.5 * (5.0 / 7.0) * g * std::sin(th) * t * t, 2e-3 * travelled);
}

TEST(MeshWall, SlidingAcrossTheEdgeOfCoplanarFacetsFeelsAContinuousForce) {
    // A ball launched sliding over a flat square of two facets: the normal force stays its
    // weight and the friction μmg, step after step, while it crosses the diagonal; there is
    // never a second contact.
    const double side = 0.1, m = sphere_mass(r, rho);
    const Vec3 corner{-0.05, -0.05, 0};
    const Vec3 x0{0.0, -0.008, r - m * g / kn};
    World w = one_sphere(
        Wall("floor", MeshWall{shared(rectangle_mesh(corner, {side, 0, 0}, {0, side, 0}, "f"))}, 1),
        x0, {0, 0, -g});
    w.particles().vel[0] = {0.0, 0.6, 0.0}; // crosses the diagonal y = x at y = 0
    use_fixed_step(w, 2e-5);
    w.prepare();
    double worst_n = 0.0, worst_t = 0.0, max_jump = 0.0;
    Vec3 last = w.wall("floor").force();
    bool crossed = false;
    // It slides until friction has spun it up to rolling, at 2 v0 / (7 μ g) = 35 ms (1750
    // steps); it crosses the diagonal at about 14 ms.
    for (int k = 0; k < 1500; ++k) {
        w.step();
        const Wall& f = w.wall("floor");
        ASSERT_LE(f.contact_count(), 1) << "step " << k;
        const Vec3 F = f.force();
        if (k > 200) { // past the launch's normal oscillation (about 7 ms period, undamped)
            worst_n = std::fmax(worst_n, std::fabs(-F.z - m * g) / (m * g));
            worst_t = std::fmax(worst_t, std::fabs(F.y - 0.5 * m * g) / (0.5 * m * g));
            max_jump = std::fmax(max_jump, math::norm(F - last) / (m * g));
        }
        last = F;
        crossed = crossed || w.particles().pos[0].y > 0.001;
    }
    EXPECT_TRUE(crossed);
    EXPECT_LT(worst_n, 0.02); // the launch's small normal vibration, undamped
    EXPECT_LT(worst_t, 0.02);
    EXPECT_LT(max_jump, 0.01);
}

TEST(MeshWall, FacesEdgesAndVerticesGiveOneContactEachAndCornersEveryFace) {
    const double a = 0.05, d = 0.9 * r; // centres 0.9 r from the surface: overlap 0.1 r
    struct Case {
        const char* what;
        Vec3 x;
        int contacts;
        Vec3 normal; ///< expected, from the wall to the centre
    };
    const double e = d / std::sqrt(2.0), c = d / std::sqrt(3.0);
    const Case cases[] = {
        {"above a face, on its diagonal", {0.5 * a, 0.5 * a, a + d}, 1, {0, 0, 1}},
        {"beside a convex edge",
         {a + e, 0.5 * a, a + e},
         1,
         {1 / std::sqrt(2.0), 0, 1 / std::sqrt(2.0)}},
        {"beyond a convex vertex",
         {a + c, a + c, a + c},
         1,
         {1 / std::sqrt(3.0), 1 / std::sqrt(3.0), 1 / std::sqrt(3.0)}},
        {"inside, on a face", {0.5 * a, 0.3 * a, d}, 1, {0, 0, 1}},
        {"inside, along an edge", {0.5 * a, d, d}, 2, {}},
        {"inside, in a corner", {d, d, d}, 3, {}},
    };
    for (const Case& k : cases) {
        World w = one_sphere(Wall("cube", MeshWall{shared(cube_mesh(a))}, 1), k.x, {});
        w.prepare();
        const Wall& cube = w.wall("cube");
        EXPECT_EQ(cube.contact_count(), k.contacts) << k.what;
        const double f = kn * (r - d);
        const Vec3 on_ball = -cube.force();
        if (k.contacts == 1) {
            EXPECT_NEAR(math::norm(on_ball - f * k.normal), 0.0, 1e-9 * f) << k.what;
        } else { // each face pushes the ball off along its normal, f each
            EXPECT_NEAR(math::norm(on_ball), f * std::sqrt(static_cast<double>(k.contacts)),
                        1e-9 * f)
                << k.what;
        }
    }
}

TEST(MeshWall, FacetsNearAParticleAreThoseWithinReach) {
    grainlab::shapes::TriangleMesh stone = grainlab::shapes::read_stl(
        std::string(GRAINLAB_SOURCE_DIR) + "/examples/stones/angular.stl");
    const FacetMesh m(stone.vertex, stone.triangle, "angular.stl");
    grainlab::math::Random rng(7);
    const Vec3 lo = m.lower(), hi = m.upper();
    std::vector<std::uint32_t> got;
    int non_empty = 0;
    for (int k = 0; k < 300; ++k) {
        const Vec3 x{lo.x + (hi.x - lo.x) * (1.4 * rng.uniform() - 0.2),
                     lo.y + (hi.y - lo.y) * (1.4 * rng.uniform() - 0.2),
                     lo.z + (hi.z - lo.z) * (1.4 * rng.uniform() - 0.2)};
        const double reach = 0.1 * (hi.x - lo.x) * rng.uniform();
        got.clear();
        m.facets_near(x, reach, got);
        std::vector<std::uint32_t> want;
        for (std::uint32_t f = 0; f < m.size(); ++f) {
            const auto& t = m.facets()[f];
            const auto& v = m.vertices();
            const Vec3 cp = grainlab::math::closest_on_triangle(x, v[t[0]], v[t[1]], v[t[2]]).point;
            if (math::norm2(x - cp) < reach * reach) want.push_back(f);
        }
        ASSERT_EQ(got, want) << "point " << k;
        non_empty += !want.empty();
    }
    EXPECT_GT(non_empty, 30); // the test exercises the lists
}

TEST(MeshWall, BadMeshesAreRejectedWithTheirFacet) {
    EXPECT_THROW(FacetMesh({}, {}, "empty"), SetupError);
    EXPECT_THROW(FacetMesh({{0, 0, 0}, {1, 0, 0}}, {{{0, 1, 2}}}, "index"), SetupError);
    EXPECT_THROW(FacetMesh({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{{0, 1, 2}}}, "flat"), SetupError);
    EXPECT_THROW(FacetMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}},
                           {{{0, 1, 2}}, {{0, 1, 3}}, {{0, 1, 4}}}, "fin"),
                 SetupError);
}

namespace {
/// 120 grains in the closed cube [0, 5 cm]³ (one mesh of 12 facets), shaken by ±1.5 mm at 25 Hz
/// in x and z, with gravity.
World shaken_box_world() {
    LinearParams lin = LinearParams::from_stiffness(kn, kn / 1.5, 0.4);
    lin.damp_normal = 0.1;
    World w = make_world(lin, 0.001, rho);
    w.settings().gravity = {0, 0, -g};
    w.settings().local_damping = 0.0;
    w.add_wall(Wall("box", MeshWall{shared(cube_mesh(0.05))}, 1));
    for (int k = 0; k < 120; ++k)
        w.add_sphere({0.006 + 0.0095 * (k % 5), 0.006 + 0.0095 * ((k / 5) % 5),
                      0.006 + 0.0095 * (k / 25) + 0.0003 * (k % 3)},
                     0.0035 + 0.0005 * (k % 3), 0);
    return w;
}
/// Returns the sum over the steps of the vertical force on the box.
double shake(World& w, int steps) {
    const double amp = 0.0015, omega = 2 * std::numbers::pi * 25.0;
    double fz = 0.0;
    for (int k = 0; k < steps; ++k) {
        const double t = w.time();
        const double v = amp * omega * std::cos(omega * t);
        w.wall("box").set_velocity({v, 0.0, v});
        w.step();
        fz += w.wall("box").force().z;
    }
    return fz;
}
bool all_inside(const World& w) {
    const Vec3 off = std::get<MeshWall>(w.wall("box").shape()).offset;
    const auto& p = w.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3 x = p.pos[i] - off;
        for (double c : {x.x, x.y, x.z})
            if (c < 0.0 || c > 0.05) return false;
    }
    return true;
}
} // namespace

TEST(MeshWall, AClosedFacetBoxUnderShakingLosesNoParticle) {
    World w = shaken_box_world();
    use_fixed_step(w, 2e-5);
    w.prepare();
    double fz = 0.0;
    for (int chunk = 0; chunk < 26; ++chunk) { // 0.52 s, 13 cycles: the grains fly about
        const double f = shake(w, 1000);
        if (chunk >= 2) fz += f; // 12 whole cycles
        ASSERT_TRUE(all_inside(w)) << "after " << (chunk + 1) * 1000 << " steps";
    }
    // Over whole cycles the box carries the grains' weight (their momentum changes by a few
    // per cent of it): no contact force is lost or counted twice at edges and corners.
    double weight = 0.0;
    for (double ri : w.particles().radius) weight += sphere_mass(ri, rho) * g;
    EXPECT_NEAR(-fz / 24000.0, weight, 0.1 * weight);
    EXPECT_LT(std::fabs(std::get<MeshWall>(w.wall("box").shape()).offset.x), 0.0016);
}

TEST(MeshWall, CheckpointsContinueBitForBitOnAnyThreadCount) {
    omp_set_num_threads(1);
    World a = shaken_box_world();
    use_fixed_step(a, 2e-5);
    a.prepare();
    shake(a, 3000);
    std::stringstream saved;
    a.save_state(saved);
    shake(a, 3000);
    World b = shaken_box_world();
    use_fixed_step(b, 2e-5);
    b.load_state(saved, "mesh checkpoint");
    omp_set_num_threads(2);
    shake(b, 3000);
    omp_set_num_threads(1);
    EXPECT_EQ(a.state_hash(), b.state_hash());
    EXPECT_EQ(a.wall("box").force(), b.wall("box").force());
}

TEST(MeshWall, ReportsTheMomentOfTheContactForces) {
    // A ball pressed on a floor square off its centre: M = (x_c − centre) × F.
    const Vec3 x{0.02, -0.01, 0.9 * r};
    World w = one_sphere(
        Wall("floor",
             MeshWall{shared(rectangle_mesh({-0.05, -0.05, 0}, {0.1, 0, 0}, {0, 0.1, 0}, "f"))}, 1),
        x, {});
    w.prepare();
    const Wall& f = w.wall("floor");
    const Vec3 force{0, 0, -kn * 0.1 * r};
    EXPECT_NEAR(math::norm(f.force() - force), 0.0, 1e-12);
    const Vec3 want = math::cross(Vec3{0.02, -0.01, 0} - f.reference_point(), force);
    EXPECT_NEAR(math::norm(f.moment() - want), 0.0, 1e-12);
    EXPECT_NEAR(f.area(), 0.01, 1e-15);
}

TEST(MeshWall, AnStlSurfaceIsAWall) {
    // A ball thrown down onto the test stone (1 280 facets, read from STL) bounces off its
    // facets: it comes back up with its energy (undamped contacts), never having sunk in.
    grainlab::shapes::TriangleMesh stone = grainlab::shapes::read_stl(
        std::string(GRAINLAB_SOURCE_DIR) + "/examples/stones/rounded.stl", 1e-3);
    auto mesh = shared(FacetMesh(stone.vertex, stone.triangle, "rounded.stl"));
    const Vec3 top{0.5 * (mesh->lower().x + mesh->upper().x),
                   0.5 * (mesh->lower().y + mesh->upper().y), mesh->upper().z};
    World w = one_sphere(Wall("stone", MeshWall{mesh}, 1), top + Vec3{0, 0, 1.5 * r}, {});
    w.particles().vel[0] = {0, 0, -0.5};
    use_fixed_step(w, 2e-6);
    w.prepare();
    const double m = sphere_mass(r, rho), e0 = 0.5 * m * 0.25;
    bool touched = false;
    for (int k = 0; k < 10000; ++k) { // 20 ms: down 2.5 mm, the impact, and back
        w.step();
        touched = touched || w.wall("stone").contact_count() > 0;
    }
    EXPECT_TRUE(touched);
    const Vec3 v = w.particles().vel[0], om = w.particles().angvel[0];
    EXPECT_GT(v.z, 0.3);
    const double e = 0.5 * m * math::norm2(v) + 0.5 * (0.4 * m * r * r) * math::norm2(om);
    EXPECT_NEAR(e, e0, 0.05 * e0); // friction takes a little where the facet is inclined
}
