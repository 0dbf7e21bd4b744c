#pragma once
// The energy budget's columns of a history (physics.md §13), in the order of columns.hpp.

#include "grainlab/engine/energy.hpp"

namespace grainlab::lab {

/// `all`: every term; `unbonded`: without the bond, rolling-spring and broken-bond terms (kept
/// in checkpoints all the same).
enum class EnergyColumns { all, unbonded };

template <class V, class E>
void energy_columns(V& v, E& e, EnergyColumns which) {
    const bool all = which == EnergyColumns::all;
    v.real("energy_boundary", "J", e.boundary, 9,
           "work of the walls on the particles since the start of the test");
    v.real("energy_body", "J", e.body, 9, "work of gravity and applied loads");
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
    v.real("energy_slip", "J", e.slip, 9, "dissipated by frictional slip");
    v.real("energy_dashpot", "J", e.dashpot, 9, "dissipated by the contact dashpots");
    v.real("energy_damping", "J", e.damping, 9, "dissipated by local damping");
    v.real("energy_rolling_slip", "J", e.rolling_slip, 9,
           "dissipated by rolling slip and the rolling dampers");
    if (all)
        v.real("energy_broken", "J", e.broken, 9, "released by broken bonds");
    else
        v.kept(e.broken);
    v.kept(e.initial);
    v.derived("energy_imbalance", "J", e.imbalance(), 6,
              "work in − (change of what is held + dissipated); 0 for an exact balance");
}

} // namespace grainlab::lab
