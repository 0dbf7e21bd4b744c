#include "grainlab/engine/particles.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/engine/array_order.hpp"

#include <fmt/format.h>
#include <numbers>

namespace grainlab::engine {

std::size_t ParticleStore::add(ParticleId pid, const Vec3& x, double r, double density,
                               std::uint16_t mat) {
    if (!(r > 0.0) || !std::isfinite(r))
        throw SetupError(fmt::format("particle {}: radius = {} m; accepted range: > 0", pid, r));
    if (!(density > 0.0) || !std::isfinite(density))
        throw SetupError(
            fmt::format("particle {}: density = {} kg/m3; accepted range: > 0", pid, density));
    if (!math::is_finite(x))
        throw SetupError(fmt::format("particle {}: position is not finite", pid));
    if (!index_.emplace(pid, id.size()).second)
        throw SetupError(fmt::format("particle ID {} is used twice", pid));

    const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    id.push_back(pid);
    pos.push_back(x);
    vel.push_back({});
    angvel.push_back({});
    force.push_back({});
    torque.push_back({});
    radius.push_back(r);
    mass.push_back(m);
    inv_mass.push_back(1.0 / m);
    inv_inertia.push_back(1.0 / (0.4 * m * r * r));
    material.push_back(mat);
    pos_at_build.push_back(x);
    if (!ext_force.empty()) {
        ext_force.push_back({});
        ext_torque.push_back({});
    }
    if (!energy.empty()) energy.push_back({});
    if (!rotation.empty()) rotation.push_back({});
    if (!body.empty()) body.push_back(no_clump);
    if (!fixed.empty()) fixed.push_back(0);
    if (!vel_step.empty()) vel_step.push_back({}), angvel_step.push_back({});
    return id.size() - 1;
}

void ParticleStore::set_external_load(std::size_t i, const Vec3& f, const Vec3& m) {
    if (ext_force.empty()) {
        ext_force.assign(size(), {});
        ext_torque.assign(size(), {});
    }
    ext_force[i] = f;
    ext_torque[i] = m;
}

void ParticleStore::permute(std::span<const std::uint32_t> order) {
    apply_order(id, order);
    apply_order(pos, order);
    apply_order(vel, order);
    apply_order(angvel, order);
    apply_order(force, order);
    apply_order(torque, order);
    apply_order(radius, order);
    apply_order(mass, order);
    apply_order(inv_mass, order);
    apply_order(inv_inertia, order);
    apply_order(material, order);
    apply_order(pos_at_build, order);
    apply_order(ext_force, order);
    apply_order(ext_torque, order);
    apply_order(energy, order);
    apply_order(rotation, order);
    apply_order(body, order);
    apply_order(fixed, order);
    apply_order(vel_step, order);
    apply_order(angvel_step, order);
    for (std::size_t k = 0; k < id.size(); ++k) index_[id[k]] = k;
}

void ParticleStore::reindex() {
    index_.clear();
    for (std::size_t k = 0; k < id.size(); ++k) index_[id[k]] = k;
}

} // namespace grainlab::engine
