#pragma once
// Every lab test, one row each: a scenario's [test] type picks its kind (lab_test.hpp), whose
// keys read the scenario, write it back resolved and make the key reference, and whose driver
// hooks run it. Adding a test: its folder beside triaxial/ and direct_shear/, and its kind in
// LabTests below.

#include "grainlab/io/run_settings.hpp"
#include "grainlab/lab/cyclic_triaxial/kind.hpp"
#include "grainlab/lab/direct_shear/kind.hpp"
#include "grainlab/lab/triaxial/kind.hpp"

#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace grainlab::lab {

template <class S, class... K>
struct KindOf {
    using type = void;
};
template <class S, class K0, class... K>
struct KindOf<S, K0, K...> {
    using type = std::conditional_t<std::is_same_v<S, typename K0::Scenario>, K0,
                                    typename KindOf<S, K...>::type>;
};

template <LabTestKind... K>
struct KindList {
    using Scenario = std::variant<typename K::Scenario...>;
    /// The kind whose Scenario is S.
    template <class S>
    using kind_of = typename KindOf<S, K...>::type;
};

/// The registry: the first is the default [test] type.
using LabTests = KindList<TriaxialKind, DirectShearKind, CyclicTriaxialKind>;

/// A scenario file of `grainlab run`: the run's settings and its test's keys.
struct RunScenario : io::RunSettings {
    LabTests::Scenario test;
    template <class S>
    const S& as() const {
        return std::get<S>(test);
    }
    template <class S>
    S& as() {
        return std::get<S>(test);
    }
    std::size_t test_count() const;
    double snapshot_every() const;
    /// The --quick preset: loading `factor` times faster.
    void speed_up(double factor);
    /// The loading rate as text ("2 %/s").
    std::string loading() const;
};

/// The [test] types a run scenario may name ("triaxial", …), in the registry's order.
const std::vector<std::string>& test_types();

/// Reads and checks the scenario with its --set overrides, before any computation.
RunScenario read_run_scenario(const std::string& path, const std::vector<std::string>& overrides);

/// The resolved scenario with every default spelled out (written as scenario.toml of a run).
std::string resolved_toml(const RunScenario& s);

/// docs/scenario-keys.md: every key of [test] and [output], by test, from their declarations.
std::string key_reference();

/// docs/history-columns.md: every column of each test's history.csv, from its declaration.
std::string column_reference();
/// The name of every column of each test's history and own table (without its unit), test after
/// test.
std::vector<std::string> column_names();

/// Calls `f.template operator()<Kind>(scenario)` with the kind of the scenario's test.
template <class F>
decltype(auto) visit_test(const RunScenario& s, F&& f) {
    return std::visit(
        [&](const auto& t) -> decltype(auto) {
            using Kind = LabTests::kind_of<std::decay_t<decltype(t)>>;
            return f.template operator()<Kind>(t);
        },
        s.test);
}
template <class F>
decltype(auto) visit_test(RunScenario& s, F&& f) {
    return std::visit(
        [&](auto& t) -> decltype(auto) {
            using Kind = LabTests::kind_of<std::decay_t<decltype(t)>>;
            return f.template operator()<Kind>(t);
        },
        s.test);
}

} // namespace grainlab::lab
