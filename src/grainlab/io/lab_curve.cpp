#include "grainlab/io/lab_curve.hpp"

#include "grainlab/base/csv_cells.hpp"
#include "grainlab/base/errors.hpp"
#include "grainlab/io/text_format.hpp"
#include "grainlab/io/toml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>

namespace grainlab::io {

LabCurve read_lab_curve(const std::string& path, const std::vector<std::string>& known) {
    std::ifstream f(path);
    if (!f) throw SetupError(fmt::format("{}: cannot be read", path));
    LabCurve c;
    c.name = std::filesystem::path(path).filename().string();
    std::string line;
    if (!std::getline(f, line))
        throw SetupError(fmt::format("{}: empty; its first line names the columns, e.g. "
                                     "\"axial_strain [%],q [kPa]\"",
                                     path));
    std::vector<double> factor;
    for (const std::string& head : csv_cells(line)) {
        const std::string name = column_name(head), unit = column_unit(head);
        if (std::find(known.begin(), known.end(), name) == known.end())
            throw SetupError(fmt::format("{}: line 1: \"{}\" is not a history column "
                                         "(docs/history-columns.md; e.g. axial_strain, q, "
                                         "volumetric_strain, p_eff, shear_displacement)",
                                         path, name));
        const std::optional<double> k = unit.empty() || unit == "-" ? 1.0 : unit_factor(unit);
        if (!k)
            throw SetupError(fmt::format("{}: line 1: column {}: unit \"{}\" is not known (a "
                                         "scenario's units: %, mm, kPa, MPa, s, …)",
                                         path, name, unit));
        c.columns.push_back(name);
        factor.push_back(*k);
    }
    c.values.resize(c.columns.size());
    for (std::size_t number = 2; std::getline(f, line); ++number) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        const std::vector<std::string> row = csv_cells(line);
        if (row.size() != c.columns.size())
            throw SetupError(fmt::format("{}: line {}: {} cells, the header names {} columns", path,
                                         number, row.size(), c.columns.size()));
        for (std::size_t k = 0; k < row.size(); ++k) {
            double v = 0.0;
            const char* end = row[k].data() + row[k].size();
            const auto [stop, ec] = std::from_chars(row[k].data(), end, v);
            if (ec != std::errc{} || stop != end)
                throw SetupError(
                    fmt::format("{}: line {}: \"{}\" is not a number", path, number, row[k]));
            c.values[k].push_back(v * factor[k]);
        }
    }
    if (c.values.empty() || c.values.front().empty())
        throw SetupError(fmt::format("{}: no rows of numbers below its header", path));
    return c;
}

std::string lab_curves_json(const std::vector<LabCurve>& curves) {
    std::string out;
    for (const LabCurve& c : curves) {
        std::string columns;
        for (std::size_t k = 0; k < c.columns.size(); ++k) {
            std::string values;
            for (const double v : c.values[k])
                values += fmt::format("{}{:.9g}", values.empty() ? "" : ",", v);
            columns += fmt::format("{}{}: [{}]", k ? ", " : "", quoted(c.columns[k]), values);
        }
        std::string name = quoted(c.name);
        // No "</script>" can end the page's data block early.
        for (std::size_t at; (at = name.find('<')) != std::string::npos;)
            name.replace(at, 1, "\\u003c");
        out += fmt::format("{}{{\"name\": {}, \"columns\": {{{}}}}}", out.empty() ? "" : ", ", name,
                           columns);
    }
    return "[" + out + "]";
}

} // namespace grainlab::io
