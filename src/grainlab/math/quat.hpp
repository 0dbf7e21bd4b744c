#pragma once
// Unit quaternions for the orientation of rigid bodies (clumps), q = (w, x, y, z), rotating body
// coordinates into global ones: v_global = R(q) v_body. Plain aggregate like Vec3, so the order
// of every operation (and the bits of the result) is explicit.

#include "grainlab/math/vec3.hpp"

#include <cmath>

namespace grainlab::math {

struct Quat {
    double w = 1.0, x = 0.0, y = 0.0, z = 0.0;
};

constexpr bool operator==(const Quat& a, const Quat& b) {
    return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z;
}

inline Quat normalized(const Quat& q) {
    const double s = 1.0 / std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    return {q.w * s, q.x * s, q.y * s, q.z * s};
}

/// R(q) v: body → global.
constexpr Vec3 rotate(const Quat& q, const Vec3& v) {
    // v + 2w (u × v) + 2 u × (u × v), u = (x, y, z)
    const Vec3 u{q.x, q.y, q.z};
    const Vec3 t = 2.0 * cross(u, v);
    return v + q.w * t + cross(u, t);
}

/// R(q)ᵀ v: global → body.
constexpr Vec3 rotate_inverse(const Quat& q, const Vec3& v) {
    return rotate({q.w, -q.x, -q.y, -q.z}, v);
}

/// The rotation matrix R(q) of a unit quaternion, row-major: cheaper than `rotate` when one
/// rotation turns several vectors.
struct Rotation {
    double m[9];
    constexpr Vec3 operator()(const Vec3& v) const { // R v
        return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
                m[6] * v.x + m[7] * v.y + m[8] * v.z};
    }
    constexpr Vec3 inverse(const Vec3& v) const { // Rᵀ v
        return {m[0] * v.x + m[3] * v.y + m[6] * v.z, m[1] * v.x + m[4] * v.y + m[7] * v.z,
                m[2] * v.x + m[5] * v.y + m[8] * v.z};
    }
};

constexpr Rotation rotation_of(const Quat& q) {
    const double xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
    const double xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
    const double wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
    return {{1.0 - 2.0 * (yy + zz), 2.0 * (xy - wz), 2.0 * (xz + wy), 2.0 * (xy + wz),
             1.0 - 2.0 * (xx + zz), 2.0 * (yz - wx), 2.0 * (xz - wy), 2.0 * (yz + wx),
             1.0 - 2.0 * (xx + yy)}};
}

/// q + h q̇ with q̇ = ½ q ⊗ (0, ω_b), ω_b the angular velocity in the body frame (docs/clumps.md,
/// YADE's DotQ).
constexpr Quat advance(const Quat& q, const Vec3& w_body, double h) {
    const double a = 0.5 * h;
    return {q.w + a * (-q.x * w_body.x - q.y * w_body.y - q.z * w_body.z),
            q.x + a * (q.w * w_body.x - q.z * w_body.y + q.y * w_body.z),
            q.y + a * (q.z * w_body.x + q.w * w_body.y - q.x * w_body.z),
            q.z + a * (-q.y * w_body.x + q.x * w_body.y + q.w * w_body.z)};
}

/// The rotation of `angle` radians about the unit vector `axis`.
inline Quat from_axis_angle(const Vec3& axis, double angle) {
    const double s = std::sin(0.5 * angle);
    return {std::cos(0.5 * angle), s * axis.x, s * axis.y, s * axis.z};
}

/// The quaternion of a proper rotation matrix given by its columns (Shepperd's method: the
/// largest of the four candidate divisors keeps it accurate for every rotation).
inline Quat from_columns(const Vec3& c0, const Vec3& c1, const Vec3& c2) {
    const double m00 = c0.x, m10 = c0.y, m20 = c0.z, m01 = c1.x, m11 = c1.y, m21 = c1.z;
    const double m02 = c2.x, m12 = c2.y, m22 = c2.z;
    const double tr = m00 + m11 + m22;
    Quat q;
    if (tr > 0.0) {
        const double s = 2.0 * std::sqrt(1.0 + tr);
        q = {0.25 * s, (m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s};
    } else if (m00 > m11 && m00 > m22) {
        const double s = 2.0 * std::sqrt(1.0 + m00 - m11 - m22);
        q = {(m21 - m12) / s, 0.25 * s, (m01 + m10) / s, (m02 + m20) / s};
    } else if (m11 > m22) {
        const double s = 2.0 * std::sqrt(1.0 + m11 - m00 - m22);
        q = {(m02 - m20) / s, (m01 + m10) / s, 0.25 * s, (m12 + m21) / s};
    } else {
        const double s = 2.0 * std::sqrt(1.0 + m22 - m00 - m11);
        q = {(m10 - m01) / s, (m02 + m20) / s, (m12 + m21) / s, 0.25 * s};
    }
    return normalized(q);
}

} // namespace grainlab::math
