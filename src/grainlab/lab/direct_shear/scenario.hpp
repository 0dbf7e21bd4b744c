#pragma once
// The direct shear test's keys of a scenario file, declared once (io/keys.hpp): its [test]
// table and output.snapshot_every. docs/scenario-keys.md is made from them.

#include "grainlab/io/keys.hpp"
#include "grainlab/lab/direct_shear/direct_shear_test.hpp"
#include "grainlab/lab/level_folder.hpp"

#include <fmt/format.h>
#include <vector>

namespace grainlab::lab {

struct DirectShearScenario {
    DirectShearSpec test;                ///< all but normal_stress
    std::vector<double> normal_stresses; ///< [Pa], one test each
    double gap = 0.0, baffle = 0.06;     ///< of the shear box [m] (its size is the specimen's)
    /// Fraction of max_displacement between snapshots, from the end of consolidation; 0: none.
    double snapshot_every = 0.5;

    std::size_t count() const { return normal_stresses.size(); }
    /// The spec of test i (of normal_stresses.size()).
    DirectShearSpec spec(std::size_t i) const {
        DirectShearSpec t = test;
        t.normal_stress = normal_stresses.at(i);
        return t;
    }
    /// The sub-folder of test i when there are several.
    std::string folder(std::size_t i) const { return stress_folder(normal_stresses.at(i)); }

    template <class K, class Self>
    static void keys(K& k, Self& s) {
        using io::Dimension;
        auto& t = s.test;
        k.levels("normal_stress", s.normal_stresses, io::Dimension::stress, 1.0, 1e9,
                 "[1 Pa, 1 GPa]", "σ_n, one test per value");
        k.choice("control", t.control,
                 io::Choices<NormalControl>{{"load", NormalControl::load},
                                            {"stress", NormalControl::stress},
                                            {"volume", NormalControl::volume}},
                 "the platen while shearing: constant normal load, constant normal stress on "
                 "the shrinking area, or fixed (constant volume)");
        k.number("speed", t.speed, Dimension::speed, 1e-7, 10.0, "[1e-4 mm/s, 10 m/s]",
                 "of the lower box");
        k.number("max_displacement", t.max_displacement, Dimension::length, 1e-5, 10.0,
                 "[0.01 mm, 10 m]", "shear displacement at which shearing ends (≤ baffle)");
        k.number("record_every", t.record_displacement, Dimension::length, 1e-7, t.max_displacement,
                 fmt::format("[1e-4 mm, max_displacement = {:.4g} mm]", 1e3 * t.max_displacement),
                 "one history row per this shear displacement");
        k.number("ramp_displacement", t.ramp_displacement, Dimension::length, 0.0,
                 t.max_displacement, "[0, max_displacement]",
                 "the lower box accelerates linearly over this displacement");
        k.number("gap", s.gap, Dimension::length, 0.0, 1.0, "[0, 1 m]",
                 "between the halves' side walls (below the smallest particle)");
        k.number("baffle", s.baffle, Dimension::length, 0.0, 10.0, "[0, 10 m]",
                 "length of the baffles that close the box's openings");
        k.number("measure_radius", t.measure_radius, Dimension::length, 0.0, 10.0,
                 "0 (a fifth of the box's smallest side) or (0, 10 m]",
                 "radius of the measurement sphere at the box's centre");
        k.number("normal_tolerance", t.normal_tolerance, Dimension::fraction, 1e-6, 0.5,
                 "[1e-4 %, 50 %]",
                 "shearing: the held normal stress, averaged over each row, within this");
        test_settings_keys(k, t);
    }
    /// Between keys, once all are read (`test` is the [test] table, for the error).
    void check(const io::TomlReader& test_table) const {
        if (test.max_displacement > baffle)
            test_table.fail("max_displacement",
                            fmt::format("= {:.4g} mm exceeds baffle = {:.4g} mm: the baffles close "
                                        "the box's openings only up to their length",
                                        1e3 * test.max_displacement, 1e3 * baffle));
    }

    template <class K, class Self>
    static void output_keys(K& k, Self& s) {
        k.number("snapshot_every", s.snapshot_every, io::Dimension::fraction, 0.0, 1.0,
                 "0 (none) or (0, 100 %] of max_displacement",
                 "fraction of max_displacement between snapshots; 0: none");
    }
};

} // namespace grainlab::lab
