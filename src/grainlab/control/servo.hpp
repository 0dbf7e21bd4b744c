#pragma once
// Servo-controlled walls (physics.md §9.2, PFC's `wall servo`): the wall's speed along its
// normal is proportional to its stress error, v = G (σ_meas − σ_target), with the gain
// G = α A / (K Δt) from the summed contact stiffness K on the wall, so that one step changes the
// wall force by α times the error (α < 1: monotone approach without overshoot).

#include <algorithm>
#include <cmath>

namespace grainlab::control {

struct ServoSettings {
    double gain = 0.5;      ///< α, (0, 1)
    double max_speed = 0.0; ///< [m/s] cap on |v|; also the speed when no contact touches the wall
};

/// Outward speed of a wall (positive: away from the specimen, the stress then drops) for its
/// measured and target compressive stresses [Pa] over `area` [m²], with stiffness K [N/m].
inline double servo_speed(double stress, double target, double area, double stiffness, double dt,
                          const ServoSettings& s) {
    if (!(stiffness > 0.0)) return -s.max_speed; // nothing touches: close in
    const double v = s.gain * area / (stiffness * dt) * (stress - target);
    return std::clamp(v, -s.max_speed, s.max_speed);
}

} // namespace grainlab::control
