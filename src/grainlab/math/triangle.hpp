#pragma once
// The point of a triangle closest to a given point, with the region it lies in (the face, one of
// the three edges or one of the three vertices): docs/direct-shear.md's barycentric region test, in
// the form of Ericson, Real-Time Collision Detection (2005), §5.1.5.

#include "grainlab/math/vec3.hpp"

#include <array>
#include <cstdint>

namespace grainlab::math {

enum class TriangleRegion : std::uint8_t {
    face,
    edge_ab,
    edge_bc,
    edge_ca,
    vertex_a,
    vertex_b,
    vertex_c
};

struct ClosestOnTriangle {
    Vec3 point;
    TriangleRegion region;
};

inline ClosestOnTriangle closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                             const Vec3& c) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0.0 && d2 <= 0.0) return {a, TriangleRegion::vertex_a};
    const Vec3 bp = p - b;
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0.0 && d4 <= d3) return {b, TriangleRegion::vertex_b};
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
        return {a + (d1 / (d1 - d3)) * ab, TriangleRegion::edge_ab};
    const Vec3 cp = p - c;
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0.0 && d5 <= d6) return {c, TriangleRegion::vertex_c};
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
        return {a + (d2 / (d2 - d6)) * ac, TriangleRegion::edge_ca};
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
        return {b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), TriangleRegion::edge_bc};
    const double denom = 1.0 / (va + vb + vc);
    return {a + (vb * denom) * ab + (vc * denom) * ac, TriangleRegion::face};
}

/// Barycentric weights (w_a, w_b, w_c) of a point p of triangle (a, b, c)'s plane: p =
/// w_a a + w_b b + w_c c with Σ w = 1 (Ericson 2005, §3.4).
inline std::array<double, 3> barycentric(const Vec3& p, const Vec3& a, const Vec3& b,
                                         const Vec3& c) {
    const Vec3 v0 = b - a, v1 = c - a, v2 = p - a;
    const double d00 = dot(v0, v0), d01 = dot(v0, v1), d11 = dot(v1, v1);
    const double d20 = dot(v2, v0), d21 = dot(v2, v1);
    const double inv = 1.0 / (d00 * d11 - d01 * d01);
    const double wb = (d11 * d20 - d01 * d21) * inv, wc = (d00 * d21 - d01 * d20) * inv;
    return {1.0 - wb - wc, wb, wc};
}

/// Solid angle of triangle (a, b, c) seen from p, signed by its orientation (Van Oosterom and
/// Strackee 1983): the winding number of a closed mesh about p is Σ Ω / 4π.
inline double solid_angle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 x = a - p, y = b - p, z = c - p;
    const double lx = norm(x), ly = norm(y), lz = norm(z);
    const double num = dot(x, cross(y, z));
    const double den = lx * ly * lz + dot(x, y) * lz + dot(y, z) * lx + dot(z, x) * ly;
    return 2.0 * std::atan2(num, den);
}

} // namespace grainlab::math
