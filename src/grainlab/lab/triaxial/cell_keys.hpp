#pragma once
// What the scenarios of every triaxial test share: one test per confining pressure, and the keys
// of TriaxialCellSpec in the [test] table, declared once (io/keys.hpp): the drainage and the
// confining pressures first, the lateral boundary and the shared settings after a test's own
// keys.

#include "grainlab/io/keys.hpp"
#include "grainlab/lab/level_folder.hpp"
#include "grainlab/lab/triaxial/apparatus.hpp"

#include <vector>

namespace grainlab::lab {

/// The tests of a triaxial scenario: one per confining pressure, each `test` at its σ3.
template <class Spec>
struct ConfiningTests {
    Spec test;                     ///< all but confining
    std::vector<double> confining; ///< [Pa], one test each
    std::size_t count() const { return confining.size(); }
    /// The spec of test i (of confining.size()).
    Spec spec(std::size_t i) const {
        Spec t = test;
        t.confining = confining.at(i);
        return t;
    }
    /// The sub-folder of test i when there are several.
    std::string folder(std::size_t i) const { return stress_folder(confining.at(i)); }
};

template <class K, class T, class C>
void cell_stress_keys(K& k, T& t, C& confining) {
    k.choice(
        "drainage", t.drainage,
        io::Choices<Drainage>{{"drained", Drainage::drained}, {"undrained", Drainage::undrained}},
        "drained: σ3 held by the servo; undrained: constant volume, Δu = σ3,0 − σ3");
    k.levels("confining", confining, io::Dimension::stress, 1.0, 1e9, "[1 Pa, 1 GPa]",
             "σ3, one test per value");
}

template <class K, class T>
void cell_boundary_keys(K& k, T& t) {
    using io::Dimension;
    k.number("confining_tolerance", t.confining_tolerance, Dimension::fraction, 1e-6, 0.5,
             "[1e-4 %, 50 %]",
             "drained shearing: σ3, averaged over each row, within this of its target");
    k.spheres("measure_spheres", t.measure_spheres,
              "measurement spheres, centres from the specimen's centre, each inside it");
    k.choice(
        "boundary", t.boundary,
        io::Choices<LateralBoundary>{{"rigid", LateralBoundary::rigid},
                                     {"membrane", LateralBoundary::membrane},
                                     {"particle_membrane", LateralBoundary::particle_membrane}},
        "the lateral boundary while shearing: rigid, the cylinder of the "
        "consolidation; membrane, a sleeve of finite elements placed on the "
        "consolidated specimen ([test.membrane]); particle_membrane, a membrane of "
        "bonded spheres placed on it ([test.particle_membrane])");
    k.when("test.boundary = \"membrane\"", t.boundary == LateralBoundary::membrane, [&](auto& m) {
        m.table("membrane", "the sleeve (test.boundary = \"membrane\")",
                [&](auto& sleeve) { SleeveSpec::keys(sleeve, t.sleeve); });
    });
    k.when("test.boundary = \"particle_membrane\"",
           t.boundary == LateralBoundary::particle_membrane, [&](auto& m) {
               m.table("particle_membrane",
                       "the membrane of bonded spheres (test.boundary = \"particle_membrane\")",
                       [&](auto& p) { ParticleMembraneSpec::keys(p, t.particle_membrane); });
           });
    test_settings_keys(k, t);
}

} // namespace grainlab::lab
