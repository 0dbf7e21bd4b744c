#pragma once
// Numbers as a JSON array, a value that is not finite written null (JSON has no NaN), and back.

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <vector>

namespace grainlab::calibrate {

inline nlohmann::json json_numbers(const std::vector<double>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const double x : v) a.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json());
    return a;
}

inline std::vector<double> numbers_of_json(const nlohmann::json& a) {
    std::vector<double> v;
    for (const nlohmann::json& x : a)
        v.push_back(x.is_number() ? x.get<double>() : std::numeric_limits<double>::quiet_NaN());
    return v;
}

} // namespace grainlab::calibrate
