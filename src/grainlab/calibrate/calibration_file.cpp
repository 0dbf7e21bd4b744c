#include "grainlab/calibrate/calibration_file.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/calibrate/journal.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/io/toml_reader.hpp"
#include "grainlab/lab/registry.hpp"

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

namespace grainlab::calibrate {

namespace fs = std::filesystem;

namespace {
std::string text_of(const std::string& path) {
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

/// The calibration file as far as a candidate's result depends on it: its tables without their
/// comments and without the keys that only choose which points run and how (the budget, the
/// design, the noise, the searches, workers and threads, the folder, the sensitivity study) or
/// how their samples are scored (a target's weight and value), so that a calibration given a
/// larger budget or other weights continues from its journal.
std::string what_a_run_depends_on(const std::string& path) {
    toml::table t = toml::parse_file(path);
    if (toml::table* cal = t["calibration"].as_table())
        for (const char* key :
             {"runs", "design", "seed", "noise", "searches", "workers", "threads", "output"})
            cal->erase(key);
    t.erase("sensitivity");
    if (toml::array* targets = t["target"].as_array())
        for (toml::node& target : *targets)
            if (toml::table* one = target.as_table()) one->erase("weight"), one->erase("value");
    std::stringstream s;
    s << t;
    return s.str();
}

/// A range end or a value: a number, or a string "value unit".
std::pair<double, std::string> quantity_of(const io::TomlReader& t, const toml::node& n,
                                           const std::string& key) {
    if (const auto v = n.value<double>()) return {*v, ""};
    const auto* s = n.as_string();
    const io::QuantityText q = s ? io::split_quantity(s->get()) : io::QuantityText{};
    if (!s || q.error != std::errc{})
        t.fail(key, "must be a number or a quantity such as \"20 MPa\"");
    if (!q.unit.empty() && !io::unit_factor(q.unit))
        t.fail(key, fmt::format("unit \"{}\" is not known (a scenario's units: %, mm, kPa, MPa, "
                                "N/m, …)",
                                q.unit));
    return {q.value, q.unit};
}

/// The value in SI of a number or a "value unit" string.
double si_of(const io::TomlReader& t, const toml::node& n, const std::string& key) {
    const auto [v, unit] = quantity_of(t, n, key);
    return unit.empty() ? v : v * *io::unit_factor(unit);
}

/// Reads the parameter's scenario at the ends of its range: a key the scenario does not have, or
/// a range beyond what the key accepts, fails here and not in the first run.
void try_range(const Calibration& c, std::size_t i, const io::TomlReader& t) {
    for (const double u : {0.0, 1.0}) {
        std::vector<Parameter> one{c.parameters[i]};
        std::vector<Tie> ties;
        for (const Tie& tie : c.ties)
            if (tie.follows == i) ties.push_back({tie.key, 0, tie.factor});
        const Scenario where = c.parameters[i].scenario;
        std::vector<std::string> set = settings(one, ties, {u}, where);
        try {
            if (where == Scenario::run) {
                set.insert(set.begin(), c.set.begin(), c.set.end());
                lab::read_run_scenario(c.scenario, set);
            } else {
                io::read_prepare_scenario(*c.preparation, set);
            }
        } catch (const SetupError& e) {
            t.fail("range",
                   fmt::format("at {}{}{}{}: {}", c.parameters[i].value(u),
                               c.parameters[i].unit.empty() ? "" : " ", c.parameters[i].unit,
                               where == Scenario::run
                                   ? " (a key of the run scenario; a preparation key "
                                     "needs scenario = \"preparation\")"
                                   : " (a key of the preparation scenario)",
                               e.what()));
        }
    }
}

void read_parameters(Calibration& c, const io::TomlReader& root) {
    const std::vector<io::TomlReader> tables = root.tables("parameter");
    if (tables.empty())
        root.fail("parameter", "no [[parameter]]: give at least one key to vary, e.g. "
                               "key = \"material.friction\", range = [0.2, 0.8]");
    struct Pending {
        std::string key, follows;
        double factor;
        io::TomlReader table;
    };
    std::vector<Pending> pending;
    std::vector<const io::TomlReader*> table_of; // each varied parameter's table
    for (const io::TomlReader& t : tables) {
        t.only({"key", "range", "scale", "scenario", "follows", "factor"});
        const std::string key = t.string("key", std::nullopt);
        if (t.has("follows")) {
            if (t.has("range") || t.has("scale"))
                t.fail("follows", "a tied key follows another parameter and has no range or "
                                  "scale of its own");
            pending.push_back(
                {key, t.string("follows", std::nullopt),
                 t.number("factor", io::Dimension::none, 1.0, 1e-12, 1e12, "[1e-12, 1e12]"), t});
            continue;
        }
        Parameter p;
        p.key = key;
        if (!t.has("range") || !t.node("range").as_array() ||
            t.node("range").as_array()->size() != 2)
            t.fail("range", "must be [low, high], e.g. [0.2, 0.8] or [\"20 MPa\", \"200 MPa\"]");
        const toml::array& range = *t.node("range").as_array();
        const auto lo = quantity_of(t, range[0], "range");
        const auto hi = quantity_of(t, range[1], "range");
        if (lo.second != hi.second)
            t.fail("range",
                   fmt::format("both ends in one unit (\"{}\" and \"{}\")", lo.second, hi.second));
        p.unit = lo.second, p.lo = lo.first, p.hi = hi.first;
        if (!(p.lo < p.hi)) t.fail("range", "the low end must be below the high end");
        p.log = t.choice("scale", {"linear", "log"}, "linear") == "log";
        if (p.log && p.lo <= 0.0) t.fail("scale", "a logarithmic range must be above zero");
        p.scenario = t.choice("scenario", {"run", "preparation"}, "run") == "run"
                         ? Scenario::run
                         : Scenario::preparation;
        if (p.scenario == Scenario::preparation && !c.preparation)
            t.fail("scenario", fmt::format("{} has no specimen.prepare: a preparation key needs a "
                                           "scenario that prepares its specimen",
                                           c.scenario));
        for (const Parameter& q : c.parameters)
            if (q.key == p.key) t.fail("key", fmt::format("{} is varied twice", p.key));
        c.parameters.push_back(p);
        table_of.push_back(&t);
    }
    for (const Pending& p : pending) {
        std::size_t i = 0;
        while (i < c.parameters.size() && c.parameters[i].key != p.follows) ++i;
        if (i == c.parameters.size())
            p.table.fail("follows",
                         fmt::format("\"{}\" is not a varied parameter's key", p.follows));
        c.ties.push_back({p.key, i, p.factor});
    }
    for (std::size_t i = 0; i < c.parameters.size(); ++i) try_range(c, i, *table_of[i]);
}

void read_targets(Calibration& c, const io::TomlReader& root, bool sensitivity) {
    const std::vector<io::TomlReader> tables = root.tables("target");
    if (tables.empty())
        root.fail("target", "no [[target]]: give a laboratory curve (curve = \"q.csv\") or a "
                            "result (result = \"peak_q_Pa\", value = \"310 kPa\")");
    const fs::path dir = fs::path(c.file).parent_path();
    for (const io::TomlReader& t : tables) {
        t.only({"curve", "result", "value", "x_range", "test", "weight"});
        Target g;
        g.weight = t.number("weight", io::Dimension::none, 1.0, 0.0, 1e6, "(0, 1e6]");
        if (g.weight <= 0.0) t.fail("weight", "must be above 0");
        g.test = static_cast<std::size_t>(
                     t.integer("test", 1, 1, static_cast<std::int64_t>(c.test_folders.size()))) -
                 1;
        if (t.has("curve") == t.has("result"))
            t.fail("curve", "give exactly one of curve (a laboratory CSV file) and result (a "
                            "key of summary.json)");
        if (t.has("curve")) {
            const fs::path file = dir / t.string("curve", std::nullopt);
            if (!fs::exists(file))
                t.fail("curve", fmt::format("no such file: {} (paths are relative to {})",
                                            file.string(), c.file));
            g.curve = io::read_lab_curve(file.string(), lab::column_names());
            g.name = g.curve->name;
            if (g.curve->columns.size() < 2)
                t.fail("curve", fmt::format("{}: the first column is the abscissa; give at least "
                                            "one more to compare",
                                            file.string()));
            const std::vector<double>& x = g.curve->values[0];
            g.x_lo = *std::min_element(x.begin(), x.end());
            g.x_hi = *std::max_element(x.begin(), x.end());
            if (t.has("x_range")) {
                const toml::array* r = t.node("x_range").as_array();
                if (!r || r->size() != 2)
                    t.fail("x_range", "must be [from, to] in the first column's dimension, e.g. "
                                      "[\"0 %\", \"10 %\"]");
                g.x_lo = si_of(t, (*r)[0], "x_range"), g.x_hi = si_of(t, (*r)[1], "x_range");
            }
            if (g.reference().empty())
                t.fail("x_range", fmt::format("no point of {} lies in it", g.name));
            c.fingerprint += text_of(file.string());
        } else {
            if (t.has("x_range")) t.fail("x_range", "only a curve has one");
            g.result = g.name = t.string("result", std::nullopt);
            if (t.has("value"))
                g.value = si_of(t, t.node("value"), "value");
            else if (!sensitivity)
                t.fail("value", "required for a calibration (the laboratory's result in its "
                                "units, \"310 kPa\"); only --sensitivity may omit it");
        }
        c.targets.push_back(std::move(g));
    }
}
} // namespace

int Calibration::fixed_runs() const {
    return (noise != Noise::none ? 2 : 0) + 2 * static_cast<int>(parameters.size());
}

int Calibration::search_count(int workers) const {
    if (searches > 0) return searches;
    const int k = static_cast<int>(parameters.size());
    return std::clamp(search_runs() / (6 * k + 2), 1, std::max(1, workers));
}

Calibration read_calibration(const std::string& path, bool sensitivity) {
    Calibration c;
    c.file = path;
    const io::TomlReader root(path);
    root.only({"calibration", "parameter", "target", "sensitivity"});
    const io::TomlReader cal = root.table("calibration");
    cal.only({"scenario", "set", "output", "runs", "design", "seed", "workers", "threads", "noise",
              "searches"});
    const fs::path scenario = fs::path(path).parent_path() / cal.string("scenario", std::nullopt);
    if (!fs::exists(scenario))
        cal.fail("scenario", fmt::format("no such file: {} (paths are relative to {})",
                                         scenario.string(), path));
    c.scenario = scenario.lexically_normal().string();
    if (cal.has("set")) {
        const toml::array* a = cal.node("set").as_array();
        if (!a)
            cal.fail("set", "must be a list of overrides, e.g. [\"test.normal_stress=100 kPa\"]");
        for (const toml::node& n : *a) {
            const auto* text = n.as_string();
            if (!text || text->get().find('=') == std::string::npos)
                cal.fail("set",
                         "each override is a string \"key=value\", as grainlab run --set takes");
            c.set.push_back(text->get());
        }
    }
    const lab::RunScenario base = lab::read_run_scenario(c.scenario, c.set);
    c.preparation = base.prepare_file;
    const std::string noise = cal.choice("noise", {"specimen", "perturbation", "none"},
                                         c.preparation ? "specimen" : "perturbation");
    c.noise = noise == "specimen"       ? Calibration::Noise::specimen
              : noise == "perturbation" ? Calibration::Noise::perturbation
                                        : Calibration::Noise::none;
    if (c.noise == Calibration::Noise::specimen && !c.preparation)
        cal.fail("noise", fmt::format("{} names a saved specimen (specimen.folder): a second "
                                      "specimen needs specimen.prepare; give noise = "
                                      "\"perturbation\" or \"none\"",
                                      c.scenario));
    lab::visit_test(base, [&]<class Kind>(const typename Kind::Scenario& t) {
        for (std::size_t i = 0; i < t.count(); ++i)
            c.test_folders.push_back(t.count() > 1 ? t.folder(i) : std::string());
        return 0;
    });
    c.output = cal.string("output", (fs::path("calibrations") / fs::path(path).stem()).string());
    c.seed = static_cast<std::uint64_t>(cal.integer("seed", 1, 0, 1LL << 62));
    c.threads = static_cast<int>(cal.integer("threads", 1, 1, 1024));
    c.workers = static_cast<int>(cal.integer("workers", 0, 0, 1024));
    c.searches = static_cast<int>(cal.integer("searches", 0, 0, 1024));
    c.fingerprint = what_a_run_depends_on(path) + text_of(c.scenario) +
                    (c.preparation ? text_of(*c.preparation) : std::string());
    read_parameters(c, root);
    read_targets(c, root, sensitivity);
    const int k = static_cast<int>(c.parameters.size());
    c.design = static_cast<int>(cal.integer("design", 2 * k + 2, k + 1, 100000));
    const int searches = std::max(1, c.searches);
    const int least = c.design + c.fixed_runs() + searches * (2 * k + 1);
    c.runs = static_cast<int>(cal.integer("runs", std::max(40, least), 1, 100000));
    if (!sensitivity && c.runs < least)
        cal.fail("runs",
                 fmt::format("{} runs cannot hold the design ({}), the noise's runs "
                             "and probes ({}) and the first {} runs of each of {} "
                             "searches (2k + 1 for {} parameters): give at least {}",
                             c.runs, c.design, c.fixed_runs(), 2 * k + 1, searches, k, least));
    const io::TomlReader sens = root.table("sensitivity");
    sens.only({"trajectories", "levels"});
    c.trajectories = static_cast<std::size_t>(sens.integer("trajectories", 4, 2, 1000));
    c.levels = static_cast<int>(sens.integer("levels", 4, 2, 100));
    if (c.levels % 2 != 0) sens.fail("levels", "must be even (Morris's grid, 2–100)");
    c.fingerprint = fingerprint(c.fingerprint);
    return c;
}

} // namespace grainlab::calibrate
