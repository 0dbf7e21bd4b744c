#pragma once
// Closed triangulated surfaces (stones, polyhedra): reading STL, checking that a mesh bounds a
// solid, and the distance and inside tests the sphere filling needs.

#include "grainlab/math/vec3.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace grainlab::shapes {

using math::Vec3;

struct TriangleMesh {
    std::vector<Vec3> vertex;
    std::vector<std::array<std::uint32_t, 3>> triangle; ///< counter-clockwise seen from outside

    double volume() const; ///< by the divergence theorem [m³]; > 0 for outward triangles
    double area() const;   ///< [m²]
    Vec3 lower() const;    ///< bounding box corners
    Vec3 upper() const;
    /// Distance from p to the surface, negative inside (the winding number decides).
    double signed_distance(const Vec3& p) const;
    /// Winding number of the surface about p: 1 inside, 0 outside a closed outward mesh.
    double winding_number(const Vec3& p) const;
    void scale(double factor);
    void translate(const Vec3& d);
};

/// Reads an ASCII or binary STL file (units as written, scaled by `unit` into metres); vertices
/// that are bit-identical are merged. Throws SetupError naming the file.
TriangleMesh read_stl(const std::string& path, double unit = 1.0);
/// Writes an ASCII STL.
void write_stl(const TriangleMesh& m, const std::string& path, const std::string& name);

/// Checks that the mesh bounds a solid and turns it outward if it was inward: throws
/// SetupError naming `what` for an empty mesh, a degenerate triangle (repeated vertex or zero
/// area), an edge not shared by exactly two triangles (open or non-manifold), inconsistently
/// oriented neighbours, or two triangles that cross each other (self-intersection).
void validate_solid(TriangleMesh& m, const std::string& what);

} // namespace grainlab::shapes
