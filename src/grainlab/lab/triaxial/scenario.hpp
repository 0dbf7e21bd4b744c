#pragma once
// The triaxial test's keys of a scenario file, declared once (io/keys.hpp): its [test] table
// and output.snapshot_every. docs/scenario-keys.md is made from them.

#include "grainlab/io/keys.hpp"
#include "grainlab/lab/triaxial/triaxial_test.hpp"

#include <fmt/format.h>
#include <vector>

namespace grainlab::lab {

struct TriaxialScenario {
    TriaxialSpec test;             ///< all but confining
    std::vector<double> confining; ///< [Pa], one test each
    /// Axial strain between snapshots while shearing (docs/output.md); 0: none.
    double snapshot_every = 0.02;

    std::size_t count() const { return confining.size(); }
    /// The spec of test i (of confining.size()).
    TriaxialSpec spec(std::size_t i) const {
        TriaxialSpec t = test;
        t.confining = confining.at(i);
        return t;
    }

    template <class K, class Self>
    static void keys(K& k, Self& s) {
        using io::Dimension;
        auto& t = s.test;
        k.choice("drainage", t.drainage,
                 io::Choices<Drainage>{{"drained", Drainage::drained},
                                       {"undrained", Drainage::undrained}},
                 "drained: σ3 held by the servo; undrained: constant volume, Δu = σ3,0 − σ3");
        k.stresses("confining", s.confining, "σ3, one test per value");
        k.number("strain_rate", t.strain_rate, Dimension::rate, 1e-6, 100.0, "[1e-6, 100] 1/s",
                 "axial engineering strain rate of the platens");
        k.number("final_strain", t.final_strain, Dimension::fraction, 1e-4, 0.5, "[0.01 %, 50 %]",
                 "axial strain at which shearing ends");
        k.number("record_every", t.record_strain, Dimension::fraction, 1e-6, t.final_strain,
                 fmt::format("[1e-4 %, final_strain = {:.4g} %]", 100 * t.final_strain),
                 "one history row per this axial strain while shearing");
        k.number("ramp_strain", t.ramp_strain, Dimension::fraction, 0.0, t.final_strain,
                 "[0, final_strain]", "the platens accelerate linearly over this axial strain");
        k.number("confining_tolerance", t.confining_tolerance, Dimension::fraction, 1e-6, 0.5,
                 "[1e-4 %, 50 %]",
                 "drained shearing: σ3, averaged over each row, within this of its target");
        k.spheres("measure_spheres", t.measure_spheres,
                  "measurement spheres, centres from the specimen's centre, each inside it");
        k.choice("boundary", t.boundary,
                 io::Choices<LateralBoundary>{{"rigid", LateralBoundary::rigid},
                                              {"membrane", LateralBoundary::membrane}},
                 "the lateral boundary while shearing: rigid, the cylinder of the "
                 "consolidation; membrane, a sleeve of finite elements placed on the "
                 "consolidated specimen ([test.membrane])");
        k.when("test.boundary = \"membrane\"", t.boundary == LateralBoundary::membrane,
               [&](auto& m) {
                   m.table("membrane", "the sleeve (test.boundary = \"membrane\")",
                           [&](auto& sleeve) { SleeveSpec::keys(sleeve, t.sleeve); });
               });
        test_settings_keys(k, t);
    }
    template <class K, class Self>
    static void output_keys(K& k, Self& s) {
        k.number("snapshot_every", s.snapshot_every, io::Dimension::fraction, 0.0,
                 s.test.final_strain,
                 fmt::format("0 (none) or (0, final_strain = {:.4g} %]", 100 * s.test.final_strain),
                 "axial strain between snapshots while shearing; 0: none");
    }
};

} // namespace grainlab::lab
