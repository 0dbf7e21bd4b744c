// Checkpoints of the World (world.hpp save_state / load_state): every array the time step reads
// or carries from step to step, in its current order, so that a restored world takes exactly
// the same steps. Scratch buffers (the grid, per-thread build buffers, the old contact list the
// next rebuild swaps in) are rebuilt when needed and not saved.

#include "grainlab/base/binary_io.hpp"
#include "grainlab/engine/world.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace grainlab::engine {

namespace {
constexpr std::uint64_t magic = 0x44544b4843474c47ull; // "GLGCHKTD"

template <class IO, class Store>
void particle_arrays(IO& io, Store& p) {
    io.vec(p.id), io.vec(p.pos), io.vec(p.vel), io.vec(p.angvel), io.vec(p.force);
    io.vec(p.torque), io.vec(p.radius), io.vec(p.mass), io.vec(p.inv_mass);
    io.vec(p.inv_inertia), io.vec(p.material), io.vec(p.pos_at_build);
    io.vec(p.ext_force), io.vec(p.ext_torque), io.vec(p.energy), io.vec(p.rotation);
    io.vec(p.body), io.vec(p.fixed);
}
template <class IO, class Store>
void clump_arrays(IO& io, Store& c) {
    io.vec(c.id), io.vec(c.pos), io.vec(c.vel), io.vec(c.angmom), io.vec(c.angvel),
        io.vec(c.orientation);
    io.vec(c.mass), io.vec(c.inv_mass), io.vec(c.inertia), io.vec(c.inertia_scale);
    io.vec(c.volume), io.vec(c.inertia_per_density), io.vec(c.density), io.vec(c.lever),
        io.vec(c.member_start), io.vec(c.member), io.vec(c.offset);
}
template <class IO, class Pairs>
void pair_arrays(IO& io, Pairs& c) {
    io.vec(c.row_start), io.vec(c.other), io.vec(c.shear), io.vec(c.touching), io.vec(c.roll);
    io.vec(c.bond), io.vec(c.work);
    io.vec(c.in_start), io.vec(c.in_owner), io.vec(c.in_slot), io.vec(c.on_other);
}
template <class IO, class Walls>
void wall_contact_arrays(IO& io, Walls& c) {
    io.vec(c.row_start), io.vec(c.wall), io.vec(c.facet), io.vec(c.shear), io.vec(c.normal);
    io.vec(c.roll), io.vec(c.work), io.vec(c.bond);
    io.vec(c.force_on_wall), io.vec(c.moment_on_wall), io.vec(c.normal_force), io.vec(c.stiffness);
    io.vec(c.point);
}
} // namespace

/// The fields of a wall that change while running (both directions; the name and the kind of
/// shape are checked by the caller).
template <class IO, class W>
void World::wall_fields(IO& io, W& wall) {
    std::visit(
        [&](auto& shape) {
            using S = std::decay_t<decltype(shape)>;
            if constexpr (std::is_same_v<S, MeshWall>) {
                io.pod(shape.offset); // the geometry is the set-up's
            } else if constexpr (std::is_same_v<S, MembraneWall>) {
                auto& m = shape.membrane; // the mesh and the ties are the set-up's
                const std::size_t nodes = m.mass_.size();
                std::vector<Vec3> reference = m.reference_;
                io.vec(reference), io.pod(shape.engaged);
                if constexpr (!std::is_const_v<W>) { // reading: the reference first
                    if (reference.size() != nodes)
                        io.fail(fmt::format("membrane '{}' has another node count", m.name()));
                    m.set_reference(reference);
                }
                io.vec(m.pos), io.vec(m.vel), io.vec(m.force), io.vec(m.contact_k);
                io.vec(m.inertia_), io.vec(m.pos_at_mark_), io.pod(shape.pressure);
                io.vec(m.pressure_force_), io.vec(m.contact_force_), io.pod(m.gravity_),
                    io.pod(m.work_);
                io.vec(m.orientation), io.vec(m.angular_velocity), io.vec(m.torque);
                if constexpr (!std::is_const_v<W>) {
                    if (m.pos.size() != nodes || m.vel.size() != nodes || m.force.size() != nodes ||
                        m.contact_k.size() != nodes || m.inertia_.size() != nodes ||
                        m.pos_at_mark_.size() != nodes || m.pressure_force_.size() != nodes ||
                        m.contact_force_.size() != nodes || m.orientation.size() != nodes ||
                        m.angular_velocity.size() != nodes || m.torque.size() != nodes)
                        io.fail(fmt::format("membrane '{}' has another node count", m.name()));
                    m.update_damping();
                    shape.surface.move_to(m.pos);
                }
            } else {
                io.pod(shape);
            }
        },
        wall.shape_);
    io.pod(wall.velocity_), io.pod(wall.radial_velocity_), io.pod(wall.travel_since_build_);
    io.pod(wall.force_), io.pod(wall.moment_), io.pod(wall.normal_force_), io.pod(wall.stiffness_);
    io.pod(wall.contacts_);
}

/// Everything after the walls: the contact lists and the counters (both directions).
template <class IO, class Self>
void World::lists_and_counters(IO& io, Self& w) {
    pair_arrays(io, w.contacts_.pairs_);
    wall_contact_arrays(io, w.contacts_.wall_contacts_);
    io.vec(w.bonds_.bonds_), io.vec(w.bonds_.cracks_), io.pod(w.energy_initial_);
    auto& step = w.stepper_;
    io.pod(w.time_), io.pod(step.dt_), io.pod(step.dt_last_), io.pod(step.dt_critical_);
    io.pod(step.dt_free_), io.pod(step.max_speed_), io.pod(w.growth_since_build_), io.pod(w.step_),
        io.pod(w.rebuilds_);
    io.pod(w.next_id_), io.pod(w.contacts_.active_pairs_), io.pod(w.contacts_.active_walls_);
    io.pod(w.settings_.local_damping), io.vec(w.settings_.material_local_damping);
    io.pod(w.mean_motion_);
}

namespace {
/// "a–b: model" for every pair of materials with a model, in table order: what the state's
/// springs, bonds and histories mean depends on them.
std::vector<std::string> model_keywords(const ContactModelTable& t) {
    std::vector<std::string> out;
    for (MaterialIndex a = 0; a < t.material_count(); ++a)
        for (MaterialIndex b = a; b < t.material_count(); ++b)
            if (t.has(a, b))
                out.push_back(fmt::format("{}–{}: {}", t.material(a).name, t.material(b).name,
                                          t.model(a, b).name()));
    return out;
}
} // namespace

void World::save_state(std::ostream& os) const {
    BinaryWriter w(os);
    w.pod(magic);
    w.pod(static_cast<std::uint64_t>(p_.size()));
    w.pod(static_cast<std::uint64_t>(walls_.size()));
    w.pod(static_cast<std::uint64_t>(c_.size()));
    const std::vector<std::string> models = model_keywords(table_);
    w.pod(static_cast<std::uint64_t>(models.size()));
    for (const std::string& m : models) w.str(m);
    particle_arrays(w, p_);
    clump_arrays(w, c_);
    for (const Wall& wall : walls_) {
        w.str(wall.name_);
        w.pod(static_cast<std::uint32_t>(wall.shape_.index()));
        wall_fields(w, wall);
    }
    lists_and_counters(w, *this);
}

void World::load_state(std::istream& is, const std::string& what) {
    if (!prepared_) prepare(); // validates the set-up and sizes the scratch buffers
    BinaryReader r(is, what);
    if (r.pod<std::uint64_t>() != magic) r.fail("wrong file type");
    const auto n = r.pod<std::uint64_t>(), nw = r.pod<std::uint64_t>();
    const auto nc = r.pod<std::uint64_t>();
    if (n != p_.size() || nw != walls_.size() || nc != c_.size())
        r.fail(fmt::format("{} particles, {} walls and {} clumps, this set-up has {}, {} and {}", n,
                           nw, nc, p_.size(), walls_.size(), c_.size()));
    const std::vector<std::string> now = model_keywords(table_);
    const auto saved = r.pod<std::uint64_t>();
    if (saved > 100000) r.fail("a model count is implausible");
    std::vector<std::string> then(saved);
    for (std::string& m : then) m = r.str();
    if (then != now) {
        auto list = [](const std::vector<std::string>& v) {
            std::string s;
            for (const auto& x : v) s += (s.empty() ? "" : "; ") + x;
            return s;
        };
        throw SetupError(fmt::format("{}: the checkpoint was written with the contact models {}, "
                                     "and this set-up has {}; resume with the scenario it was "
                                     "written with",
                                     what, list(then), list(now)));
    }
    particle_arrays(r, p_);
    clump_arrays(r, c_);
    p_.reindex();
    p_.vel_step.clear(), p_.angvel_step.clear(); // estimated afresh (not state)
    for (Wall& wall : walls_) {
        if (r.str() != wall.name_) r.fail("the walls differ from this set-up's");
        if (r.pod<std::uint32_t>() != wall.shape_.index()) r.fail("a wall's shape differs");
        wall_fields(r, wall);
    }
    lists_and_counters(r, *this);
    check_state(r, n);
    bonds_.parallel_ = std::any_of(bonds_.bonds_.begin(), bonds_.bonds_.end(),
                                   [](const Bond& b) { return b.parallel; });
    contacts_.rebalance();
    needs_rebuild_ = false;
}

} // namespace grainlab::engine
