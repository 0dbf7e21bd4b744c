// The triaxial boundary with a flexible sleeve (membrane_cell.hpp).

#include "grainlab/lab/membrane/membrane_cell.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/engine/membrane/sleeve_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace grainlab::lab {

using namespace engine;

MembraneCell::MembraneCell(prep::Container& container, const World& world,
                           control::ServoSettings servo, double max_step, const SleeveSpec& spec)
    : cell_(container, world, servo, max_step), spec_(spec),
      sleeve_(world.wall_handle(sleeve_wall)) {
    const MembraneWall& m = *world.wall(sleeve_).membrane();
    const WallHandle bottom = world.wall_handle("bottom");
    for (const MembraneTie& t : m.ties)
        (t.wall.index == bottom.index ? bottom_ : top_).push_back(t.node);
}

const Membrane& MembraneCell::membrane(const World& w) const {
    return w.wall(sleeve_).membrane()->membrane;
}

double MembraneCell::end_area(const World& w) const {
    const Membrane& m = membrane(w);
    Vec3 twice{};
    for (std::size_t k = 0; k < top_.size(); ++k)
        twice += math::cross(m.pos[top_[k]], m.pos[top_[(k + 1) % top_.size()]]);
    return 0.5 * std::fabs(twice.z);
}

void MembraneCell::sync(const World& w) {
    if (placed(w)) cell_.set_end_area(end_area(w));
}

bool MembraneCell::placed(const World& w) const {
    return w.wall(sleeve_).membrane()->engaged;
}

std::size_t MembraneCell::node_count(const World& w) const {
    return membrane(w).node_count();
}

void MembraneCell::place(World& w) {
    const double lateral = cell_.wall_stresses(w).radial();
    const prep::Container& c = cell_.container();
    MembraneWall& mw = *w.wall(sleeve_).membrane();
    Membrane& m = mw.membrane;
    // The parked sleeve is the container's as the specimen was made: stretch it onto the
    // cylinder now, its facets tangent to it (nodes at R / cos(π/N)).
    const std::vector<Vec3> parked = m.reference();
    const double r0 = std::hypot(parked[bottom_[0]].x, parked[bottom_[0]].y);
    const double z0 = parked[bottom_[0]].z, h0 = parked[top_[0]].z - z0;
    const double r = 0.5 * c.diameter / std::cos(std::numbers::pi / bottom_.size());
    std::vector<Vec3> x(parked.size());
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = {parked[i].x * (r / r0), parked[i].y * (r / r0),
                c.bottom + (parked[i].z - z0) * (c.height / h0)};
    m.set_reference(x);
    mw.surface.move_to(m.pos);
    mw.engaged = true;
    mw.pressure = lateral;                       // what the cylinder carried, now on the sleeve
    cell_.move_lateral_out(w, 0.5 * c.diameter); // out of reach
    sync(w);
    w.prepare(); // the sleeve's facets in the contact list, its nodes in the time step
}

void MembraneCell::control_pressure(World& w, double target, double lateral) {
    MembraneWall& m = *w.wall(sleeve_).membrane();
    if (spec_.pressure.control == MembraneControl::pressure) {
        m.pressure = target;
        return;
    }
    m.pressure =
        std::clamp(m.pressure + spec_.pressure.servo_gain * (target - lateral), 0.0, 3.0 * target);
}

control::HeldStresses MembraneCell::hold(World& w, double target) {
    if (!placed(w)) return cell_.hold(w, target);
    sync(w);
    const prep::CellStresses s = cell_.hold_platens(w, target);
    const double lateral = w.wall(sleeve_).normal_stress();
    control_pressure(w, target, lateral);
    control::HeldStresses h;
    h[0] = s.top, h[1] = s.bottom, h[2] = lateral;
    h.n = 3;
    return h;
}

void MembraneCell::stop(World& w) {
    const bool was_placed = placed(w);
    cell_.stop(w);
    if (was_placed) return;
    place(w);
    placed_now_ = true;
}

double MembraneCell::volume(const World& w) {
    if (!placed(w)) return cell_.volume(w);
    return closed_volume(membrane(w), bottom_, top_);
}

double MembraneCell::height(const World& w) {
    return cell_.height(w);
}

control::TriaxialStresses MembraneCell::stresses(const World& w) {
    sync(w);
    control::TriaxialStresses t = cell_.stresses(w);
    if (!placed(w)) return t;
    const Wall& sleeve = w.wall(sleeve_);
    t.lateral = sleeve.normal_stress();
    t.lateral_force = sleeve.normal_force();
    return t;
}

control::TriaxialStresses MembraneCell::close_platens(World& w, double strain_rate, double h0) {
    const control::TriaxialStresses t = stresses(w);
    cell_.close_platens(w, strain_rate, h0);
    return t;
}

control::TriaxialStresses MembraneCell::shear_drained(World& w, double strain_rate, double h0,
                                                      double confining) {
    if (!placed(w)) return cell_.shear_drained(w, strain_rate, h0, confining);
    const control::TriaxialStresses t = close_platens(w, strain_rate, h0);
    control_pressure(w, confining, t.lateral);
    return t;
}

control::TriaxialStresses MembraneCell::shear_undrained(World& w, double strain_rate, double h0,
                                                        double volume) {
    if (!placed(w)) return cell_.shear_undrained(w, strain_rate, h0, volume);
    const control::TriaxialStresses t = close_platens(w, strain_rate, h0);
    // Constant volume through the pressure: the volume the platens leave at the end of this
    // step, less the one to hold, is made up by the sleeve moving out by ΔV/A; against its
    // contacts (stiffness Σk on area A) that takes Δp = Σk ΔV / A², of which the servo
    // corrects the fraction volume_gain per step.
    MembraneWall& mw = *w.wall(sleeve_).membrane();
    const Membrane& m = mw.membrane;
    double k = 0.0;
    for (double ki : m.contact_k) k += ki;
    const double area = w.wall(sleeve_).area();
    const double closing = strain_rate * h0 * end_area(w) * w.timestep();
    const double excess = volume - (closed_volume(m, bottom_, top_) - closing);
    mw.pressure =
        std::max(0.0, mw.pressure - spec_.pressure.volume_gain * k * excess / (area * area));
    return t;
}

measure::Region MembraneCell::region(const World& w) {
    if (!placed(w)) return cell_.region(w);
    const double h = height(w), v = volume(w);
    const prep::Container& c = cell_.container();
    return measure::CylinderRegion{
        {0, 0, c.bottom}, {0, 0, 1}, std::sqrt(v / (std::numbers::pi * h)), h};
}

SleeveMeasures MembraneCell::measures(const World& w) const {
    const MembraneWall& mw = *w.wall(sleeve_).membrane();
    const Membrane& m = mw.membrane;
    SleeveMeasures s;
    s.pressure = mw.engaged ? mw.pressure : 0.0;
    double area = 0.0;
    for (std::size_t e = 0; e < m.element_count(); ++e) {
        const auto& tri = m.triangles()[e];
        const Vec3 c = (1.0 / 3.0) * (m.pos[tri[0]] + m.pos[tri[1]] + m.pos[tri[2]]);
        const double rc = std::hypot(c.x, c.y);
        const MembraneElementState st = m.state(e, {-c.y / rc, c.x / rc, 0.0}, {0, 0, 1});
        const double a = m.area(e);
        s.hoop_stress += a * st.stress_aa;
        s.axial_stress += a * st.stress_bb;
        area += a;
    }
    s.hoop_stress /= area, s.axial_stress /= area;
    for (std::uint32_t i : top_) s.axial_force += m.force[i].z;
    s.end_area = end_area(w);
    const std::size_t around = bottom_.size(), rings = ring_count(w);
    const double n = static_cast<double>(around);
    for (std::size_t j = 0; j < rings; ++j) {
        double u = 0.0, z = 0.0;
        for (std::size_t k = 0; k < around; ++k) {
            const Vec3 &x = m.pos[j * around + k], &x0 = m.reference()[j * around + k];
            u += std::hypot(x.x, x.y) - std::hypot(x0.x, x0.y);
            z += x.z;
        }
        s.radial_displacement.push_back(u / n);
        s.ring_height.push_back(z / n);
    }
    for (double& z : s.ring_height) z -= s.ring_height.front();
    return s;
}

} // namespace grainlab::lab
