#pragma once
// What a lab test gives the one driver that runs every test (apps/grainlab/lab_run.hpp): its
// kind, a struct of types and static functions, one per test type, registered in
// registry.hpp. docs/extending.md walks through adding one.
//
//   K::name                  the [test] type of a scenario file ("triaxial")
//   K::level_noun            what the tests of one run differ in ("confining pressure")
//   K::Scenario              its keys of a scenario file (io/keys.hpp): keys(), output_keys(),
//                            count() tests, spec(i) and folder(i) of each (its sub-folder when
//                            there are several), snapshot_every, and check(), the checks
//                            between keys once all are read
//   K::Spec, Row, Outcome,   one test: its settings (TestSettings and more), history row
//   Summary, Test            (columns.hpp), outcome (results.hpp), summary, and the test, a
//                            StagedTest built as Test(world, setup, spec, observer)
//   K::Setup                 what a test is built around (its boundary), made once per run
//   K::setup(run, scenario, specimen)   the Setup, checked before any work
//   K::world(setup, spec, specimen, run)  the world of one test, its boundary's walls added
//   K::title(spec), K::apparatus(setup), K::shearing(spec), K::shear_steps(spec, dt)
//                            the words of the opening line of each test in the log
//   K::snapshot_label(row, spec)  a snapshot's label (its %), none outside shearing
//   K::result(summary, spec) the log's result line
//   K::combine(summaries)    several tests: the combined summary.json and its log line
//   K::speed_up(scenario, f), K::loading(scenario)  the --quick preset's faster loading
// and, found by argument-dependent lookup, summarise(history, spec, outcome) and
// summary_json(summary, warnings, interrupted). Optional: K::write_files(dir, test, world, run)
// for files of its own beside history.csv and summary.json, and K::TableRow with K::table_file
// for one of them that is a table of rows (columns.hpp), for the column reference;
// K::end_label(row, spec) for the last snapshot of a test that may end between two labels (a
// cyclic test that liquefies inside a cycle).

#include "grainlab/engine/world.hpp"
#include "grainlab/io/run_settings.hpp"
#include "grainlab/io/specimen_file.hpp"
#include "grainlab/lab/observer.hpp"

#include <concepts>
#include <optional>
#include <string>
#include <vector>

namespace grainlab::lab {

/// A combined summary of several tests: summary.json's text and its line in the log.
struct Combined {
    std::string json, line;
};

template <class K>
concept LabTestKind = requires(const typename K::Scenario& scenario, typename K::Scenario& edit,
                               const typename K::Spec& spec, const typename K::Setup& setup,
                               const typename K::Row& row, const typename K::Summary& summary,
                               const std::vector<typename K::Row>& history,
                               const typename K::Outcome& outcome,
                               const std::vector<typename K::Summary>& summaries,
                               const io::RunSettings& run, const io::SpecimenData& specimen,
                               engine::World& world, double x) {
    { K::name } -> std::convertible_to<const char*>;
    { K::level_noun } -> std::convertible_to<const char*>;
    { scenario.count() } -> std::convertible_to<std::size_t>;
    { scenario.spec(std::size_t{}) } -> std::same_as<typename K::Spec>;
    { scenario.folder(std::size_t{}) } -> std::same_as<std::string>;
    { scenario.snapshot_every } -> std::convertible_to<double>;
    { K::setup(run, scenario, specimen) } -> std::same_as<typename K::Setup>;
    { K::world(setup, spec, specimen, run) } -> std::same_as<engine::World>;
    requires std::constructible_from<typename K::Test, engine::World&, const typename K::Setup&,
                                     const typename K::Spec&, TestObserver<typename K::Row>>;
    { K::title(spec) } -> std::same_as<std::string>;
    { K::apparatus(setup) } -> std::same_as<std::string>;
    { K::shearing(spec) } -> std::same_as<std::string>;
    { K::shear_steps(spec, x) } -> std::same_as<double>;
    { K::snapshot_label(row, spec) } -> std::same_as<std::optional<double>>;
    { summarise(history, spec, outcome) } -> std::same_as<typename K::Summary>;
    { summary_json(summary, outcome.warnings, true) } -> std::same_as<std::string>;
    { K::result(summary, spec) } -> std::same_as<std::string>;
    { K::combine(summaries) } -> std::same_as<Combined>;
    {K::speed_up(edit, x)};
    { K::loading(scenario) } -> std::same_as<std::string>;
};

} // namespace grainlab::lab
