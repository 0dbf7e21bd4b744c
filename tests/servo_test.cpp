// The wall servo (control/servo.hpp, docs/triaxial.md) on a plant with a known answer: a wall
// pressing a specimen 50 times softer than the wall's own contacts, while the specimen creeps
// away from the wall at a constant speed (a specimen that keeps compacting).
#include "grainlab/control/servo.hpp"

#include <cmath>
#include <gtest/gtest.h>

using grainlab::control::Servo;
using grainlab::control::ServoSettings;

namespace {
constexpr double area = 0.01, k_wall = 1e8, k_specimen = 2e6, dt = 1e-6, target = 1e5;
constexpr double creep = 1e-3; // [m/s] the specimen's surface moving away from the wall

struct Outcome {
    double final_error = 0.0; ///< σ − σ_target at the end [Pa]
    double worst_overshoot = 0.0;
};

Outcome run(const ServoSettings& s, int steps) {
    Servo servo;
    double compression = target * area / k_specimen; // starts at the target stress
    Outcome r;
    for (int i = 0; i < steps; ++i) {
        const double stress = k_specimen * compression / area;
        const double v = servo.speed(stress, target, area, k_wall, dt, s);
        compression -= (v + creep) * dt;
        r.final_error = k_specimen * compression / area - target;
        if (i > steps / 2) r.worst_overshoot = std::fmax(r.worst_overshoot, r.final_error);
    }
    return r;
}
} // namespace

TEST(Servo, ProportionalServoLagsACreepingSpecimenByItsSpeedOverTheGain) {
    ServoSettings s;
    s.max_speed = 1.0;
    s.integral_steps = 0.0; // PFC's servo
    const Outcome r = run(s, 200000);
    const double gain = s.gain * area / (k_wall * dt);
    EXPECT_NEAR(r.final_error, -creep / gain, 1e-3 * creep / gain); // −20 kPa of 100
}

TEST(Servo, IntegralTermRemovesTheLagWithoutOvershoot) {
    ServoSettings s;
    s.max_speed = 1.0; // integral_steps: the default
    const Outcome r = run(s, 200000);
    const double lag = creep / (s.gain * area / (k_wall * dt));
    EXPECT_LT(std::fabs(r.final_error), 1e-4 * lag);
    EXPECT_LT(r.worst_overshoot, 1e-3 * target);
}

TEST(Servo, ClosesInAtTheSpeedCapWhenNothingTouches) {
    ServoSettings s;
    s.max_speed = 0.25;
    Servo servo;
    EXPECT_EQ(servo.speed(0.0, target, area, 0.0, dt, s), -0.25);
    EXPECT_EQ(servo.speed(1e9, target, area, k_wall, dt, s), 0.25); // capped
}
