#include "grainlab/prep/cell.hpp"

#include <cmath>
#include <initializer_list>
#include <numbers>

namespace grainlab::prep {

using namespace engine;

namespace {
constexpr double pi = std::numbers::pi;
} // namespace

double CellStresses::radial() const {
    double s = 0.0;
    for (std::size_t k = 0; k < lateral.n; ++k) s += lateral[k];
    return lateral.n == 0 ? 0.0 : s / static_cast<double>(lateral.n);
}

namespace {
LateralValues values(std::initializer_list<double> x) {
    LateralValues l;
    for (double v : x) l[l.n++] = v;
    return l;
}
} // namespace

Cell::Cell(Container& container, const World& world, control::ServoSettings servo, double max_step)
    : c_(container), walls_(container.walls_in(world)), settings_(servo), max_step_(max_step) {}

std::size_t Cell::lateral_count() const {
    return c_.shape == ContainerShape::cylinder ? 1 : 4;
}

LateralValues Cell::lateral_areas() const {
    if (c_.shape == ContainerShape::cylinder) return values({pi * c_.diameter * c_.height});
    const double ax = c_.size.y * c_.height, ay = c_.size.x * c_.height;
    return values({ax, ax, ay, ay});
}

double Cell::end_area() const {
    if (end_area_ > 0.0) return end_area_;
    return c_.shape == ContainerShape::cylinder ? 0.25 * pi * c_.diameter * c_.diameter
                                                : c_.size.x * c_.size.y;
}

control::ServoSettings Cell::settings(const World& w) const {
    control::ServoSettings s = settings_;
    if (s.max_speed <= 0.0) s.max_speed = max_step_ / w.timestep();
    return s;
}

CellStresses Cell::wall_stresses(const World& w) {
    c_.update_from_walls(w, walls_);
    const double end = end_area();
    CellStresses s;
    s.top = w.wall(walls_.top).normal_force() / end;
    s.bottom = w.wall(walls_.bottom).normal_force() / end;
    const LateralValues areas = lateral_areas();
    s.lateral.n = areas.n;
    for (std::size_t k = 0; k < areas.n; ++k)
        s.lateral[k] = w.wall(walls_.lateral[k]).normal_force() / areas[k];
    return s;
}

void Cell::set_axial(World& w, double v_top, double v_bottom) {
    // Positive: outwards (the top up, the bottom down).
    w.wall(walls_.top).set_velocity({0, 0, v_top});
    w.wall(walls_.bottom).set_velocity({0, 0, -v_bottom});
}

void Cell::set_lateral(World& w, const LateralValues& outward) {
    if (c_.shape == ContainerShape::cylinder) {
        w.wall(walls_.lateral[0]).set_radial_velocity(outward[0]);
        return;
    }
    w.wall(walls_.lateral[0]).set_velocity({-outward[0], 0, 0});
    w.wall(walls_.lateral[1]).set_velocity({outward[1], 0, 0});
    w.wall(walls_.lateral[2]).set_velocity({0, -outward[2], 0});
    w.wall(walls_.lateral[3]).set_velocity({0, outward[3], 0});
}

void Cell::publish_mean_motion(World& w) const {
    // The walls' deformation of the material between them, about the specimen's centre: each
    // pair of opposite faces stretches it uniformly (a cylinder's radius: x and y alike about
    // its axis). A translation of the whole (both faces of a pair moving alike) is no
    // deformation: it stays damped.
    const double bottom = w.wall(walls_.bottom).reference_point().z;
    const double top = w.wall(walls_.top).reference_point().z;
    MeanMotion m;
    m.origin.z = 0.5 * (bottom + top);
    m.rate.z =
        (w.wall(walls_.top).velocity().z - w.wall(walls_.bottom).velocity().z) / (top - bottom);
    if (c_.shape == ContainerShape::cylinder) {
        const Wall& side = w.wall(walls_.lateral[0]);
        const auto& cylinder = std::get<CylinderWall>(side.shape());
        m.origin.x = cylinder.base.x, m.origin.y = cylinder.base.y;
        m.rate.x = m.rate.y = side.radial_velocity() / cylinder.radius;
    } else {
        auto face = [&](std::size_t k) -> const Wall& { return w.wall(walls_.lateral[k]); };
        auto point = [&](std::size_t k) { return std::get<PlaneWall>(face(k).shape()).point; };
        m.origin.x = 0.5 * (point(0).x + point(1).x), m.origin.y = 0.5 * (point(2).y + point(3).y);
        m.rate.x = (face(1).velocity().x - face(0).velocity().x) / (point(1).x - point(0).x);
        m.rate.y = (face(3).velocity().y - face(2).velocity().y) / (point(3).y - point(2).y);
    }
    w.set_mean_motion(m);
}

CellStresses Cell::servo_all(World& w, double target) {
    const CellStresses s = hold_platens(w, target);
    const control::ServoSettings set = settings(w);
    const LateralValues areas = lateral_areas();
    LateralValues out = areas;
    for (std::size_t k = 0; k < areas.n; ++k)
        out[k] = servos_[2 + k].speed(s.lateral[k], target, areas[k],
                                      w.wall(walls_.lateral[k]).stiffness(), w.timestep(), set);
    set_lateral(w, out);
    return s;
}

CellStresses Cell::hold_platens(World& w, double target) {
    // Servo walls move by their stress errors, not by a deformation the material follows (a
    // loose packing is swept, not strained): the absolute velocities are damped.
    w.set_mean_motion({});
    const CellStresses s = wall_stresses(w);
    const control::ServoSettings set = settings(w);
    const double end = end_area();
    set_axial(
        w, servos_[0].speed(s.top, target, end, w.wall(walls_.top).stiffness(), w.timestep(), set),
        servos_[1].speed(s.bottom, target, end, w.wall(walls_.bottom).stiffness(), w.timestep(),
                         set));
    return s;
}

CellStresses Cell::hold_platens_together(World& w, double target) {
    w.set_mean_motion({}); // as hold_platens
    const CellStresses s = wall_stresses(w);
    const double k = 0.5 * (w.wall(walls_.top).stiffness() + w.wall(walls_.bottom).stiffness());
    // Half each: the platens together close at the speed one would.
    const double v =
        0.5 * servos_[0].speed(s.axial(), target, end_area(), k, w.timestep(), settings(w));
    set_axial(w, v, v);
    return s;
}

void Cell::close_platens(World& w, double strain_rate, double h0) {
    set_closing(w, strain_rate, h0);
    publish_mean_motion(w);
}

void Cell::set_closing(World& w, double strain_rate, double h0) {
    const double v = 0.5 * strain_rate * h0;
    set_axial(w, -v, -v);
}

void Cell::move_lateral_out(World& w, double distance) {
    const bool cylinder = lateral_count() == 1;
    set_lateral(w, cylinder ? values({1.0}) : values({1.0, 1.0, 1.0, 1.0})); // 1 m/s …
    for (std::size_t k = 0; k < lateral_count(); ++k) // … for `distance` seconds
        w.wall(walls_.lateral[k]).advance(distance);
    set_lateral(w, cylinder ? values({0.0}) : values({0.0, 0.0, 0.0, 0.0}));
}

control::HeldStresses Cell::hold(World& w, double target) {
    const CellStresses s = servo_all(w, target);
    control::HeldStresses h;
    for (h.n = 0; h.n < s.wall_count(); ++h.n) h[h.n] = s.wall(h.n);
    return h;
}

control::TriaxialStresses Cell::triaxial(const CellStresses& s, const World& w) const {
    control::TriaxialStresses t;
    t.top = s.top, t.bottom = s.bottom, t.lateral = s.radial();
    t.top_force = w.wall(walls_.top).normal_force();
    t.bottom_force = w.wall(walls_.bottom).normal_force();
    t.end_area = end_area();
    t.axial_stiffness = 0.5 * (w.wall(walls_.top).stiffness() + w.wall(walls_.bottom).stiffness());
    const LateralValues areas = lateral_areas();
    for (std::size_t k = 0; k < areas.n; ++k) t.lateral_force += s.lateral[k] * areas[k];
    if (c_.shape == ContainerShape::box)
        for (t.sides = 0; t.sides < 4; ++t.sides) t.side[t.sides] = s.lateral[t.sides];
    return t;
}

control::TriaxialStresses Cell::stresses(const World& w) {
    return triaxial(wall_stresses(w), w);
}

measure::Region Cell::region(const World& w) {
    c_.update_from_walls(w, walls_);
    return c_.region();
}

double Cell::volume(const World& w) {
    c_.update_from_walls(w, walls_);
    return c_.volume();
}

double Cell::height(const World& w) {
    c_.update_from_walls(w, walls_);
    return c_.height;
}

control::TriaxialStresses Cell::shear_drained(World& w, double strain_rate, double h0,
                                              double confining) {
    const CellStresses s = wall_stresses(w);
    set_closing(w, strain_rate, h0);
    const control::ServoSettings set = settings(w);
    const LateralValues areas = lateral_areas();
    LateralValues out = areas;
    for (std::size_t k = 0; k < areas.n; ++k) {
        const Wall& wall = w.wall(walls_.lateral[k]);
        out[k] = servos_[2 + k].speed(s.lateral[k], confining, areas[k], wall.stiffness(),
                                      w.timestep(), set);
    }
    set_lateral(w, out);
    publish_mean_motion(w);
    return triaxial(s, w);
}

control::TriaxialStresses Cell::shear_drained_sides(World& w, double strain_rate, double h0,
                                                    double sigma_x, double sigma_y) {
    const CellStresses s = wall_stresses(w);
    set_closing(w, strain_rate, h0);
    const control::ServoSettings set = settings(w);
    const LateralValues areas = lateral_areas();
    LateralValues out = areas;
    for (std::size_t k = 0; k < 4; ++k) {
        const double target = k < 2 ? sigma_x : sigma_y;
        const Wall& wall = w.wall(walls_.lateral[k]);
        out[k] = std::isnan(target) ? 0.0
                                    : servos_[2 + k].speed(s.lateral[k], target, areas[k],
                                                           wall.stiffness(), w.timestep(), set);
    }
    set_lateral(w, out);
    publish_mean_motion(w);
    return triaxial(s, w);
}

control::TriaxialStresses Cell::shear_undrained(World& w, double strain_rate, double h0,
                                                double volume) {
    const CellStresses s = wall_stresses(w);
    const double v = 0.5 * strain_rate * h0, dt = w.timestep();
    set_closing(w, strain_rate, h0);
    // The lateral size the volume needs at the end of this step, reached in this step: the
    // volume is held from the positions, so it does not drift (docs/triaxial.md).
    const double h_next = c_.height - 2.0 * v * dt;
    if (c_.shape == ContainerShape::cylinder) {
        const double r_next = std::sqrt(volume / (pi * h_next));
        set_lateral(w, values({(r_next - 0.5 * c_.diameter) / dt}));
        publish_mean_motion(w);
        return triaxial(s, w);
    }
    const double f = std::sqrt(volume / (c_.size.x * c_.size.y * h_next)); // ε_x = ε_y
    const double vx = 0.5 * (f - 1.0) * c_.size.x / dt, vy = 0.5 * (f - 1.0) * c_.size.y / dt;
    set_lateral(w, values({vx, vx, vy, vy}));
    publish_mean_motion(w);
    return triaxial(s, w);
}

void Cell::stop(World& w) {
    set_axial(w, 0.0, 0.0);
    set_lateral(w, lateral_count() == 1 ? values({0.0}) : values({0.0, 0.0, 0.0, 0.0}));
    w.set_mean_motion({});
    for (auto& s : servos_) s.reset();
}

std::vector<double> Cell::servo_state() const {
    std::vector<double> v;
    for (const auto& s : servos_) v.push_back(s.integral());
    return v;
}

void Cell::set_servo_state(const std::vector<double>& v) {
    for (std::size_t k = 0; k < servos_.size() && k < v.size(); ++k) servos_[k].set_integral(v[k]);
}

} // namespace grainlab::prep
