// Particle–wall contacts (docs/contact-models.md with the wall as piece 1): per particle, the sum
// of the pairs where it is piece 2 and its wall contacts, in a fixed order; then the walls' totals.

#include "grainlab/engine/contact_laws.hpp"
#include "grainlab/engine/contact_network.hpp"

#include <algorithm>
#include <limits>

namespace grainlab::engine {

namespace {
/// The linear law for a particle–wall contact, with energy when `diss` is given. Out of line:
/// one copy for the four variants, apart from the pair loop's.
[[gnu::noinline]] LinearForce wall_force(const LinearConstants& c, const ContactKinematics& k,
                                         Vec3& fs, ContactDissipation* diss, bool on_step) {
    if (diss)
        return on_step ? linear_force<true, true>(c, k, fs, diss)
                       : linear_force<true>(c, k, fs, diss);
    return on_step ? linear_force<false, true>(c, k, fs) : linear_force(c, k, fs);
}
} // namespace

ContactNetwork::PassCount ContactNetwork::particle_rows(const ForcePass& pass, std::size_t first,
                                                        std::size_t last,
                                                        std::vector<WallHit>& hits,
                                                        std::vector<Crack>& cracks) {
    ParticleStore& particles = pass.scene->particles;
    std::vector<Wall>& walls = pass.scene->walls;
    const Vec3* __restrict pos = particles.pos.data();
    const double* __restrict radius = particles.radius.data();
    Vec3* __restrict force = particles.force.data();
    Vec3* __restrict torque = particles.torque.data();
    const PairLoad* __restrict out = pairs_.on_other.data();
    const std::uint32_t* __restrict in_start = near_.in_start.data();
    const std::uint32_t* __restrict in_slot = near_.in_slot.data();
    const WallContacts& wc = wall_contacts_;
    // The loads are read sparsely (near pairs only) from the transposed rows: fetch ahead.
    const std::uint32_t in_end = in_start[std::max(first, last)];
    constexpr std::uint32_t prefetch_distance = 16; // loads ahead
    PassCount count;
    for (std::size_t j = first; j < last; ++j) {
        Vec3 f = force[j], t = torque[j];
        for (std::uint32_t k = in_start[j]; k < in_start[j + 1]; ++k) {
            __builtin_prefetch(&out[in_slot[std::min(k + prefetch_distance, in_end - 1)]]);
            const PairLoad& load = out[in_slot[k]];
            f += load.force;
            t += load.moment;
        }
        const std::uint32_t k0 = wc.row_start[j], k1 = wc.row_start[j + 1];
        hits.resize(k1 - k0); // within capacity after the first steps
        for (std::uint32_t k = k0; k < k1; ++k) {
            // A facet candidate with nothing carried over (no contact last step, no bond, no
            // work to book) that is a radius or more from its facet's plane cannot touch: it
            // needs no closest point.
            const bool fresh = pass.meshes && wc.normal[k] == Vec3{} &&
                               (!pass.wall_bonds || wc.bond[k] == no_bond) &&
                               (!pass.tally || idle(wc.work[k]));
            hits[k - k0] = fresh ? walls[wc.wall[k]].hit_within(pos[j], wc.facet[k], radius[j])
                                 : walls[wc.wall[k]].hit(pos[j], wc.facet[k]);
        }
        if (pass.meshes) settle_mesh_contacts(pass, k0, k1, hits.data(), radius[j]);
        for (std::uint32_t k = k0; k < k1; ++k) {
            const WallHit& hit = hits[k - k0];
            const double overlap = radius[j] - hit.distance;
            const std::uint32_t bond = pass.wall_bonds ? wc.bond[k] : no_bond;
            if (overlap <= 0.0 && bond == no_bond) { // a bonded contact acts at any gap
                if (const Vec3 pull = end_wall_contact(pass, j, k, hit); pull != Vec3{}) f += pull;
                continue;
            }
            ++count.active;
            if (overlap > 0.5 * radius[j])
                count.bad = std::min(count.bad, static_cast<std::uint32_t>(j));
            wall_contact(pass, j, k, hit, overlap, f, t, cracks);
        }
        force[j] = f;
        torque[j] = t;
    }
    return count;
}

Vec3 ContactNetwork::end_wall_contact(const ForcePass& pass, std::size_t j, std::uint32_t k,
                                      const WallHit& hit) {
    ParticleStore& particles = pass.scene->particles;
    std::vector<Wall>& walls = pass.scene->walls;
    WallContacts& wc = wall_contacts_;
    const Wall& w = walls[wc.wall[k]];
    const double dt = pass.dt;
    // Just parted (a normal kept): an on-step normal dashpot adds what it did before the
    // separation, as between particles.
    const Vec3 pull = pass.on_step && wc.normal[k] != Vec3{}
                          ? wall_separation_pull(pass, j, w, hit, wc.facet[k])
                          : Vec3{};
    EnergyTally* tally = pass.tally;
    if (tally && (pull != Vec3{} || wc.force_on_wall[k] != Vec3{} || !idle(wc.work[k]))) {
        // The last forces' works over this step's motion (nothing to book for a candidate
        // that was not touching).
        const ContactWork& cw = wc.work[k];
        const Vec3 v_wall = w.surface_velocity(hit, wc.facet[k]);
        const Vec3 du = dt * (particles.vel[j] - v_wall);
        (w.membrane() ? tally[j].membrane : tally[j].boundary) +=
            0.5 * dt * math::dot(pull - wc.force_on_wall[k], v_wall);
        tally[j].dashpot -= 0.5 * math::dot(cw.dashpot + pull, du);
        tally[j].broken += cw.stored - 0.5 * math::dot(cw.elastic, du);
        tally[j].rolling_slip -= 0.5 * dt * math::dot(cw.roll_damper, particles.angvel[j]);
        wc.work[k] = {};
        wc.work[k].dashpot = pull;
    }
    wc.shear[k] = {};
    wc.roll[k] = {};
    wc.normal[k] = {};
    wc.force_on_wall[k] = {};
    wc.moment_on_wall[k] = {};
    wc.normal_force[k] = 0.0;
    wc.stiffness[k] = 0.0;
    wc.point[k] = hit.point;
    if (pull != Vec3{}) {
        wc.force_on_wall[k] = -pull;
        wc.moment_on_wall[k] = math::cross(hit.point, -pull);
    }
    return pull;
}

void ContactNetwork::wall_contact(const ForcePass& pass, std::size_t j, std::uint32_t k,
                                  const WallHit& hit, double overlap, Vec3& f, Vec3& t,
                                  std::vector<Crack>& cracks) {
    ParticleStore& particles = pass.scene->particles;
    const ContactModelTable& table = pass.scene->table;
    std::vector<Wall>& walls = pass.scene->walls;
    BondSet& bond_set = *pass.bond_set;
    WallContacts& wc = wall_contacts_;
    const Wall& w = walls[wc.wall[k]];
    const double dt = pass.dt, r = particles.radius[j];
    const Vec3 omega = particles.angvel[j];
    EnergyTally* tally = pass.tally;
    const Vec3 nrm = hit.normal; // from the wall (piece 1) to the particle (piece 2)
    Vec3 fs = wc.shear[k];
    if (fs.x != 0.0 || fs.y != 0.0 || fs.z != 0.0)
        fs = follow_contact_plane(fs, math::cross(wc.normal[k], nrm), nrm,
                                  0.5 * dt * math::dot(omega, nrm));
    // From the centre to the contact point, R − δ; with Lever::radius, R.
    const Vec3 arm = hit.point - particles.pos[j] - ((1.0 - pass.wall_lever) * overlap) * nrm;
    const Vec3 v_wall = w.surface_velocity(hit, wc.facet[k]);
    const Vec3 vrel = particles.vel[j] + math::cross(omega, arm) - v_wall;
    const Vec3 vrel_step =
        pass.on_step ? particles.vel_step[j] + math::cross(particles.angvel_step[j], arm) - v_wall
                     : vrel;
    const ContactModel& model = table.model(particles.material[j], w.material());
    LinearConstants c = resolve(model, r, 0.0, particles.inv_mass[j], 0.0, overlap);
    const std::uint32_t wbond = pass.wall_bonds ? wc.bond[k] : no_bond;
    Bond* bond = wbond != no_bond ? &bond_set[wbond] : nullptr;
    if (bond && !bond->parallel) { // docs/contact-models.md: tension carried, no slip
        c.bonded = 1.0;
        c.no_tension = 0.0;
    } else if (bond && overlap <= 0.0) { // docs/contact-models.md: the linear part needs contact
        c.kn = c.ks = c.cn = c.cs = 0.0;
        c.bonded = 1.0;
        fs = {};
    }
    ContactDissipation diss;
    if (tally) {
        diss.dashpot_force = wc.work[k].dashpot;
        diss.elastic_force = wc.work[k].elastic;
        diss.stored = wc.work[k].stored;
    }
    LinearForce lf = wall_force(c, {nrm, overlap, vrel, dt, vrel_step}, fs, tally ? &diss : nullptr,
                                pass.on_step);
    double stiffness = c.kn;
    if (bond)
        stiffness += wall_bond(pass, j, k, *bond, hit, c, overlap, vrel, fs, lf, diss, t, cracks);
    if (tally) {
        // The wall's work on the particle over the step, trapezoidal in the force.
        (w.membrane() ? tally[j].membrane : tally[j].boundary) +=
            0.5 * dt * math::dot(lf.force - wc.force_on_wall[k], v_wall);
        tally[j].slip += diss.slip, tally[j].dashpot += diss.dashpot;
        wc.work[k] = {diss.dashpot_force, diss.elastic_force, diss.stored, wc.work[k].roll_damper};
    }
    if (model.kind == ModelKind::rolling_linear)
        t += wall_rolling_moment(pass, j, k, model, c, overlap, nrm);
    wc.shear[k] = fs;
    wc.normal[k] = nrm;
    wc.force_on_wall[k] = -lf.force;
    wc.moment_on_wall[k] = math::cross(hit.point, -lf.force); // about the origin
    wc.normal_force[k] = lf.fn;
    wc.stiffness[k] = stiffness;
    wc.point[k] = hit.point;
    f += lf.force;
    t += math::cross(arm, lf.force);
}

double ContactNetwork::wall_bond(const ForcePass& pass, std::size_t j, std::uint32_t k, Bond& bond,
                                 const WallHit& hit, const LinearConstants& c, double overlap,
                                 const Vec3& vrel, Vec3& fs, LinearForce& lf,
                                 ContactDissipation& diss, Vec3& t, std::vector<Crack>& cracks) {
    ParticleStore& particles = pass.scene->particles;
    // The same laws as between particles, the wall as piece 1.
    WallContacts& wc = wall_contacts_;
    const double dt = pass.dt;
    const Vec3 nrm = hit.normal, omega = particles.angvel[j];
    double failed = bond_holds, released = 0.0, stiffness = 0.0;
    if (!bond.parallel) {
        failed = contact_bond_check(bond.tensile_force, bond.shear_force, c.kn * overlap, fs);
        if (failed == bond_fails_in_tension) { // both forces vanish
            released = diss.stored + 0.5 * dt * math::dot(diss.elastic_force, vrel);
            diss.stored = 0.0;
            diss.elastic_force = {};
            fs = {};
            lf = {};
        }
    } else {
        const Vec3 tilt = math::cross(wc.normal[k], nrm);
        const double twist = 0.5 * dt * math::dot(omega, nrm);
        bond.force_s = follow_contact_plane(bond.force_s, tilt, nrm, twist);
        bond.moment = math::rotate_by(bond.moment, tilt + twist * nrm);
        const ParallelBondProps props = bond.props();
        released = parallel_bond_energy(bond.force_n, bond.force_s, bond.moment, props, nrm);
        failed = parallel_bond_update(bond.force_n, bond.force_s, bond.moment, props, nrm,
                                      dt * vrel, dt * omega);
        if (failed == bond_holds) {
            released = 0.0;
            lf.force += bond.force_n * nrm + bond.force_s;
            lf.fn += bond.force_n;
            stiffness = props.kn_a;
            t += bond.moment;
        } else {
            bond.force_n = 0.0;
            bond.force_s = bond.moment = {};
        }
    }
    if (failed != bond_holds) {
        const bool tensile = failed == bond_fails_in_tension;
        bond.state = tensile ? BondState::failed_tension : BondState::failed_shear;
        wc.bond[k] = no_bond;
        cracks.push_back({pass.time, pass.step, hit.point, nrm, tensile, bond.parallel, bond.id1, 0,
                          bond.wall, bond.radius});
        if (pass.tally) pass.tally[j].broken += released;
    }
    return stiffness;
}

Vec3 ContactNetwork::wall_rolling_moment(const ForcePass& pass, std::size_t j, std::uint32_t k,
                                         const ContactModel& model, const LinearConstants& c,
                                         double overlap, const Vec3& nrm) {
    ParticleStore& particles = pass.scene->particles;
    // docs/contact-models.md, R̄ = R1 against a wall.
    WallContacts& wc = wall_contacts_;
    const double dt = pass.dt, r = particles.radius[j];
    const Vec3 omega = particles.angvel[j];
    Vec3 mr = wc.roll[k];
    if (mr.x != 0.0 || mr.y != 0.0 || mr.z != 0.0)
        mr = follow_contact_plane(mr, math::cross(wc.normal[k], nrm), nrm,
                                  0.5 * dt * math::dot(omega, nrm));
    const double kr = c.ks * r * r;
    const Vec3 rate = omega - math::dot(omega, nrm) * nrm;
    double slipped;
    Vec3 damper;
    const Vec3 moment = rolling_resistance(
        mr, kr, model.rolling.friction * r * c.kn * overlap, dt * rate,
        rolling_damper(model.rolling.damping, kr, r, particles.inv_mass[j], 0.0, 0.0), rate,
        slipped, damper);
    if (pass.tally) {
        Vec3& before = wc.work[k].roll_damper;
        pass.tally[j].rolling_slip += slipped - 0.5 * dt * math::dot(before + damper, rate);
        before = damper;
    }
    wc.roll[k] = mr;
    return moment;
}

void ContactNetwork::sum_wall_loads(std::vector<Wall>& walls) const {
    const WallContacts& wc = wall_contacts_;
    for (Wall& w : walls)
        w.force_ = w.moment_ = {}, w.normal_force_ = 0.0, w.stiffness_ = 0.0, w.contacts_ = 0;
    for (std::size_t k = 0; k < wc.size(); ++k) {
        if (wc.normal_force[k] == 0.0 && wc.force_on_wall[k] == Vec3{}) continue;
        Wall& w = walls[wc.wall[k]];
        w.force_ += wc.force_on_wall[k];
        w.moment_ += wc.moment_on_wall[k];
        w.normal_force_ += wc.normal_force[k];
        w.stiffness_ += wc.stiffness[k];
        if (wc.normal[k] != Vec3{}) ++w.contacts_; // not a parted contact's dashpot pull
    }
    // Σ x × F about the origin, moved to the wall's reference point: M_ref = M_0 − x_ref × F.
    for (Wall& w : walls) w.moment_ -= math::cross(w.reference_point(), w.force_);
}

Vec3 ContactNetwork::wall_separation_pull(const ForcePass& pass, std::size_t j, const Wall& w,
                                          const WallHit& hit, std::uint32_t facet) const {
    ParticleStore& particles = pass.scene->particles;
    const ContactModelTable& table = pass.scene->table;
    const double dt = pass.dt;
    const Vec3 v_wall = w.surface_velocity(hit, facet);
    return separation_pull_along(table.model(particles.material[j], w.material()),
                                 particles.radius[j], 0.0, particles.inv_mass[j], 0.0,
                                 hit.distance - particles.radius[j],
                                 math::dot(particles.vel[j] - v_wall, hit.normal), hit.normal, dt);
}

void ContactNetwork::settle_mesh_contacts(const ForcePass& pass, std::uint32_t k0, std::uint32_t k1,
                                          WallHit* hits, double radius) {
    std::vector<Wall>& walls = pass.scene->walls;
    WallContacts& wc = wall_contacts_;
    const double same2 = 1e-18 * radius * radius;
    for (std::uint32_t k = k0; k < k1; ++k) {
        if (!walls[wc.wall[k]].is_mesh() || !std::isfinite(hits[k - k0].distance)) continue;
        // Rounding can let two facets claim one point (a centre right above their common edge).
        for (std::uint32_t q = k0; q < k; ++q)
            if (wc.wall[q] == wc.wall[k] && std::isfinite(hits[q - k0].distance) &&
                math::norm2(hits[q - k0].point - hits[k - k0].point) <= same2)
                hits[k - k0].distance = std::numeric_limits<double>::infinity();
    }
    for (std::uint32_t k = k0; k < k1; ++k) {
        const WallHit& h = hits[k - k0];
        if (!walls[wc.wall[k]].is_mesh() || !(h.distance < radius) || wc.normal[k] != Vec3{})
            continue;
        // A new contact: take the history of the same wall's contact that stopped counting
        // this step (it moved here across an edge), the one whose normal is nearest.
        std::uint32_t from = k1;
        double best = -2.0;
        for (std::uint32_t q = k0; q < k1; ++q)
            if (q != k && wc.wall[q] == wc.wall[k] && wc.normal[q] != Vec3{} &&
                !std::isfinite(hits[q - k0].distance) && math::dot(wc.normal[q], h.normal) > best)
                best = math::dot(wc.normal[q], h.normal), from = q;
        if (from == k1) continue;
        std::swap(wc.shear[k], wc.shear[from]);
        std::swap(wc.roll[k], wc.roll[from]);
        std::swap(wc.normal[k], wc.normal[from]);
        std::swap(wc.force_on_wall[k], wc.force_on_wall[from]);
        if (!wc.work.empty()) std::swap(wc.work[k], wc.work[from]);
    }
}

} // namespace grainlab::engine
