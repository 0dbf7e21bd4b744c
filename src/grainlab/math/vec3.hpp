#pragma once
// A 3-vector of doubles for the engine's hot loops.
//
// Deliberately a plain aggregate rather than Eigen::Vector3d: it is trivially copyable into the
// structure-of-arrays stores, every operation inlines to a fixed sequence of scalar operations,
// and so the evaluation order (and therefore the bitwise result) is explicit in the source.

#include <cmath>

namespace grainlab::math {

struct Vec3 {
    double x = 0.0, y = 0.0, z = 0.0;

    constexpr Vec3& operator+=(const Vec3& o) {
        x += o.x, y += o.y, z += o.z;
        return *this;
    }
    constexpr Vec3& operator-=(const Vec3& o) {
        x -= o.x, y -= o.y, z -= o.z;
        return *this;
    }
    constexpr Vec3& operator*=(double s) {
        x *= s, y *= s, z *= s;
        return *this;
    }
    constexpr double operator[](int k) const { return k == 0 ? x : (k == 1 ? y : z); }
};

constexpr Vec3 operator+(const Vec3& a, const Vec3& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
constexpr Vec3 operator-(const Vec3& a, const Vec3& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
constexpr Vec3 operator-(const Vec3& a) {
    return {-a.x, -a.y, -a.z};
}
constexpr Vec3 operator*(double s, const Vec3& a) {
    return {s * a.x, s * a.y, s * a.z};
}
constexpr Vec3 operator*(const Vec3& a, double s) {
    return {s * a.x, s * a.y, s * a.z};
}
constexpr bool operator==(const Vec3& a, const Vec3& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z;
}

constexpr double dot(const Vec3& a, const Vec3& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
constexpr double norm2(const Vec3& a) {
    return dot(a, a);
}
inline double norm(const Vec3& a) {
    return std::sqrt(norm2(a));
}
inline bool is_finite(const Vec3& a) {
    return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

/// Rotates v by the minimal rotation that takes unit vector `from` onto unit vector `to`
/// (axis from × to, angle acos(from·to)); exact and magnitude-preserving (Rodrigues' formula
/// with the sine and cosine taken from the cross and dot products). Used to carry shear
/// history into the current contact plane (physics.md §3.4, PFC's minimal rotation).
inline Vec3 rotate_minimal(const Vec3& v, const Vec3& from, const Vec3& to) {
    const double c = dot(from, to);
    if (c <= -1.0 + 1e-12) return -v; // antiparallel: the pair swapped sides; reflect
    const Vec3 k = cross(from, to);
    return v * c + cross(k, v) + k * (dot(k, v) / (1.0 + c));
}

/// Rotates v about unit axis a by the small angle theta with the Cayley transform: an exactly
/// orthogonal rotation by 2·atan(theta/2) = theta − theta³/12 + …, cheaper than sin/cos.
inline Vec3 rotate_about(const Vec3& v, const Vec3& a, double theta) {
    const Vec3 t = a * (0.5 * theta);
    const Vec3 tv = cross(t, v);
    return v + (2.0 / (1.0 + norm2(t))) * (tv + cross(t, tv));
}

} // namespace grainlab::math
