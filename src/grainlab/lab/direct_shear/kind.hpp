#pragma once
// The direct shear test as the lab driver runs it (lab_test.hpp).

#include "grainlab/lab/direct_shear/direct_shear_test.hpp"
#include "grainlab/lab/direct_shear/files.hpp"
#include "grainlab/lab/direct_shear/scenario.hpp"
#include "grainlab/lab/direct_shear/summary.hpp"
#include "grainlab/lab/lab_test.hpp"
#include "grainlab/lab/plausibility.hpp"

namespace grainlab::lab {

struct DirectShearKind {
    static constexpr const char* name = "direct_shear";
    static constexpr const char* level_noun = "normal stress";
    using Scenario = DirectShearScenario;
    using Spec = DirectShearSpec;
    using Row = ShearRow;
    using Outcome = ShearOutcome;
    using Summary = ShearSummary;
    using Test = DirectShearTest;
    using Setup = ShearBox; ///< fitted to the specimen, checked against its smallest particle

    static Setup setup(const io::RunSettings& run, const Scenario& s,
                       const io::SpecimenData& specimen);
    static engine::World world(const Setup& box, const Spec& spec, const io::SpecimenData& specimen,
                               const io::RunSettings& run);
    static std::string title(const Spec& spec);
    static std::string apparatus(const Setup& box);
    static std::string shearing(const Spec& spec);
    static double shear_steps(const Spec& spec, double dt);
    /// The shear displacement in % of the maximum.
    /// The shear displacement in mm.
    static std::optional<double> snapshot_label(const Row& row, const Spec& spec);
    static double snapshot_spacing(const Scenario& s) {
        return 1e3 * s.snapshot_every * s.test.max_displacement;
    }
    static std::string result(const Summary& s, const Spec& spec);
    /// A warning on a stress no laboratory applies (plausibility.hpp).
    static std::vector<std::string> implausible_input(const Spec& spec) {
        std::vector<std::string> out;
        if (auto w = implausible_stress("test.normal_stress", spec.normal_stress))
            out.push_back(*w);
        return out;
    }
    /// Warnings on results outside what a soil shows (plausibility.hpp).
    static std::vector<std::string> implausible(const Summary& s) {
        std::vector<std::string> out;
        if (auto w = implausible_peak_friction(s.friction_peak_deg)) out.push_back(*w);
        return out;
    }
    static Combined combine(const std::vector<Summary>& tests);
    static void speed_up(Scenario& s, double factor) { s.test.speed *= factor; }
    static std::string loading(const Scenario& s);
};

} // namespace grainlab::lab
