#include "calibration_report.hpp"

#include "grainlab/base/atomic_file.hpp"
#include "grainlab/calibrate/json_numbers.hpp"
#include "grainlab/report/report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/chrono.h>
#include <fmt/format.h>

namespace grainlab::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
/// A target's laboratory values and the best run's, column by column.
json target_json(const calibrate::Target& t, const std::vector<double>* best) {
    json j{{"name", t.name}, {"curve", t.is_curve()}};
    if (!t.is_curve()) {
        j["value"] = t.value ? json(*t.value) : json(nullptr);
        j["best_value"] = best && std::isfinite((*best)[0]) ? json((*best)[0]) : json(nullptr);
        return j;
    }
    const std::vector<double> x = t.abscissae(), lab = t.reference();
    j["columns"] = t.curve->columns;
    j["x"] = calibrate::json_numbers(x);
    json labs = json::array(), fits = json::array();
    for (std::size_t c = 0; c + 1 < t.curve->columns.size(); ++c) {
        const auto from = static_cast<std::ptrdiff_t>(c * x.size());
        const auto to = from + static_cast<std::ptrdiff_t>(x.size());
        labs.push_back(calibrate::json_numbers({lab.begin() + from, lab.begin() + to}));
        if (best)
            fits.push_back(calibrate::json_numbers({best->begin() + from, best->begin() + to}));
    }
    j["lab"] = labs;
    j["best"] = fits;
    return j;
}
} // namespace

void write_calibration_report(const calibrate::Calibration& c, const Candidates& runs,
                              const fs::path& folder, const json& summary,
                              const calibrate::Evaluation* best) {
    json parameters = json::array();
    for (const calibrate::Parameter& p : c.parameters)
        parameters.push_back(
            {{"key", p.key}, {"unit", p.unit}, {"lo", p.lo}, {"hi", p.hi}, {"log", p.log}});
    json targets = json::array();
    for (std::size_t j = 0; j < c.targets.size(); ++j)
        targets.push_back(target_json(c.targets[j], best ? &best->samples[j] : nullptr));
    const bool scored =
        std::all_of(c.targets.begin(), c.targets.end(),
                    [](const calibrate::Target& t) { return t.is_curve() || t.value; });
    std::vector<const calibrate::Evaluation*> order;
    for (const calibrate::Evaluation& e : runs.journal().entries()) order.push_back(&e);
    std::sort(order.begin(), order.end(),
              [](const auto* a, const auto* b) { return a->run < b->run; });
    json list = json::array();
    for (const calibrate::Evaluation* e : order) {
        std::vector<double> values;
        for (std::size_t i = 0; i < c.parameters.size(); ++i)
            values.push_back(c.parameters[i].value(e->u[i]));
        list.push_back(
            {{"run", e->run},
             {"role", e->role},
             {"specimen", e->specimen},
             {"ok", e->ok},
             {"values", values},
             {"misfit", scored && e->ok ? json(std::sqrt(runs.objective(*e))) : json(nullptr)}});
    }
    const json data{{"title", c.file},
                    {"generated", fmt::format("made by grainlab on {:%Y-%m-%d %H:%M} UTC",
                                              std::chrono::system_clock::now())},
                    {"summary", summary},
                    {"parameters", parameters},
                    {"targets", targets},
                    {"runs", list}};
    std::string text = data.dump();
    // No "</script>" can end the page's data block early.
    for (std::size_t at = 0; (at = text.find("</", at)) != std::string::npos; at += 3)
        text.replace(at, 2, "<\\/");
    write_atomic(
        (folder / "report.html").string(),
        report::page_html("grainlab calibration", text, report::calibration_page_script()));
}

} // namespace grainlab::app
