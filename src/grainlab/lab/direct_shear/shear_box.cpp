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

} // namespace grainlab::lab
