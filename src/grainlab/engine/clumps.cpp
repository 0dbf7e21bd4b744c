#include "grainlab/engine/clumps.hpp"

#include "grainlab/engine/array_order.hpp"

#include <algorithm>

namespace grainlab::engine {

std::uint32_t ClumpStore::add(const ClumpGeometry& g, const Vec3& x, const Quat& q, double density,
                              std::uint32_t first_pebble) {
    if (member_start.empty()) member_start.push_back(0);
    id.push_back(static_cast<std::uint32_t>(pos.size()));
    pos.push_back(x);
    vel.push_back({});
    angmom.push_back({});
    angvel.push_back({});
    orientation.push_back(q);
    const double m = density * g.volume;
    mass.push_back(m);
    inv_mass.push_back(1.0 / m);
    inertia.push_back(density * g.inertia_per_density);
    inertia_scale.push_back(1.0);
    volume.push_back(g.volume);
    inertia_per_density.push_back(g.inertia_per_density);
    this->density.push_back(density);
    double reach = 0.0;
    for (std::size_t k = 0; k < g.centre.size(); ++k) {
        member.push_back(first_pebble + static_cast<std::uint32_t>(k));
        offset.push_back(g.centre[k]);
        reach = std::max(reach, math::norm(g.centre[k]) + g.radius[k]);
    }
    lever.push_back(reach);
    member_start.push_back(static_cast<std::uint32_t>(member.size()));
    return static_cast<std::uint32_t>(pos.size() - 1);
}

void ClumpStore::remap(const std::vector<std::uint32_t>& inv, std::vector<std::uint32_t>& body) {
    for (std::uint32_t& m : member) m = inv[m];
    const std::size_t n = size();
    std::vector<std::uint32_t> first(n), order(n);
    for (std::size_t c = 0; c < n; ++c) {
        first[c] = *std::min_element(member.begin() + member_start[c],
                                     member.begin() + member_start[c + 1]);
        order[c] = static_cast<std::uint32_t>(c);
    }
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return first[a] < first[b]; });
    apply_order(id, order), apply_order(pos, order), apply_order(vel, order);
    apply_order(angmom, order);
    apply_order(angvel, order), apply_order(orientation, order), apply_order(mass, order);
    apply_order(inv_mass, order), apply_order(inertia, order), apply_order(inertia_scale, order);
    apply_order(volume, order), apply_order(inertia_per_density, order);
    apply_order(density, order), apply_order(lever, order);
    std::vector<std::uint32_t> start{0}, mem;
    std::vector<Vec3> off;
    for (std::uint32_t c : order) {
        for (std::uint32_t k = member_start[c]; k < member_start[c + 1]; ++k) {
            mem.push_back(member[k]);
            off.push_back(offset[k]);
            body[member[k]] = static_cast<std::uint32_t>(start.size() - 1);
        }
        start.push_back(static_cast<std::uint32_t>(mem.size()));
    }
    member_start.swap(start), member.swap(mem), offset.swap(off);
}

void ClumpStore::scale(double factor) {
    const double f3 = factor * factor * factor, f5 = f3 * factor * factor;
    for (Vec3& p : offset) p = factor * p;
    for (std::size_t c = 0; c < size(); ++c) {
        // Mass and inertia from the scaled geometry, as add() makes them: a clump saved and
        // loaded again has the same bits.
        volume[c] *= f3;
        inertia_per_density[c] = f5 * inertia_per_density[c];
        mass[c] = density[c] * volume[c];
        inv_mass[c] = 1.0 / mass[c];
        inertia[c] = density[c] * inertia_per_density[c];
        inertia_scale[c] = 1.0;
        lever[c] *= factor;
        // The angular velocity is kept, as a sphere's is: L = R I Rᵀ ω with the new moments.
        const math::Rotation R = math::rotation_of(orientation[c]);
        const Vec3 wb = R.inverse(angvel[c]), I = inertia[c];
        angmom[c] = R(Vec3{I.x * wb.x, I.y * wb.y, I.z * wb.z});
    }
}

void ClumpStore::give_pebbles_masses(std::size_t c, ParticleStore& p) const {
    const Vec3 moments = inertial_moments(c);
    const double inv_i = 1.0 / std::min({moments.x, moments.y, moments.z});
    for (std::uint32_t k = member_start[c]; k < member_start[c + 1]; ++k) {
        const std::uint32_t i = member[k];
        p.mass[i] = mass[c];
        p.inv_mass[i] = inv_mass[c];
        p.inv_inertia[i] = inv_i;
    }
}

} // namespace grainlab::engine
