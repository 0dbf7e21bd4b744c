// The bonded-particle membrane (lab/membrane/particle_membrane.hpp): its lattice closes around
// the specimen in equilateral triangles facing outward, it refuses a lattice that cannot close
// or that lets soil through, and, free of soil, it stretches as the thin membrane whose E·t and
// ν the lattice formula gives — inflated (hoop) and pulled along its axis: E·t within 2 %, ν
// within 5 % (measured: 0.4 % and 0.2 %, 3 % and 1.7 %); inflated as a closed cylinder, its
// hoop and axial strains within 5 % of the thin-walled cylinder's (measured 0.05 % and 2.3 %).
#include "grainlab/base/errors.hpp"
#include "grainlab/lab/membrane/particle_membrane.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <gtest/gtest.h>
#include <numbers>

using namespace grainlab;
using engine::Vec3;

namespace {

TEST(ParticleMembrane, LatticeClosesInEquilateralTrianglesFacingOutward) {
    const lab::MembraneLattice l = lab::cylinder_lattice(0.025, 0.001, 0.099, 0.001, "r");
    // π / asin(1/25) = 78.5 spheres fit around the ring; grown to touch, their radius is
    // 25 sin(π/78) mm.
    EXPECT_EQ(l.per_ring, 78u);
    EXPECT_NEAR(l.sphere_radius, 0.025 * std::sin(std::numbers::pi / 78), 1e-15);
    EXPECT_NEAR(l.largest_gap(), 0.0, 1e-15);
    EXPECT_NEAR(l.diagonal(), l.spacing, 1e-15);
    EXPECT_EQ(l.centre.size(), l.per_ring * l.rings);
    EXPECT_EQ(l.triangles.size(), 2 * l.per_ring * (l.rings - 1));
    EXPECT_LE(l.centre.back().z, 0.099);
    EXPECT_GT(l.centre.back().z + l.pitch, 0.099);
    for (std::size_t k = 1; k < l.centre.size(); ++k) // no two spheres overlap
        for (std::size_t q = 0; q < k; ++q)
            EXPECT_GE(math::norm(l.centre[k] - l.centre[q]), l.spacing * (1 - 1e-12));
    double area = 0.0;
    for (const auto& [a, b, c] : l.triangles) {
        const Vec3 xa = l.centre[a], xb = l.centre[b], xc = l.centre[c];
        for (const double edge : {math::norm(xb - xa), math::norm(xc - xb), math::norm(xa - xc)})
            EXPECT_NEAR(edge, l.spacing, 1e-12 * l.spacing);
        const Vec3 n = math::cross(xb - xa, xc - xa);
        const Vec3 mid = (xa + xb + xc) * (1.0 / 3.0);
        EXPECT_GT(n.x * mid.x + n.y * mid.y, 0.0) << "a triangle faces inward";
        area += 0.5 * math::norm(n);
    }
    // The triangles tile the cylinder of the centres (chords: a little less than its area).
    const double cylinder = 2 * std::numbers::pi * 0.025 * (l.centre.back().z - 0.001);
    EXPECT_NEAR(area / cylinder, 1.0, 2e-3);
    // Equilateral triangles of side 2r leave a hole of (2/√3 − 1) r.
    EXPECT_NEAR(l.hole_radius(), (2 / std::sqrt(3.0) - 1) * l.sphere_radius, 1e-12);
}

TEST(ParticleMembrane, RefusesALatticeThatCannotCloseOrLetsSoilThrough) {
    const auto message = [](auto&& f) {
        try {
            f();
        } catch (const SetupError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message([] { lab::cylinder_lattice(0.025, 0, 0.1, 0.02, "membrane.radius"); })
                  .find("membrane.radius = 20 mm: the membrane spheres must be positive and "
                        "smaller than half the radius of the cylinder their centres lie on "
                        "(12.5 mm)"),
              std::string::npos);
    // A ring of 25 mm holds 7 spheres of 10 mm radius.
    EXPECT_NE(message([] {
                  lab::cylinder_lattice(0.025, 0, 0.1, 0.01, "membrane.radius");
              }).find("membrane.radius = 10 mm: a ring of the membrane around the specimen"),
              std::string::npos);
    EXPECT_NE(message([] {
                  lab::cylinder_lattice(0.025, 0, 0.001, 0.001, "membrane.radius");
              }).find("fewer than two rings"),
              std::string::npos);
    const lab::MembraneLattice l = lab::cylinder_lattice(0.025, 0, 0.1, 0.001, "membrane.radius");
    EXPECT_NO_THROW(lab::check_membrane_holds(l, 0.0005, "membrane.radius"));
    EXPECT_NE(message([&] {
                  lab::check_membrane_holds(l, 0.0001, "membrane.radius");
              }).find("soil particles of radius 0.1 mm could pass between the membrane's"),
              std::string::npos);
}

TEST(ParticleMembrane, FittedLatticeTouchesTheSoilAndFillsTheHeight) {
    // Round a specimen of radius 25 mm between platens 102 mm apart, spheres of about 2 mm: the
    // inner surface on the specimen, every neighbour touching, the end rings' centres a radius
    // and at most a tenth of one more from their platens, the same at both ends.
    const lab::MembraneLattice l = lab::fitted_lattice(0.025, 0.004, 0.106, 0.002, "r");
    const double r = l.sphere_radius;
    EXPECT_NEAR(r / 0.002, 1.0, 0.1);
    EXPECT_NEAR(l.axis_radius - r, 0.025, 1e-15);
    EXPECT_NEAR(l.largest_gap(), 0.0, 1e-15);
    EXPECT_NEAR(l.spacing, 2 * r, 1e-15);
    const double bottom = l.centre.front().z - 0.004, top = 0.106 - l.centre.back().z;
    EXPECT_NEAR(bottom, top, 1e-12);
    EXPECT_GE(bottom, r);
    EXPECT_LT(bottom - r, 0.1 * r);
}

TEST(ParticleMembrane, EnclosedVolumeIsTheInnerSurfacesBetweenThePlatens) {
    // The undeformed lattice: its inner surface (centres moved in by r) is a prism of the
    // n-gon of radius R − r between the platens, πρ² H (n/2π) sin(2π/n), to the chords' and
    // the staggered rings' effect (under 0.1 % here).
    engine::World w;
    const auto m = w.contact_models().add_material("membrane", 1000.0);
    w.contact_models().assign("membrane", "membrane",
                              engine::LinearParams::from_stiffness(1e4, 1e4, 0.0));
    const lab::MembraneLattice l = lab::fitted_lattice(0.025, 0.0, 0.1, 0.002, "r");
    lab::ParticleMembrane membrane(w, l, m);
    const double rho = l.axis_radius - l.sphere_radius, n = static_cast<double>(l.per_ring);
    const double polygon = 0.5 * n * rho * rho * std::sin(2 * std::numbers::pi / n);
    EXPECT_NEAR(membrane.enclosed_volume(w, 0.0, 0.1) / (polygon * 0.1), 1.0, 1e-3);
    EXPECT_NEAR(membrane.ring_area(w, 0) / polygon, 1.0, 1e-12);
}

TEST(ParticleMembrane, LatticeElasticityOfItsBonds) {
    // Central bonds alone: the triangular spring lattice's E·t = 2 kn / √3, ν = 1/3.
    EXPECT_NEAR(lab::lattice_elasticity(1e4, 0).young_thickness, 2e4 / std::sqrt(3.0), 1e-9);
    EXPECT_NEAR(lab::lattice_elasticity(1e4, 0).poisson, 1.0 / 3.0, 1e-15);
    // kn = ks, as the embankment-fill study's membrane: E·t = √3 kn, ν = 0.
    EXPECT_NEAR(lab::lattice_elasticity(1e8, 1e8).young_thickness, std::sqrt(3.0) * 1e8, 1e-3);
    EXPECT_NEAR(lab::lattice_elasticity(1e8, 1e8).poisson, 0.0, 1e-15);
    EXPECT_NEAR(
        lab::bond_normal_stiffness(lab::lattice_elasticity(3e5, 1.5e5).young_thickness, 0.5), 3e5,
        1e-6);
}

/// A free membrane tube of bonded spheres (radius 10 mm, 20 mm high, spheres of 0.5 mm, bonds
/// kn = 1e4 N/m and ks = kn/2) without gravity, with local damping to reach equilibrium.
struct Tube {
    static constexpr double kn = 1e4, ks = 0.5e4, radius = 0.01;
    engine::World world;
    lab::ParticleMembrane membrane;
    Tube() : membrane(make(world)) {
        world.prepare();
        const double gap = membrane.lattice().largest_gap();
        EXPECT_EQ(world.install_bonds("membrane", "membrane", gap + 1e-9),
                  membrane.lattice().per_ring * (3 * membrane.lattice().rings - 2));
    }
    static lab::ParticleMembrane make(engine::World& w) {
        auto& s = w.settings();
        s.local_damping = 0.7;
        s.skin = 0.1e-3;
        const auto m = w.contact_models().add_material("membrane", 1000.0);
        w.contact_models().assign("membrane", "membrane",
                                  engine::ContactModel::linear_contact_bond(
                                      engine::LinearParams::from_stiffness(kn, ks, 0.0),
                                      {1e9, 1e9, engine::ContactBondParams::Unit::force}));
        return {w, lab::cylinder_lattice(radius, 0.0, 0.02, 0.5e-3, "r"), m};
    }
    /// Mean radius and mean ring pitch of the middle rings (a quarter of the height from
    /// either end: the end rings carry half a pressure load).
    std::pair<double, double> middle() {
        const lab::MembraneLattice& l = membrane.lattice();
        const std::size_t first = l.rings / 4, last = l.rings - 1 - l.rings / 4;
        double r = 0.0, z_first = 0.0, z_last = 0.0;
        std::size_t count = 0;
        for (std::size_t j = first; j <= last; ++j)
            for (std::size_t i = 0; i < l.per_ring; ++i) {
                const Vec3 x = world.particles().pos[membrane.index(world, j * l.per_ring + i)];
                r += std::hypot(x.x, x.y), ++count;
                if (j == first) z_first += x.z / static_cast<double>(l.per_ring);
                if (j == last) z_last += x.z / static_cast<double>(l.per_ring);
            }
        return {r / static_cast<double>(count),
                (z_last - z_first) / static_cast<double>(last - first)};
    }
    /// Steps (`before_step` before each) until the middle's radius and pitch change by less
    /// than 1e-9 of themselves over 1000 steps.
    void settle(const std::function<void()>& before_step) {
        auto before = middle();
        for (int block = 0; block < 200; ++block) {
            for (int k = 0; k < 1000; ++k) {
                if (before_step) before_step();
                world.step();
            }
            const auto now = middle();
            if (std::fabs(now.first - before.first) < 1e-9 * now.first &&
                std::fabs(now.second - before.second) < 1e-9 * now.second)
                return;
            before = now;
        }
        ADD_FAILURE() << "the tube did not settle";
    }
};

TEST(ParticleMembrane, InflatedTubeStretchesAsItsHoopStiffnessSays) {
    Tube t;
    const auto [r0, pitch0] = t.middle();
    const lab::MembraneElasticity e = lab::lattice_elasticity(Tube::kn, Tube::ks);
    // An open tube under an inner pressure: hoop tension N = p r at the current radius, no
    // axial tension; a strain of about 1 %.
    const double p = -0.01 * e.young_thickness / r0;
    t.settle([&] { t.membrane.apply_pressure(t.world, p); });
    const auto [r, pitch] = t.middle();
    const double hoop = (r - r0) / r0, axial = (pitch - pitch0) / pitch0;
    const double want = -p * r0 / (e.young_thickness + p * r0); // E t ε = p r0 (1 + ε)
    EXPECT_NEAR(hoop / want, 1.0, 0.02) << "hoop strain " << hoop << " want " << want;
    EXPECT_NEAR(axial / (-e.poisson * hoop), 1.0, 0.05) << "axial strain " << axial;
}

TEST(ParticleMembrane, ClosedCylinderInflatesAsTheThinWalledCylinder) {
    // A closed cylinder under an inner pressure p: hoop tension p r and axial tension p r / 2
    // (the end caps' load p π r², here on the top ring, the bottom ring held along the axis
    // only), so E·t ε_θ = p r (1 − ν/2) and E·t ε_z = p r (1/2 − ν) at the current radius r.
    Tube t;
    const auto [r0, pitch0] = t.middle();
    const lab::MembraneLattice& l = t.membrane.lattice();
    const lab::MembraneElasticity e = lab::lattice_elasticity(Tube::kn, Tube::ks);
    const double p = -0.01 * e.young_thickness / r0;
    for (std::size_t i = 0; i < l.per_ring; ++i)
        t.world.fix_velocity(t.membrane.ids()[i], {}, {false, false, true});
    double radius = r0;
    std::size_t step = 0;
    t.settle([&] {
        if (step++ % 100 == 0) radius = t.middle().first;
        t.membrane.apply_pressure(t.world, p);
        const double cap =
            -p * std::numbers::pi * radius * radius / static_cast<double>(l.per_ring);
        auto& ps = t.world.particles();
        for (std::size_t i = 0; i < l.per_ring; ++i) {
            const std::size_t top = t.membrane.index(t.world, (l.rings - 1) * l.per_ring + i);
            ps.set_external_load(top, ps.ext_force[top] + Vec3{0, 0, cap}, {});
        }
    });
    const auto [r, pitch] = t.middle();
    const double hoop = (r - r0) / r0, axial = (pitch - pitch0) / pitch0;
    const double a = -p * r0 * (1 - 0.5 * e.poisson) / e.young_thickness;
    const double want_hoop = a / (1 - a); // ε = a (1 + ε)
    const double want_axial = -p * r * (0.5 - e.poisson) / e.young_thickness;
    std::printf("closed cylinder: hoop strain %.5g (want %.5g), axial %.5g (want %.5g)\n", hoop,
                want_hoop, axial, want_axial);
    EXPECT_NEAR(hoop / want_hoop, 1.0, 0.05) << "hoop strain " << hoop << " want " << want_hoop;
    EXPECT_NEAR(axial / want_axial, 1.0, 0.05)
        << "axial strain " << axial << " want " << want_axial;
}

TEST(ParticleMembrane, TubePulledAlongItsAxisStretchesAsItsStiffnessSays) {
    Tube t;
    const auto [r0, pitch0] = t.middle();
    const lab::MembraneLattice& l = t.membrane.lattice();
    const lab::MembraneElasticity e = lab::lattice_elasticity(Tube::kn, Tube::ks);
    // The bottom ring held, the top ring pulled up by a force that stretches the tube 1 %.
    const double force = 0.01 * e.young_thickness * 2 * std::numbers::pi * r0;
    for (std::size_t i = 0; i < l.per_ring; ++i) {
        t.world.fix_velocity(t.membrane.ids()[i], {});
        const std::size_t top = t.membrane.index(t.world, (l.rings - 1) * l.per_ring + i);
        t.world.particles().set_external_load(top, {0, 0, force / static_cast<double>(l.per_ring)},
                                              {});
    }
    t.settle({});
    const auto [r, pitch] = t.middle();
    const double axial = (pitch - pitch0) / pitch0, hoop = (r - r0) / r0;
    EXPECT_NEAR(axial / 0.01, 1.0, 0.02) << "axial strain " << axial;
    EXPECT_NEAR(hoop / (-e.poisson * axial), 1.0, 0.05) << "hoop strain " << hoop;
}

} // namespace
