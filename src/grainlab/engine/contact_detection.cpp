// Contact detection: the Verlet list of particle pairs and particle–wall contacts, rebuilt when
// the skin is used up, with the contact history carried over (contacts.hpp).

#include "grainlab/base/errors.hpp"
#include "grainlab/engine/contact_network.hpp"

#include <algorithm>
#include <numeric>
#include <omp.h>

namespace grainlab::engine {

namespace {

/// Re-indexes rows and (optionally) the entries of a CSR list after the particles were permuted:
/// `inv[old] = new`. Returns, for each new entry, the old entry it comes from.
std::vector<std::uint32_t> remap_rows(std::vector<std::uint32_t>& start,
                                      std::vector<std::uint32_t>* other,
                                      const std::vector<std::uint32_t>& inv) {
    const std::size_t n = start.size() - 1;
    std::vector<std::uint32_t> new_start(n + 1, 0);
    for (std::size_t r = 0; r < n; ++r) new_start[inv[r] + 1] = start[r + 1] - start[r];
    std::partial_sum(new_start.begin(), new_start.end(), new_start.begin());
    std::vector<std::uint32_t> from(start.back());
    for (std::size_t r = 0; r < n; ++r)
        std::iota(from.begin() + new_start[inv[r]], from.begin() + new_start[inv[r] + 1], start[r]);
    if (other) {
        std::vector<std::uint32_t> remapped(other->size());
        for (std::size_t k = 0; k < from.size(); ++k) remapped[k] = inv[(*other)[from[k]]];
        for (std::size_t r = 0; r < n; ++r) { // keep rows sorted by the other particle
            std::vector<std::uint32_t> idx(new_start[r + 1] - new_start[r]);
            std::iota(idx.begin(), idx.end(), new_start[r]);
            std::sort(idx.begin(), idx.end(),
                      [&](auto a, auto b) { return remapped[a] < remapped[b]; });
            std::vector<std::uint32_t> f(idx.size()), o(idx.size());
            for (std::size_t k = 0; k < idx.size(); ++k)
                f[k] = from[idx[k]], o[k] = remapped[idx[k]];
            std::copy(f.begin(), f.end(), from.begin() + new_start[r]);
            std::copy(o.begin(), o.end(), remapped.begin() + new_start[r]);
        }
        other->swap(remapped);
    }
    start.swap(new_start);
    return from;
}

template <class T>
void gather(std::vector<T>& v, const std::vector<std::uint32_t>& from) {
    std::vector<T> out(from.size());
    for (std::size_t k = 0; k < from.size(); ++k) out[k] = v[from[k]];
    v.swap(out);
}

} // namespace

void ContactNetwork::rebuild(const Scene& s, const BondSet& bonds, bool reorder, bool rolling) {
    ParticleStore& particles = s.particles;
    const WorldSettings& settings = s.settings;
    std::swap(pairs_, old_pairs_);
    std::swap(wall_contacts_, old_wall_contacts_);
    const std::size_t listed = old_pairs_.row_start.empty() ? 0 : old_pairs_.row_start.size() - 1;
    if (listed != 0 && listed < particles.size()) {
        // Particles were appended (World::add_sphere adds at the end of the arrays: a membrane
        // placed on a running test): their rows are empty, and every other row keeps its
        // history and its bonds.
        old_pairs_.row_start.resize(particles.size() + 1, old_pairs_.row_start.back());
        old_wall_contacts_.row_start.resize(particles.size() + 1,
                                            old_wall_contacts_.row_start.back());
    } else if (listed != particles.size()) { // the first build, or particles removed
        if (!bonds.empty())
            throw SetupError("particles were removed after bonds were installed; install the "
                             "bonds once the specimen is complete");
        old_pairs_ = {};
        old_pairs_.row_start.assign(particles.size() + 1, 0);
        old_wall_contacts_ = {};
        old_wall_contacts_.row_start.assign(particles.size() + 1, 0);
    }
    grid_.build(particles.pos, particles.radius, settings.skin);
    if (reorder) {
        reorder_particles(s);
        grid_.build(particles.pos, particles.radius, settings.skin);
    }
    build_pairs(s, bonds, rolling);
    build_wall_contacts(s);
    row_split_.clear(); // rebalanced by the next force evaluation
    near_.valid = false;
}

bool ContactNetwork::near_pairs_stale(const Scene& s, double growth) const {
    if (!near_.valid) return true;
    const ParticleStore& particles = s.particles;
    const std::size_t n = particles.size();
    if (near_.pos_at_build.size() != n) return true;
    const Vec3* __restrict pos = particles.pos.data();
    const Vec3* __restrict then = near_.pos_at_build.data();
    double moved2 = 0.0;
#pragma omp parallel for schedule(static) if (n >= s.settings.parallel_min_particles)              \
    reduction(max                                                                                  \
              : moved2)
    for (std::size_t i = 0; i < n; ++i) moved2 = std::max(moved2, math::norm2(pos[i] - then[i]));
    // Two pieces closing by their moves and growths: a gap of more than the margin stays open.
    return 2.0 * (std::sqrt(moved2) + (growth - near_.growth_at_build)) >= near_.margin;
}

void ContactNetwork::build_near_pairs(const Scene& s, double growth) {
    ParticleStore& particles = s.particles;
    const std::size_t n = particles.size();
    const PairContacts& pc = pairs_;
    const Vec3* __restrict pos = particles.pos.data();
    const double* __restrict radius = particles.radius.data();
    const bool bonds = !pc.bond.empty();
    const double margin = near_margin_fraction * s.settings.skin;
    auto near = [&](std::size_t i, std::uint32_t p) {
        const std::uint32_t j = pc.other[p];
        const double reach = radius[i] + radius[j] + margin;
        return pc.touching[p] != 0 || (bonds && pc.bond[p] != no_bond) ||
               math::norm2(pos[j] - pos[i]) < reach * reach;
    };
    row_len_.resize(n);
#pragma omp parallel for schedule(static) if (n >= s.settings.parallel_min_particles)
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t count = 0;
        for (std::uint32_t p = pc.row_start[i]; p < pc.row_start[i + 1]; ++p)
            count += near(i, p) ? 1 : 0;
        row_len_[i] = count;
    }
    near_.row_start.resize(n + 1);
    near_.row_start[0] = 0;
    for (std::size_t i = 0; i < n; ++i) near_.row_start[i + 1] = near_.row_start[i] + row_len_[i];
    near_.pair.resize(near_.row_start[n]);
#pragma omp parallel for schedule(static) if (n >= s.settings.parallel_min_particles)
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t q = near_.row_start[i];
        for (std::uint32_t p = pc.row_start[i]; p < pc.row_start[i + 1]; ++p)
            if (near(i, p)) near_.pair[q++] = p;
    }
    // Transposed, by counting: each particle's slots come in pair order, which is slot order.
    near_.in_start.assign(n + 1, 0);
    for (std::uint32_t p : near_.pair) ++near_.in_start[pc.other[p] + 1];
    std::partial_sum(near_.in_start.begin(), near_.in_start.end(), near_.in_start.begin());
    near_.in_slot.resize(near_.pair.size());
    std::copy(near_.in_start.begin(), near_.in_start.end() - 1, row_len_.begin());
    for (std::uint32_t p : near_.pair) near_.in_slot[row_len_[pc.other[p]]++] = pc.in_slot[p];
    near_.pos_at_build = particles.pos;
    near_.margin = margin;
    near_.growth_at_build = growth;
    near_.valid = true;
    ++near_builds_;
    row_split_.clear(); // the rows' work changed
}

void ContactNetwork::reorder_particles(const Scene& s) {
    ParticleStore& particles = s.particles;
    ClumpStore& clumps = s.clumps;
    const std::size_t n = particles.size();
    // A clump's pebbles share its centroid's key and stay together (then in member order), so
    // the clump loop reads and writes the particle arrays in one sweep.
    std::vector<std::uint64_t> key(n);
    std::vector<std::uint32_t> group(n);
    for (std::size_t i = 0; i < n; ++i) {
        const bool pebble = particles.is_pebble(i);
        key[i] = grid_.locality_key(pebble ? clumps.pos[particles.body[i]] : particles.pos[i]);
        group[i] = pebble ? particles.body[i] : no_clump;
    }
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) {
        return key[a] != key[b] ? key[a] < key[b] : group[a] < group[b];
    });
    particles.permute(order);
    std::vector<std::uint32_t> inv(n);
    for (std::size_t k = 0; k < n; ++k) inv[order[k]] = static_cast<std::uint32_t>(k);
    clumps.remap(inv, particles.body);

    const auto from = remap_rows(old_pairs_.row_start, &old_pairs_.other, inv);
    gather(old_pairs_.shear, from);
    if (!old_pairs_.roll.empty()) gather(old_pairs_.roll, from);
    if (!old_pairs_.bond.empty()) gather(old_pairs_.bond, from);
    if (!old_pairs_.work.empty()) gather(old_pairs_.work, from);
    const auto wfrom = remap_rows(old_wall_contacts_.row_start, nullptr, inv);
    gather(old_wall_contacts_.wall, wfrom);
    gather(old_wall_contacts_.facet, wfrom);
    gather(old_wall_contacts_.shear, wfrom);
    gather(old_wall_contacts_.normal, wfrom);
    gather(old_wall_contacts_.roll, wfrom);
    if (!old_wall_contacts_.work.empty()) gather(old_wall_contacts_.work, wfrom);
    if (!old_wall_contacts_.bond.empty()) gather(old_wall_contacts_.bond, wfrom);
}

void ContactNetwork::build_pairs(const Scene& s, const BondSet& bonds, bool rolling) {
    ParticleStore& particles = s.particles;
    const WorldSettings& settings = s.settings;
    const std::size_t n = particles.size();
    const double skin = settings.skin;
    thread_rows_.resize(static_cast<std::size_t>(omp_get_max_threads()));
    row_len_.resize(n);
    PairContacts& pc = pairs_;
    const PairContacts& old = old_pairs_;
    pc.row_start.resize(n + 1);
    const bool keep_bonds = !bonds.empty() && !old.bond.empty();
    // Whether the old list bonds the pair (i, j) in this orientation.
    auto bonded = [&](std::uint32_t i, std::uint32_t j) {
        const std::uint32_t q = find_sorted(old.other, old.row_start[i], old.row_start[i + 1], j);
        return q != old.row_start[i + 1] && old.bond[q] != no_bond;
    };

#pragma omp parallel if (n >= settings.parallel_min_particles)
    {
        std::vector<std::uint32_t>& buf =
            thread_rows_[static_cast<std::size_t>(omp_get_thread_num())];
        buf.clear();
        std::size_t first_row = n;
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            if (first_row == n) first_row = i;
            const std::size_t begin = buf.size();
            const Vec3 xi = particles.pos[i];
            const double ri = particles.radius[i] + skin;
            // Pebbles of one clump never touch each other (docs/clumps.md).
            const std::uint32_t own = particles.body.empty() ? no_clump : particles.body[i];
            grid_.for_each_candidate(static_cast<std::uint32_t>(i), xi, particles.radius[i],
                                     [&](std::uint32_t j) {
                                         const double reach = ri + particles.radius[j];
                                         if (math::norm2(particles.pos[j] - xi) < reach * reach &&
                                             (own == no_clump || particles.body[j] != own))
                                             buf.push_back(j);
                                     });
            if (keep_bonds) { // bonded pairs stay, in the orientation they were bonded in
                const auto ii = static_cast<std::uint32_t>(i);
                const auto row = buf.begin() + static_cast<std::ptrdiff_t>(begin);
                buf.erase(
                    std::remove_if(row, buf.end(), [&](std::uint32_t j) { return bonded(j, ii); }),
                    buf.end());
                for (std::uint32_t q = old.row_start[i]; q < old.row_start[i + 1]; ++q)
                    if (old.bond[q] != no_bond &&
                        std::find(buf.begin() + static_cast<std::ptrdiff_t>(begin), buf.end(),
                                  old.other[q]) == buf.end())
                        buf.push_back(old.other[q]);
            }
            std::sort(buf.begin() + static_cast<std::ptrdiff_t>(begin), buf.end());
            row_len_[i] = static_cast<std::uint32_t>(buf.size() - begin);
        }
#pragma omp single
        {
            pc.row_start[0] = 0;
            for (std::size_t i = 0; i < n; ++i) pc.row_start[i + 1] = pc.row_start[i] + row_len_[i];
            const std::size_t m = pc.row_start[n];
            pc.other.resize(m);
            pc.shear.resize(m);
            pc.touching.resize(m);
            pc.roll.assign(rolling ? m : 0, Vec3{});
            pc.bond.assign(keep_bonds ? m : 0, no_bond);
            pc.work.assign(particles.energy.empty() ? 0 : m, ContactWork{});
        }
        if (first_row < n)
            std::copy(buf.begin(), buf.end(), pc.other.begin() + pc.row_start[first_row]);
#pragma omp barrier
        // Carry the history over from the old list, in either orientation.
        const bool carry_roll = !pc.roll.empty() && !old.roll.empty();
        const bool carry_work = !pc.work.empty() && !old.work.empty();
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            for (std::uint32_t p = pc.row_start[i]; p < pc.row_start[i + 1]; ++p) {
                const std::uint32_t j = pc.other[p];
                const auto ii = static_cast<std::uint32_t>(i);
                std::uint32_t q = find_sorted(old.other, old.row_start[i], old.row_start[i + 1], j);
                bool bond = false;
                if (q != old.row_start[i + 1]) {
                    pc.shear[p] = old.shear[q];
                    if (carry_roll) pc.roll[p] = old.roll[q];
                    if (carry_work) pc.work[p] = old.work[q];
                    if (keep_bonds) pc.bond[p] = old.bond[q], bond = old.bond[q] != no_bond;
                } else {
                    q = find_sorted(old.other, old.row_start[j], old.row_start[j + 1], ii);
                    const bool found = q != old.row_start[j + 1];
                    pc.shear[p] = found ? -old.shear[q] : Vec3{};
                    if (carry_roll) pc.roll[p] = found ? -old.roll[q] : Vec3{};
                    if (carry_work) pc.work[p] = found ? reversed(old.work[q]) : ContactWork{};
                }
                // A carried spring is reset by the next evaluation if the pair no longer touches;
                // a carried dashpot force has its work booked there (compute_forces).
                const bool springs = pc.shear[p] != Vec3{} || bond;
                pc.touching[p] = springs ? 1 : carry_work && pc.work[p].dashpot != Vec3{} ? 2 : 0;
            }
        }
    }

    // Transposed rows: for each particle, the pairs in which it is piece 2 (in pair order).
    pc.in_start.assign(n + 1, 0);
    for (std::uint32_t j : pc.other) ++pc.in_start[j + 1];
    std::partial_sum(pc.in_start.begin(), pc.in_start.end(), pc.in_start.begin());
    pc.in_owner.resize(pc.other.size());
    pc.in_slot.resize(pc.other.size());
    row_len_.assign(n, 0);
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t p = pc.row_start[i]; p < pc.row_start[i + 1]; ++p) {
            const std::uint32_t j = pc.other[p];
            const std::uint32_t slot = pc.in_start[j] + row_len_[j]++;
            pc.in_owner[slot] = i;
            pc.in_slot[p] = slot;
        }
    pc.on_other.assign(pc.other.size(), PairLoad{});
}

void ContactNetwork::build_wall_contacts(const Scene& s) {
    ParticleStore& particles = s.particles;
    std::vector<Wall>& walls = s.walls;
    const WorldSettings& settings = s.settings;
    const std::size_t n = particles.size();
    WallContacts& wc = wall_contacts_;
    const WallContacts& old = old_wall_contacts_;
    wc.row_start.assign(n + 1, 0);
    wc.wall.clear();
    wc.facet.clear();
    wc.shear.clear();
    wc.normal.clear();
    wc.roll.clear();
    wc.work.clear();
    wc.bond.clear();
    const bool dashpots = !particles.energy.empty(), bonds = !old.bond.empty();
    std::vector<std::uint32_t> near; // facets of a mesh near the particle
    if (!walls.empty()) {
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t lo = old.row_start[i], hi = old.row_start[i + 1];
            // A candidate (wall, facet): kept within the skin, or bonded at any gap, with the
            // history of the old list's same candidate.
            auto add = [&](std::uint16_t wi, std::uint32_t facet, double gap) {
                std::uint32_t from = hi;
                for (std::uint32_t q = lo; q < hi; ++q)
                    if (old.wall[q] == wi && old.facet[q] == facet) from = q;
                const bool carried = from != hi;
                const std::uint32_t bond = carried && bonds ? old.bond[from] : no_bond;
                if (gap >= settings.skin && bond == no_bond) return;
                wc.wall.push_back(wi);
                wc.facet.push_back(facet);
                Vec3 shear{}, normal{}, roll{};
                ContactWork work;
                if (carried) {
                    shear = old.shear[from], normal = old.normal[from], roll = old.roll[from];
                    if (!old.work.empty()) work = old.work[from];
                }
                if (bonds) wc.bond.push_back(bond);
                wc.shear.push_back(shear);
                wc.normal.push_back(normal);
                wc.roll.push_back(roll);
                if (dashpots) wc.work.push_back(work);
            };
            const Vec3& x = particles.pos[i];
            const double r = particles.radius[i];
            for (std::size_t w = 0; w < walls.size(); ++w) {
                const auto wi = static_cast<std::uint16_t>(w);
                Vec3 offset;
                if (walls[w].is_mesh()) {
                    const FacetMesh* mesh = walls[w].facets(offset);
                    if (!mesh) continue; // a parked membrane
                    near.clear();
                    mesh->facets_near(x - offset, r + settings.skin, near);
                    // Bonded candidates stay even beyond the skin.
                    for (std::uint32_t q = lo; q < hi && bonds; ++q)
                        if (old.wall[q] == wi && old.bond[q] != no_bond)
                            near.push_back(old.facet[q]);
                    std::sort(near.begin(), near.end());
                    near.erase(std::unique(near.begin(), near.end()), near.end());
                    for (std::uint32_t f : near) add(wi, f, 0.0);
                } else {
                    add(wi, 0, walls[w].hit(x).distance - r);
                }
            }
            wc.row_start[i + 1] = static_cast<std::uint32_t>(wc.wall.size());
        }
    }
    wc.force_on_wall.assign(wc.wall.size(), {});
    wc.moment_on_wall.assign(wc.wall.size(), {});
    wc.normal_force.assign(wc.wall.size(), 0.0);
    wc.stiffness.assign(wc.wall.size(), 0.0);
    wc.point.assign(wc.wall.size(), {});
}

} // namespace grainlab::engine
