#pragma once
// A clump's shape in its principal frame: what shapes/ computes for a grain (union_properties)
// and what the engine's ClumpStore takes to add one. A plain value, below both.

#include "grainlab/math/vec3.hpp"

#include <vector>

namespace grainlab::shapes {

/// Pebble centres relative to the centroid, radii, and the union's volume and principal
/// moments per unit density.
struct ClumpGeometry {
    std::vector<math::Vec3> centre; ///< [m], body frame
    std::vector<double> radius;     ///< [m]
    double volume = 0.0;            ///< of the union of the pebbles [m³]
    math::Vec3 inertia_per_density; ///< principal moments of the union / ρ [m⁵]
};

} // namespace grainlab::shapes
