#pragma once
// The settings every lab test has, whatever it shears: how it records, damps and consolidates.

#include "grainlab/control/servo.hpp"
#include "grainlab/io/keys.hpp"
#include "grainlab/lab/consolidation.hpp"

namespace grainlab::lab {

struct TestSettings {
    int record_steps = 1000;      ///< one history row per this many steps while consolidating
    double local_damping = 0.7;   ///< PFC local damping during the test
    double inertial_limit = 1e-3; ///< quasi-static bound of the inertial number (docs/triaxial.md)
    /// Inertial masses raised so that the time step is √(this) times the automatic one
    /// (density scaling, docs/triaxial.md); 1: real masses.
    double density_scaling = 1.0;
    bool energy =
        true; ///< track the energy budget from the start of the test (docs/contact-models.md)
    ConsolidationCriteria consolidation;
    /// max_speed 0: 0.002 of the smallest radius per step. A short integral time: shearing
    /// a stiff specimen changes its lateral load within a few hundred steps.
    control::ServoSettings servo{0.5, 0.0, 200};
};

/// The keys of TestSettings in a test's [test] table (io/keys.hpp).
template <class K, class S>
void test_settings_keys(K& k, S& s) {
    using io::Dimension;
    k.integer("record_steps", s.record_steps, 1, 100'000'000,
              "one history row per this many steps while consolidating");
    k.number("local_damping", s.local_damping, Dimension::none, 0.0, 0.99, "[0, 0.99]",
             "local (non-viscous) damping during the test, as PFC's");
    k.number("inertial_limit", s.inertial_limit, Dimension::none, 1e-8, 1.0, "[1e-8, 1]",
             "the inertial number below which shearing counts as quasi-static (a warning above)");
    k.number("density_scaling", s.density_scaling, Dimension::none, 1.0, 1e6, "[1 (none), 1e6]",
             "inertial masses raised so that the time step is √(this) times the automatic one");
    k.boolean("energy", s.energy, "track the energy budget from the start of the test");
    k.table("consolidation", "when the consolidation ends", [&](auto& c) {
        auto& cc = s.consolidation;
        c.number("stress_tolerance", cc.stress_tolerance, Dimension::fraction, 1e-6, 0.5,
                 "[1e-4 %, 50 %]", "every held stress within this of its target, over a check");
        c.number("unbalanced_force_ratio", cc.unbalanced_force_ratio, Dimension::none, 1e-9, 1.0,
                 "[1e-9, 1]", "mean resultant over mean contact force, at most this");
        c.integer("check_interval", cc.check_interval, 1, 1'000'000,
                  "steps between the checks (the stresses are averaged over them)");
        c.integer("max_steps", cc.max_steps, 100, 1'000'000'000,
                  "a consolidation not done by then ends with a warning");
    });
    k.table("servo", "the servo-controlled walls", [&](auto& c) {
        c.number("gain", s.servo.gain, Dimension::none, 1e-3, 0.99, "[0.001, 0.99]",
                 "the fraction of the stress error a wall corrects per step");
        c.number("integral_steps", s.servo.integral_steps, Dimension::none, 0.0, 1e9,
                 "0 (off) or [1, 1e9]", "the integral term's time in steps");
    });
}

} // namespace grainlab::lab
