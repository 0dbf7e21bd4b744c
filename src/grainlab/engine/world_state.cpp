// Checkpoints of the World (world.hpp save_state / load_state): every array the time step reads
// or carries from step to step, in its current order, so that a restored world takes exactly
// the same steps. Scratch buffers (the grid, per-thread build buffers, the old contact list the
// next rebuild swaps in) are rebuilt when needed and not saved.

#include "grainlab/engine/binary_io.hpp"
#include "grainlab/engine/world.hpp"

#include <fmt/format.h>

namespace grainlab::engine {

namespace {
constexpr std::uint64_t magic = 0x31544b4843474c47ull; // "GLGCHKT1"

template <class IO, class Store>
void particle_arrays(IO& io, Store& p) {
    io.vec(p.id), io.vec(p.pos), io.vec(p.vel), io.vec(p.angvel), io.vec(p.force);
    io.vec(p.torque), io.vec(p.radius), io.vec(p.mass), io.vec(p.inv_mass);
    io.vec(p.inv_inertia), io.vec(p.material), io.vec(p.pos_at_build);
    io.vec(p.ext_force), io.vec(p.ext_torque);
}
template <class IO, class Pairs>
void pair_arrays(IO& io, Pairs& c) {
    io.vec(c.row_start), io.vec(c.other), io.vec(c.shear), io.vec(c.touching);
    io.vec(c.in_start), io.vec(c.in_owner), io.vec(c.in_slot), io.vec(c.on_other);
}
template <class IO, class Walls>
void wall_contact_arrays(IO& io, Walls& c) {
    io.vec(c.row_start), io.vec(c.wall), io.vec(c.shear), io.vec(c.normal);
    io.vec(c.force_on_wall), io.vec(c.normal_force), io.vec(c.stiffness);
}
} // namespace

void World::save_state(std::ostream& os) const {
    BinaryWriter w(os);
    w.pod(magic);
    w.pod(static_cast<std::uint64_t>(p_.size()));
    w.pod(static_cast<std::uint64_t>(walls_.size()));
    particle_arrays(w, p_);
    for (const Wall& wall : walls_) {
        w.str(wall.name_);
        w.pod(static_cast<std::uint32_t>(wall.shape_.index()));
        std::visit([&](const auto& s) { w.pod(s); }, wall.shape_);
        w.pod(wall.velocity_), w.pod(wall.radial_velocity_), w.pod(wall.travel_since_build_);
        w.pod(wall.force_), w.pod(wall.normal_force_), w.pod(wall.stiffness_);
        w.pod(wall.contacts_);
    }
    pair_arrays(w, pairs_);
    wall_contact_arrays(w, wall_contacts_);
    w.pod(time_), w.pod(dt_), w.pod(dt_last_), w.pod(dt_critical_), w.pod(dt_free_);
    w.pod(max_speed_), w.pod(growth_since_build_), w.pod(step_), w.pod(rebuilds_);
    w.pod(next_id_), w.pod(active_pairs_), w.pod(active_walls_), w.pod(settings_.local_damping);
}

void World::load_state(std::istream& is, const std::string& what) {
    if (!prepared_) prepare(); // validates the set-up and sizes the scratch buffers
    BinaryReader r(is, what);
    if (r.pod<std::uint64_t>() != magic) r.fail("wrong file type");
    const auto n = r.pod<std::uint64_t>(), nw = r.pod<std::uint64_t>();
    if (n != p_.size() || nw != walls_.size())
        r.fail(fmt::format("{} particles and {} walls, this set-up has {} and {}", n, nw, p_.size(),
                           walls_.size()));
    particle_arrays(r, p_);
    p_.reindex();
    for (Wall& wall : walls_) {
        if (r.str() != wall.name_) r.fail("the walls differ from this set-up's");
        if (r.pod<std::uint32_t>() != wall.shape_.index()) r.fail("a wall's shape differs");
        std::visit([&](auto& s) { r.pod(s); }, wall.shape_);
        r.pod(wall.velocity_), r.pod(wall.radial_velocity_), r.pod(wall.travel_since_build_);
        r.pod(wall.force_), r.pod(wall.normal_force_), r.pod(wall.stiffness_);
        r.pod(wall.contacts_);
    }
    pair_arrays(r, pairs_);
    wall_contact_arrays(r, wall_contacts_);
    r.pod(time_), r.pod(dt_), r.pod(dt_last_), r.pod(dt_critical_), r.pod(dt_free_);
    r.pod(max_speed_), r.pod(growth_since_build_), r.pod(step_), r.pod(rebuilds_);
    r.pod(next_id_), r.pod(active_pairs_), r.pod(active_walls_), r.pod(settings_.local_damping);
    row_split_.clear(); // rebalanced by the next force evaluation
    needs_rebuild_ = false;
}

} // namespace grainlab::engine
