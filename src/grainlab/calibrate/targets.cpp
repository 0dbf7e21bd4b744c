#include "grainlab/calibrate/targets.hpp"

#include "grainlab/base/csv_cells.hpp"
#include "grainlab/base/errors.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

namespace grainlab::calibrate {

namespace fs = std::filesystem;

namespace {
constexpr double missing = std::numeric_limits<double>::quiet_NaN();

/// The laboratory points whose abscissa lies in [x_lo, x_hi].
std::vector<std::size_t> compared_rows(const Target& t) {
    std::vector<std::size_t> rows;
    const std::vector<double>& x = t.curve->values[0];
    for (std::size_t i = 0; i < x.size(); ++i)
        if (x[i] >= t.x_lo && x[i] <= t.x_hi) rows.push_back(i);
    return rows;
}

/// A CSV file grainlab wrote ("name [unit],…" then rows): its column names and text cells.
struct Table {
    std::vector<std::string> names;
    std::vector<std::vector<std::string>> rows;
    std::optional<std::size_t> column(const std::string& name) const {
        const auto it = std::find(names.begin(), names.end(), name);
        if (it == names.end()) return std::nullopt;
        return static_cast<std::size_t>(it - names.begin());
    }
};

std::optional<Table> read_table(const fs::path& path) {
    std::ifstream f(path);
    if (!f) return std::nullopt;
    Table t;
    std::string line;
    if (!std::getline(f, line)) return std::nullopt;
    for (const std::string& head : csv_cells(line)) t.names.push_back(column_name(head));
    while (std::getline(f, line))
        if (!line.empty()) t.rows.push_back(csv_cells(line));
    return t;
}

double number(const std::string& cell) {
    try {
        return std::stod(cell);
    } catch (const std::exception&) {
        return missing;
    }
}

/// y(x) interpolated at `at` on the first segment of the rows that brackets it; beyond the last
/// row (or before the first) by at most one segment, extrapolated from that segment: a run that
/// ends at 7.99998 % still answers a laboratory point at 8 %.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
        const double a = x[i], b = x[i + 1];
        if ((at - a) * (at - b) > 0.0) continue;
        if (a == b) return y[i];
        return y[i] + (y[i + 1] - y[i]) * (at - a) / (b - a);
    }
    if (x.size() < 2) return x.size() == 1 && x[0] == at ? y[0] : missing;
    for (const std::size_t i : {std::size_t{0}, x.size() - 2}) {
        const double a = x[i], b = x[i + 1];
        const double beyond = i == 0 ? (at - a) / (a - b) : (at - b) / (b - a);
        if (a != b && beyond > 0.0 && beyond <= 1.0)
            return y[i] + (y[i + 1] - y[i]) * (at - a) / (b - a);
    }
    return missing;
}

std::vector<double> sample_curve(const Target& t, const fs::path& dir) {
    const io::LabCurve& lab = *t.curve;
    std::optional<Table> table;
    for (const char* file : {"history.csv", "cycles.csv"}) {
        table = read_table(dir / file);
        if (table && std::all_of(lab.columns.begin(), lab.columns.end(),
                                 [&](const std::string& c) { return table->column(c); }))
            break;
        table.reset();
    }
    const std::vector<std::size_t> rows = compared_rows(t);
    std::vector<double> out((lab.columns.size() - 1) * rows.size(), missing);
    if (!table) return out;
    // Rows of the last stage only: a triaxial history starts with its consolidation.
    std::vector<const std::vector<std::string>*> kept;
    const std::optional<std::size_t> stage = table->column("stage");
    for (const auto& row : table->rows)
        if (row.size() == table->names.size() &&
            (!stage || row[*stage] == table->rows.back()[*stage]))
            kept.push_back(&row);
    auto column = [&](const std::string& name) {
        const std::size_t c = *table->column(name);
        std::vector<double> v;
        for (const auto* row : kept) v.push_back(number((*row)[c]));
        return v;
    };
    const std::vector<double> x = column(lab.columns[0]);
    for (std::size_t c = 1; c < lab.columns.size(); ++c) {
        const std::vector<double> y = column(lab.columns[c]);
        for (std::size_t i = 0; i < rows.size(); ++i)
            out[(c - 1) * rows.size() + i] = interpolate(x, y, lab.values[0][rows[i]]);
    }
    return out;
}

double sample_result(const Target& t, const fs::path& dir) {
    std::ifstream f(dir / "summary.json");
    if (!f) return missing;
    const nlohmann::json j = nlohmann::json::parse(f, nullptr, false);
    if (j.is_discarded() || !j.contains(t.result) || !j[t.result].is_number()) return missing;
    return j[t.result].get<double>();
}
} // namespace

std::vector<double> Target::abscissae() const {
    std::vector<double> out;
    for (const std::size_t i : compared_rows(*this)) out.push_back(curve->values[0][i]);
    return out;
}

std::vector<double> Target::reference() const {
    if (!is_curve()) return value ? std::vector<double>{*value} : std::vector<double>{};
    std::vector<double> out;
    const std::vector<std::size_t> rows = compared_rows(*this);
    for (std::size_t c = 1; c < curve->columns.size(); ++c)
        for (const std::size_t i : rows) out.push_back(curve->values[c][i]);
    return out;
}

std::vector<double> Target::scales() const {
    auto scale_of = [](double range, double magnitude) {
        return range > 0.0 ? range : magnitude > 0.0 ? magnitude : 1.0;
    };
    if (!is_curve()) return {scale_of(0.0, value ? std::abs(*value) : 0.0)};
    std::vector<double> out;
    const std::vector<std::size_t> rows = compared_rows(*this);
    for (std::size_t c = 1; c < curve->columns.size(); ++c) {
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        for (const std::size_t i : rows)
            lo = std::min(lo, curve->values[c][i]), hi = std::max(hi, curve->values[c][i]);
        out.insert(out.end(), rows.size(), scale_of(hi - lo, std::max(std::abs(lo), std::abs(hi))));
    }
    return out;
}

std::vector<double> sample(const Target& t, const fs::path& dir) {
    return t.is_curve() ? sample_curve(t, dir) : std::vector<double>{sample_result(t, dir)};
}

std::vector<std::string> summary_numbers(const fs::path& dir) {
    std::ifstream f(dir / "summary.json");
    const nlohmann::json j = nlohmann::json::parse(f, nullptr, false);
    std::vector<std::string> keys;
    if (j.is_object())
        for (const auto& [key, v] : j.items())
            if (v.is_number()) keys.push_back(key);
    return keys;
}

double error(const Target& t, const std::vector<double>& model,
             const std::vector<double>& reference) {
    const std::vector<double> scale = t.scales();
    if (model.size() != reference.size() || reference.size() != scale.size())
        throw std::logic_error(fmt::format("calibration target {}: {} model values, {} reference "
                                           "values, {} scales",
                                           t.name, model.size(), reference.size(), scale.size()));
    double sum = 0.0;
    for (std::size_t i = 0; i < model.size(); ++i) {
        const bool m = std::isfinite(model[i]), r = std::isfinite(reference[i]);
        const double e = m && r ? (model[i] - reference[i]) / scale[i] : m == r ? 0.0 : 1.0;
        sum += e * e;
    }
    return model.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(model.size()));
}

double objective(const std::vector<Target>& targets, const std::vector<double>& errors) {
    double sum = 0.0, weights = 0.0;
    for (std::size_t i = 0; i < targets.size(); ++i) {
        sum += targets[i].weight * errors[i] * errors[i];
        weights += targets[i].weight;
    }
    return weights > 0.0 ? sum / weights : 0.0;
}

} // namespace grainlab::calibrate
