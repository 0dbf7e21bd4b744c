#include "grainlab/prep/container.hpp"

#include <cmath>
#include <numbers>

namespace grainlab::prep {

using namespace engine;

Container Container::cylinder(double diameter, double height) {
    Container c;
    c.shape = ContainerShape::cylinder;
    c.diameter = diameter;
    c.height = height;
    return c;
}

Container Container::box(const Vec3& size) {
    Container c;
    c.shape = ContainerShape::box;
    c.size = size;
    c.height = size.z;
    return c;
}

double Container::volume() const {
    return shape == ContainerShape::cylinder
               ? std::numbers::pi * 0.25 * diameter * diameter * height
               : size.x * size.y * height;
}

double Container::smallest_dimension() const {
    return shape == ContainerShape::cylinder ? std::fmin(diameter, height)
                                             : std::fmin(std::fmin(size.x, size.y), height);
}

measure::Region Container::region() const {
    if (shape == ContainerShape::cylinder)
        return measure::CylinderRegion{{0, 0, bottom}, {0, 0, 1}, 0.5 * diameter, height};
    return measure::BoxRegion{{-0.5 * size.x, -0.5 * size.y, bottom},
                              {0.5 * size.x, 0.5 * size.y, bottom + height}};
}

Vec3 Container::random_point(math::Random& rng, double margin) const {
    const double z = rng.uniform(bottom + margin, bottom + height - margin);
    if (shape == ContainerShape::box)
        return {rng.uniform(-0.5 * size.x + margin, 0.5 * size.x - margin),
                rng.uniform(-0.5 * size.y + margin, 0.5 * size.y - margin), z};
    const double r = 0.5 * diameter - margin;
    for (;;) { // rejection from the square keeps the point uniform over the disc
        const double x = rng.uniform(-r, r), y = rng.uniform(-r, r);
        if (x * x + y * y <= r * r) return {x, y, z};
    }
}

Container Container::scaled(double factor) const {
    Container c = *this;
    c.diameter *= factor;
    c.size = factor * c.size;
    c.height *= factor;
    return c;
}

void Container::add_walls(World& world, MaterialIndex material) const {
    const double top = bottom + height;
    if (shape == ContainerShape::cylinder) {
        const double r = 0.5 * diameter;
        // The platens overhang the side so that they still cover it if it moves outwards.
        world.add_wall(Wall("bottom", DiscWall{{0, 0, bottom}, {0, 0, 1}, 1.5 * r}, material));
        world.add_wall(Wall("top", DiscWall{{0, 0, top}, {0, 0, -1}, 1.5 * r}, material));
        world.add_wall(
            Wall("lateral", CylinderWall{{0, 0, bottom}, {0, 0, 1}, r, height}, material));
        return;
    }
    const double hx = 0.5 * size.x, hy = 0.5 * size.y;
    auto plane = [&](const char* name, Vec3 point, Vec3 normal, double area) {
        Wall w(name, PlaneWall{point, normal}, material);
        w.set_reference_area(area);
        world.add_wall(std::move(w));
    };
    plane("bottom", {0, 0, bottom}, {0, 0, 1}, size.x * size.y);
    plane("top", {0, 0, top}, {0, 0, -1}, size.x * size.y);
    plane("x-", {-hx, 0, bottom}, {1, 0, 0}, size.y * height);
    plane("x+", {hx, 0, bottom}, {-1, 0, 0}, size.y * height);
    plane("y-", {0, -hy, bottom}, {0, 1, 0}, size.x * height);
    plane("y+", {0, hy, bottom}, {0, -1, 0}, size.x * height);
}

ContainerWalls Container::walls_in(const World& world) const {
    ContainerWalls c;
    c.bottom = world.wall_handle("bottom");
    c.top = world.wall_handle("top");
    if (shape == ContainerShape::cylinder) {
        c.lateral[c.lateral_count++] = world.wall_handle("lateral");
        return c;
    }
    for (const char* side : {"x-", "x+", "y-", "y+"})
        c.lateral[c.lateral_count++] = world.wall_handle(side);
    return c;
}

void Container::update_from_walls(const World& w, const ContainerWalls& walls) {
    auto z_of = [&](WallHandle h) {
        const auto& s = w.wall(h).shape();
        if (const auto* d = std::get_if<DiscWall>(&s)) return d->centre.z;
        return std::get<PlaneWall>(s).point.z;
    };
    bottom = z_of(walls.bottom);
    height = z_of(walls.top) - bottom;
    if (shape == ContainerShape::cylinder) {
        diameter = 2.0 * std::get<CylinderWall>(w.wall(walls.lateral[0]).shape()).radius;
        return;
    }
    auto at = [&](std::size_t k) {
        return std::get<PlaneWall>(w.wall(walls.lateral[k]).shape()).point;
    };
    size = {at(1).x - at(0).x, at(3).y - at(2).y, height};
}

const char* to_string(ContainerShape s) {
    return s == ContainerShape::cylinder ? "cylinder" : "box";
}

} // namespace grainlab::prep
