// The linear contact law against analytic solutions (physics.md §2.3, §3).

#include "helpers.hpp"

#include <cstdio>
#include <gtest/gtest.h>

using namespace grainlab::test;

namespace {

struct Impact {
    double duration, restitution;
};

/// Two equal spheres meet head-on at relative speed 2 v0 without gravity, `steps` per contact.
Impact head_on_impact(double beta, double kn, double steps = 2000.0) {
    const double r = 0.005, rho = 2650.0, v0 = 0.1;
    LinearParams lin = LinearParams::from_stiffness(kn, kn / 1.5, 0.5);
    lin.damp_normal = beta;
    World w = make_world(lin, 0.5 * r, rho);
    const double m = sphere_mass(r, rho), mc = 0.5 * m;
    const double tc = std::numbers::pi / (std::sqrt(kn / mc) * std::sqrt(1.0 - beta * beta));
    use_fixed_step(w, tc / steps);
    w.add_sphere({-r - 0.0001, 0, 0}, r, 0);
    w.add_sphere({r + 0.0001, 0, 0}, r, 0);
    w.particles().vel[0] = {v0, 0, 0};
    w.particles().vel[1] = {-v0, 0, 0};
    w.prepare();
    double t_start = -1.0, t_end = -1.0;
    for (int k = 0; k < 200000 && t_end < 0.0; ++k) {
        const double t_before = w.time();
        w.step();
        if (t_start < 0.0 && w.contact_count() == 1) t_start = 0.5 * (t_before + w.time());
        if (t_start >= 0.0 && w.contact_count() == 0) t_end = 0.5 * (t_before + w.time());
    }
    const auto& p = w.particles();
    const double v_after = p.vel[p.index_of(1)].x - p.vel[p.index_of(0)].x;
    return {t_end - t_start, v_after / (2.0 * v0)};
}

} // namespace

TEST(LinearContact, ImpactDurationAndRestitutionMatchSpringDashpot) {
    for (double e : {0.9, 0.5, 0.2}) {
        const double beta = -std::log(e) / std::sqrt(std::numbers::pi * std::numbers::pi +
                                                     std::log(e) * std::log(e));
        const double kn = 1e5, m = sphere_mass(0.005, 2650.0), mc = 0.5 * m;
        const double tc = std::numbers::pi / (std::sqrt(kn / mc) * std::sqrt(1.0 - beta * beta));
        const Impact got = head_on_impact(beta, kn);
        EXPECT_NEAR(got.duration / tc, 1.0, 0.01) << "e = " << e;
        EXPECT_NEAR(got.restitution / e, 1.0, 0.01) << "e = " << e;
    }
}

TEST(LinearContact, DashpotRestitutionErrorIsFirstOrderInTheStep) {
    // The dashpot acts with the half-step velocity v(t − Δt/2) and for whole steps at first
    // touch and separation, so the restitution error is of first order in Δt: for e = 0.5 it is
    // 0.34–0.36 divided by the steps per contact, of either sign as the touch falls between
    // steps (contact-models.md tabulates it); the spring alone is second order (below).
    const double e = 0.5;
    const double beta =
        -std::log(e) / std::sqrt(std::numbers::pi * std::numbers::pi + std::log(e) * std::log(e));
    for (double steps : {250.0, 500.0, 1000.0, 2000.0, 4000.0, 8000.0, 16000.0}) {
        const double error = head_on_impact(beta, 1e5, steps).restitution - e;
        std::printf("e = 0.5, %5.0f steps per contact: e_measured − e = %+.3e\n", steps, error);
        EXPECT_GT(std::fabs(error) * steps, 0.30) << steps << " steps";
        EXPECT_LT(std::fabs(error) * steps, 0.40) << steps << " steps";
    }
}

TEST(LinearContact, UndampedImpactIsElastic) {
    const Impact got = head_on_impact(0.0, 1e5);
    EXPECT_NEAR(got.restitution, 1.0, 1e-3);
}

TEST(LinearContact, DeformabilityMethodGivesStiffnessFromModulus) {
    // physics.md §3.2: kn = π min(R)² E* / (R1 + R2); against a wall kn = π R E*.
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
    // mode 0 the dashpot pulls as the spheres separate (physics.md §2.2).
    EXPECT_LT(least_normal_force(DashpotMode::full), -1e-3);
    EXPECT_GE(least_normal_force(DashpotMode::no_tension), -1e-12); // zero up to round-off
}
