// The sleeve mesh and the closed volume (sleeve_mesh.hpp).

#include "grainlab/engine/membrane/sleeve_mesh.hpp"

#include "grainlab/base/errors.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace grainlab::engine {

SleeveMesh sleeve_mesh(const Vec3& base, const Vec3& axis, double radius, double height, int around,
                       int along) {
    if (around < 3 || along < 1)
        throw SetupError(fmt::format("a membrane sleeve needs at least 3 segments around and 1 "
                                     "along (got {} and {})",
                                     around, along));
    if (!(radius > 0.0) || !(height > 0.0))
        throw SetupError(
            fmt::format("a membrane sleeve needs a positive radius and height (got {} m and {} m)",
                        radius, height));
    // A right-handed frame (e1, e2, axis).
    const Vec3 helper = std::abs(axis.x) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
    Vec3 e1 = helper - math::dot(helper, axis) * axis;
    e1 = e1 * (1.0 / math::norm(e1));
    const Vec3 e2 = math::cross(axis, e1);
    SleeveMesh s;
    for (int j = 0; j <= along; ++j)
        for (int k = 0; k < around; ++k) {
            const double theta = 2.0 * std::numbers::pi * k / around;
            s.nodes.push_back(base + (height * j / along) * axis +
                              radius * (std::cos(theta) * e1 + std::sin(theta) * e2));
        }
    auto node = [&](int j, int k) { return static_cast<std::uint32_t>(j * around + k % around); };
    for (int j = 0; j < along; ++j)
        for (int k = 0; k < around; ++k) {
            const std::uint32_t a = node(j, k), b = node(j, k + 1), c = node(j + 1, k),
                                d = node(j + 1, k + 1);
            s.triangles.push_back({a, b, d});
            s.triangles.push_back({a, d, c});
        }
    for (int k = 0; k < around; ++k) {
        s.bottom.push_back(node(0, k));
        s.top.push_back(node(along, k));
    }
    return s;
}

namespace {
/// (1/6) Σ c·(x_k × x_k+1) of the fan from the ring's centroid, ring order as given.
double cap_term(const Membrane& m, const std::vector<std::uint32_t>& ring) {
    Vec3 c{};
    for (std::uint32_t i : ring) c += m.pos[i];
    c = c * (1.0 / static_cast<double>(ring.size()));
    double v = 0.0;
    for (std::size_t k = 0; k < ring.size(); ++k)
        v += math::dot(c, math::cross(m.pos[ring[k]], m.pos[ring[(k + 1) % ring.size()]]));
    return v / 6.0;
}
} // namespace

double closed_volume(const Membrane& membrane, const std::vector<std::uint32_t>& bottom,
                     const std::vector<std::uint32_t>& top) {
    // The bottom cap faces down, so its fan runs against the ring's order.
    return membrane.volume_term() - cap_term(membrane, bottom) + cap_term(membrane, top);
}

} // namespace grainlab::engine
