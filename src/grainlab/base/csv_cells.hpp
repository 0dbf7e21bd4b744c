#pragma once
// The cells of a line of the CSV files grainlab reads and writes (history.csv, cycles.csv, a
// laboratory's curve): comma-separated, no quoting, a header of "name [unit]" cells.

#include <string>
#include <vector>

namespace grainlab {

/// The cells of `line`, split at its commas and trimmed of blanks (and of a Windows line's
/// carriage return); a trailing comma gives an empty last cell.
std::vector<std::string> csv_cells(const std::string& line);

/// A header cell's column name and unit: "q [kPa]" is q and kPa; "porosity" is porosity and "".
std::string column_name(const std::string& header_cell);
std::string column_unit(const std::string& header_cell);

} // namespace grainlab
