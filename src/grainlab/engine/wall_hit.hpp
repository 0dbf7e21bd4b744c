#pragma once
// Where a wall meets a particle: the closest point of its surface to the particle's centre.

#include "grainlab/math/vec3.hpp"

namespace grainlab::engine {

struct WallHit {
    double distance;   ///< from the centre to the surface point (negative: centre behind a plane)
    math::Vec3 normal; ///< unit, from the wall towards the centre
    math::Vec3 point;  ///< the surface point (contact point)
};

} // namespace grainlab::engine
