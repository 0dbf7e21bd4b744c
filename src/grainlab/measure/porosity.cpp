#include "grainlab/measure/porosity.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace grainlab::measure {

PorosityResult porosity(const engine::World& world, const Region& region,
                        std::optional<VoidRatioLimits> limits) {
    const auto& p = world.particles();
    PorosityResult out;
    out.region_volume = region_volume(region);
    const auto& c = world.clumps();
    std::vector<double> weight(c.size(), 0.0); // union / Σ pebble volumes
    for (std::size_t k = 0; k < c.size(); ++k) {
        double sum = 0.0;
        for (std::uint32_t m = c.member_start[k]; m < c.member_start[k + 1]; ++m)
            sum += 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[c.member[m]], 3);
        weight[k] = c.volume[k] / sum;
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
        double v = sphere_volume_inside(region, p.pos[i], p.radius[i]);
        if (p.is_pebble(i)) v *= weight[p.body[i]];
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

std::vector<std::pair<std::uint32_t, std::uint32_t>> body_contacts(const engine::World& world) {
    const auto& p = world.particles();
    const auto n = static_cast<std::uint32_t>(p.size());
    auto body = [&](std::uint32_t i) { return p.is_pebble(i) ? n + p.body[i] : i; };
    std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
    for (const auto& [i, j] : world.touching_pairs()) out.push_back(std::minmax(body(i), body(j)));
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

double coordination_number(const engine::World& world) {
    const double n = static_cast<double>(world.body_count());
    if (world.clumps().size() == 0) // the fast path: every pair is a pair of bodies
        return n > 0 ? 2.0 * static_cast<double>(world.contact_count()) / n : 0.0;
    return n > 0 ? 2.0 * static_cast<double>(body_contacts(world).size()) / n : 0.0;
}

double coordination_number(const engine::World& world, const Region& region) {
    const auto& p = world.particles();
    const std::size_t n = p.size() + world.clumps().size();
    std::vector<std::uint32_t> count(n, 0);
    for (const auto& [i, j] : body_contacts(world)) ++count[i], ++count[j];
    double bodies = 0, contacts = 0;
    for (std::size_t b = 0; b < n; ++b) {
        if (b < p.size() && p.is_pebble(b)) continue; // its clump is the body
        const engine::Vec3& x = b < p.size() ? p.pos[b] : world.clumps().pos[b - p.size()];
        if (!region_contains(region, x)) continue;
        bodies += 1, contacts += count[b];
    }
    return bodies > 0 ? contacts / bodies : 0.0;
}

double mechanical_coordination_number(const engine::World& world) {
    const auto pairs = body_contacts(world);
    const std::size_t n = world.particles().size() + world.clumps().size();
    std::vector<std::uint32_t> count(n, 0);
    for (const auto& [i, j] : pairs) ++count[i], ++count[j];
    double n0 = 0, n1 = 0;
    const auto& p = world.particles();
    for (std::size_t b = 0; b < n; ++b) {
        if (b < p.size() && p.is_pebble(b)) continue; // its clump is the body
        n0 += count[b] == 0, n1 += count[b] == 1;
    }
    const double bodies = static_cast<double>(world.body_count()) - n0 - n1;
    return bodies > 0 ? (2.0 * static_cast<double>(pairs.size()) - n1) / bodies : 0.0;
}

std::vector<double> body_diameters(const engine::World& world) {
    const auto& p = world.particles();
    std::vector<double> d;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (!p.is_pebble(i)) d.push_back(2.0 * p.radius[i]);
    for (double v : world.clumps().volume) d.push_back(std::cbrt(6.0 * v / std::numbers::pi));
    return d;
}

BodyMasses body_masses(const engine::World& world) {
    const auto& p = world.particles();
    const auto& c = world.clumps();
    BodyMasses m;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (!p.is_pebble(i)) m.real += p.mass[i], m.inertial += 1.0 / p.inv_mass[i];
    for (std::size_t k = 0; k < c.size(); ++k)
        m.real += c.mass[k], m.inertial += 1.0 / c.inv_mass[k];
    return m;
}

ContactClasses contact_classes(const engine::World& world) {
    const auto& p = world.particles();
    ContactClasses out;
    double total = 0.0;
    for (const engine::ContactReport& r : world.contact_reports()) {
        const Vec3 d = p.pos[r.j] - p.pos[r.i];
        const double fn = math::dot(r.force, d) / math::norm(d);
        const int clumps = (p.is_pebble(r.i) ? 1 : 0) + (p.is_pebble(r.j) ? 1 : 0);
        ContactClass& c = clumps == 0   ? out.sphere_sphere
                          : clumps == 1 ? out.sphere_clump
                                        : out.clump_clump;
        ++c.contacts;
        c.mean_normal += fn;
        c.max_normal = std::max(c.max_normal, fn);
        total += fn;
    }
    for (ContactClass* c : {&out.sphere_sphere, &out.sphere_clump, &out.clump_clump}) {
        c->share = total != 0.0 ? c->mean_normal / total : 0.0;
        if (c->contacts) c->mean_normal /= static_cast<double>(c->contacts);
    }
    return out;
}

} // namespace grainlab::measure
