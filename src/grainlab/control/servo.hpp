#pragma once
// Servo-controlled walls (docs/triaxial.md, PFC's `wall servo`): the wall's speed along its
// normal is proportional to its stress error, v = G (σ_meas − σ_target), with the gain
// G = α A / (K Δt) from the summed contact stiffness K on the wall, so that one step changes the
// wall force by α times the error (α < 1: monotone approach without overshoot).
//
// K counts only the contacts on the wall; the specimen behind them is far softer (it is many
// contacts in series), so a purely proportional servo lags a specimen that keeps compacting or
// dilating: its steady error is the specimen's speed divided by G. An integral term removes that
// lag: the speed the error asked for is accumulated with the weight 1/N per step, so an error
// that persists over N steps adds its own speed again. N must exceed the time the specimen takes
// to answer a wall move (a few elastic wave crossings); integral_steps = 0 gives PFC's servo.

#include <algorithm>
#include <cmath>

namespace grainlab::control {

struct ServoSettings {
    double gain = 0.5;      ///< α, (0, 1)
    double max_speed = 0.0; ///< [m/s] cap on |v|; also the speed when no contact touches the wall
    double integral_steps = 1000; ///< N [steps] of the integral term; 0: proportional only
};

/// One servo-controlled wall (or pair of walls moving together): keeps the integral term.
class Servo {
  public:
    /// Outward speed (positive: away from the specimen, the stress then drops) for the measured
    /// and target compressive stresses [Pa] over `area` [m²], with contact stiffness K [N/m].
    double speed(double stress, double target, double area, double stiffness, double dt,
                 const ServoSettings& s) {
        if (!(stiffness > 0.0)) { // nothing touches: close in
            integral_ = 0.0;
            return -s.max_speed;
        }
        const double p = s.gain * area / (stiffness * dt) * (stress - target);
        // Anti-windup: no integration while the proportional part alone saturates (a large
        // transient, e.g. the overload after restoring stiffer contacts).
        if (s.integral_steps > 0.0 && std::fabs(p) < s.max_speed)
            integral_ = std::clamp(integral_ + p / s.integral_steps, -s.max_speed, s.max_speed);
        return std::clamp(p + integral_, -s.max_speed, s.max_speed);
    }
    void reset() { integral_ = 0.0; }
    double integral() const { return integral_; }
    void set_integral(double v) { integral_ = v; } ///< restoring a checkpoint

  private:
    double integral_ = 0.0;
};

} // namespace grainlab::control
