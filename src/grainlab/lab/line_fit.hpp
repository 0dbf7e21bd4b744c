#pragma once
// The least-squares line y = a + b x through points, with its coefficient of determination.

#include <utility>
#include <vector>

namespace grainlab::lab {

struct Line {
    double slope = 0.0, intercept = 0.0;
    double r2 = 0.0;    ///< 1 for points on the line (or all y equal)
    bool valid = false; ///< false for fewer than two distinct x
};

inline Line least_squares_line(const std::vector<std::pair<double, double>>& points) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
    const double m = static_cast<double>(points.size());
    for (const auto& [x, y] : points) sx += x, sy += y, sxx += x * x, sxy += x * y, syy += y * y;
    const double den = m * sxx - sx * sx;
    Line l;
    if (!(den > 0)) return l;
    l.valid = true;
    l.slope = (m * sxy - sx * sy) / den;
    l.intercept = (sy - l.slope * sx) / m;
    const double ss_tot = syy - sy * sy / m, ss_res = ss_tot - l.slope * (sxy - sx * sy / m);
    l.r2 = ss_tot > 0 ? 1.0 - ss_res / ss_tot : 1.0;
    return l;
}

} // namespace grainlab::lab
