#include "grainlab/lab/direct_shear/shear_box.hpp"

#include "grainlab/base/errors.hpp"

#include <cmath>
#include <fmt/format.h>
#include <memory>

namespace grainlab::lab {

using namespace engine;

void ShearBox::validate(double smallest_diameter) const {
    auto positive = [](const char* key, double v) {
        if (!(v > 0.0) || !std::isfinite(v))
            throw SetupError(fmt::format("shear box: {} = {} m; accepted range: > 0", key, v));
    };
    positive("length", length), positive("width", width), positive("height", height);
    if (!(gap >= 0.0 && gap < smallest_diameter))
        throw SetupError(fmt::format("shear box: gap = {:.4g} mm; accepted range: [0, {:.4g} mm) "
                                     "(below the smallest particle's diameter, or particles "
                                     "escape between the halves)",
                                     1e3 * gap, 1e3 * smallest_diameter));
    if (!(baffle >= 0.0 && baffle <= length))
        throw SetupError(fmt::format("shear box: baffle = {:.4g} mm; accepted range: [0, length "
                                     "= {:.4g} mm]",
                                     1e3 * baffle, 1e3 * length));
}

ShearBox ShearBox::around(const World& world, double bottom, double height) {
    const auto& p = world.particles();
    if (p.size() == 0) throw SetupError("shear box: the specimen has no particles");
    Vec3 lo = p.pos[0], hi = p.pos[0];
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3 r{p.radius[i], p.radius[i], p.radius[i]};
        lo = math::min(lo, p.pos[i] - r), hi = math::max(hi, p.pos[i] + r);
    }
    ShearBox b;
    b.length = hi.x - lo.x, b.width = hi.y - lo.y;
    b.centre_x = 0.5 * (lo.x + hi.x), b.centre_y = 0.5 * (lo.y + hi.y);
    b.bottom = bottom, b.height = height;
    return b;
}

void ShearBox::add_walls(World& world, MaterialIndex material) const {
    const double hx = 0.5 * length, hy = 0.5 * width, z0 = bottom, zm = shear_plane();
    const double lower_top = zm - 0.5 * gap, upper_bottom = zm + 0.5 * gap;
    const double upper_top = bottom + 1.5 * height; // room for the platen to rise
    const double hl = lower_top - z0, hu = upper_top - upper_bottom;
    auto add = [&](const std::string& name, const Vec3& corner, const Vec3& u, const Vec3& v) {
        world.add_wall(
            Wall(name,
                 MeshWall{std::make_shared<const FacetMesh>(rectangle_mesh(
                     corner + Vec3{centre_x, centre_y, 0}, u, v, "shear box wall '" + name + "'"))},
                 material));
    };
    const Vec3 ex{length, 0, 0}, ey{0, width, 0};
    add("lower-bottom", {-hx, -hy, z0}, ex, ey);
    add("lower-x-", {-hx, -hy, z0}, ey, {0, 0, hl});
    add("lower-x+", {hx, -hy, z0}, ey, {0, 0, hl});
    add("lower-y-", {-hx, -hy, z0}, ex, {0, 0, hl});
    add("lower-y+", {-hx, hy, z0}, ex, {0, 0, hl});
    add("baffle-x-", {-hx - baffle, -hy, lower_top}, {baffle, 0, 0}, ey);
    add("top", {-hx, -hy, bottom + height}, ex, ey);
    add("upper-x-", {-hx, -hy, upper_bottom}, ey, {0, 0, hu});
    add("upper-x+", {hx, -hy, upper_bottom}, ey, {0, 0, hu});
    add("upper-y-", {-hx, -hy, upper_bottom}, ex, {0, 0, hu});
    add("upper-y+", {-hx, hy, upper_bottom}, ex, {0, 0, hu});
    add("baffle-x+", {hx, -hy, upper_bottom}, {baffle, 0, 0}, ey);
}

ShearBoxWalls ShearBoxWalls::in(const World& world) {
    auto handle = [&](const char* name) {
        try {
            return world.wall_handle(name);
        } catch (const SetupError&) {
            throw SetupError(fmt::format("direct shear test: the world has no wall '{}' "
                                         "(ShearBox::add_walls makes them)",
                                         name));
        }
    };
    ShearBoxWalls w;
    const char* const lower[] = {"lower-bottom", "lower-x-", "lower-x+",
                                 "lower-y-",     "lower-y+", "baffle-x-"};
    const char* const upper[] = {"top",      "upper-x-", "upper-x+",
                                 "upper-y-", "upper-y+", "baffle-x+"};
    for (std::size_t k = 0; k < 6; ++k)
        w.lower[k] = handle(lower[k]), w.upper[k] = handle(upper[k]);
    w.top = w.upper[0];
    return w;
}

const char* to_string(NormalControl c) {
    switch (c) {
    case NormalControl::load:
        return "constant normal load";
    case NormalControl::stress:
        return "constant normal stress";
    case NormalControl::volume:
        return "constant volume";
    }
    return "";
}

namespace {
Vec3 offset_of(const Wall& w) {
    return std::get<MeshWall>(w.shape()).offset;
}
} // namespace

ShearBoxLoading::ShearBoxLoading(const World& world, const ShearBox& box,
                                 control::ServoSettings servo, double max_step)
    : box_(box), walls_(ShearBoxWalls::in(world)), settings_(servo), max_step_(max_step) {}

double ShearBoxLoading::displacement(const World& w) const {
    return origin_.shearing ? offset_of(w.wall(walls_.lower[0])).x - origin_.x : 0.0;
}

double ShearBoxLoading::rise(const World& w) const {
    return origin_.shearing ? offset_of(w.wall(walls_.top)).z - origin_.z : 0.0;
}

double ShearBoxLoading::area(const World& w) const {
    return box_.width * (box_.length - std::fabs(displacement(w)));
}

double ShearBoxLoading::volume(const World& w) {
    return box_.length * box_.width * height(w);
}

double ShearBoxLoading::height(const World& w) {
    return box_.height + offset_of(w.wall(walls_.top)).z;
}

double ShearBoxLoading::platen_speed(const World& w, double target_force) {
    const Wall& top = w.wall(walls_.top);
    control::ServoSettings s = settings_;
    if (s.max_speed <= 0.0) s.max_speed = max_step_ / w.timestep();
    const double a0 = box_.length * box_.width;
    // The servo's stress is the platen force over A0, its target the force over A0 likewise.
    return servo_.speed(top.normal_force() / a0, target_force / a0, a0, top.stiffness(),
                        w.timestep(), s);
}

control::HeldStresses ShearBoxLoading::hold(World& w, double target) {
    Wall& top = w.wall(walls_.top);
    top.set_velocity({0, 0, platen_speed(w, target * (box_.length * box_.width))});
    w.set_mean_motion({}); // a servo's platen sweeps its specimen (prep::Cell::hold_platens)
    control::HeldStresses h;
    h[h.n++] = top.normal_force() / area(w);
    return h;
}

void ShearBoxLoading::stop(World& w) {
    for (WallHandle k : walls_.lower) w.wall(k).set_velocity({});
    w.wall(walls_.top).set_velocity({});
    w.set_mean_motion({});
    servo_.reset();
}

void ShearBoxLoading::set_servo_state(const std::vector<double>& s) {
    servo_.set_integral(s.empty() ? 0.0 : s.front());
}

void ShearBoxLoading::start_shear(const World& w) {
    origin_ = {offset_of(w.wall(walls_.lower[0])).x, offset_of(w.wall(walls_.top)).z, true};
    servo_.reset();
}

std::optional<double> ShearBoxLoading::shear(World& w, double speed, NormalControl control,
                                             double target) {
    for (WallHandle k : walls_.lower) w.wall(k).set_velocity({speed, 0, 0});
    // Each half carries its grains: local damping acts on their velocity relative to their
    // half's, not against the shearing (docs/contact-models.md).
    MeanMotion carried;
    carried.split = box_.shear_plane(), carried.below = {speed, 0, 0};
    w.set_mean_motion(carried);
    if (control == NormalControl::volume) return std::nullopt;
    // The held quantity: the platen force over the area its target is set on.
    const double held_area = control == NormalControl::stress ? area(w) : box_.length * box_.width;
    Wall& top = w.wall(walls_.top);
    top.set_velocity({0, 0, platen_speed(w, target * held_area)});
    return top.normal_force() / held_area;
}

} // namespace grainlab::lab
