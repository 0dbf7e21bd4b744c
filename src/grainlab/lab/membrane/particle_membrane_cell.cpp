// The triaxial boundary with a membrane of bonded spheres (particle_membrane_cell.hpp).

#include "grainlab/lab/membrane/particle_membrane_cell.hpp"

#include "grainlab/base/binary_io.hpp"
#include "grainlab/base/errors.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace grainlab::lab {

using namespace engine;

std::pair<double, double> ParticleMembraneSpec::bond_stiffness() const {
    if (kn > 0.0) return {kn, ks};
    const double k = bond_normal_stiffness(young * thickness, shear_ratio);
    return {k, shear_ratio * k};
}

double ParticleMembraneSpec::holding_radius(double p) const {
    return std::sqrt(3.0) * bond_stiffness().second / (10.0 * p);
}

namespace {
/// Strong enough never to break: the membrane is a boundary, not a material under test.
constexpr double unbreakable = 1e15; // [N]

/// The soil's material: every particle's before the membrane is added.
MaterialIndex soil_material(const World& w) {
    if (w.particles().size() == 0) throw SetupError("the specimen holds no particles");
    return w.particles().material.front();
}

double smallest_radius(const World& w) {
    const auto& r = w.particles().radius;
    return *std::min_element(r.begin(), r.end());
}
} // namespace

void add_membrane_material(World& world, const prep::Container& c,
                           const ParticleMembraneSpec& spec) {
    if (c.shape != prep::ContainerShape::cylinder)
        throw SetupError("test.boundary = \"particle_membrane\" needs a cylindrical specimen (the "
                         "membrane is a cylinder); this specimen was made in a box");
    ContactModelTable& t = world.contact_models();
    const MaterialIndex soil = soil_material(world);
    const MaterialIndex wall = world.wall("lateral").material();
    const std::string soil_name = t.material(soil).name; // copies: the table grows below
    const std::string wall_name = t.material(wall).name;
    // The density is set per sphere when the membrane is placed.
    t.add_material(membrane_material, t.material(soil).density);
    if (spec.local_damping) {
        std::vector<double>& damping = world.settings().material_local_damping;
        damping.assign(t.material_count(), -1.0); // the others: the test's
        damping[t.material_index(membrane_material)] = *spec.local_damping;
    }
    const auto [kn, ks] = spec.bond_stiffness();
    if (!(kn > 0.0))
        throw SetupError("test.particle_membrane.kn must be positive (or 0 with young and "
                         "thickness giving it)");
    t.assign(membrane_material, membrane_material,
             ContactModel::linear_contact_bond(
                 LinearParams::from_stiffness(kn, ks, 0.0),
                 {unbreakable, unbreakable, ContactBondParams::Unit::force}));
    // Against the soil and the platens: the soil–wall model (the surface the soil had), its
    // friction the membrane's; unbonded.
    ContactModel against = t.model(soil, wall);
    if (against.is_bond()) against.kind = ModelKind::linear;
    against.set_friction(spec.friction);
    t.assign(membrane_material, soil_name, against);
    t.assign(membrane_material, wall_name, against);
}

ParticleMembraneCell::ParticleMembraneCell(prep::Container& container, const World& world,
                                           control::ServoSettings servo, double max_step,
                                           const ParticleMembraneSpec& spec, double confining)
    : cell_(container, world, servo, max_step), spec_(spec),
      material_(world.contact_models().material_index(membrane_material)),
      soil_(soil_material(world)) {
    const char* key = "test.particle_membrane.radius";
    const double holding = spec_.holding_radius(confining), smallest = smallest_radius(world);
    if (spec_.radius == 0.0) spec_.radius = std::min(smallest, holding);
    if (spec_.radius > holding)
        throw SetupError(fmt::format(
            "{} = {:.4g} mm: at σ3 = {:.4g} kPa a membrane sphere over a void between the soil's "
            "grains would sink {:.2g} of its radius between its bonds (k_s = {:.4g} N/m); "
            "accepted: at most {:.4g} mm (a tenth), or stiffer bonds (test.particle_membrane.ks, "
            "or young and thickness)",
            key, 1e3 * spec_.radius, confining / 1e3, 0.1 * spec_.radius / holding,
            spec_.bond_stiffness().second, 1e3 * holding));
    // The lattice round the specimen as it stands: it is refused now rather than after the
    // consolidation (placement builds it again round the consolidated specimen).
    const prep::Container& c = cell_.container();
    check_membrane_holds(
        fitted_lattice(0.5 * c.diameter, c.bottom, c.bottom + c.height, spec_.radius, key),
        smallest, key);
}

void ParticleMembraneCell::set_masses(World& w, double dt) {
    const double r = membrane_->lattice().sphere_radius;
    double m = spec_.density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    if (spec_.density == 0.0) {
        // A sphere's stiffest degree of freedom with its six bonds and a few soil contacts
        // (time_stepper.cpp's diagonal sums, bounded): in the plane 3 (kn + ks) + 6 ks, turning
        // 6 ks r² + 4 k r² over I = 0.4 m r²; Δt_cr = √(2 m / K) at least the soil's.
        const auto [kn, ks] = spec_.bond_stiffness();
        const double k = contact_stiffness_;
        const double stiffest =
            std::max(3.0 * (kn + ks) + 6.0 * ks + 4.0 * k, (6.0 * ks + 4.0 * k) / 0.4);
        m = 1.1 * 0.5 * dt * dt * stiffest;
    }
    ParticleStore& p = w.particles();
    for (std::size_t k = 0; k < membrane_->ids().size(); ++k) {
        const std::size_t i = membrane_->index(w, k);
        p.mass[i] = m, p.inv_mass[i] = 1.0 / m, p.inv_inertia[i] = 1.0 / (0.4 * m * r * r);
    }
}

void ParticleMembraneCell::bond(World& w) {
    const std::string& name = w.contact_models().material(material_).name;
    const MembraneLattice& l = membrane_->lattice();
    const std::size_t made = w.install_bonds(name, name, 1e-6 * l.sphere_radius);
    const std::size_t want = l.per_ring * (3 * l.rings - 2);
    if (made != want)
        throw SetupError(fmt::format("the particle membrane's lattice has {} neighbour pairs, and "
                                     "{} were bonded",
                                     want, made));
}

void ParticleMembraneCell::tie_ends(World& w) {
    // Each end ring keeps its place on its platen: its spheres get the velocity that brings
    // them, in the next step, to their lattice site as far off the platen as they were placed,
    // where that platen will be. (Matching the platens' velocities alone would let round-off and
    // the order of the updates drift them into the platen, whose servo would then chase them.)
    const MembraneLattice& l = membrane_->lattice();
    const double dt = w.timestep();
    cell_.height(w); // the container follows the platens
    const prep::Container& c = cell_.container();
    const double bottom = c.bottom + w.wall(cell_.walls().bottom).velocity().z * dt + end_offset_;
    const double top =
        c.bottom + c.height + w.wall(cell_.walls().top).velocity().z * dt - end_offset_;
    const ParticleStore& p = w.particles();
    for (std::size_t ring : {std::size_t{0}, l.rings - 1})
        for (std::size_t i = 0; i < l.per_ring; ++i) {
            const std::size_t k = ring * l.per_ring + i;
            const Vec3 site{l.centre[k].x, l.centre[k].y, ring == 0 ? bottom : top};
            w.fix_velocity(membrane_->ids()[k],
                           (1.0 / dt) * (site - p.pos[membrane_->index(w, k)]));
        }
}

void ParticleMembraneCell::place(World& w) {
    const double lateral = cell_.wall_stresses(w).radial();
    const double dt = w.critical_timestep();
    const prep::Container& c = cell_.container();
    const MembraneLattice lattice = fitted_lattice(0.5 * c.diameter, c.bottom, c.bottom + c.height,
                                                   spec_.radius, "test.particle_membrane.radius");
    check_membrane_holds(lattice, smallest_radius(w), "test.particle_membrane.radius");
    const ContactModel& against = w.contact_models().model(material_, soil_);
    contact_stiffness_ = resolve(against, lattice.sphere_radius, smallest_radius(w), 1.0, 1.0,
                                 hertz_reference_overlap * lattice.sphere_radius)
                             .kn;
    membrane_.emplace(w, lattice, material_);
    end_offset_ = lattice.centre.front().z - c.bottom;
    set_masses(w, dt);
    cell_.move_lateral_out(w, 0.5 * c.diameter); // out of reach
    bond(w);                                     // prepares the world
    pressure_ = lateral;                         // what the cylinder carried, now on the membrane
    sync(w);
    load(w);
}

void ParticleMembraneCell::load(World& w) {
    membrane_->apply_pressure(w, pressure_);
    tie_ends(w);
}

double ParticleMembraneCell::end_area(const World& w) {
    return membrane_->ring_area(w, membrane_->lattice().rings - 1);
}

void ParticleMembraneCell::sync(const World& w) {
    if (placed()) cell_.set_end_area(end_area(w));
}

std::pair<double, double> ParticleMembraneCell::lateral(const World& w, std::size_t* contacts) {
    const ParticleStore& p = w.particles();
    double force = 0.0;
    std::size_t count = 0;
    for (std::size_t k = 0; k < membrane_->ids().size(); ++k) {
        const std::size_t i = membrane_->index(w, k);
        const World::ContactSum s = w.contacts_from(i, soil_);
        const Vec3& x = p.pos[i];
        force += (s.force.x * x.x + s.force.y * x.y) / std::hypot(x.x, x.y); // outward
        count += s.contacts;
    }
    if (contacts) *contacts = count;
    const double h = cell_.height(w), v = volume(w);
    return {force / (2.0 * std::sqrt(std::numbers::pi * v * h)), force}; // over 2π R h
}

void ParticleMembraneCell::control_pressure(double target, double lateral) {
    if (spec_.pressure.control == MembraneControl::pressure) {
        pressure_ = target;
        return;
    }
    // Within [0, 3 σ3], as the sleeve's: a stiff membrane placed a little off the soil would
    // otherwise be driven in by a pressure of its whole hoop stiffness, and crush what it meets.
    pressure_ =
        std::clamp(pressure_ + spec_.pressure.servo_gain * (target - lateral), 0.0, 3.0 * target);
}

control::HeldStresses ParticleMembraneCell::hold(World& w, double target) {
    if (!placed()) return cell_.hold(w, target);
    sync(w);
    // The platens together: the membrane's contacts carry a little of the soil's axial load
    // to the ties, and two servos would then drive the whole column along the axis.
    const prep::CellStresses s = cell_.hold_platens_together(w, target);
    const double sigma = lateral(w).first;
    control_pressure(target, sigma);
    load(w);
    control::HeldStresses h;
    h[0] = s.axial(), h[1] = sigma;
    h.n = 2;
    return h;
}

void ParticleMembraneCell::stop(World& w) {
    const bool was_placed = placed();
    cell_.stop(w);
    if (was_placed) {
        tie_ends(w);
        return;
    }
    place(w);
    placed_now_ = true;
}

double ParticleMembraneCell::volume(const World& w) {
    if (!placed()) return cell_.volume(w);
    const prep::Container& c = cell_.container();
    cell_.height(w); // the container follows the platens
    return membrane_->enclosed_volume(w, c.bottom, c.bottom + c.height);
}

double ParticleMembraneCell::height(const World& w) {
    return cell_.height(w);
}

std::vector<double> ParticleMembraneCell::servo_state() const {
    std::vector<double> s = cell_.servo_state();
    s.push_back(pressure_);
    return s;
}

void ParticleMembraneCell::set_servo_state(const std::vector<double>& s) {
    if (s.empty()) throw SetupError("a particle membrane's checkpoint has no pressure");
    pressure_ = s.back();
    cell_.set_servo_state({s.begin(), s.end() - 1});
}

namespace {
constexpr std::uint64_t layout_magic = 0x324d5052544c47ull; // "GLTRPM2"
} // namespace

void ParticleMembraneCell::save_layout(const World& w, std::ostream& os) const {
    BinaryWriter out(os);
    out.pod(layout_magic);
    out.pod(static_cast<std::uint8_t>(placed()));
    if (!placed()) return;
    const MembraneLattice& l = membrane_->lattice();
    out.pod(static_cast<std::uint64_t>(l.per_ring)), out.pod(static_cast<std::uint64_t>(l.rings));
    out.pod(l.axis_radius), out.pod(l.centre.front().z), out.pod(contact_stiffness_);
    out.pod(end_offset_);
    out.vec(membrane_->ids());
    // Where the spheres are: rebuilt there, they touch the fresh world's particles and walls
    // no more than the saved state does (the world's state then overwrites them).
    std::vector<Vec3> at;
    for (const ParticleId id : membrane_->ids())
        at.push_back(w.particles().pos[w.particles().index_of(id)]);
    out.vec(at);
}

void ParticleMembraneCell::restore_layout(World& w, std::istream& is, const std::string& what) {
    BinaryReader r(is, what);
    if (r.pod<std::uint64_t>() != layout_magic)
        r.fail("no particle membrane where one is expected");
    if (r.pod<std::uint8_t>() == 0) return;
    const auto n = r.pod<std::uint64_t>(), rings = r.pod<std::uint64_t>();
    double axis = 0.0, bottom = 0.0;
    r.pod(axis), r.pod(bottom), r.pod(contact_stiffness_), r.pod(end_offset_);
    std::vector<ParticleId> ids;
    std::vector<Vec3> at;
    r.vec(ids), r.vec(at);
    if (n < 12 || rings < 2 || n * rings != ids.size() || at.size() != ids.size() ||
        !(axis > 0.0) || !std::isfinite(bottom))
        r.fail("the particle membrane's lattice is implausible");
    membrane_.emplace(w, ring_lattice(n, axis, bottom, rings), material_, ids);
    for (std::size_t k = 0; k < at.size(); ++k) w.particles().pos[membrane_->index(w, k)] = at[k];
    cell_.move_lateral_out(w, 0.5 * cell_.container().diameter); // as it was placed
}

control::TriaxialStresses ParticleMembraneCell::stresses(const World& w) {
    sync(w);
    control::TriaxialStresses t = cell_.stresses(w);
    if (!placed()) return t;
    std::tie(t.lateral, t.lateral_force) = lateral(w);
    return t;
}

control::TriaxialStresses ParticleMembraneCell::shear_drained(World& w, double strain_rate,
                                                              double h0, double confining) {
    if (!placed()) return cell_.shear_drained(w, strain_rate, h0, confining);
    const control::TriaxialStresses t = stresses(w);
    cell_.close_platens(w, strain_rate, h0);
    control_pressure(confining, t.lateral);
    load(w);
    return t;
}

control::TriaxialStresses ParticleMembraneCell::shear_undrained(World& w, double strain_rate,
                                                                double h0, double volume) {
    if (!placed()) return cell_.shear_undrained(w, strain_rate, h0, volume);
    const control::TriaxialStresses t = stresses(w);
    cell_.close_platens(w, strain_rate, h0);
    // As the sleeve's: the volume the platens leave at the end of this step, less the one to
    // hold, is made up by the membrane moving out by ΔV/A against its soil contacts (Σk on the
    // lateral area A): Δp = Σk ΔV / A², of which volume_gain is corrected per step.
    std::size_t contacts = 0;
    lateral(w, &contacts);
    const double h = cell_.height(w), v = this->volume(w);
    const double area = 2.0 * std::sqrt(std::numbers::pi * v * h);
    const double closing = strain_rate * h0 * end_area(w) * w.timestep();
    const double excess = volume - (v - closing);
    const double k = contact_stiffness_ * static_cast<double>(contacts);
    pressure_ = std::max(0.0, pressure_ - spec_.pressure.volume_gain * k * excess / (area * area));
    load(w);
    return t;
}

measure::Region ParticleMembraneCell::region(const World& w) {
    if (!placed()) return cell_.region(w);
    const double h = height(w), v = volume(w);
    const prep::Container& c = cell_.container();
    return measure::CylinderRegion{
        {0, 0, c.bottom}, {0, 0, 1}, std::sqrt(v / (std::numbers::pi * h)), h};
}

ParticleMembraneMeasures ParticleMembraneCell::measures(const World& w) {
    ParticleMembraneMeasures m;
    m.radial_displacement.assign(profile_bands, 0.0);
    m.band_height.assign(profile_bands, 0.0);
    if (!placed()) return m;
    m.pressure = pressure_;
    m.end_area = end_area(w);
    const MembraneLattice& l = membrane_->lattice();
    const ParticleStore& p = w.particles();
    for (std::size_t i = 0; i < l.per_ring; ++i) {
        const std::size_t k = membrane_->index(w, (l.rings - 1) * l.per_ring + i);
        Vec3 f = p.force[k];
        if (!p.ext_force.empty()) f += p.ext_force[k];
        m.axial_force += f.z; // what the tie holds it against: its push on the platen
    }
    // Each ring's mean radial displacement since placement (from the lattice's axis radius)
    // and mean height, interpolated at the middles of bands of equal height between the
    // platens: the same columns whatever the lattice (it is built only at placement).
    const prep::Container& c = cell_.container();
    cell_.height(w);
    std::vector<double> u(l.rings, 0.0), z(l.rings, 0.0);
    const double n = static_cast<double>(l.per_ring);
    for (std::size_t k = 0; k < membrane_->ids().size(); ++k) {
        const Vec3& x = p.pos[membrane_->index(w, k)];
        u[k / l.per_ring] += (std::hypot(x.x, x.y) - l.axis_radius) / n;
        z[k / l.per_ring] += (x.z - c.bottom) / n;
    }
    std::size_t j = 0;
    for (std::size_t b = 0; b < profile_bands; ++b) {
        const double at = (static_cast<double>(b) + 0.5) * c.height / profile_bands;
        while (j + 2 < l.rings && z[j + 1] < at) ++j;
        const double f = std::clamp((at - z[j]) / (z[j + 1] - z[j]), 0.0, 1.0);
        m.band_height[b] = at;
        m.radial_displacement[b] = u[j] + f * (u[j + 1] - u[j]);
    }
    return m;
}

} // namespace grainlab::lab
