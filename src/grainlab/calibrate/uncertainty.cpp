#include "grainlab/calibrate/uncertainty.hpp"

#include <cmath>
#include <utility>

namespace grainlab::calibrate {

std::optional<double> half_width(double best, const Probe& a, const Probe& b, double rise) {
    // Second derivative of the parabola through (0, best), (a.offset, a), (b.offset, b).
    const double h = 2.0 * ((a.objective - best) / a.offset - (b.objective - best) / b.offset) /
                     (a.offset - b.offset);
    if (!(h > 0.0) || !(rise >= 0.0)) return std::nullopt;
    return std::sqrt(2.0 * rise / h);
}

bool identifiable(double best, const Probe& a, const Probe& b, double rise, double most) {
    const std::optional<double> w = half_width(best, a, b, rise);
    const double mean_rise = 0.5 * (a.objective + b.objective) - best;
    return w && *w < most && mean_rise > rise;
}

std::pair<double, double> probe_offsets(double u, double h) {
    if (u + h > 1.0) return {-h, -2.0 * h};
    if (u - h < 0.0) return {h, 2.0 * h};
    return {h, -h};
}

} // namespace grainlab::calibrate
