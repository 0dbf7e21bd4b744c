#include "grainlab/measure/stress.hpp"

#include <cmath>

namespace grainlab::measure {

namespace {
using engine::Vec3;

/// A body's centre: a sphere's own, a pebble's clump's centroid.
Vec3 body_centre(const engine::World& w, std::uint32_t i) {
    const engine::ParticleStore& p = w.particles();
    return p.is_pebble(i) ? w.clumps().pos[p.body[i]] : p.pos[i];
}

void add_outer(Tensor3& t, const Vec3& a, const Vec3& b, double scale) {
    const double av[3] = {a.x, a.y, a.z}, bv[3] = {b.x, b.y, b.z};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) t.m[i][j] += scale * av[i] * bv[j];
}

void symmetrise(Tensor3& t) {
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j) t.m[i][j] = t.m[j][i] = 0.5 * (t.m[i][j] + t.m[j][i]);
}

Tensor3 stress_sum(const engine::World& w, const Region* region, double volume) {
    Tensor3 t;
    const double scale = 1.0 / volume;
    for (const engine::ContactReport& c : w.contact_reports())
        if (!region || region_contains(*region, c.point))
            add_outer(t, c.force, body_centre(w, c.j) - body_centre(w, c.i), scale);
    for (const engine::WallContactReport& c : w.wall_contact_reports())
        if (!region || region_contains(*region, c.point))
            add_outer(t, c.force, body_centre(w, c.particle) - c.point, scale);
    symmetrise(t);
    return t;
}

Tensor3 fabric_sum(const engine::World& w, const Region* region) {
    Tensor3 t;
    std::size_t count = 0;
    for (const engine::ContactReport& c : w.contact_reports())
        if (c.normal_force() > 0.0 && (!region || region_contains(*region, c.point))) {
            add_outer(t, c.normal, c.normal, 1.0);
            ++count;
        }
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            t.m[i][j] = count ? t.m[i][j] / static_cast<double>(count) : (i == j ? 1.0 / 3 : 0.0);
    return t;
}
} // namespace

double Tensor3::von_mises() const {
    const double p = trace() / 3.0;
    double ss = 0.0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const double s = m[i][j] - (i == j ? p : 0.0);
            ss += s * s;
        }
    return std::sqrt(1.5 * ss);
}

Tensor3 average_stress(const engine::World& world, double volume) {
    return stress_sum(world, nullptr, volume);
}
Tensor3 average_stress(const engine::World& world, const Region& region) {
    return stress_sum(world, &region, region_volume(region));
}
Tensor3 fabric(const engine::World& world) {
    return fabric_sum(world, nullptr);
}
Tensor3 fabric(const engine::World& world, const Region& region) {
    return fabric_sum(world, &region);
}

} // namespace grainlab::measure
