#pragma once
// Volume, centroid and inertia of a union of overlapping spheres (docs/clumps.md), and the
// clump geometry in its principal frame (docs/clumps.md).
//
// Summing the pebbles' own volumes would count every lens of overlap twice. The union is
// integrated by an octree over its bounding cube: a cell inside some sphere counts whole, a cell
// clear of every sphere counts nothing, a cell on a surface is split, down to the finest level,
// where its centre decides. Each cell adds its exact cube moments, so the only error is in the
// finest surface cells (relative volume error ≈ 1e-4 at the default resolution).

#include "grainlab/math/quat.hpp"
#include "grainlab/math/vec3.hpp"
#include "grainlab/shapes/clump_geometry.hpp"

#include <array>
#include <vector>

namespace grainlab::shapes {

using math::Vec3;

struct UnionProperties {
    double volume = 0.0;             ///< [m³]
    Vec3 centroid;                   ///< [m]
    std::array<double, 9> inertia{}; ///< about the centroid, per unit density, row-major [m⁵]
};

/// `resolution`: cells per edge of the bounding cube at the finest level (a power of two).
UnionProperties union_properties(const std::vector<Vec3>& centre, const std::vector<double>& radius,
                                 int resolution = 512);

/// The clump geometry of pebbles given in any frame: centred on the union's centroid and turned
/// into its principal frame (a proper rotation, moments ascending). Throws SetupError for an
/// empty list or a non-positive radius.
ClumpGeometry clump_geometry(const std::vector<Vec3>& centre, const std::vector<double>& radius,
                             int resolution = 512);

/// A clump geometry with the pose that puts its pebbles back where they were given.
struct PlacedClump {
    ClumpGeometry geometry;
    Vec3 centroid;
    math::Quat orientation; ///< body (principal) frame → the given frame
};

/// The clump of pebbles that do not overlap, exactly: m = Σ m_k, I = Σ [I_k + m_k (|d|² 𝟙 −
/// d dᵀ)] (docs/clumps.md). Throws SetupError if two pebbles overlap.
PlacedClump disjoint_clump(const std::vector<Vec3>& centre, const std::vector<double>& radius);

} // namespace grainlab::shapes
