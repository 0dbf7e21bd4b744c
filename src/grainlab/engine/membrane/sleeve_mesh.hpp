#pragma once
// The triangulated sleeve of a cylindrical specimen, and the volume it encloses between two
// flat end caps (docs/membrane.md).

#include "grainlab/engine/membrane/membrane.hpp"

#include <cstdint>
#include <vector>

namespace grainlab::engine {

struct SleeveMesh {
    std::vector<Vec3> nodes;
    std::vector<Membrane::Triangle> triangles; ///< normals outward (right-hand rule)
    /// The end rings, each going around the axis counter-clockwise seen from above.
    std::vector<std::uint32_t> bottom, top;
};

/// A sleeve of `around` × `along` quadrilaterals, each split in two along the same diagonal
/// (so that every node carries the same share of a uniform pressure: alternating diagonals
/// would load the nodes unevenly and crease the sleeve), on the cylinder of `radius` from `base` up
/// `height` along the unit `axis`; node (ring j, segment k) lies at angle 2πk/around. Throws
/// SetupError for fewer than 3 segments around or 1 along, or a radius or height that is not
/// positive.
SleeveMesh sleeve_mesh(const Vec3& base, const Vec3& axis, double radius, double height, int around,
                       int along);

/// The volume of the membrane closed by two flat caps, each fanned from its ring's centroid
/// (divergence theorem; exact for planar rings) [m³].
double closed_volume(const Membrane& membrane, const std::vector<std::uint32_t>& bottom,
                     const std::vector<std::uint32_t>& top);

} // namespace grainlab::engine
