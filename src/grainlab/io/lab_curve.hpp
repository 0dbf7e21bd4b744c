#pragma once
// A laboratory curve to compare with a run (`grainlab report DIR --lab FILE`, docs/output.md):
// a CSV file whose header names history columns with their units in brackets,
// "axial_strain [%],q [kPa]", then one row of numbers per point, read into SI values.

#include <string>
#include <vector>

namespace grainlab::io {

struct LabCurve {
    std::string name;                        ///< the file's name, without its folder
    std::vector<std::string> columns;        ///< history column names
    std::vector<std::vector<double>> values; ///< per column, in SI units
};

/// Reads the curve of `path`. A column that is not among `known` (the history columns), a unit
/// of no dimension, a row of another length or a cell that is not a number is a SetupError
/// naming the file, its line and what is accepted.
LabCurve read_lab_curve(const std::string& path, const std::vector<std::string>& known);

/// The curves as JSON for the report page: [{"name": …, "columns": {column: [values], …}}, …].
std::string lab_curves_json(const std::vector<LabCurve>& curves);

} // namespace grainlab::io
