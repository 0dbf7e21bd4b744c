#include "grainlab/lab/registry.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/io/scenario.hpp"

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>

namespace grainlab::lab {

namespace fs = std::filesystem;

namespace {
template <LabTestKind... K>
std::vector<std::string> names(KindList<K...>*) {
    return {K::name...};
}

/// The scenario of the kind named `type`, default-constructed.
template <LabTestKind... K>
LabTests::Scenario blank(const std::string& type, KindList<K...>*) {
    LabTests::Scenario out;
    (void)((type == K::name ? (out = typename K::Scenario{}, true) : false) || ...);
    return out;
}

/// [output]: the run's keys around the test's own.
template <class Kind, class K, class R, class S>
void output_keys(K& k, R& run, S& test) {
    k.text("folder", run.output, "the run folder (default: runs/ and the scenario's name)");
    Kind::Scenario::output_keys(k, test);
    k.boolean("report", run.report, "write report.html at the end");
}
} // namespace

const std::vector<std::string>& test_types() {
    static const std::vector<std::string> n = names(static_cast<LabTests*>(nullptr));
    return n;
}

RunScenario read_run_scenario(const std::string& path, const std::vector<std::string>& overrides) {
    if (!fs::exists(path)) throw SetupError(fmt::format("{}: no such file", path));
    const io::TomlReader root(path, overrides);
    if (!root.has("test") && (root.has("container") || root.has("gradation")))
        throw SetupError(fmt::format(
            "{}: a specimen scenario ([container], [gradation]), not a run scenario: make the "
            "specimen with grainlab prepare {}, or run a test on it from a scenario whose "
            "[specimen] prepare names this file",
            path, path));
    root.only({"specimen", "material", "test", "output"});
    RunScenario s;
    static_cast<io::RunSettings&>(s) = io::read_run_settings(root, path, overrides);
    s.output = io::default_output(path);

    io::KeyReader tt(root.table("test"));
    std::string type = test_types().front();
    tt.text_choice("type", type, test_types(), "");
    s.test = blank(type, static_cast<LabTests*>(nullptr));
    visit_test(s, [&]<class Kind>(typename Kind::Scenario& t) {
        Kind::Scenario::keys(tt, t);
        tt.finish();
        if constexpr (requires { t.check(tt.toml()); }) t.check(tt.toml());
        io::KeyReader ot(root.table("output"));
        output_keys<Kind>(ot, s, t);
        ot.finish();
    });
    return s;
}

std::string resolved_toml(const RunScenario& s) {
    return visit_test(s, [&]<class Kind>(const typename Kind::Scenario& t) {
        io::KeyWriter tw("test");
        tw.text("type", Kind::name, "");
        Kind::Scenario::keys(tw, t);
        io::KeyWriter ow("output");
        output_keys<Kind>(ow, s, t);
        return io::run_settings_toml(s) + "\n" + tw.text() + "\n" + ow.text();
    });
}

std::size_t RunScenario::test_count() const {
    return visit_test(*this,
                      []<class Kind>(const typename Kind::Scenario& t) { return t.count(); });
}

double RunScenario::snapshot_every() const {
    return visit_test(
        *this, []<class Kind>(const typename Kind::Scenario& t) { return t.snapshot_every; });
}

void RunScenario::speed_up(double factor) {
    visit_test(*this, [&]<class Kind>(typename Kind::Scenario& t) { Kind::speed_up(t, factor); });
}

std::string RunScenario::loading() const {
    return visit_test(
        *this, []<class Kind>(const typename Kind::Scenario& t) { return Kind::loading(t); });
}

namespace {
template <LabTestKind... K>
std::string references(KindList<K...>*) {
    std::string out;
    auto one = [&]<class Kind>(Kind*) {
        const typename Kind::Scenario t{};
        io::KeyReference tr("test", fmt::format("`[test]` with `type = \"{}\"`", Kind::name));
        Kind::Scenario::keys(tr, t);
        io::RunSettings run;
        run.output = "runs/<scenario name>";
        io::KeyReference orf("output", fmt::format("`[output]` of a {} scenario", Kind::name));
        output_keys<Kind>(orf, run, t);
        out += "\n" + tr.text() + "\n" + orf.text();
    };
    (one(static_cast<K*>(nullptr)), ...);
    return out;
}
} // namespace

namespace {
/// The models' keywords, as `a`, `b`, ….
std::string model_keywords() {
    std::string out;
    for (std::size_t k = 0; k < engine::model_kinds; ++k)
        out += fmt::format("{}`{}`", out.empty() ? "" : ", ",
                           engine::model_row(static_cast<engine::ModelKind>(k)).keyword);
    return out;
}
} // namespace

std::string key_reference() {
    std::string types;
    for (const auto& n : test_types()) types += fmt::format("{}`{}`", types.empty() ? "" : ", ", n);
    // The linear part of a run's [material]; its defaults are the specimen's.
    io::KeyReference material("material",
                              "`[material]` of a run scenario (and its `[material.wall]`): "
                              "the linear part of the contact model");
    const engine::LinearParams linear = engine::LinearParams::from_modulus(1e8, 1.5, 0.5);
    io::linear_contact_keys(material, linear);
    io::KeyReference specimen("specimen", "`[specimen]` of a run scenario");
    std::string folder, prepare;
    io::specimen_keys(specimen, folder, prepare);
    return fmt::format(
        "# Scenario keys\n\n"
        "Generated by `grainlab keys` from the keys' declarations; a test checks that this file "
        "matches them. A quantity may carry a unit as a string (`\"100 kPa\"`, `\"2 mm/s\"`, "
        "`\"20 %\"`); a bare number is SI (a test stress below 1 kPa is warned of: a unit "
        "forgotten).\n\n"
        "## `grainlab run`\n\n"
        "`[test].type` is one of {} (default `{}`).\n\n{}{}\n{}"
        "\nIn a run the defaults are the specimen's. `model` chooses the contact model (one of "
        "{}; default `linear`; docs/contact-models.md); each model's own keys follow.\n{}\n"
        "## `grainlab prepare`\n{}",
        types, test_types().front(), specimen.text(), references(static_cast<LabTests*>(nullptr)),
        material.text(), model_keywords(), io::model_key_reference(), io::prepare_key_reference());
}

namespace {
/// The history's columns of a kind, and those of its own table file if it has one.
template <LabTestKind K>
std::string kind_tables() {
    std::string out = fmt::format("\n### `history.csv` of a {} test\n\n{}", K::name,
                                  column_table<typename K::Row>());
    if constexpr (requires { typename K::TableRow; })
        out += fmt::format("\n### `{}` of a {} test\n\n{}", K::table_file, K::name,
                           column_table<typename K::TableRow>());
    return out;
}

template <LabTestKind... K>
std::string column_tables(KindList<K...>*) {
    return (kind_tables<K>() + ...);
}
} // namespace

namespace {
template <LabTestKind... K>
std::vector<std::string> names_of(KindList<K...>*) {
    std::vector<std::string> out;
    auto add = [&](const std::string& header) {
        std::size_t from = 0;
        while (from <= header.size()) {
            const std::size_t comma = std::min(header.find(',', from), header.size());
            const std::string column = header.substr(from, comma - from);
            out.push_back(column.substr(0, column.find(" [")));
            from = comma + 1;
        }
    };
    auto add_kind = [&]<class Kind>(Kind*) {
        add(history_header<typename Kind::Row>());
        if constexpr (requires { typename Kind::TableRow; })
            add(history_header<typename Kind::TableRow>());
    };
    (add_kind(static_cast<K*>(nullptr)), ...);
    return out;
}
} // namespace

std::vector<std::string> column_names() {
    return names_of(static_cast<LabTests*>(nullptr));
}

std::string column_reference() {
    return fmt::format(
        "# History columns\n\n"
        "Generated by `grainlab columns` from the columns' declarations; a test checks that this "
        "file matches them. One row of `history.csv` per recording; its header names each "
        "column with its unit in brackets. Stresses and strains are compression positive, "
        "stresses effective (a dry specimen's). Measurement-sphere columns repeat for each "
        "sphere k = 1, 2, … of `test.measure_spheres`.\n{}",
        column_tables(static_cast<LabTests*>(nullptr)));
}

} // namespace grainlab::lab
