#include "grainlab/measure/volumes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace grainlab::measure {

namespace {
constexpr double pi = std::numbers::pi;

/// Gauss–Legendre nodes and weights on [−1, 1], found once by Newton's method.
struct GaussLegendre {
    static constexpr int n = 24;
    std::array<double, n> x{}, w{};
    GaussLegendre() {
        for (int i = 0; i < n; ++i) {
            double z = std::cos(pi * (i + 0.75) / (n + 0.5)), dp = 0.0;
            for (int it = 0; it < 100; ++it) {
                double p0 = 1.0, p1 = 0.0;
                for (int k = 1; k <= n; ++k) {
                    const double p2 = p1;
                    p1 = p0;
                    p0 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p2) / k;
                }
                dp = n * (z * p0 - p1) / (z * z - 1.0);
                const double dz = p0 / dp;
                z -= dz;
                if (std::fabs(dz) < 1e-16) break;
            }
            x[i] = z;
            w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
        }
    }
};

/// ∫_a^b f over pieces split at `breaks`; each piece is mapped by the smoothstep t ↦ 3t² − 2t³
/// so that the square-root kinks at its ends (an outline touching an edge) become smooth.
template <class F>
double integrate_pieces(double a, double b, std::vector<double> breaks, F f) {
    static const GaussLegendre gl;
    breaks.push_back(a);
    breaks.push_back(b);
    std::sort(breaks.begin(), breaks.end());
    double sum = 0.0;
    for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
        const double lo = std::max(a, breaks[k]), hi = std::min(b, breaks[k + 1]);
        if (!(hi > lo)) continue;
        for (int i = 0; i < GaussLegendre::n; ++i) {
            const double t = 0.5 * (gl.x[i] + 1.0);
            const double s = t * t * (3.0 - 2.0 * t), ds = 6.0 * t * (1.0 - t);
            sum += 0.5 * gl.w[i] * ds * (hi - lo) * f(lo + s * (hi - lo));
        }
    }
    return sum;
}

/// ∫_lo^hi √(r² − x²) dx for −r ≤ lo ≤ hi ≤ r.
double chord_integral(double r, double lo, double hi) {
    auto g = [r](double x) {
        const double xc = std::clamp(x, -r, r);
        return 0.5 * (xc * std::sqrt(std::fmax(0.0, r * r - xc * xc)) + r * r * std::asin(xc / r));
    };
    return hi > lo ? g(hi) - g(lo) : 0.0;
}

/// Area of the disc (radius r, at the origin) in the quadrant x ≥ a, y ≥ b.
double disc_quadrant_area(double r, double a, double b) {
    if (b >= r || a >= r) return 0.0;
    // ∫ over x ≥ a of the chord's part above y = b: 2s where the whole chord is above b,
    // s − b where b cuts it (s = √(r² − x²)).
    auto part = [&](double lo, double hi, bool whole) {
        lo = std::max(lo, a);
        if (!(hi > lo)) return 0.0;
        return whole ? 2.0 * chord_integral(r, lo, hi) : chord_integral(r, lo, hi) - b * (hi - lo);
    };
    if (b <= -r) return part(-r, r, true);
    const double w = std::sqrt(r * r - b * b);
    if (b >= 0.0) return part(-w, w, false);
    return part(-r, -w, true) + part(-w, w, false) + part(w, r, true);
}

double sphere_in_sphere(const SphereRegion& s, const Vec3& c, double radius) {
    return lens_volume(s.radius, radius, math::norm(c - s.centre));
}

double sphere_in_cylinder(const CylinderRegion& cyl, const Vec3& c, double radius) {
    const Vec3 rel = c - cyl.base;
    const double zc = math::dot(rel, cyl.axis);
    const double s = math::norm(rel - zc * cyl.axis); // centre's distance from the axis
    const double z0 = std::max(zc - radius, 0.0), z1 = std::min(zc + radius, cyl.height);
    if (!(z1 > z0)) return 0.0;
    if (s + radius <= cyl.radius) // the side is not cut: caps by the end planes only
        return cap_volume(radius, z1 - (zc - radius)) - cap_volume(radius, z0 - (zc - radius));
    // Heights where the slice's circle (radius ρ) touches the cylinder's circle: ρ = |Rc − s|
    // and ρ = Rc + s; and the equator.
    std::vector<double> breaks{zc};
    for (double rho : {std::fabs(cyl.radius - s), cyl.radius + s})
        if (rho < radius) {
            const double h = std::sqrt(radius * radius - rho * rho);
            breaks.push_back(zc - h), breaks.push_back(zc + h);
        }
    return integrate_pieces(z0, z1, breaks, [&](double z) {
        const double rho = std::sqrt(std::fmax(0.0, radius * radius - (z - zc) * (z - zc)));
        return disc_lens_area(rho, cyl.radius, s);
    });
}

double sphere_in_box(const BoxRegion& b, const Vec3& c, double radius) {
    const double z0 = std::max(c.z - radius, b.lo.z), z1 = std::min(c.z + radius, b.hi.z);
    if (!(z1 > z0)) return 0.0;
    const double x0 = b.lo.x - c.x, x1 = b.hi.x - c.x, y0 = b.lo.y - c.y, y1 = b.hi.y - c.y;
    if (x0 <= -radius && x1 >= radius && y0 <= -radius && y1 >= radius)
        return cap_volume(radius, z1 - (c.z - radius)) - cap_volume(radius, z0 - (c.z - radius));
    // Heights where the slice's circle touches an edge line or passes a corner.
    std::vector<double> breaks{c.z};
    auto add = [&](double rho) {
        if (rho < radius) {
            const double h = std::sqrt(radius * radius - rho * rho);
            breaks.push_back(c.z - h), breaks.push_back(c.z + h);
        }
    };
    for (double e : {x0, x1, y0, y1}) add(std::fabs(e));
    for (double x : {x0, x1})
        for (double y : {y0, y1}) add(std::hypot(x, y));
    return integrate_pieces(z0, z1, breaks, [&](double z) {
        const double rho = std::sqrt(std::fmax(0.0, radius * radius - (z - c.z) * (z - c.z)));
        return disc_in_rectangle_area(rho, x0, x1, y0, y1);
    });
}
} // namespace

double cap_volume(double radius, double h) {
    h = std::clamp(h, 0.0, 2.0 * radius);
    return pi * h * h * (3.0 * radius - h) / 3.0;
}

double lens_volume(double r1, double r2, double d) {
    if (d >= r1 + r2) return 0.0;
    const double rmin = std::min(r1, r2);
    if (d <= std::fabs(r1 - r2)) return 4.0 / 3.0 * pi * rmin * rmin * rmin;
    // docs/triaxial.md, two-cap form.
    const double d1 = (d * d + r1 * r1 - r2 * r2) / (2.0 * d), d2 = d - d1;
    return cap_volume(r1, r1 - d1) + cap_volume(r2, r2 - d2);
}

double disc_lens_area(double r1, double r2, double d) {
    if (r1 <= 0.0 || r2 <= 0.0 || d >= r1 + r2) return 0.0;
    const double rmin = std::min(r1, r2);
    if (d <= std::fabs(r1 - r2)) return pi * rmin * rmin;
    const double a1 = std::acos(std::clamp((d * d + r1 * r1 - r2 * r2) / (2 * d * r1), -1.0, 1.0));
    const double a2 = std::acos(std::clamp((d * d + r2 * r2 - r1 * r1) / (2 * d * r2), -1.0, 1.0));
    const double k = (-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2);
    return r1 * r1 * a1 + r2 * r2 * a2 - 0.5 * std::sqrt(std::fmax(0.0, k));
}

double disc_in_rectangle_area(double r, double x0, double x1, double y0, double y1) {
    if (r <= 0.0 || x1 <= x0 || y1 <= y0) return 0.0;
    return disc_quadrant_area(r, x0, y0) - disc_quadrant_area(r, x1, y0) -
           disc_quadrant_area(r, x0, y1) + disc_quadrant_area(r, x1, y1);
}

double region_volume(const Region& r) {
    struct {
        double operator()(const SphereRegion& s) const {
            return 4.0 / 3.0 * pi * std::pow(s.radius, 3);
        }
        double operator()(const CylinderRegion& c) const {
            return pi * c.radius * c.radius * c.height;
        }
        double operator()(const BoxRegion& b) const {
            const Vec3 e = b.hi - b.lo;
            return e.x * e.y * e.z;
        }
    } v;
    return std::visit(v, r);
}

bool region_contains(const Region& r, const Vec3& x) {
    struct {
        const Vec3& x;
        bool operator()(const SphereRegion& s) const {
            return math::norm(x - s.centre) <= s.radius;
        }
        bool operator()(const CylinderRegion& c) const {
            const Vec3 rel = x - c.base;
            const double z = math::dot(rel, c.axis);
            return z >= 0.0 && z <= c.height && math::norm(rel - z * c.axis) <= c.radius;
        }
        bool operator()(const BoxRegion& b) const {
            return x.x >= b.lo.x && x.y >= b.lo.y && x.z >= b.lo.z && x.x <= b.hi.x &&
                   x.y <= b.hi.y && x.z <= b.hi.z;
        }
    } v{x};
    return std::visit(v, r);
}

double sphere_volume_inside(const Region& r, const Vec3& c, double radius) {
    struct {
        const Vec3& c;
        double radius;
        double operator()(const SphereRegion& s) const { return sphere_in_sphere(s, c, radius); }
        double operator()(const CylinderRegion& s) const {
            return sphere_in_cylinder(s, c, radius);
        }
        double operator()(const BoxRegion& s) const { return sphere_in_box(s, c, radius); }
    } v{c, radius};
    return std::visit(v, r);
}

} // namespace grainlab::measure
