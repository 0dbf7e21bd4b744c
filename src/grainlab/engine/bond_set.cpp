// Installing bonds on the contact lists (docs/contact-models.md) and gathering the cracks of their
// failures.

#include "grainlab/engine/bond_set.hpp"

#include "grainlab/base/errors.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace grainlab::engine {

namespace {
/// A bond of model `m` between pieces of radii r1, r2 (r2 = 0: a wall), free of force, with its
/// strengths and stiffnesses resolved (docs/contact-models.md).
Bond make_bond(const ContactModel& m, double r1, double r2) {
    Bond bond;
    const double r_min = r2 > 0.0 && r2 < r1 ? r2 : r1;
    if (m.kind ==
        ModelKind::contact_bond) { // docs/contact-models.md: A = π r_min² (ball–wall π R1²)
        const ContactBondParams& cb = m.contact_bond;
        const double area =
            cb.unit == ContactBondParams::Unit::stress ? std::numbers::pi * r_min * r_min : 1.0;
        bond.tensile_force = cb.tensile * area;
        bond.shear_force = cb.shear * area;
        bond.radius = r_min;
        return bond;
    }
    const ParallelBondParams& pb = m.parallel_bond; // docs/contact-models.md
    bond.parallel = true;
    bond.radius = pb.radius_multiplier * r_min;
    bond.area = std::numbers::pi * bond.radius * bond.radius;
    bond.inertia = 0.25 * bond.area * bond.radius * bond.radius;
    if (pb.stiffness == StiffnessMethod::deformability) {
        bond.kn = pb.emod / (r1 + r2); // L = R1 + R2 (ball–wall: R1)
        bond.ks = bond.kn / pb.kratio;
    } else {
        bond.kn = pb.kn, bond.ks = pb.ks;
    }
    bond.tensile = pb.tensile;
    bond.cohesion = pb.cohesion;
    bond.tan_friction = std::tan(pb.friction_angle * std::numbers::pi / 180.0);
    bond.moment_factor = pb.moment_factor;
    return bond;
}

} // namespace

std::size_t BondSet::install(const Scene& s, PairContacts& pc, WallContacts& wc,
                             const std::string& a, const std::string& b, double gap) {
    const ParticleStore& particles = s.particles;
    if (!(gap >= 0.0 && gap <= s.settings.skin))
        throw SetupError(fmt::format("install_bonds: gap = {} m; accepted range: [0, {}] m (the "
                                     "Verlet skin: farther pairs are not in the contact list)",
                                     gap, s.settings.skin));
    const bool any_a = a.empty(), any_b = b.empty();
    const MaterialIndex ma = any_a ? 0 : s.table.material_index(a);
    const MaterialIndex mb = any_b ? 0 : s.table.material_index(b);
    auto selected = [&](MaterialIndex m1, MaterialIndex m2) {
        return ((any_a || m1 == ma) && (any_b || m2 == mb)) ||
               ((any_a || m2 == ma) && (any_b || m1 == mb));
    };
    if (pc.bond.empty()) pc.bond.assign(pc.size(), no_bond);
    std::size_t made = 0;
    for (std::uint32_t i = 0; i < particles.size(); ++i) {
        for (std::uint32_t p = pc.row_start[i]; p < pc.row_start[i + 1]; ++p) {
            const std::uint32_t j = pc.other[p];
            const ContactModel& m = s.table.model(particles.material[i], particles.material[j]);
            if (!m.is_bond() || pc.bond[p] != no_bond ||
                !selected(particles.material[i], particles.material[j]))
                continue;
            const double r1 = particles.radius[i], r2 = particles.radius[j];
            if (math::norm(particles.pos[j] - particles.pos[i]) - r1 - r2 > gap) continue;
            Bond bond = make_bond(m, r1, r2);
            bond.id1 = particles.id[i], bond.id2 = particles.id[j];
            pc.bond[p] = static_cast<std::uint32_t>(bonds_.size());
            pc.touching[p] = 1;
            parallel_ = parallel_ || bond.parallel;
            bonds_.push_back(bond);
            ++made;
        }
    }
    // Particle–wall contacts (docs/contact-models.md: ball–wall R̄ = λ̄R1, L = R1, A = πR1²).
    for (std::uint32_t i = 0; i < particles.size(); ++i) {
        for (std::uint32_t k = wc.row_start[i]; k < wc.row_start[i + 1]; ++k) {
            const Wall& w = s.walls[wc.wall[k]];
            const ContactModel& m = s.table.model(particles.material[i], w.material());
            if (!m.is_bond() || !selected(particles.material[i], w.material())) continue;
            if (!wc.bond.empty() && wc.bond[k] != no_bond) continue;
            const double r1 = particles.radius[i];
            if (w.hit(particles.pos[i], wc.facet[k]).distance - r1 > gap) continue;
            if (wc.bond.empty()) wc.bond.assign(wc.size(), no_bond);
            Bond bond = make_bond(m, r1, 0.0);
            bond.id1 = particles.id[i], bond.wall = wc.wall[k];
            wc.bond[k] = static_cast<std::uint32_t>(bonds_.size());
            parallel_ = parallel_ || bond.parallel;
            bonds_.push_back(bond);
            ++made;
        }
    }
    return made;
}

std::size_t BondSet::intact_count() const {
    return static_cast<std::size_t>(std::count_if(
        bonds_.begin(), bonds_.end(), [](const Bond& b) { return b.state == BondState::intact; }));
}

void BondSet::size_threads(std::size_t threads) {
    thread_cracks_.resize(threads);
    thread_wall_cracks_.resize(threads);
}

void BondSet::collect_cracks() {
    for (auto* lists : {&thread_cracks_, &thread_wall_cracks_})
        for (std::vector<Crack>& c : *lists) {
            cracks_.insert(cracks_.end(), c.begin(), c.end());
            c.clear();
        }
}

} // namespace grainlab::engine
