#include "grainlab/base/csv_cells.hpp"

#include <sstream>

namespace grainlab {

namespace {
std::string trimmed(const std::string& s) {
    const auto a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}
} // namespace

std::vector<std::string> csv_cells(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) out.push_back(trimmed(cell));
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
}

std::string column_name(const std::string& header_cell) {
    return trimmed(header_cell.substr(0, header_cell.find('[')));
}

std::string column_unit(const std::string& header_cell) {
    const auto open = header_cell.find('[');
    if (open == std::string::npos) return {};
    return trimmed(header_cell.substr(open + 1, header_cell.find(']', open) - open - 1));
}

} // namespace grainlab
