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
/// Componentwise minimum and maximum (bounding boxes).
inline Vec3 min(const Vec3& a, const Vec3& b) {
    return {std::fmin(a.x, b.x), std::fmin(a.y, b.y), std::fmin(a.z, b.z)};
}
inline Vec3 max(const Vec3& a, const Vec3& b) {
    return {std::fmax(a.x, b.x), std::fmax(a.y, b.y), std::fmax(a.z, b.z)};
}
inline bool is_finite(const Vec3& a) {
    return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

/// Rotates v by the small rotation vector theta (axis theta/|theta|, angle |theta|) with the
/// Cayley transform: exactly orthogonal (magnitude kept to round-off), the angle being
/// 2·atan(|theta|/2) = |theta| − |theta|³/12 + …; cheaper than sine and cosine.
inline Vec3 rotate_by(const Vec3& v, const Vec3& theta) {
    const Vec3 t = 0.5 * theta;
    const Vec3 tv = cross(t, v);
    // 2/(1 + e); for the tiny turns of a time step the series 2(1 − e + e²) equals it to
    // round-off (the error 2e³ is below 2e-18) and saves a division.
    const double e = norm2(t);
    const double s = e < 1e-6 ? 2.0 * (1.0 - e + e * e) : 2.0 / (1.0 + e);
    return v + s * (tv + cross(t, tv));
}

} // namespace grainlab::math
