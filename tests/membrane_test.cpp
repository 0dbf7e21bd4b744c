// The membrane (docs/membrane.md): patch tests of the co-rotational plane-stress triangle, the
// thin-walled cylinder under pressure, the enclosed volume, energy conservation and the stable
// step, and the errors for bad input and collapsed elements.

#include "grainlab/base/errors.hpp"
#include "grainlab/engine/membrane/membrane.hpp"
#include "grainlab/engine/membrane/sleeve_mesh.hpp"
#include "grainlab/math/random.hpp"
#include "helpers.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace grainlab::engine;
using grainlab::SetupError;
using grainlab::SimulationError;
using grainlab::math::Vec3;
namespace math = grainlab::math;

namespace {

constexpr double E = 2.0e6, nu = 0.3, t = 1.0e-3, rho = 1000.0;
const MembraneMaterial rubber{E, nu, t, rho, 0.0};

Membrane square_patch(double L, int n, const MembraneMaterial& m = rubber) {
    return grainlab::test::square_membrane("patch", L, n, m);
}

/// Rotation of v by angle a about the unit axis u (Rodrigues).
Vec3 rotate(const Vec3& v, const Vec3& u, double a) {
    return std::cos(a) * v + std::sin(a) * math::cross(u, v) +
           (1.0 - std::cos(a)) * math::dot(u, v) * u;
}

TEST(Membrane, UniformStretchGivesTheExactPlaneStressState) {
    const double L = 0.1, lx = 1.004, ly = 0.997;
    Membrane m = square_patch(L, 4);
    for (Vec3& x : m.pos) x = {lx * x.x, ly * x.y, 0.0};
    m.clear_forces();
    m.add_elastic_forces(0);
    const double ex = lx - 1.0, ey = ly - 1.0, k = E / (1.0 - nu * nu);
    const double sx = k * (ex + nu * ey), sy = k * (ey + nu * ex);
    for (std::size_t e = 0; e < m.element_count(); ++e) {
        const MembraneElementState s = m.state(e, {1, 0, 0}, {0, 1, 0});
        EXPECT_NEAR(s.strain_aa, ex, 1e-14);
        EXPECT_NEAR(s.strain_bb, ey, 1e-14);
        EXPECT_NEAR(s.strain_ab, 0.0, 1e-14);
        EXPECT_NEAR(s.stress_aa, sx, 1e-8 * std::abs(sx));
        EXPECT_NEAR(s.stress_bb, sy, 1e-8 * std::abs(sx));
        EXPECT_NEAR(s.stress_ab, 0.0, 1e-8 * std::abs(sx));
    }
    // Interior nodes are in equilibrium; each edge carries σ t times its reference length.
    const double scale = std::abs(sx) * t * L;
    Vec3 right{}, top{};
    for (std::size_t i = 0; i < m.node_count(); ++i) {
        const Vec3 X{m.pos[i].x / lx, m.pos[i].y / ly, 0.0};
        const bool edge_x = X.x < 1e-12 || X.x > L - 1e-12, edge_y = X.y < 1e-12 || X.y > L - 1e-12;
        if (!edge_x && !edge_y) {
            EXPECT_LT(math::norm(m.force[i]), 1e-12 * scale) << i;
        }
        if (X.x > L - 1e-12) right += m.force[i];
        if (X.y > L - 1e-12) top += m.force[i];
    }
    // The nodal forces are those the membrane exerts: the edges are pulled back inward.
    EXPECT_NEAR(right.x, -sx * t * L, 1e-10 * scale);
    EXPECT_NEAR(top.y, -sy * t * L, 1e-10 * scale);
    EXPECT_NEAR(m.strain_energy(), 0.5 * (sx * ex + sy * ey) * t * L * L, 1e-10 * scale * L);
}

TEST(Membrane, ShearStrainAndStressMatchPlaneStress) {
    const double L = 0.1, g = 0.002; // x = X + g Y, y = Y + g X: a pure shear of ε12 = g
    Membrane m = square_patch(L, 3);
    for (Vec3& x : m.pos) x = {x.x + g * x.y, x.y + g * x.x, 0.0};
    // The polar decomposition of [[1, g], [g, 1]] is R = I, U = F: ε12 = g exactly.
    const double s12 = E / (1.0 + nu) * g;
    for (std::size_t e = 0; e < m.element_count(); ++e) {
        const MembraneElementState s = m.state(e, {1, 0, 0}, {0, 1, 0});
        EXPECT_NEAR(s.strain_ab, g, 1e-14);
        EXPECT_NEAR(s.stress_ab, s12, 1e-8 * s12);
        EXPECT_NEAR(s.stress_aa, 0.0, 1e-8 * s12);
    }
}

TEST(Membrane, RigidRotationOfNinetyDegreesGivesNoStress) {
    const double L = 0.1;
    const Vec3 axis = Vec3{1.0, 2.0, 2.0} * (1.0 / 3.0), shift{0.3, -0.2, 0.5};
    Membrane m = square_patch(L, 4);
    for (Vec3& x : m.pos) x = rotate(x, axis, 0.5 * std::numbers::pi) + shift;
    m.clear_forces();
    m.add_elastic_forces(0);
    const double scale = E * t * L;
    for (std::size_t i = 0; i < m.node_count(); ++i)
        EXPECT_LT(math::norm(m.force[i]), 1e-12 * scale) << i;
    EXPECT_LT(m.strain_energy(), 1e-24 * scale * L);
    // Stretched, then rotated: the stress travels with the material, unchanged in size.
    Membrane s = square_patch(L, 4);
    for (Vec3& x : s.pos) x = rotate({1.01 * x.x, x.y, 0.0}, axis, 0.5 * std::numbers::pi);
    const double sx = E / (1.0 - nu * nu) * 0.01;
    const Vec3 along = rotate({1, 0, 0}, axis, 0.5 * std::numbers::pi);
    const Vec3 across = rotate({0, 1, 0}, axis, 0.5 * std::numbers::pi);
    for (std::size_t e = 0; e < s.element_count(); ++e) {
        const MembraneElementState st = s.state(e, along, across);
        EXPECT_NEAR(st.stress_aa, sx, 1e-9 * sx);
        EXPECT_NEAR(st.stress_bb, nu * sx, 1e-9 * sx);
        EXPECT_NEAR(st.stress_ab, 0.0, 1e-9 * sx);
    }
}

TEST(Membrane, ClosedSleeveVolumeIsThePrismsToRoundOff) {
    const int N = 40;
    const double R = 0.05, H = 0.12;
    const Vec3 axis = Vec3{0.0, 0.6, 0.8};
    SleeveMesh s = sleeve_mesh({0.2, -0.1, 0.3}, axis, R, H, N, 17);
    Membrane m("sleeve", s.nodes, s.triangles, rubber);
    const double exact = 0.5 * N * R * R * std::sin(2.0 * std::numbers::pi / N) * H;
    EXPECT_NEAR(closed_volume(m, s.bottom, s.top), exact, 1e-13 * exact);
    // The normals point outward: a facet's normal has a positive radial part.
    for (std::size_t e = 0; e < m.element_count(); ++e) {
        const auto& tri = m.triangles()[e];
        const Vec3 centre_to_c =
            (1.0 / 3.0) * (m.pos[tri[0]] + m.pos[tri[1]] + m.pos[tri[2]]) - (Vec3{0.2, -0.1, 0.3});
        const Vec3 radial = centre_to_c - math::dot(centre_to_c, axis) * axis;
        EXPECT_GT(math::dot(m.normal(e), radial), 0.9 * math::norm(radial)) << e;
    }
}

/// Relaxes a damped membrane to rest under a pressure p; returns after the kinetic energy has
/// fallen below `rest` or the steps run out.
void relax(Membrane& m, double p, int steps) {
    const double dt = 0.5 * m.critical_step();
    for (int n = 0; n < steps; ++n) {
        m.clear_forces();
        m.add_elastic_forces(static_cast<std::uint64_t>(n));
        m.add_pressure(p);
        m.advance(dt);
    }
}

TEST(Membrane, InflatedSleeveFollowsTheThinWalledCylinder) {
    // Open ends, each end ring held axially and free radially: ε_z = 0, σ_z = ν σ_θ, no end
    // load. Virtual work of the Biot energy against the follower pressure on the current
    // radius r = R(1 + ε_θ) gives E t ε_θ / (1 − ν²) = p_in r, so
    //   ε_θ = κ / (1 − κ),  κ = p_in R (1 − ν²) / (E t),  and σ_θ = p_in r / t.
    const int N = 48;
    const double R = 0.05, H = 0.1, kappa = 0.02;
    const double p_in = kappa * E * t / (R * (1.0 - nu * nu));
    SleeveMesh s = sleeve_mesh({0, 0, 0}, {0, 0, 1}, R, H, N, 10);
    Membrane m("sleeve", s.nodes, s.triangles, {E, nu, t, rho, 0.3});
    for (std::uint32_t i : s.bottom) m.fixed[i] = Membrane::fix_z;
    for (std::uint32_t i : s.top) m.fixed[i] = Membrane::fix_z;
    relax(m, -p_in, 20000); // an inner pressure pushes against the outward normals
    const double eps = kappa / (1.0 - kappa), r = R * (1.0 + eps);
    double mean_r = 0.0;
    for (const Vec3& x : m.pos) mean_r += std::hypot(x.x, x.y);
    mean_r /= static_cast<double>(m.node_count());
    EXPECT_LT(m.kinetic_energy(), 1e-12 * m.strain_energy());
    EXPECT_NEAR(mean_r - R, eps * R, 0.01 * eps * R);
    for (std::size_t e = 0; e < m.element_count(); ++e) {
        const auto& tri = m.triangles()[e];
        const Vec3 c = (1.0 / 3.0) * (m.pos[tri[0]] + m.pos[tri[1]] + m.pos[tri[2]]);
        const Vec3 hoop = Vec3{-c.y, c.x, 0.0} * (1.0 / std::hypot(c.x, c.y));
        const MembraneElementState st = m.state(e, hoop, {0, 0, 1});
        EXPECT_NEAR(st.stress_aa, p_in * r / t, 0.01 * p_in * r / t) << e;
        EXPECT_NEAR(st.stress_bb, nu * p_in * r / t, 0.01 * p_in * r / t) << e;
        EXPECT_NEAR(st.strain_bb, 0.0, 1e-3 * eps) << e;
    }
}

TEST(Membrane, UndampedFreeVibrationConservesEnergy) {
    // A sleeve released from a smooth bulge and ovalisation, its end rings clamped: strain plus
    // kinetic energy stays constant (the leapfrog's kinetic energy at whole steps from the
    // mean of the half-step velocities).
    const double R = 0.05, H = 0.1;
    SleeveMesh s = sleeve_mesh({0, 0, 0}, {0, 0, 1}, R, H, 32, 12);
    Membrane m("sleeve", s.nodes, s.triangles, rubber);
    for (std::uint32_t i : s.bottom) m.fixed[i] = Membrane::fix_all;
    for (std::uint32_t i : s.top) m.fixed[i] = Membrane::fix_all;
    for (Vec3& x : m.pos) {
        const double th = std::atan2(x.y, x.x);
        const double u = 0.01 * R * std::sin(std::numbers::pi * x.z / H) * (1.0 + std::cos(2 * th));
        x = x + u * Vec3{std::cos(th), std::sin(th), 0.0};
    }
    const double e0 = m.strain_energy();
    const double dt = 0.05 * m.critical_step();
    double worst = 0.0;
    std::vector<Vec3> before;
    for (int n = 0; n < 4000; ++n) {
        m.clear_forces();
        m.add_elastic_forces(static_cast<std::uint64_t>(n));
        const double strain = m.strain_energy();
        before = m.vel;
        m.advance(dt);
        double kinetic = 0.0;
        for (std::size_t i = 0; i < m.node_count(); ++i)
            kinetic += 0.5 * m.mass(i) * math::norm2(0.5 * (before[i] + m.vel[i]));
        worst = std::max(worst, std::abs(strain + kinetic - e0) / e0);
    }
    EXPECT_GT(m.kinetic_energy(), 0.1 * e0); // it did vibrate
    EXPECT_LT(worst, 1e-4);
}

TEST(Membrane, CriticalStepIsStableAndDampingDissipates) {
    // Random perturbations at 0.99 of the critical step stay bounded, undamped.
    Membrane m = square_patch(0.1, 6);
    math::Random rng(7);
    for (std::size_t i = 0; i < m.node_count(); ++i) {
        const Vec3 x = m.pos[i];
        if (x.x < 1e-9 || x.x > 0.1 - 1e-9 || x.y < 1e-9 || x.y > 0.1 - 1e-9)
            m.fixed[i] = Membrane::fix_all;
        else
            m.pos[i] += 1e-5 * Vec3{rng.uniform() - 0.5, rng.uniform() - 0.5, 0.0};
    }
    const double e0 = m.strain_energy();
    EXPECT_LT(grainlab::test::free_membrane_energy(m, 0.99 * m.critical_step(), 20000), 2.0 * e0);
    // The same membrane, damped: the dampers take the energy (to leapfrog accuracy).
    MembraneMaterial damped = rubber;
    damped.damping = 0.2;
    Membrane d = square_patch(0.1, 6, damped);
    d.fixed = m.fixed;
    math::Random rng2(7);
    for (std::size_t i = 0; i < d.node_count(); ++i)
        if (!d.fixed[i]) d.pos[i] += 1e-5 * Vec3{rng2.uniform() - 0.5, rng2.uniform() - 0.5, 0.0};
    const double d0 = d.strain_energy();
    EXPECT_LT(grainlab::test::free_membrane_energy(d, 0.1 * d.critical_step(), 20000), 1e-6 * d0);
    EXPECT_NEAR(d.work().damping, d0, 0.01 * d0);
}

TEST(Membrane, ScaledInertiaMakesEveryNodeStableAtTheGivenStep) {
    Membrane m = square_patch(0.1, 6);
    for (double& k : m.contact_k) k = 1e4; // as if each node carried a contact
    const double dt = 10.0 * m.critical_step_with_contacts();
    m.scale_inertia(dt);
    EXPECT_GE(m.critical_step_with_contacts(), std::sqrt(2.0) * dt * (1.0 - 1e-12));
    for (std::size_t i = 0; i < m.node_count(); ++i) EXPECT_GT(m.inertia(i), m.mass(i));
    // A step it allows already keeps the real masses.
    Membrane heavy = square_patch(0.1, 6);
    heavy.scale_inertia(0.1 * heavy.critical_step());
    for (std::size_t i = 0; i < heavy.node_count(); ++i) EXPECT_EQ(heavy.inertia(i), heavy.mass(i));
}

TEST(Membrane, CollapsedElementStopsTheRunNamingIt) {
    Membrane m = square_patch(0.1, 1);
    m.pos[3] = 0.5 * (m.pos[0] + m.pos[1]) + Vec3{0.0, 1e-6, 0.0}; // element 0 flattened
    m.clear_forces();
    try {
        m.add_elastic_forces(7);
        FAIL() << "no error";
    } catch (const SimulationError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("element 0 (nodes 0, 1, 3)"), std::string::npos) << what;
        EXPECT_NE(what.find("collapsed"), std::string::npos) << what;
        EXPECT_NE(what.find("step 7"), std::string::npos) << what;
    }
}

TEST(Membrane, BadInputIsRefusedNamingTheKey) {
    auto refuses = [](MembraneMaterial m, const char* key) {
        try {
            square_patch(0.1, 1, m);
            ADD_FAILURE() << key << " accepted";
        } catch (const SetupError& e) {
            EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
        }
    };
    refuses({0.0, nu, t, rho, 0.0}, "young");
    refuses({E, 0.5, t, rho, 0.0}, "poisson");
    refuses({E, nu, -t, rho, 0.0}, "thickness");
    refuses({E, nu, t, 0.0, 0.0}, "density");
    refuses({E, nu, t, rho, 1.0}, "damping");
    EXPECT_THROW(Membrane("m", {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{{0, 1, 2}}}, rubber),
                 SetupError); // zero area
    EXPECT_THROW(Membrane("m", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{{0, 1, 3}}}, rubber),
                 SetupError); // no node 3
    EXPECT_THROW(Membrane("m", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}}, {{{0, 1, 2}}}, rubber),
                 SetupError); // node 3 in no element
    EXPECT_THROW(sleeve_mesh({0, 0, 0}, {0, 0, 1}, 0.05, 0.1, 2, 4), SetupError);
}

} // namespace
