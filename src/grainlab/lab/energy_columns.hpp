#pragma once
// The energy budget's columns of a history (docs/contact-models.md), in the order of columns.hpp.

#include "grainlab/engine/energy.hpp"

namespace grainlab::lab {

/// Which terms a test's history shows; the others are kept in checkpoints all the same.
struct EnergyColumns {
    bool bonds = true;    ///< bond, rolling-spring and broken-bond terms
    bool membrane = true; ///< a membrane's pressure work, energies, damping and coupling
};

template <class V, class E>
void energy_columns(V& v, E& e, EnergyColumns which) {
    const bool all = which.bonds;
    v.real("energy_boundary", "J", e.boundary, 9,
           "work of the rigid walls on the particles (and on a sleeve's tied rings) since the "
           "start of the test");
    v.real("energy_body", "J", e.body, 9, "work of gravity and applied loads");
    if (which.membrane) {
        v.real("energy_pressure", "J", e.pressure, 9, "work of the cell pressure on the sleeve");
        v.real("energy_coupling", "J", e.coupling, 9,
               "the particle–sleeve contacts' work on both sides together; 0 for an exact "
               "coupling");
        v.real("energy_membrane_scaling", "J", e.membrane_scaling, 9,
               "kinetic energy added by raising the sleeve's inertial masses (scaled inertia)");
    } else {
        v.kept(e.pressure), v.kept(e.coupling), v.kept(e.membrane_scaling);
    }
    v.real("energy_kinetic", "J", e.kinetic, 9,
           "kinetic energy now (inertial masses, on-step velocities)");
    v.real("energy_strain", "J", e.strain, 9, "strain energy of the contact springs now");
    if (all) {
        v.real("energy_bond_strain", "J", e.bond_strain, 9,
               "strain energy of the parallel bonds now");
        v.real("energy_rolling_strain", "J", e.rolling_strain, 9,
               "strain energy of the rolling springs now");
    } else {
        v.kept(e.bond_strain), v.kept(e.rolling_strain);
    }
    if (which.membrane) {
        v.real("energy_membrane_strain", "J", e.membrane_strain, 9,
               "strain energy of the sleeve now");
        v.real("energy_membrane_kinetic", "J", e.membrane_kinetic, 9,
               "kinetic energy of the sleeve's nodes now (inertial masses)");
    } else {
        v.kept(e.membrane_strain), v.kept(e.membrane_kinetic);
    }
    v.real("energy_slip", "J", e.slip, 9, "dissipated by frictional slip");
    v.real("energy_dashpot", "J", e.dashpot, 9, "dissipated by the contact dashpots");
    v.real("energy_damping", "J", e.damping, 9, "dissipated by local damping");
    v.real("energy_rolling_slip", "J", e.rolling_slip, 9,
           "dissipated by rolling slip and the rolling dampers");
    if (all)
        v.real("energy_broken", "J", e.broken, 9, "released by broken bonds");
    else
        v.kept(e.broken);
    if (which.membrane)
        v.real("energy_membrane_damping", "J", e.membrane_damping, 9,
               "dissipated by the sleeve's dampers");
    else
        v.kept(e.membrane_damping);
    v.kept(e.initial);
    v.derived("energy_imbalance", "J", e.imbalance(), 6,
              "work in − (change of what is held + dissipated); 0 for an exact balance");
}

} // namespace grainlab::lab
