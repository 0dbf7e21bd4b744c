#pragma once
// The time step (docs/contact-models.md): the critical step from the bodies' masses and the
// stiffness of their contacts, the step the mode sets from it (fixed, automatic or density-scaled),
// and, for density scaling, the inertial masses that make the chosen step stable.

#include "grainlab/engine/bonds.hpp"
#include "grainlab/engine/contacts.hpp"
#include "grainlab/engine/scene.hpp"

#include <limits>
#include <vector>

namespace grainlab::engine {

class TimeStepper {
  public:
    /// The critical step of a body meeting one contact of the stiffest model it can meet, which
    /// bounds the step of bodies without contacts; call when models, masses or radii change.
    void estimate_free_flight(const Scene& s);
    /// Estimates the critical step from the contacts of the last force evaluation (scaling the
    /// inertial masses first in the density-scaled mode) and sets the step its mode asks for;
    /// `first`: an automatic step may start at any size rather than grow from the last.
    void update(const Scene& s, const PairContacts& pairs, const WallContacts& walls,
                const std::vector<Bond>& bonds, bool first);
    /// The step the next integration takes [s].
    double step() const { return dt_; }
    /// The step the last integration took [s] (on-step velocities are half of it ahead).
    double last_step() const { return dt_last_; }
    /// Critical step of the last estimate, without the safety factor [s].
    double critical() const { return dt_critical_; }
    void took(double dt) { dt_last_ = dt; }
    /// The fastest particle of the last integration: an automatic step keeps it within the
    /// kinematic fraction of the skin.
    void set_max_speed(double v) { max_speed_ = v; }

  private:
    /// Clump critical steps and density scaling from the pebbles' stiffness sums; returns the
    /// smallest squared critical step over clumps.
    double clump_timestep(const Scene& s, bool scale, double f);

    /// Per pebble, from the last estimate: the translational stiffness diagonal, Σ kn, Σ ks and
    /// the moment springs' Σ k_rot.
    struct PebbleStiffness {
        Vec3 trans, trans_damp;
        double kn_sum = 0.0, ks_sum = 0.0, moment = 0.0, cn_sum = 0.0, cs_sum = 0.0;
    };
    std::vector<PebbleStiffness> pebble_k_;
    double dt_ = 0.0, dt_last_ = 0.0, dt_critical_ = 0.0, dt_free_ = 0.0;
    double max_speed_ = 0.0;
    /// (t_c/π)² = m_c/k_n of the shortest dashpot contact a body can meet (estimate_free_flight)
    double dashpot_period2_free_ = std::numeric_limits<double>::infinity();

    friend class World; // its checkpoints hold the step
};

} // namespace grainlab::engine
