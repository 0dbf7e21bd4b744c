// Fixed velocities and spins (PFC's `ball fix`) and velocities set on step, against free flight
// and the driven sphere on a plane.

#include "helpers.hpp"

#include <gtest/gtest.h>

using namespace grainlab::test;

TEST(MotionControl, VelocitySetOnStepGivesTheExactFreeFlight) {
    // Leapfrog is exact for a constant force: with v(0) set on step the centre follows
    // x0 + v0 t + ½ g t²; written into particles().vel (the half step) it is v0 t + ½ g t² +
    // ½ g Δt t (g pointing down: below by ½ g Δt t).
    const double g = 9.81, dt = 1e-4;
    const Vec3 v0{0.3, 0, 1.0};
    for (bool on_step : {true, false}) {
        World w = make_world(LinearParams::from_stiffness(1e5, 1e5, 0.5), 1e-3);
        w.settings().gravity = {0, 0, -g};
        w.settings().domain = Box{{-10, -10, -10}, {10, 10, 10}};
        use_fixed_step(w, dt);
        const ParticleId id = w.add_sphere({0, 0, 0}, 0.005, 0);
        if (on_step) {
            w.set_velocity_on_step(id, v0);
        } else {
            w.particles().vel[0] = v0;
        }
        w.run(1000);
        const double t = w.time();
        const Vec3 x = w.particles().pos[0];
        const double exact = v0.z * t - 0.5 * g * t * t;
        if (on_step) {
            EXPECT_NEAR(x.z, exact, 1e-12);
            EXPECT_NEAR(x.x, v0.x * t, 1e-12);
        } else {
            EXPECT_NEAR(x.z - exact, -0.5 * g * dt * t, 1e-12);
        }
    }
}

TEST(MotionControl, FixedVelocityHoldsAgainstGravityAndContacts) {
    // A sphere fixed at rest under gravity stays; one fixed at a speed along x moves at it
    // exactly while the y and z components stay free; a second sphere resting on the fixed one
    // is carried by its contact. Released, it falls.
    const double r = 0.005, g = 9.81;
    World w = make_world(LinearParams::from_stiffness(1e5, 1e5, 0.5), 0.5 * r);
    w.settings().gravity = {0, 0, -g};
    w.settings().domain = Box{{-10, -10, -10}, {10, 10, 10}};
    use_fixed_step(w, 1e-5);
    const ParticleId a = w.add_sphere({0, 0, 0}, r, 0);
    const ParticleId b = w.add_sphere({0, 0, 2 * r}, r, 0);
    w.fix_velocity(a, {});
    w.run(20000);
    const auto& p = w.particles();
    EXPECT_EQ(p.pos[p.index_of(a)], (Vec3{0, 0, 0}));
    EXPECT_NEAR(p.pos[p.index_of(b)].z, 2 * r, 0.01 * r); // resting on it
    w.free_motion(a);
    w.fix_velocity(a, {0.1, 0, 0}, {.x = true, .y = false, .z = false});
    const double t0 = w.time();
    w.run(1000);
    EXPECT_NEAR(p.pos[p.index_of(a)].x, 0.1 * (w.time() - t0), 1e-12);
    EXPECT_LT(p.pos[p.index_of(a)].z, -1e-4); // z is free: it falls
    EXPECT_THROW(w.fix_velocity(12345, {}), std::out_of_range);
}

TEST(MotionControl, SphereWithFixedSpinIsDrivenUntilItRolls) {
    // A sphere spun at ω0 and held at that spin, set on a plane with friction μ: friction drives
    // it at a = μg until its contact point stops slipping, v = ω0R at t = ω0R/(μg), then it rolls
    // at ω0R.
    const double r = 0.01, rho = 2650.0, mu = 0.3, g = 9.81, kn = 1e7, spin = 50.0;
    LinearParams lin = LinearParams::from_stiffness(kn, kn, mu);
    lin.damp_normal = 0.7;
    World w = make_world(lin, 0.2 * r, rho);
    w.settings().gravity = {0, 0, -g};
    w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, 1));
    w.settings().domain = Box{{-10, -10, -10}, {10, 10, 10}};
    const ParticleId id = w.add_sphere({0, 0, r - sphere_mass(r, rho) * g / kn}, r, 0);
    w.fix_spin(id, {0, spin, 0});
    use_fixed_step(w, 2e-6);
    w.prepare();
    const double t_roll = spin * r / (mu * g);
    double t_slip_end = -1.0;
    while (w.time() < 1.5 * t_roll) {
        w.step();
        const auto& p = w.particles();
        EXPECT_EQ(p.angvel[0].y, spin);
        if (t_slip_end < 0.0 && spin * r - p.vel[0].x < 1e-3 * spin * r) t_slip_end = w.time();
    }
    EXPECT_NEAR(t_slip_end / t_roll, 1.0, 0.01);
    EXPECT_NEAR(w.particles().vel[0].x / (spin * r), 1.0, 1e-3);
}
