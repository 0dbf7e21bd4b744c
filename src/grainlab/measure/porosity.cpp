#include "grainlab/measure/porosity.hpp"

namespace grainlab::measure {

PorosityResult porosity(const engine::World& world, const Region& region,
                        std::optional<VoidRatioLimits> limits) {
    const auto& p = world.particles();
    PorosityResult out;
    out.region_volume = region_volume(region);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double v = sphere_volume_inside(region, p.pos[i], p.radius[i]);
        if (v > 0.0) out.solid_volume += v, ++out.particles;
    }
    for (const auto& [i, j] : world.touching_pairs()) {
        const Vec3 d = p.pos[j] - p.pos[i];
        const double dist = math::norm(d);
        // Contact point: the middle of the overlap along the branch vector.
        const double t = (p.radius[i] + 0.5 * (dist - p.radius[i] - p.radius[j])) / dist;
        if (region_contains(region, p.pos[i] + t * d))
            out.solid_volume -= lens_volume(p.radius[i], p.radius[j], dist);
    }
    out.porosity = 1.0 - out.solid_volume / out.region_volume;
    out.void_ratio = out.porosity / (1.0 - out.porosity);
    if (limits)
        out.relative_density = (limits->e_max - out.void_ratio) / (limits->e_max - limits->e_min);
    return out;
}

double coordination_number(const engine::World& world) {
    const double n = static_cast<double>(world.particles().size());
    return n > 0 ? 2.0 * static_cast<double>(world.contact_count()) / n : 0.0;
}

double mechanical_coordination_number(const engine::World& world) {
    const auto pairs = world.touching_pairs();
    std::vector<std::uint32_t> count(world.particles().size(), 0);
    for (const auto& [i, j] : pairs) ++count[i], ++count[j];
    double n0 = 0, n1 = 0;
    for (std::uint32_t c : count) n0 += c == 0, n1 += c == 1;
    const double bodies = static_cast<double>(count.size()) - n0 - n1;
    return bodies > 0 ? (2.0 * static_cast<double>(pairs.size()) - n1) / bodies : 0.0;
}

} // namespace grainlab::measure
