#include "grainlab/calibrate/parameters.hpp"

#include <cmath>
#include <fmt/format.h>

namespace grainlab::calibrate {

double Parameter::value(double u) const {
    if (log) return lo * std::pow(hi / lo, u);
    return lo + (hi - lo) * u;
}

double Parameter::coordinate(double v) const {
    if (log) return std::log(v / lo) / std::log(hi / lo);
    return (v - lo) / (hi - lo);
}

namespace {
std::string setting(const std::string& key, double v, const std::string& unit) {
    return unit.empty() ? fmt::format("{}={:.17g}", key, v)
                        : fmt::format("{}={:.17g} {}", key, v, unit);
}
} // namespace

std::vector<std::string> settings(const std::vector<Parameter>& parameters,
                                  const std::vector<Tie>& ties, const std::vector<double>& u,
                                  Scenario scenario) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < parameters.size(); ++i)
        if (parameters[i].scenario == scenario)
            out.push_back(
                setting(parameters[i].key, parameters[i].value(u[i]), parameters[i].unit));
    for (const Tie& t : ties) {
        const Parameter& p = parameters[t.follows];
        if (p.scenario == scenario)
            out.push_back(setting(t.key, t.factor * p.value(u[t.follows]), p.unit));
    }
    return out;
}

} // namespace grainlab::calibrate
