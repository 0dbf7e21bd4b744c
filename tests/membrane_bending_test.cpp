// The membrane's bending (docs/membrane.md): patch tests of the Discrete Kirchhoff Triangle,
// a rigid rotation of a bending membrane, Kirchhoff's square plate clamped and simply
// supported under a uniform pressure, energy conservation and the stable step.

#include "grainlab/engine/membrane/dkt.hpp"
#include "grainlab/engine/membrane/membrane.hpp"
#include "grainlab/math/random.hpp"
#include "helpers.hpp"

#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <numbers>

using namespace grainlab::engine;
using grainlab::math::Vec3;
namespace math = grainlab::math;

namespace {

constexpr double E = 2.0e6, nu = 0.3, rho = 1000.0;

MembraneMaterial plate(double t, double damping) {
    MembraneMaterial m{E, nu, t, rho, damping};
    m.bending = true;
    return m;
}

double rigidity(double t) {
    return E * t * t * t / (12.0 * (1.0 - nu * nu));
}

/// ½ uᵀ K u for the deflection w(x, y) with slopes (w_x, w_y) at the corners, and the largest
/// |K u|.
struct Quadratic {
    double energy = 0.0, largest = 0.0;
};
Quadratic energy_of(const std::array<double, 81>& k, const double x[3], const double y[3],
                    const std::function<double(double, double)>& w,
                    const std::function<double(double, double)>& wx,
                    const std::function<double(double, double)>& wy) {
    double u[9];
    for (int i = 0; i < 3; ++i) // θx = ∂w/∂y, θy = −∂w/∂x
        u[3 * i] = w(x[i], y[i]), u[3 * i + 1] = wy(x[i], y[i]), u[3 * i + 2] = -wx(x[i], y[i]);
    Quadratic q;
    for (int i = 0; i < 9; ++i) {
        double r = 0.0;
        for (int j = 0; j < 9; ++j) r += k[9 * i + j] * u[j];
        q.energy += 0.5 * u[i] * r;
        q.largest = std::max(q.largest, std::abs(r));
    }
    return q;
}

TEST(Dkt, RigidMotionsCarryNothingAndConstantCurvaturesTheirExactEnergy) {
    // An oblique triangle: the Kirchhoff plate's energy density is
    // ½ D (κxx² + κyy² + 2ν κxx κyy + 2(1 − ν) κxy²).
    const double x[3] = {0.0, 1.3, 0.4}, y[3] = {0.0, 0.0, 0.9}, D = 2.0, A = 0.5 * 1.3 * 0.9;
    const std::array<double, 81> k = dkt_stiffness(x[1], x[2], y[2], D, nu);
    for (int i = 0; i < 9; ++i)
        for (int j = 0; j < 9; ++j) EXPECT_NEAR(k[9 * i + j], k[9 * j + i], 1e-13 * D);
    const Quadratic rigid = energy_of(
        k, x, y, [](double a, double b) { return 1.0 + 2.0 * a - 3.0 * b; },
        [](double, double) { return 2.0; }, [](double, double) { return -3.0; });
    EXPECT_LT(rigid.largest, 1e-13 * D);
    const Quadratic xx = energy_of(
        k, x, y, [](double a, double) { return 0.5 * a * a; }, [](double a, double) { return a; },
        [](double, double) { return 0.0; });
    EXPECT_NEAR(xx.energy, 0.5 * D * A, 1e-13 * D);
    const Quadratic yy = energy_of(
        k, x, y, [](double, double b) { return 0.5 * b * b; }, [](double, double) { return 0.0; },
        [](double, double b) { return b; });
    EXPECT_NEAR(yy.energy, 0.5 * D * A, 1e-13 * D);
    const Quadratic xy = energy_of(
        k, x, y, [](double a, double b) { return a * b; }, [](double, double b) { return b; },
        [](double a, double) { return a; });
    EXPECT_NEAR(xy.energy, D * (1.0 - nu) * A, 1e-13 * D); // κxy = 1
    const Quadratic bowl = energy_of(
        k, x, y, [](double a, double b) { return 0.5 * (a * a + b * b); },
        [](double a, double) { return a; }, [](double, double b) { return b; });
    EXPECT_NEAR(bowl.energy, D * (1.0 + nu) * A, 1e-13 * D);
}

/// Rotation of v by angle a about the unit axis u (Rodrigues).
Vec3 rotate(const Vec3& v, const Vec3& u, double a) {
    return std::cos(a) * v + std::sin(a) * math::cross(u, v) +
           (1.0 - std::cos(a)) * math::dot(u, v) * u;
}

TEST(MembraneBending, RigidRotationOfNinetyDegreesGivesNoForceOrMoment) {
    const double L = 0.1, t = 5e-3;
    const Vec3 axis = Vec3{1.0, 2.0, 2.0} * (1.0 / 3.0), shift{0.3, -0.2, 0.5};
    Membrane m = grainlab::test::square_membrane("patch", L, 4, plate(t, 0.0));
    for (Vec3& x : m.pos) x = rotate(x, axis, 0.5 * std::numbers::pi) + shift;
    for (math::Quat& q : m.orientation) q = math::from_axis_angle(axis, 0.5 * std::numbers::pi);
    m.clear_forces();
    m.add_elastic_forces(0);
    const double scale = E * t * L;
    for (std::size_t i = 0; i < m.node_count(); ++i) {
        EXPECT_LT(math::norm(m.force[i]), 1e-12 * scale) << i;
        EXPECT_LT(math::norm(m.torque[i]), 1e-12 * scale * L) << i;
    }
    EXPECT_LT(m.strain_energy(), 1e-24 * scale * L);
    // The nodes turned and the sheet not: each corner bends its elements by the same angle.
    Membrane turned = grainlab::test::square_membrane("patch", L, 4, plate(t, 0.0));
    for (math::Quat& q : turned.orientation) q = math::from_axis_angle({1, 0, 0}, 1e-3);
    turned.clear_forces();
    turned.add_elastic_forces(0);
    EXPECT_GT(turned.strain_energy(), 0.0);
}

/// The centre deflection of a square plate of side a, n × n squares each in two triangles, under
/// the pressure p at rest: the edge nodes held in place, and turned neither (clamped) or free to
/// turn (simply supported).
double centre_deflection(double a, int n, double t, double p, bool clamped) {
    Membrane m = grainlab::test::square_membrane("plate", a, n, plate(t, 0.02));
    std::size_t centre = 0;
    for (std::size_t i = 0; i < m.node_count(); ++i) {
        const Vec3 x = m.pos[i];
        if (x.x < 1e-9 || x.y < 1e-9 || x.x > a - 1e-9 || x.y > a - 1e-9)
            m.fixed[i] =
                clamped ? Membrane::fix_all : Membrane::fix_x | Membrane::fix_y | Membrane::fix_z;
        if (math::norm(x - Vec3{0.5 * a, 0.5 * a, 0.0}) < 1e-9) centre = i;
    }
    const double dt = 0.5 * m.critical_step();
    for (int s = 0; s < 30000; ++s) {
        m.clear_forces();
        m.add_elastic_forces(static_cast<std::uint64_t>(s));
        m.add_pressure(p);
        m.advance(dt);
    }
    EXPECT_LT(m.kinetic_energy(), 1e-10 * m.strain_energy());
    return -m.pos[centre].z; // p > 0 pushes against the +z normals
}

TEST(MembraneBending, SquarePlatesUnderPressureDeflectAsKirchhoffsSolutions) {
    // Timoshenko & Woinowsky-Krieger, Theory of Plates and Shells (2nd ed., 1959): at the centre
    // of a square plate under a uniform load q, w = α q a⁴ / D with α = 0.00406 simply supported
    // (Navier's series, §30: 0.004062) and 0.00126 clamped (§44: 0.001265). Deflections of a
    // thousandth of the thickness keep the stretching of the mid-plane negligible; 16 × 16
    // squares put the DKT within a per cent of the series.
    const double a = 1.0, t = 0.05, D = rigidity(t);
    const double p = 1e-3 * t * D / (0.00406 * a * a * a * a);
    const double clamped = centre_deflection(a, 16, t, p, true) * D / (p * a * a * a * a);
    const double supported = centre_deflection(a, 16, t, p, false) * D / (p * a * a * a * a);
    EXPECT_NEAR(clamped, 0.001265, 0.01 * 0.001265);
    EXPECT_NEAR(supported, 0.004062, 0.01 * 0.004062);
}

TEST(MembraneBending, UndampedFreeVibrationConservesEnergy) {
    // A clamped plate released from a bent shape, its nodes turned with the slopes: strain
    // (stretching and bending) plus kinetic energy of translations and rotations stays constant.
    const double a = 0.2, t = 5e-3, w0 = 0.5 * t; // turns of up to 0.04 rad
    Membrane m = grainlab::test::square_membrane("plate", a, 10, plate(t, 0.0));
    const double k = std::numbers::pi / a;
    for (std::size_t i = 0; i < m.node_count(); ++i) {
        const Vec3 x = m.pos[i];
        if (x.x < 1e-9 || x.y < 1e-9 || x.x > a - 1e-9 || x.y > a - 1e-9) {
            m.fixed[i] = Membrane::fix_all;
            continue;
        }
        const double sx = std::sin(k * x.x), sy = std::sin(k * x.y);
        m.pos[i].z = w0 * sx * sx * sy * sy;
        const double wx = w0 * 2 * k * sx * std::cos(k * x.x) * sy * sy;
        const double wy = w0 * 2 * k * sy * std::cos(k * x.y) * sx * sx;
        const Vec3 turn{wy, -wx, 0.0}; // θx = ∂w/∂y, θy = −∂w/∂x
        if (const double angle = math::norm(turn); angle > 0.0)
            m.orientation[i] = math::from_axis_angle(turn * (1.0 / angle), angle);
    }
    const double e0 = m.strain_energy();
    const double dt = 0.05 * m.critical_step();
    double worst = 0.0;
    std::vector<Vec3> before, spin;
    for (int n = 0; n < 6000; ++n) {
        m.clear_forces();
        m.add_elastic_forces(static_cast<std::uint64_t>(n));
        const double strain = m.strain_energy();
        before = m.vel, spin = m.angular_velocity;
        m.advance(dt);
        double kinetic = 0.0;
        for (std::size_t i = 0; i < m.node_count(); ++i)
            kinetic +=
                0.5 * m.inertia(i) * math::norm2(0.5 * (before[i] + m.vel[i])) +
                0.5 * m.rotary_inertia(i) * math::norm2(0.5 * (spin[i] + m.angular_velocity[i]));
        worst = std::max(worst, std::abs(strain + kinetic - e0) / e0);
    }
    EXPECT_GT(m.kinetic_energy(), 0.1 * e0); // it did vibrate
    EXPECT_LT(worst, 1e-4);
}

TEST(MembraneBending, CriticalStepIsStable) {
    // Random deflections and turns at 0.99 of the critical step stay bounded, undamped, for
    // a thin plate (stretching sets the step) and a thick one (bending does).
    for (double t : {1e-3, 2e-2}) {
        SCOPED_TRACE(t);
        Membrane m = grainlab::test::square_membrane("plate", 0.1, 6, plate(t, 0.0));
        math::Random rng(7);
        for (std::size_t i = 0; i < m.node_count(); ++i) {
            const Vec3 x = m.pos[i];
            if (x.x < 1e-9 || x.x > 0.1 - 1e-9 || x.y < 1e-9 || x.y > 0.1 - 1e-9) {
                m.fixed[i] = Membrane::fix_all;
                continue;
            }
            m.pos[i] += 1e-5 * Vec3{rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5};
            m.orientation[i] = math::from_axis_angle({1, 0, 0}, 1e-4 * (rng.uniform() - 0.5));
        }
        const double e0 = m.strain_energy();
        EXPECT_LT(grainlab::test::free_membrane_energy(m, 0.99 * m.critical_step(), 20000),
                  2.0 * e0);
    }
}

} // namespace
