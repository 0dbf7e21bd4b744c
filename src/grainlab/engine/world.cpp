#include "grainlab/engine/world.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/math/hash.hpp"
#include "grainlab/math/triangle.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <limits>
#include <numbers>
#include <numeric>
#include <utility>

namespace grainlab::engine {

namespace {
constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

std::string fmt_vec(const Vec3& v) {
    return fmt::format("({:.6g}, {:.6g}, {:.6g})", v.x, v.y, v.z);
}

/// 1, −1 or 0 (also for NaN), by arithmetic: the sign of a velocity is a coin toss for the
/// branch predictor.
inline double sign(double x) {
    return static_cast<double>(x > 0.0) - static_cast<double>(x < 0.0);
}

/// ½ ωᵀ I ω for a body of principal moments I and orientation q (ω global).
double rotational_energy(const Quat& q, const Vec3& w, const Vec3& moments) {
    const Vec3 wb = math::rotate_inverse(q, w);
    return 0.5 * (moments.x * wb.x * wb.x + moments.y * wb.y * wb.y + moments.z * wb.z * wb.z);
}

/// PFC local damping, docs/contact-models.md, with the on-step velocity estimate v + ½aΔt (YADE's
/// cundallDamp2nd) relative to the mean motion `v_mean` deciding the sign, component by component.
inline Vec3 local_damping(const Vec3& f, const Vec3& v, const Vec3& v_mean, double inv_m, double dt,
                          double alpha) {
    const Vec3 v_est = v - v_mean + (0.5 * dt * inv_m) * f;
    return {f.x - alpha * std::fabs(f.x) * sign(v_est.x),
            f.y - alpha * std::fabs(f.y) * sign(v_est.y),
            f.z - alpha * std::fabs(f.z) * sign(v_est.z)};
}
} // namespace

World::World(WorldSettings settings) : settings_(settings) {}

ParticleId World::add_sphere(const Vec3& pos, double radius, MaterialIndex material) {
    while (p_.contains(next_id_)) ++next_id_;
    return add_sphere(next_id_, pos, radius, material);
}

ParticleId World::add_sphere(ParticleId id, const Vec3& pos, double radius,
                             MaterialIndex material) {
    if (material >= table_.material_count())
        throw SetupError(
            fmt::format("particle {}: material index {} is not defined", id, material));
    p_.add(id, pos, radius, table_.material(material).density, material);
    prepared_ = false;
    return id;
}

std::uint32_t World::add_clump(const ClumpGeometry& g, const Vec3& centroid, const Quat& q,
                               MaterialIndex material) {
    std::vector<ParticleId> ids;
    for (std::size_t k = 0; k < g.centre.size(); ++k) {
        while (p_.contains(next_id_) || std::find(ids.begin(), ids.end(), next_id_) != ids.end())
            ++next_id_;
        ids.push_back(next_id_);
    }
    return add_clump(g, centroid, q, material, ids);
}

std::uint32_t World::add_clump(const ClumpGeometry& g, const Vec3& centroid, const Quat& q,
                               MaterialIndex material, const std::vector<ParticleId>& ids) {
    const std::size_t c = c_.size();
    if (ids.size() != g.centre.size())
        throw SetupError(
            fmt::format("clump {}: {} pebble IDs for {} pebbles", c, ids.size(), g.centre.size()));
    if (material >= table_.material_count())
        throw SetupError(fmt::format("clump {}: material index {} is not defined", c, material));
    if (g.centre.empty() || g.centre.size() != g.radius.size())
        throw SetupError(
            fmt::format("clump {}: no pebbles, or centres and radii differ in number", c));
    if (!(g.volume > 0.0) || !(g.inertia_per_density.x > 0.0) || !(g.inertia_per_density.y > 0.0) ||
        !(g.inertia_per_density.z > 0.0))
        throw SetupError(
            fmt::format("clump {}: volume {} m3 and principal moments must be > 0", c, g.volume));
    if (!math::is_finite(centroid))
        throw SetupError(fmt::format("clump {}: centroid is not finite", c));
    const auto first = static_cast<std::uint32_t>(p_.size());
    const double rho = table_.material(material).density;
    // A unit quaternion (a saved one) is kept as it is: normalising again could change its bits.
    const double q2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    const Quat qn = std::fabs(q2 - 1.0) < 1e-14 ? q : math::normalized(q);
    for (std::size_t k = 0; k < g.centre.size(); ++k) {
        p_.add(ids[k], centroid + math::rotation_of(qn)(g.centre[k]), g.radius[k], rho, material);
        p_.body.resize(p_.size(), no_clump); // the first pebble starts the array
        p_.body.back() = static_cast<std::uint32_t>(c);
    }
    c_.add(g, centroid, qn, rho, first);
    place_pebbles(c);
    c_.give_pebbles_masses(c, p_);
    prepared_ = false;
    return static_cast<std::uint32_t>(c);
}

void World::place_pebbles(std::size_t c) {
    place_pebbles(c, math::rotation_of(c_.orientation[c]));
}

std::pair<double, double> World::place_pebbles(std::size_t c, const math::Rotation& R) {
    const Vec3 xc = c_.pos[c], vc = c_.vel[c], w = c_.angvel[c];
    double disp2 = 0.0, v2 = 0.0;
    for (std::uint32_t k = c_.member_start[c]; k < c_.member_start[c + 1]; ++k) {
        const std::uint32_t i = c_.member[k];
        const Vec3 arm = R(c_.offset[k]);
        const Vec3 x = xc + arm, v = vc + math::cross(w, arm);
        p_.pos[i] = x;
        p_.vel[i] = v;
        p_.angvel[i] = w;
        disp2 = std::max(disp2, math::norm2(x - p_.pos_at_build[i]));
        v2 = std::max(v2, math::norm2(v));
    }
    return {disp2, v2};
}

std::size_t World::add_wall(Wall wall) {
    if (wall.material() >= table_.material_count())
        throw SetupError(fmt::format("wall '{}': material index {} is not defined", wall.name(),
                                     wall.material()));
    for (const Wall& w : walls_)
        if (w.name() == wall.name())
            throw SetupError(fmt::format("wall name '{}' is used twice", wall.name()));
    if (walls_.size() >= 65535) throw SetupError("too many walls (at most 65535)");
    walls_.push_back(std::move(wall));
    prepared_ = false;
    return walls_.size() - 1;
}

WallHandle World::wall_handle(const std::string& name) const {
    for (std::size_t k = 0; k < walls_.size(); ++k)
        if (walls_[k].name() == name) return {k};
    throw SetupError(fmt::format("no wall named '{}'", name));
}

void World::require_models() const {
    // Every material pair that can meet needs a model.
    std::vector<char> used(table_.material_count(), 0);
    for (auto m : p_.material) used[m] = 1;
    for (std::size_t a = 0; a < used.size(); ++a) {
        if (!used[a]) continue;
        for (std::size_t b = a; b < used.size(); ++b)
            if (used[b])
                table_.require(static_cast<MaterialIndex>(a), static_cast<MaterialIndex>(b));
        for (const Wall& w : walls_) table_.require(static_cast<MaterialIndex>(a), w.material());
    }
}

void World::validate() const {
    const auto& s = settings_;
    const auto& ts = s.timestep;
    auto bad = [](const char* key, double v, const char* range) {
        return SetupError(fmt::format("setting {} = {}; accepted range: {}", key, v, range));
    };
    if (!(s.skin > 0.0) || !std::isfinite(s.skin)) throw bad("skin", s.skin, "> 0 m");
    if (!(s.local_damping >= 0.0 && s.local_damping < 1.0))
        throw bad("local_damping", s.local_damping, "[0, 1)");
    for (const double alpha : s.material_local_damping)
        if (!(alpha < 1.0))
            throw bad("material_local_damping", alpha, "< 1 (negative: local_damping)");
    if (!math::is_finite(s.gravity)) throw SetupError("setting gravity is not finite");
    if (!(ts.safety > 0.0 && ts.safety <= 1.0)) throw bad("timestep.safety", ts.safety, "(0, 1]");
    if (!(ts.max_growth >= 1.0)) throw bad("timestep.max_growth", ts.max_growth, ">= 1");
    if (ts.interval < 1) throw bad("timestep.interval", ts.interval, ">= 1");
    if (!(ts.kinematic > 0.0 && ts.kinematic <= 1.0))
        throw bad("timestep.kinematic", ts.kinematic, "(0, 1]");
    if (!(ts.steps_per_contact >= 0.0 && std::isfinite(ts.steps_per_contact)))
        throw bad("timestep.steps_per_contact", ts.steps_per_contact, ">= 0");
    if (ts.mode != TimestepMode::automatic && !(ts.fixed > 0.0 && std::isfinite(ts.fixed)))
        throw bad("timestep.fixed", ts.fixed, "> 0 s");
    if (s.reorder_interval < 0) throw bad("reorder_interval", s.reorder_interval, ">= 0");

    require_models();
    for (const Wall& w : walls_)
        if (const MembraneWall* m = w.membrane())
            for (const MembraneTie& t : m->ties)
                if (t.wall.index >= walls_.size() || walls_[t.wall.index].membrane())
                    throw SetupError(fmt::format("membrane '{}': node {} is tied to no rigid wall",
                                                 w.name(), t.node));
    for (const Wall& w : walls_) w.validate();
}

void World::prepare() {
    validate();
    if (settings_.domain) {
        domain_ = *settings_.domain;
    } else {
        Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                std::numeric_limits<double>::infinity()};
        Vec3 hi = -lo;
        for (std::size_t i = 0; i < p_.size(); ++i) {
            const Vec3& x = p_.pos[i];
            const double r = p_.radius[i];
            lo = {std::min(lo.x, x.x - r), std::min(lo.y, x.y - r), std::min(lo.z, x.z - r)};
            hi = {std::max(hi.x, x.x + r), std::max(hi.y, x.y + r), std::max(hi.z, x.z + r)};
        }
        const Vec3 size = hi - lo;
        const double grow = std::max({size.x, size.y, size.z, settings_.skin});
        domain_ = {lo - Vec3{grow, grow, grow}, hi + Vec3{grow, grow, grow}};
    }
    for (std::size_t i = 0; i < p_.size(); ++i)
        if (p_.pos[i].x < domain_.lo.x || p_.pos[i].y < domain_.lo.y ||
            p_.pos[i].z < domain_.lo.z || p_.pos[i].x > domain_.hi.x ||
            p_.pos[i].y > domain_.hi.y || p_.pos[i].z > domain_.hi.z)
            throw SetupError(fmt::format("particle {} at {} lies outside the domain {} – {}",
                                         p_.id[i], fmt_vec(p_.pos[i]), fmt_vec(domain_.lo),
                                         fmt_vec(domain_.hi)));

    single_material_ = !p_.material.empty() &&
                       std::all_of(p_.material.begin(), p_.material.end(),
                                   [&](MaterialIndex m) { return m == p_.material.front(); });
    rolling_models_ = table_.uses(ModelKind::rolling_linear);
    membranes_ = std::any_of(walls_.begin(), walls_.end(),
                             [](const Wall& w) { return w.membrane() != nullptr; });
    step_dashpots_ =
        settings_.dashpot_velocity == DashpotVelocity::on_step && table_.uses_dashpots();
    rebuild(reorder_due());
    compute_forces(0.0); // no increment: the state is taken as given
    stepper_.estimate_free_flight(scene());
    update_timestep(true);
    const auto& ts = settings_.timestep;
    const double dt_critical = stepper_.critical();
    if (ts.mode == TimestepMode::fixed && ts.fixed > dt_critical)
        throw SetupError(fmt::format(
            "setting timestep.fixed = {:.4g} s is above the critical time step {:.4g} s of this "
            "set-up (from masses and contact stiffnesses); accepted range: (0, {:.4g}] s",
            ts.fixed, dt_critical, dt_critical));
    prepared_ = true;
}

void World::scale_radii(double factor) {
    if (!(factor > 0.0) || !std::isfinite(factor))
        throw SetupError(fmt::format("scale_radii: factor {} is not > 0", factor));
    double r_max = 0.0;
    for (std::size_t i = 0; i < p_.size(); ++i) {
        p_.radius[i] *= factor;
        r_max = std::max(r_max, p_.radius[i]);
        if (p_.is_pebble(i)) continue; // its clump's mass is scaled below
        const double rho = table_.material(p_.material[i]).density;
        p_.mass[i] =
            rho * 4.0 / 3.0 * std::numbers::pi * p_.radius[i] * p_.radius[i] * p_.radius[i];
        p_.inv_mass[i] = 1.0 / p_.mass[i];
        p_.inv_inertia[i] = 1.0 / p_.real_inertia(i);
    }
    // A clump grows about its centroid: its pebbles move out as their radii grow.
    c_.scale(factor);
    double reach = r_max;
    for (std::size_t c = 0; c < c_.size(); ++c) {
        place_pebbles(c);
        c_.give_pebbles_masses(c, p_);
        reach = std::max(reach, c_.lever[c]);
    }
    if (factor > 1.0) growth_since_build_ += reach * (1.0 - 1.0 / factor);
    // Stiffnesses (deformability method) and masses changed: estimate the step again.
    if (prepared_) stepper_.estimate_free_flight(scene());
    if (prepared_ && settings_.timestep.mode != TimestepMode::fixed) update_timestep(false);
}

void World::contact_models_changed() {
    if (!prepared_) return; // prepare() estimates it
    step_dashpots_ =
        settings_.dashpot_velocity == DashpotVelocity::on_step && table_.uses_dashpots();
    stepper_.estimate_free_flight(scene());
    if (settings_.timestep.mode != TimestepMode::fixed) update_timestep(true);
}

void World::scale_shear_history(double factor) {
    for (Vec3& f : contacts_.pairs().shear) f = factor * f;
    for (Vec3& f : contacts_.wall_contacts().shear) f = factor * f;
    for (Vec3& m : contacts_.pairs().roll) m = factor * m; // k_r = k_s R̄² scales with k_s
    for (Vec3& m : contacts_.wall_contacts().roll) m = factor * m;
}

std::size_t World::install_bonds(const std::string& a, const std::string& b, double gap) {
    if (!prepared_) prepare();
    const std::size_t made =
        bonds_.install(scene(), contacts_.pairs(), contacts_.wall_contacts(), a, b, gap);
    contacts_.rebalance();
    compute_forces(0.0);      // the bonded pairs' constants, no increment
    contact_models_changed(); // bond stiffness shortens the step
    return made;
}

void World::start_energy_tracking() {
    if (!prepared_) prepare();
    p_.energy.assign(p_.size(), EnergyTally{});
    // Each contact starts holding its current strain energy, with the spring force of the last
    // evaluation (the dashpots' taken as zero).
    contacts_.pairs().work.assign(contacts_.pairs().size(), ContactWork{});
    contacts_.wall_contacts().work.assign(contacts_.wall_contacts().size(), ContactWork{});
    for_each_spring([&](ContactWork& w, const Vec3& elastic, double energy) {
        w.elastic = elastic;
        w.stored = energy;
    });
    for (Wall& w : walls_)
        if (MembraneWall* m = w.membrane()) m->membrane.reset_work();
    EnergyBudget now;
    held_energy(now);
    energy_initial_ = now.held();
}

EnergyBudget World::energy() const {
    EnergyBudget e;
    if (p_.energy.empty()) return e;
    for (const EnergyTally& t : p_.energy) {
        e.boundary += t.boundary, e.body += t.body, e.damping += t.damping;
        e.slip += t.slip, e.dashpot += t.dashpot, e.rolling_slip += t.rolling_slip;
        e.broken += t.broken, e.coupling += t.membrane;
    }
    // The membranes: their own works, and the contacts' work on them, which with the
    // particles' `membrane` share is the coupling's residue.
    for (const Wall& w : walls_)
        if (const MembraneWall* m = w.membrane()) {
            const MembraneWork& mw = m->membrane.work();
            e.pressure += mw.pressure, e.body += mw.gravity, e.boundary += mw.ties;
            e.coupling += mw.contacts, e.membrane_scaling += mw.rescaled;
            e.membrane_damping += mw.damping;
        }
    held_energy(e);
    e.initial = energy_initial_;
    return e;
}

void World::rebuild_contacts(bool reorder) {
    rebuild(reorder);
    compute_forces(0.0);
}

bool World::reorder_due() const {
    const int every = settings_.reorder_interval;
    return every > 0 && rebuilds_ % static_cast<std::uint64_t>(every) == 0;
}

void World::rebuild(bool reorder) {
    for (Wall& w : walls_)
        if (MembraneWall* m = w.membrane(); m && m->engaged) {
            m->surface.index_facets();
            m->membrane.mark_places();
        }
    contacts_.rebuild(scene(), bonds_, reorder, rolling_models_);
    p_.pos_at_build = p_.pos;
    for (Wall& w : walls_) w.travel_since_build_ = 0.0;
    growth_since_build_ = 0.0;
    ++rebuilds_;
}

void World::compute_forces(double dt) {
    const ContactNetwork::Overlaps bad =
        contacts_.compute_forces(scene(), bonds_,
                                 {dt, time_ + dt, step_ + (dt > 0.0 ? 1 : 0), single_material_,
                                  step_dashpots_, growth_since_build_});
    if (bad.pair != ContactNetwork::no_row) report_overlap(bad.pair, false);
    if (bad.wall != ContactNetwork::no_row) report_overlap(bad.wall, true);
    if (membranes_) load_membranes(step_ + (dt > 0.0 ? 1 : 0));
}

void World::load_membranes(std::uint64_t step) {
    for (Wall& w : walls_)
        if (MembraneWall* mw = w.membrane(); mw && mw->engaged) {
            Membrane& m = mw->membrane;
            m.clear_forces();
            m.add_elastic_forces(step);
            m.add_pressure(mw->pressure);
            m.add_gravity(settings_.gravity);
        }
    // Each contact's reaction and stiffness to its facet's nodes by the barycentric weights of
    // its point, in contact order (the same sums on any thread count).
    const WallContacts& wc = contacts_.wall_contacts();
    for (std::size_t k = 0; k < wc.size(); ++k) {
        if (wc.force_on_wall[k] == Vec3{} && wc.stiffness[k] == 0.0) continue;
        MembraneWall* mw = walls_[wc.wall[k]].membrane();
        if (!mw) continue;
        Membrane& m = mw->membrane;
        const auto& tri = m.triangles()[wc.facet[k]];
        const auto w = math::barycentric(wc.point[k], m.pos[tri[0]], m.pos[tri[1]], m.pos[tri[2]]);
        for (int i = 0; i < 3; ++i)
            m.add_contact(tri[i], w[i] * wc.force_on_wall[k], w[i] * wc.stiffness[k]);
    }
}

void World::hold_membrane_ties() {
    for (Wall& w : walls_)
        if (MembraneWall* m = w.membrane(); m && m->engaged)
            for (const MembraneTie& t : m->ties)
                m->membrane.give_velocity(t.node, walls_[t.wall.index].velocity());
}

void World::run(std::uint64_t steps) {
    for (std::uint64_t k = 0; k < steps; ++k) step();
}

void World::step() {
    if (!prepared_) prepare();
    const double dt = stepper_.step();
    estimate_step_velocities(true);
    integrate(dt);
    estimate_step_velocities(false);
    if (membranes_) hold_membrane_ties();
    for (Wall& w : walls_) w.advance(dt);
    if (needs_rebuild_) rebuild(reorder_due());
    compute_forces(dt);
    stepper_.took(dt);
    time_ += dt;
    ++step_;
    if (settings_.timestep.mode != TimestepMode::fixed &&
        (step_ % static_cast<std::uint64_t>(settings_.timestep.interval) == 0 || needs_rebuild_))
        update_timestep(false);
    needs_rebuild_ = false;
}

void World::estimate_step_velocities(bool before_kick) {
    if (!step_dashpots_) {
        p_.vel_step.clear(), p_.angvel_step.clear();
        return;
    }
    if (before_kick) {
        p_.vel_step = p_.vel, p_.angvel_step = p_.angvel;
        return;
    }
    // v(t + Δt) ≈ v(t + Δt/2) + ½Δt a(t), a(t) = (v(t + Δt/2) − v(t − Δt/2))/Δt: the kick just
    // made, whatever its forces (contacts, gravity, loads, local damping, fixations, clumps).
    const std::size_t n = p_.size();
    Vec3* __restrict vs = p_.vel_step.data();
    Vec3* __restrict ws = p_.angvel_step.data();
    const Vec3* __restrict v = p_.vel.data();
    const Vec3* __restrict w = p_.angvel.data();
#pragma omp parallel for schedule(static) if (n >= settings_.parallel_min_particles)
    for (std::size_t i = 0; i < n; ++i) {
        vs[i] = v[i] + 0.5 * (v[i] - vs[i]);
        ws[i] = w[i] + 0.5 * (w[i] - ws[i]);
    }
}

namespace {
/// The components of `v` that bits `first`, +1, +2 of `mask` mark; the others zero.
inline Vec3 held(std::uint8_t mask, int first, const Vec3& v) {
    return {(mask >> first & 1) ? v.x : 0.0, (mask >> (first + 1) & 1) ? v.y : 0.0,
            (mask >> (first + 2) & 1) ? v.z : 0.0};
}
} // namespace

void World::translate(const Vec3& d) {
    for (Wall& w : walls_) w.translate(d); // first: a membrane refuses before anything moved
    for (Vec3& x : p_.pos) x += d;
    for (Vec3& x : p_.pos_at_build) x += d;
    for (Vec3& x : c_.pos) x += d;
    domain_.lo += d, domain_.hi += d;
    if (settings_.domain) settings_.domain->lo += d, settings_.domain->hi += d;
    mean_motion_.origin += d;
    mean_motion_.split += d.z;
}

void World::fix_velocity(ParticleId id, const Vec3& v, Axes axes) {
    fix_motion(id, 0, v, axes);
}

void World::fix_spin(ParticleId id, const Vec3& w, Axes axes) {
    fix_motion(id, 3, w, axes);
}

void World::fix_motion(ParticleId id, int first_bit, const Vec3& value, Axes axes) {
    const std::size_t i = p_.index_of(id);
    if (p_.is_pebble(i))
        throw SetupError(fmt::format(
            "particle {} is a pebble: it moves with its clump and cannot be fixed alone", id));
    if (p_.fixed.empty()) p_.fixed.assign(p_.size(), 0);
    const auto bits = static_cast<std::uint8_t>(
        ((axes.x ? 1 : 0) | (axes.y ? 2 : 0) | (axes.z ? 4 : 0)) << first_bit);
    p_.fixed[i] |= bits;
    Vec3& v = (first_bit == 0 ? p_.vel : p_.angvel)[i];
    v = v - held(bits, first_bit, v) + held(bits, first_bit, value);
}

void World::free_motion(ParticleId id) {
    if (!p_.fixed.empty()) p_.fixed[p_.index_of(id)] = 0;
}

void World::set_velocity_on_step(ParticleId id, const Vec3& v, const Vec3& w) {
    if (!prepared_) prepare();
    const std::size_t i = p_.index_of(id);
    Vec3 f = p_.force[i] + p_.mass[i] * settings_.gravity, m = p_.torque[i];
    if (!p_.ext_force.empty()) f += p_.ext_force[i], m += p_.ext_torque[i];
    p_.vel[i] = v - (0.5 * stepper_.step() * p_.inv_mass[i]) * f;
    p_.angvel[i] = w - (0.5 * stepper_.step() * p_.inv_inertia[i]) * m;
}

void World::integrate(double dt) {
    const std::size_t n = p_.size();
    const Vec3 g = settings_.gravity;
    const double alpha_all = settings_.local_damping;
    const std::vector<double>& alpha_of = settings_.material_local_damping;
    const MaterialIndex* __restrict material = alpha_of.empty() ? nullptr : p_.material.data();
    const bool loads = !p_.ext_force.empty();
    EnergyTally* __restrict tally = p_.energy.empty() ? nullptr : p_.energy.data();
    Vec3* __restrict rotation = p_.rotation.empty() ? nullptr : p_.rotation.data();
    const Box dom = domain_;
    const MeanMotion mean = mean_motion_;
    double max_disp2 = 0.0, max_v2 = 0.0;
    std::uint32_t bad = none;
    Vec3* __restrict pos = p_.pos.data();
    Vec3* __restrict vel = p_.vel.data();
    Vec3* __restrict angvel = p_.angvel.data();
    const std::uint32_t* __restrict body = p_.body.empty() ? nullptr : p_.body.data();
    const std::uint8_t* __restrict fixed = p_.fixed.empty() ? nullptr : p_.fixed.data();

#pragma omp parallel for schedule(static) if (n >= settings_.parallel_min_particles)               \
    reduction(max                                                                                  \
              : max_disp2, max_v2) reduction(min                                                   \
                                             : bad)
    for (std::size_t i = 0; i < n; ++i) {
        if (body && body[i] != no_clump) continue; // moved with its clump
        Vec3 f = p_.force[i] + p_.mass[i] * g;
        Vec3 m = p_.torque[i];
        if (loads) f += p_.ext_force[i], m += p_.ext_torque[i];
        // A fixed component's force is taken by the fixation (it does the holding work).
        Vec3 f_hold{}, m_hold{};
        if (fixed) {
            f_hold = -held(fixed[i], 0, f), m_hold = -held(fixed[i], 3, m);
            f += f_hold, m += m_hold;
        }
        const Vec3 f_undamped = f, m_undamped = m, v_before = vel[i], w_before = angvel[i];
        double alpha = alpha_all;
        if (material && material[i] < alpha_of.size() && alpha_of[material[i]] >= 0.0)
            alpha = alpha_of[material[i]];
        if (alpha > 0.0) {
            f = local_damping(f, vel[i], mean.at(pos[i]), p_.inv_mass[i], dt, alpha);
            m = local_damping(m, angvel[i], Vec3{}, p_.inv_inertia[i], dt, alpha);
        }
        vel[i] += (dt * p_.inv_mass[i]) * f;
        angvel[i] += (dt * p_.inv_inertia[i]) * m;
        if (tally) { // docs/contact-models.md: works over the step, with the mean of v⁻ and v⁺
            const Vec3 dx = (0.5 * dt) * (v_before + vel[i]);
            const Vec3 dtheta = (0.5 * dt) * (w_before + angvel[i]);
            Vec3 body_force = p_.mass[i] * g;
            double body = 0.0;
            if (loads) body_force += p_.ext_force[i], body += math::dot(p_.ext_torque[i], dtheta);
            if (fixed) body_force += f_hold, body += math::dot(m_hold, dtheta);
            tally[i].body += body + math::dot(body_force, dx);
            tally[i].damping -= math::dot(f - f_undamped, dx) + math::dot(m - m_undamped, dtheta);
        }
        pos[i] += dt * vel[i];
        if (rotation) rotation[i] += dt * angvel[i];
        max_disp2 = std::max(max_disp2, math::norm2(pos[i] - p_.pos_at_build[i]));
        max_v2 = std::max(max_v2, math::norm2(vel[i]));
        const Vec3& x = pos[i];
        // Written so that NaN fails every comparison and is caught too.
        if (!(x.x >= dom.lo.x && x.y >= dom.lo.y && x.z >= dom.lo.z && x.x <= dom.hi.x &&
              x.y <= dom.hi.y && x.z <= dom.hi.z && math::is_finite(vel[i]) &&
              math::is_finite(angvel[i])))
            bad = std::min(bad, static_cast<std::uint32_t>(i));
    }
    if (c_.size() != 0) {
        const ClumpStep s = integrate_clumps(dt);
        max_disp2 = std::max(max_disp2, s.max_disp2);
        max_v2 = std::max(max_v2, s.max_v2);
        if (s.bad != none) bad = std::min(bad, c_.member[c_.member_start[s.bad]]);
    }
    if (bad != none) report_bad_particle(bad);
    stepper_.set_max_speed(std::sqrt(max_v2));

    double wall_travel = 0.0;
    for (const Wall& w : walls_) wall_travel = std::max(wall_travel, w.travel_since_build_);
    // Radius growth closes gaps like displacement does.
    const double disp = std::sqrt(max_disp2) + growth_since_build_;
    needs_rebuild_ = 2.0 * disp > settings_.skin || disp + wall_travel > settings_.skin;
}

void World::report_bad_particle(std::uint32_t i) const {
    const Vec3& x = p_.pos[i];
    const bool finite =
        math::is_finite(x) && math::is_finite(p_.vel[i]) && math::is_finite(p_.angvel[i]);
    const std::string what =
        finite ? fmt::format("left the domain {} – {}", fmt_vec(domain_.lo), fmt_vec(domain_.hi))
               : std::string("has a non-finite position or velocity");
    throw SimulationError(fmt::format(
        "step {}: particle ID {} {} at {} with velocity {} m/s. Likely cause: the time step "
        "({:.4g} s; critical estimate {:.4g} s) is too large for the contact stiffness, so "
        "overlaps grew and ejected it, or it escaped through a gap between walls.",
        step_, p_.id[i], what, fmt_vec(x), fmt_vec(p_.vel[i]), stepper_.step(),
        stepper_.critical()));
}

void World::report_overlap(std::uint32_t row, bool wall) const {
    // Find the offending contact again, serially, to name it.
    const Vec3& x = p_.pos[row];
    const double ri = p_.radius[row];
    if (wall) {
        for (std::uint32_t k = contacts_.wall_contacts().row_start[row];
             k < contacts_.wall_contacts().row_start[row + 1]; ++k) {
            const Wall& w = walls_[contacts_.wall_contacts().wall[k]];
            const double overlap = ri - w.hit(x, contacts_.wall_contacts().facet[k]).distance;
            if (overlap > 0.5 * ri)
                throw SimulationError(fmt::format(
                    "step {}: particle ID {} at {} overlaps wall '{}' by {:.4g} m ({:.0f} % of its "
                    "radius; the limit is 50 %). Likely cause: the wall moves too fast (|v| = "
                    "{:.4g} m/s, {:.3g} radii per step) or the time step ({:.4g} s; critical "
                    "estimate {:.4g} s) is too large for the contact stiffness.",
                    step_, p_.id[row], fmt_vec(x), w.name(), overlap, 100.0 * overlap / ri,
                    math::norm(w.velocity()) + std::fabs(w.radial_velocity()),
                    (math::norm(w.velocity()) + std::fabs(w.radial_velocity())) * stepper_.step() /
                        ri,
                    stepper_.step(), stepper_.critical()));
        }
    }
    for (std::uint32_t p = contacts_.pairs().row_start[row];
         p < contacts_.pairs().row_start[row + 1]; ++p) {
        const std::uint32_t j = contacts_.pairs().other[p];
        const double overlap = ri + p_.radius[j] - math::norm(p_.pos[j] - x);
        const double rmin = std::min(ri, p_.radius[j]);
        if (overlap <= 0.5 * rmin) continue;
        const LinearConstants c = resolve(table_.model(p_.material[row], p_.material[j]), ri,
                                          p_.radius[j], p_.inv_mass[row], p_.inv_mass[j], overlap);
        // A stable step and a wide gradation: the deformability method gives a small sphere
        // between large ones the stiffness π r_min² E*/(r1 + r2), which may be too soft for the
        // force the large ones pass through it.
        const bool soft =
            stepper_.step() <= stepper_.critical() && std::max(ri, p_.radius[j]) > 3.0 * rmin;
        throw SimulationError(fmt::format(
            "step {}: particles ID {} at {} and ID {} at {} (radii {:.4g} and {:.4g} m) overlap "
            "by {:.4g} m ({:.0f} % of the smaller radius; the limit is 50 %): a normal stiffness "
            "of {:.4g} N/m carrying {:.4g} N. Likely cause: {}",
            step_, p_.id[row], fmt_vec(x), p_.id[j], fmt_vec(p_.pos[j]), ri, p_.radius[j], overlap,
            100.0 * overlap / rmin, c.kn, c.kn * overlap,
            step_ == 0 ? std::string("the initial packing overlaps too much; generate it with "
                                     "smaller radii and let it expand.")
            : soft     ? fmt::format("the contact between a small and a large sphere is too soft "
                                         "for the load it carries (with the deformability method "
                                         "its stiffness is π r_min² E*/(r1 + r2)): raise the "
                                         "modulus, lower the stress, or narrow the gradation. "
                                         "(The time step, {:.4g} s, is within the critical {:.4g} s.)",
                                     stepper_.step(), stepper_.critical())
                       : fmt::format("the time step ({:.4g} s; critical estimate {:.4g} s) is too "
                                         "large for the contact stiffness, or a wall moving too fast is "
                                         "crushing them.",
                                     stepper_.step(), stepper_.critical())));
    }
    throw SimulationError(
        fmt::format("step {}: excessive overlap at particle ID {}", step_, p_.id[row]));
}

std::pair<Vec3, Vec3> World::on_step_velocity(std::size_t i) const {
    // Half-step velocities brought on step with the forces of the last evaluation.
    Vec3 f = p_.force[i] + p_.mass[i] * settings_.gravity, m = p_.torque[i];
    if (!p_.ext_force.empty()) f += p_.ext_force[i], m += p_.ext_torque[i];
    return {p_.vel[i] + (0.5 * stepper_.last_step() * p_.inv_mass[i]) * f,
            p_.angvel[i] + (0.5 * stepper_.last_step() * p_.inv_inertia[i]) * m};
}

KineticEnergy World::kinetic_energy_parts() const {
    KineticEnergy e;
    for (std::size_t i = 0; i < p_.size(); ++i) {
        if (p_.is_pebble(i)) continue;
        const auto [v, w] = on_step_velocity(i);
        e.translational += 0.5 * p_.mass[i] * math::norm2(v);
        e.rotational += 0.5 * p_.real_inertia(i) * math::norm2(w);
    }
    for (std::size_t c = 0; c < c_.size(); ++c) {
        const auto [v, w] = clump_on_step_velocity(c);
        e.translational += 0.5 * c_.mass[c] * math::norm2(v);
        e.rotational += rotational_energy(c_.orientation[c], w, c_.inertia[c]);
    }
    return e;
}

double World::gravitational_energy() const {
    double e = 0.0;
    for (std::size_t i = 0; i < p_.size(); ++i)
        if (!p_.is_pebble(i)) e -= p_.mass[i] * math::dot(settings_.gravity, p_.pos[i]);
    for (std::size_t c = 0; c < c_.size(); ++c)
        e -= c_.mass[c] * math::dot(settings_.gravity, c_.pos[c]);
    return e;
}

double World::strain_energy() const {
    EnergyBudget e;
    held_energy(e);
    return e.strain;
}

template <class F>
void World::for_each_spring(F&& f) {
    const_cast<const World&>(*this).for_each_spring(
        [&](const ContactWork& w, const Vec3& elastic, double energy) {
            f(const_cast<ContactWork&>(w), elastic, energy);
        });
}

template <class F>
void World::for_each_spring(F&& f) const {
    static const ContactWork none{};
    // Hertz: ∫ (4/3)E*√R* δ^{3/2} dδ = (2/5) k_n δ² with the secant k_n; linear ½ k_n δ².
    auto normal_factor = [](const ContactModel& m) {
        return m.kind == ModelKind::hertz_mindlin ? 0.4 : 0.5;
    };
    for (std::size_t i = 0; i < p_.size(); ++i) {
        for (std::uint32_t p = contacts_.pairs().row_start[i];
             p < contacts_.pairs().row_start[i + 1]; ++p) {
            const std::uint32_t j = contacts_.pairs().other[p];
            const Vec3 d = p_.pos[j] - p_.pos[i];
            const double overlap = p_.radius[i] + p_.radius[j] - math::norm(d);
            const std::uint32_t bi =
                contacts_.pairs().bond.empty() ? no_bond : contacts_.pairs().bond[p];
            if (overlap <= 0.0 && (bi == no_bond || bonds_[bi].parallel)) continue;
            const ContactModel& model = table_.model(p_.material[i], p_.material[j]);
            const LinearConstants c =
                resolve(model, p_.radius[i], p_.radius[j], p_.inv_mass[i], p_.inv_mass[j], overlap);
            const Vec3 n = d * (1.0 / math::norm(d));
            const Vec3& fs = contacts_.pairs().shear[p];
            f(contacts_.pairs().work.empty() ? none : contacts_.pairs().work[p],
              c.kn * overlap * n + fs,
              normal_factor(model) * c.kn * overlap * overlap +
                  (c.ks > 0.0 ? 0.5 * math::norm2(fs) / c.ks : 0.0));
        }
        for (std::uint32_t k = contacts_.wall_contacts().row_start[i];
             k < contacts_.wall_contacts().row_start[i + 1]; ++k) {
            const Wall& w = walls_[contacts_.wall_contacts().wall[k]];
            const WallHit hit = w.hit(p_.pos[i], contacts_.wall_contacts().facet[k]);
            const double overlap = p_.radius[i] - hit.distance;
            const std::uint32_t bi = contacts_.wall_contacts().bond.empty()
                                         ? no_bond
                                         : contacts_.wall_contacts().bond[k];
            if (overlap <= 0.0 && (bi == no_bond || bonds_[bi].parallel)) continue;
            const ContactModel& model = table_.model(p_.material[i], w.material());
            const LinearConstants c =
                resolve(model, p_.radius[i], 0.0, p_.inv_mass[i], 0.0, overlap);
            const Vec3& fs = contacts_.wall_contacts().shear[k];
            f(contacts_.wall_contacts().work.empty() ? none : contacts_.wall_contacts().work[k],
              c.kn * overlap * hit.normal + fs,
              normal_factor(model) * c.kn * overlap * overlap +
                  (c.ks > 0.0 ? 0.5 * math::norm2(fs) / c.ks : 0.0));
        }
    }
}

void World::held_energy(EnergyBudget& e) const {
    e.kinetic = e.strain = e.bond_strain = e.rolling_strain = 0.0;
    for (std::size_t i = 0; i < p_.size(); ++i) {
        // With the inertial masses, which are the ones the motion obeys.
        if (!p_.is_pebble(i)) {
            const auto [v, w] = on_step_velocity(i);
            e.kinetic +=
                0.5 * math::norm2(v) / p_.inv_mass[i] + 0.5 * math::norm2(w) / p_.inv_inertia[i];
        }
        for (std::uint32_t p = contacts_.pairs().row_start[i];
             p < contacts_.pairs().row_start[i + 1]; ++p) {
            const std::uint32_t j = contacts_.pairs().other[p];
            const std::uint32_t bi =
                contacts_.pairs().bond.empty() ? no_bond : contacts_.pairs().bond[p];
            if (bi != no_bond) {
                const Vec3 d = p_.pos[j] - p_.pos[i];
                e.bond_strain += bonds_[bi].strain_energy(d * (1.0 / math::norm(d)));
            }
            const ContactModel& model = table_.model(p_.material[i], p_.material[j]);
            if (contacts_.pairs().roll.empty() || model.kind != ModelKind::rolling_linear) continue;
            const double rbar = p_.radius[i] * p_.radius[j] / (p_.radius[i] + p_.radius[j]);
            const LinearConstants c =
                resolve(model, p_.radius[i], p_.radius[j], p_.inv_mass[i], p_.inv_mass[j], 0.0);
            e.rolling_strain += 0.5 * math::norm2(contacts_.pairs().roll[p]) / (c.ks * rbar * rbar);
        }
        for (std::uint32_t k = contacts_.wall_contacts().row_start[i];
             k < contacts_.wall_contacts().row_start[i + 1]; ++k) {
            const Wall& w = walls_[contacts_.wall_contacts().wall[k]];
            const WallHit hit = w.hit(p_.pos[i], contacts_.wall_contacts().facet[k]);
            const std::uint32_t bi = contacts_.wall_contacts().bond.empty()
                                         ? no_bond
                                         : contacts_.wall_contacts().bond[k];
            if (bi != no_bond) e.bond_strain += bonds_[bi].strain_energy(hit.normal);
            const ContactModel& model = table_.model(p_.material[i], w.material());
            if (model.kind != ModelKind::rolling_linear || hit.distance >= p_.radius[i]) continue;
            const LinearConstants c =
                resolve(model, p_.radius[i], 0.0, p_.inv_mass[i], 0.0, p_.radius[i] - hit.distance);
            e.rolling_strain += 0.5 * math::norm2(contacts_.wall_contacts().roll[k]) /
                                (c.ks * p_.radius[i] * p_.radius[i]);
        }
    }
    for (std::size_t c = 0; c < c_.size(); ++c) {
        const auto [v, w] = clump_on_step_velocity(c);
        e.kinetic += 0.5 * math::norm2(v) / c_.inv_mass[c] +
                     rotational_energy(c_.orientation[c], w, c_.inertial_moments(c));
    }
    // Tracked, the springs hold the work done on them (less slip); otherwise ½F²/k.
    const bool tracked = !p_.energy.empty();
    for_each_spring([&](const ContactWork& w, const Vec3&, double energy) {
        e.strain += tracked ? w.stored : energy;
    });
    e.membrane_strain = e.membrane_kinetic = 0.0;
    for (const Wall& w : walls_)
        if (const MembraneWall* m = w.membrane(); m && m->engaged) {
            e.membrane_strain += m->membrane.strain_energy();
            e.membrane_kinetic += m->membrane.kinetic_energy();
        }
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> World::touching_pairs() const {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
    for (std::uint32_t i = 0; i < p_.size(); ++i)
        for (std::uint32_t p = contacts_.pairs().row_start[i];
             p < contacts_.pairs().row_start[i + 1]; ++p)
            if (contacts_.pairs().touching[p] == 1) out.emplace_back(i, contacts_.pairs().other[p]);
    return out;
}

World::ContactSum World::contacts_from(std::size_t i, MaterialIndex from) const {
    const PairContacts& pc = contacts_.pairs();
    ContactSum sum;
    // Pairs i owns carry their load on the other piece; the transposed row, the loads on i.
    for (std::uint32_t p = pc.row_start[i]; p < pc.row_start[i + 1]; ++p) {
        if (pc.touching[p] != 1 || p_.material[pc.other[p]] != from) continue;
        sum.force -= pc.on_other[pc.in_slot[p]].force;
        ++sum.contacts;
    }
    for (std::uint32_t q = pc.in_start[i]; q < pc.in_start[i + 1]; ++q) {
        const Vec3& f = pc.on_other[q].force;
        if (p_.material[pc.in_owner[q]] != from || f == Vec3{}) continue;
        sum.force += f;
        ++sum.contacts;
    }
    return sum;
}

std::vector<ContactReport> World::contact_reports() const {
    std::vector<ContactReport> out;
    out.reserve(contacts_.active_pairs());
    for (std::uint32_t i = 0; i < p_.size(); ++i)
        for (std::uint32_t p = contacts_.pairs().row_start[i];
             p < contacts_.pairs().row_start[i + 1]; ++p) {
            const std::uint32_t b =
                contacts_.pairs().bond.empty() ? no_bond : contacts_.pairs().bond[p];
            const BondState bond = b == no_bond ? BondState::never : bonds_[b].state;
            if (contacts_.pairs().touching[p] != 1 && bond != BondState::intact) continue;
            const std::uint32_t j = contacts_.pairs().other[p];
            const Vec3 d = p_.pos[j] - p_.pos[i];
            const double dist = math::norm(d);
            const Vec3 n = (1.0 / dist) * d;
            const double overlap = p_.radius[i] + p_.radius[j] - dist;
            out.push_back({i, j, contacts_.pairs().on_other[contacts_.pairs().in_slot[p]].force,
                           bond, n, overlap, p_.pos[i] + (p_.radius[i] - 0.5 * overlap) * n});
        }
    return out;
}

std::vector<WallContactReport> World::wall_contact_reports() const {
    std::vector<WallContactReport> out;
    out.reserve(contacts_.active_walls());
    const WallContacts& wc = contacts_.wall_contacts();
    for (std::uint32_t i = 0; i < p_.size(); ++i)
        for (std::uint32_t k = wc.row_start[i]; k < wc.row_start[i + 1]; ++k) {
            const std::uint32_t b = wc.bond.empty() ? no_bond : wc.bond[k];
            const BondState bond = b == no_bond ? BondState::never : bonds_[b].state;
            if (wc.normal[k] == Vec3{} && bond != BondState::intact) continue; // not touching
            const WallHit hit = walls_[wc.wall[k]].hit(p_.pos[i], wc.facet[k]);
            out.push_back({i, wc.wall[k], -wc.force_on_wall[k], bond, hit.normal,
                           p_.radius[i] - hit.distance, hit.point});
        }
    return out;
}

double World::unbalanced_force_ratio() const {
    double unbalanced = 0.0, contact = 0.0;
    std::size_t n_contacts = 0;
    for (std::size_t c = 0; c < c_.size(); ++c) unbalanced += math::norm(clump_load(c).first);
    for (std::size_t i = 0; i < p_.size(); ++i) {
        Vec3 f = p_.force[i] + p_.mass[i] * settings_.gravity;
        if (!p_.ext_force.empty()) f += p_.ext_force[i];
        if (!p_.fixed.empty()) f -= held(p_.fixed[i], 0, f); // the fixation takes it
        if (!p_.is_pebble(i)) unbalanced += math::norm(f);
        for (std::uint32_t p = contacts_.pairs().row_start[i];
             p < contacts_.pairs().row_start[i + 1]; ++p) {
            if (contacts_.pairs().touching[p] != 1) continue;
            contact += math::norm(contacts_.pairs().on_other[contacts_.pairs().in_slot[p]].force);
            ++n_contacts;
        }
    }
    for (std::size_t k = 0; k < contacts_.wall_contacts().size(); ++k) {
        const double fc = math::norm(contacts_.wall_contacts().force_on_wall[k]);
        if (fc > 0.0) contact += fc, ++n_contacts;
    }
    if (n_contacts == 0 || p_.size() == 0) return std::numeric_limits<double>::infinity();
    return (unbalanced / static_cast<double>(body_count())) /
           (contact / static_cast<double>(n_contacts));
}

Vec3 World::shear_force(ParticleId a, ParticleId b) const {
    const auto ia = static_cast<std::uint32_t>(p_.index_of(a));
    const auto ib = static_cast<std::uint32_t>(p_.index_of(b));
    const auto& rs = contacts_.pairs().row_start;
    std::uint32_t q = find_sorted(contacts_.pairs().other, rs[ia], rs[ia + 1], ib);
    if (q != rs[ia + 1]) return contacts_.pairs().shear[q];
    q = find_sorted(contacts_.pairs().other, rs[ib], rs[ib + 1], ia);
    if (q != rs[ib + 1]) return -contacts_.pairs().shear[q];
    return {};
}

std::uint64_t World::state_hash() const {
    std::vector<std::uint32_t> order(p_.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return p_.id[a] < p_.id[b]; });
    math::Fnv1a h;
    for (auto i : order) {
        h.add(p_.id[i]);
        for (const Vec3* v : {&p_.pos[i], &p_.vel[i], &p_.angvel[i]})
            h.add(v->x), h.add(v->y), h.add(v->z);
    }
    return h.value();
}

} // namespace grainlab::engine
