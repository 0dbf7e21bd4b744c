#include "grainlab/report/rose.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace grainlab::report {

std::array<double, rose_bands> normal_rose(const std::vector<float>& normals,
                                           const std::vector<float>& normal_force) {
    std::array<double, rose_bands> rose{};
    double total = 0.0;
    const std::size_t n = std::min(normals.size() / 3, normal_force.size());
    for (std::size_t k = 0; k < n; ++k) {
        if (!(normal_force[k] > 0.0f)) continue;
        const double x = normals[3 * k], z = normals[3 * k + 2];
        const double weight = x * x + z * z;
        if (weight <= 0.0) continue;
        // From the vertical towards x, folded onto [0°, 180°): n and −n are one direction.
        const double angle = std::fmod(std::atan2(x, z) * 180.0 / std::numbers::pi + 180.0, 180.0);
        const int band = std::min(rose_bands - 1, static_cast<int>(angle * rose_bands / 180.0));
        rose[static_cast<std::size_t>(band)] += weight;
        total += weight;
    }
    for (double& r : rose) r = total > 0.0 ? r * rose_bands / total : 1.0;
    return rose;
}

} // namespace grainlab::report
