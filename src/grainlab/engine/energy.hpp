#pragma once
// Energy accounting as PFC does it (docs/contact-models.md), switched on by
// World::start_energy_tracking.
//
// Work done on the particles (by moving walls, by gravity and applied loads) must equal what they
// hold (kinetic energy, strain energy in contacts, bonds and rolling springs) plus what has been
// dissipated (friction slip, dashpots, local damping, rolling slip, bonds breaking, contacts
// ending). The works and dissipations accumulate every step per particle — a contact's share
// goes to the particle that owns its row — so that every sum has a fixed order and the totals do
// not depend on the number of threads. A contact's strain energy is the work done on its springs
// (contacts.hpp ContactWork); the kinetic, bond and rolling energies come from the state.

namespace grainlab::engine {

/// Cumulative works and dissipations of one particle [J].
struct EnergyTally {
    double boundary = 0.0; ///< work of moving rigid walls on it, ½(F_old + F_new)·v_wall Δt
    double membrane = 0.0; ///< work of membranes on it, the same way
    double body = 0.0;     ///< work of gravity and applied loads, F·½(v⁻ + v⁺)Δt
    double damping = 0.0;  ///< dissipated by local damping, −F_d·½(v⁻ + v⁺)Δt
    double slip = 0.0;    ///< dissipated by friction slip (PFC energy-slip, docs/contact-models.md)
    double dashpot = 0.0; ///< dissipated by contact dashpots (docs/contact-models.md)
    double rolling_slip = 0.0; ///< dissipated by rolling-resistance slip (docs/contact-models.md)
    /// Strain energy held by bonds when they broke and by contacts when they ended
    /// (docs/contact-models.md); for a contact that ends unloaded, the time-integration error of
    /// its first and last steps.
    double broken = 0.0;
};

/// The energy budget of the whole assembly, particles and membranes, since tracking started
/// [J].
struct EnergyBudget {
    // work done on the assembly
    double boundary = 0.0; ///< by moving rigid walls, on particles and on tied membrane nodes
    double body = 0.0;     ///< by gravity and applied loads
    double pressure = 0.0; ///< by a membrane's pressure
    /// The particle–membrane contacts' work on both sides together: zero for an exact
    /// coupling, a residue of the interpolation and discretisation.
    double coupling = 0.0;
    /// Kinetic energy that raising a membrane's inertial masses (scaled inertia) adds.
    double membrane_scaling = 0.0;
    // held now
    double kinetic = 0.0;     ///< ½ m v² + ½ I ω² with the inertial masses, on-step velocities
    double strain = 0.0;      ///< contact springs (linear, Hertz)
    double bond_strain = 0.0; ///< parallel bonds
    double rolling_strain = 0.0;   ///< rolling-resistance springs, ½|M_r|²/k_r
    double membrane_strain = 0.0;  ///< membranes' elements, Σ A₀ t ½ σ:ε
    double membrane_kinetic = 0.0; ///< membranes' nodes, inertial masses, half-step velocities
    // dissipated
    double slip = 0.0, dashpot = 0.0, damping = 0.0, rolling_slip = 0.0, broken = 0.0;
    double membrane_damping = 0.0; ///< by the membranes' viscous dampers
    // held when tracking started
    double initial = 0.0;

    double work_in() const { return boundary + body + pressure + coupling + membrane_scaling; }
    double held() const {
        return kinetic + strain + bond_strain + rolling_strain + membrane_strain + membrane_kinetic;
    }
    double dissipated() const {
        return slip + dashpot + damping + rolling_slip + broken + membrane_damping;
    }
    /// work in − (change of what is held + dissipated); zero for an exact balance.
    double imbalance() const { return work_in() - (held() - initial + dissipated()); }
};

} // namespace grainlab::engine
