#pragma once
// The cyclic triaxial test as the lab driver runs it (lab_test.hpp).

#include "grainlab/lab/cyclic_triaxial/cyclic_test.hpp"
#include "grainlab/lab/cyclic_triaxial/files.hpp"
#include "grainlab/lab/cyclic_triaxial/scenario.hpp"
#include "grainlab/lab/cyclic_triaxial/summary.hpp"
#include "grainlab/lab/lab_test.hpp"
#include "grainlab/lab/plausibility.hpp"

#include <filesystem>

namespace grainlab::lab {

struct CyclicTriaxialKind {
    static constexpr const char* name = "cyclic_triaxial";
    static constexpr const char* level_noun = "confining pressure and amplitude";
    using Scenario = CyclicScenario;
    using Spec = CyclicSpec;
    using Row = CyclicRow;
    using Outcome = CyclicOutcome;
    using Summary = CyclicSummary;
    using Test = CyclicTriaxialTest;
    using Setup = prep::Container; ///< the cell's walls as the specimen was made
    /// One row per cycle in a file of its own (write_files).
    using TableRow = CycleRow;
    static constexpr const char* table_file = "cycles.csv";

    static Setup setup(const io::RunSettings& run, const Scenario& s,
                       const io::SpecimenData& specimen);
    static engine::World world(const Setup& setup, const Spec& spec,
                               const io::SpecimenData& specimen, const io::RunSettings& run);
    static std::string title(const Spec& spec);
    static std::string apparatus(const Setup&) { return {}; }
    static std::string shearing(const Spec& spec);
    static double shear_steps(const Spec& spec, double) {
        return static_cast<double>(spec.cycles) * spec.steps_per_cycle;
    }
    /// The cycle, at the ends of cycles.
    static std::optional<double> snapshot_label(const Row& row, const Spec& spec);
    /// The cycle at the end, whole or not: a test a liquefaction criterion ends inside a cycle
    /// gets a snapshot of its end state.
    static std::optional<double> end_label(const Row& row, const Spec& spec);
    static double snapshot_spacing(const Scenario& s) { return s.snapshot_every; }
    static std::vector<double> snapshot_labels(const Scenario& s) {
        return {s.snapshot_cycles.begin(), s.snapshot_cycles.end()};
    }
    static std::string result(const Summary& s, const Spec& spec);
    /// A warning on a stress no laboratory applies (plausibility.hpp).
    static std::vector<std::string> implausible_input(const Spec& spec) {
        std::vector<std::string> out;
        if (auto w = implausible_stress("test.confining", spec.confining)) out.push_back(*w);
        return out;
    }
    static Combined combine(const std::vector<Summary>& tests);
    /// Cycles of fewer steps (not below 100).
    static void speed_up(Scenario& s, double factor);
    static std::string loading(const Scenario& s);
    /// table_file.
    static void write_files(const std::filesystem::path& dir, const Test& test,
                            const engine::World& world, const io::RunSettings& run);
};

} // namespace grainlab::lab
