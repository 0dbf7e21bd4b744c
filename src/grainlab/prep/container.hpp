#pragma once
// The vessel a specimen is made in: a cylinder (diameter, height) or a box (three edge lengths),
// standing on z = 0 and centred on the z axis. Its walls become the test's boundaries.

#include "grainlab/engine/world.hpp"
#include "grainlab/math/random.hpp"
#include "grainlab/measure/volumes.hpp"

#include <array>

namespace grainlab::prep {

using math::Vec3;

enum class ContainerShape { cylinder, box };

/// A container's walls in a world, resolved once: bottom, top and the lateral ones (cylinder:
/// "lateral"; box: "x-", "x+", "y-", "y+").
struct ContainerWalls {
    engine::WallHandle bottom, top;
    std::array<engine::WallHandle, 4> lateral{};
    std::size_t lateral_count = 0;
};

struct Container {
    ContainerShape shape = ContainerShape::cylinder;
    double diameter = 0.0; ///< [m] cylinder
    Vec3 size{};           ///< [m] box edges along x, y, z
    double height = 0.0;   ///< [m] both (for a box, size.z)
    double bottom = 0.0;   ///< [m] z of the bottom face (moves during servo compression)

    static Container cylinder(double diameter, double height);
    static Container box(const Vec3& size);

    double volume() const;
    double smallest_dimension() const;
    measure::Region region() const;
    /// Uniform random point at least `margin` inside every face.
    Vec3 random_point(math::Random& rng, double margin) const;
    /// The same shape scaled by `factor` about the centre of its bottom face.
    Container scaled(double factor) const;

    /// Adds the walls: cylinder "bottom", "top" (discs) and "lateral"; box "bottom", "top",
    /// "x-", "x+", "y-", "y+" (planes, each with its face area as reference area).
    void add_walls(engine::World& world, engine::MaterialIndex material) const;
    /// Its walls in `world` (throws SetupError when one is missing).
    ContainerWalls walls_in(const engine::World& world) const;
    /// Reads the current geometry back from the walls (after they have moved).
    void update_from_walls(const engine::World& world, const ContainerWalls& walls);
    void update_from_walls(const engine::World& world) {
        update_from_walls(world, walls_in(world));
    }
};

const char* to_string(ContainerShape s);

} // namespace grainlab::prep
