// The linear contact law against analytic solutions (docs/contact-models.md).

#include "helpers.hpp"

#include <cstdio>
#include <gtest/gtest.h>

using namespace grainlab::test;

namespace {

struct Impact {
    double duration, restitution, step;
};

/// Two equal spheres meet head-on at relative speed 2 v0 without gravity, `steps` per contact
/// (0: the automatic step). `phase` ∈ [0, 1) shifts the first touch within a step.
Impact head_on_impact(double beta, double kn, double steps = 2000.0, double phase = 0.0,
                      DashpotVelocity velocity = DashpotVelocity::on_step) {
    const double r = 0.005, rho = 2650.0, v0 = 0.1;
    LinearParams lin = LinearParams::from_stiffness(kn, kn / 1.5, 0.5);
    lin.damp_normal = beta;
    World w = make_world(lin, 0.5 * r, rho);
    w.settings().dashpot_velocity = velocity;
    const double m = sphere_mass(r, rho), mc = 0.5 * m;
    const double tc = std::numbers::pi / (std::sqrt(kn / mc) * std::sqrt(1.0 - beta * beta));
    if (steps > 0.0) use_fixed_step(w, tc / steps);
    const double gap = 2e-4 + (steps > 0.0 ? phase * 2.0 * v0 * tc / steps : 0.0);
    w.add_sphere({-r - 0.5 * gap, 0, 0}, r, 0);
    w.add_sphere({r + 0.5 * gap, 0, 0}, r, 0);
    w.particles().vel[0] = {v0, 0, 0};
    w.particles().vel[1] = {-v0, 0, 0};
    w.prepare();
    double t_start = -1.0, t_end = -1.0;
    for (int k = 0; k < 2000000 && t_end < 0.0; ++k) {
        const double t_before = w.time();
        w.step();
        if (t_start < 0.0 && w.contact_count() == 1) t_start = 0.5 * (t_before + w.time());
        if (t_start >= 0.0 && w.contact_count() == 0) t_end = 0.5 * (t_before + w.time());
    }
    w.run(3); // the kicks of the last forces (an on-step dashpot's separation pull, one step on)
    const auto& p = w.particles();
    const double v_after = p.vel[p.index_of(1)].x - p.vel[p.index_of(0)].x;
    return {t_end - t_start, v_after / (2.0 * v0), w.timestep()};
}

double damping_ratio_of(double e) {
    return -std::log(e) /
           std::sqrt(std::numbers::pi * std::numbers::pi + std::log(e) * std::log(e));
}

} // namespace

TEST(LinearContact, ImpactDurationAndRestitutionMatchSpringDashpot) {
    for (double e : {0.9, 0.5, 0.2}) {
        const double beta = damping_ratio_of(e);
        const double kn = 1e5, m = sphere_mass(0.005, 2650.0), mc = 0.5 * m;
        const double tc = std::numbers::pi / (std::sqrt(kn / mc) * std::sqrt(1.0 - beta * beta));
        const Impact got = head_on_impact(beta, kn);
        EXPECT_NEAR(got.duration / tc, 1.0, 0.01) << "e = " << e;
        EXPECT_NEAR(got.restitution / e, 1.0, 0.01) << "e = " << e;
    }
}

TEST(LinearContact, DashpotRestitutionErrorIsSecondOrderInTheStep) {
    // On-step dashpots (the velocity at the force's instant, and the part of the step in
    // contact at touch and separation): the leapfrog's error in e is that of a second-order
    // scheme, at most about 3/N² for N steps per contact, wherever the touch falls between steps
    // (contact-models.md tabulates it). A first-order error would be 0.1–0.4/N.
    for (double e : {0.2, 0.5, 0.9})
        // Not a whole number of steps per contact: the touch and the separation then fall at
        // different places within their steps, and neither's error can cancel the other's.
        for (double steps : {30.4, 60.4, 120.4, 250.4, 1000.4})
            for (double phase : {0.0, 0.3, 0.6, 0.9}) {
                const double error =
                    head_on_impact(damping_ratio_of(e), 1e5, steps, phase).restitution - e;
                if (phase == 0.0)
                    std::printf("e = %.1f, %6.1f steps per contact: e_measured − e = %+.3e\n", e,
                                steps, error);
                EXPECT_LT(std::fabs(error) * steps * steps, 3.0)
                    << "e = " << e << ", " << steps << " steps, phase " << phase;
            }
}

TEST(LinearContact, HalfStepDashpotRestitutionErrorIsFirstOrder) {
    // PFC's and LIGGGHTS's convention (DashpotVelocity::half_step): the dashpot acts with
    // v(t − Δt/2) for whole steps, and the error falls only as 1/N: 0.30–0.40/N for e = 0.5.
    for (double steps : {250.0, 1000.0, 4000.0}) {
        const double error =
            head_on_impact(damping_ratio_of(0.5), 1e5, steps, 0.0, DashpotVelocity::half_step)
                .restitution -
            0.5;
        EXPECT_GT(std::fabs(error) * steps, 0.30) << steps << " steps";
        EXPECT_LT(std::fabs(error) * steps, 0.40) << steps << " steps";
    }
}

TEST(LinearContact, AutomaticStepGivesTheRestitutionWithinOneThousandth) {
    // TimestepSettings::steps_per_contact (60 by default) resolves every dashpot contact well
    // enough for e to within 1e-3, where the stability limit alone would give about two steps
    // per contact.
    const double kn = 1e5, mc = 0.5 * sphere_mass(0.005, 2650.0);
    for (double e : {0.1, 0.3, 0.5, 0.7, 0.9}) {
        const Impact got = head_on_impact(damping_ratio_of(e), kn, 0.0);
        std::printf("e = %.1f, automatic step: %.1f steps per contact, e_measured − e = %+.3e\n", e,
                    got.duration / got.step, got.restitution - e);
        EXPECT_LE(got.step, std::numbers::pi * std::sqrt(mc / kn) / 60.0 * (1.0 + 1e-12));
        EXPECT_NEAR(got.restitution, e, 1e-3) << "e = " << e;
    }
}

TEST(LinearContact, WallImpactRestitutionIsSecondOrderInTheStep) {
    // A sphere hitting a plane wall head-on, the wall as piece 1: the same on-step dashpot,
    // and the separation pull of the first evaluation apart (its kick follows a step later).
    const double r = 0.005, rho = 2650.0, v0 = 0.1, kn = 1e5, e = 0.5;
    const double beta = damping_ratio_of(e), m = sphere_mass(r, rho);
    const double tc = std::numbers::pi / (std::sqrt(kn / m) * std::sqrt(1.0 - beta * beta));
    for (double steps : {60.4, 250.4})
        for (double phase : {0.0, 0.25, 0.5, 0.75}) {
            LinearParams lin = LinearParams::from_stiffness(kn, kn / 1.5, 0.5);
            lin.damp_normal = beta;
            World w = make_world(lin, 0.5 * r, rho);
            use_fixed_step(w, tc / steps);
            w.settings().domain = Box{{-1, -1, -1}, {1, 1, 1}};
            w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, 1));
            w.add_sphere({0, 0, r + 1e-4 + phase * v0 * tc / steps}, r, 0);
            w.particles().vel[0] = {0, 0, -v0};
            w.prepare();
            while (w.particles().vel[0].z < 0.0 || w.wall_contact_count() > 0) w.step();
            w.run(3);
            const double error = w.particles().vel[0].z / v0 - e;
            EXPECT_LT(std::fabs(error) * steps * steps, 3.0) << steps << " steps, phase " << phase;
        }
}

TEST(LinearContact, UndampedImpactIsElastic) {
    const Impact got = head_on_impact(0.0, 1e5);
    EXPECT_NEAR(got.restitution, 1.0, 1e-3);
}

TEST(LinearContact, DeformabilityMethodGivesStiffnessFromModulus) {
    // docs/contact-models.md: kn = π min(R)² E* / (R1 + R2); against a wall kn = π R E*.
    LinearParams p = LinearParams::from_modulus(1e8, 2.0, 0.5);
    const LinearConstants ball = resolve(p, 0.002, 0.003, 1.0, 1.0);
    EXPECT_DOUBLE_EQ(ball.kn, std::numbers::pi * 0.002 * 0.002 * 1e8 / 0.005);
    EXPECT_DOUBLE_EQ(ball.ks, ball.kn / 2.0);
    const LinearConstants wall = resolve(p, 0.002, 0.0, 1.0, 0.0);
    EXPECT_DOUBLE_EQ(wall.kn, std::numbers::pi * 0.002 * 1e8);
}

namespace {
/// Smallest normal force on the right-hand sphere during a damped head-on impact.
double least_normal_force(DashpotMode mode) {
    const double r = 0.005, kn = 1e5;
    LinearParams lin = LinearParams::from_stiffness(kn, kn, 0.5);
    lin.damp_normal = 0.5;
    lin.dashpot_mode = mode;
    World w = make_world(lin, 0.5 * r);
    use_fixed_step(w, 1e-6);
    w.add_sphere({-r - 1e-5, 0, 0}, r, 0);
    w.add_sphere({r + 1e-5, 0, 0}, r, 0);
    w.particles().vel[0] = {0.1, 0, 0};
    w.particles().vel[1] = {-0.1, 0, 0};
    w.prepare();
    double least = 0.0;
    for (int k = 0; k < 20000; ++k) {
        w.step();
        least = std::min(least, w.contact_force(1).x); // + x pushes sphere 1 away: compression
    }
    return least;
}
} // namespace

TEST(LinearContact, NoTensionDashpotNeverPullsThePiecesTogether) {
    // PFC dp_mode 1 limits the dashpot so that the total normal force stays compressive; in
    // mode 0 the dashpot pulls as the spheres separate (docs/contact-models.md).
    EXPECT_LT(least_normal_force(DashpotMode::full), -1e-3);
    EXPECT_GE(least_normal_force(DashpotMode::no_tension), -1e-12); // zero up to round-off
}
