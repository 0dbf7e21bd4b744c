// Exact sphere–region volumes (docs/triaxial.md) against closed forms.
#include "grainlab/measure/volumes.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace grainlab::measure;
using grainlab::math::Vec3;

namespace {
constexpr double pi = std::numbers::pi;
double ball(double r) {
    return 4.0 / 3.0 * pi * r * r * r;
}

/// ∫∫ of the unit sphere's chord length 2√(1 − x² − y²) over a plane region, by the midpoint
/// rule on a fine grid: an independent reference for the slice integration.
template <class Inside>
double reference_volume(Inside inside) {
    const int n = 2000;
    const double h = 2.0 / n;
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double x = -1 + (i + 0.5) * h, y = -1 + (j + 0.5) * h, q = 1 - x * x - y * y;
            if (q > 0 && inside(x, y)) sum += 2 * std::sqrt(q);
        }
    return sum * h * h;
}
/// Part of the unit sphere with x > a and y > b.
double reference_outside_edge(double a, double b) {
    return reference_volume([&](double x, double y) { return x > a && y > b; });
}
/// Part of the unit sphere (centre s from the axis) inside a cylinder of radius rc.
double reference_inside_cylinder(double rc, double s) {
    return reference_volume([&](double x, double y) { return std::hypot(x + s, y) < rc; });
}
} // namespace

TEST(Volumes, LensMatchesPhysicsReference) {
    // docs/triaxial.md: R1 = 1, R2 = 0.7, d = 1.2 → 0.28634 (two-cap form = closed form).
    EXPECT_NEAR(lens_volume(1.0, 0.7, 1.2), 0.28634, 5e-6);
    const double r1 = 1.0, r2 = 0.7, d = 1.2;
    const double closed =
        pi * std::pow(r1 + r2 - d, 2) *
        (d * d + 2 * d * r2 - 3 * r2 * r2 + 2 * d * r1 + 6 * r1 * r2 - 3 * r1 * r1) / (12 * d);
    EXPECT_NEAR(lens_volume(r1, r2, d), closed, 1e-14);
    EXPECT_EQ(lens_volume(1.0, 0.5, 1.6), 0.0);
    EXPECT_NEAR(lens_volume(1.0, 0.5, 0.2), ball(0.5), 1e-15);
}

TEST(Volumes, DiscInRectangleByQuadrants) {
    EXPECT_NEAR(disc_in_rectangle_area(1.0, -2, 2, -2, 2), pi, 1e-14);
    EXPECT_NEAR(disc_in_rectangle_area(1.0, 0, 2, -2, 2), pi / 2, 1e-14);
    EXPECT_NEAR(disc_in_rectangle_area(1.0, 0, 2, 0, 2), pi / 4, 1e-14);
    // Circular segment beyond x = 0.5: r² acos(h/r) − h √(r² − h²).
    const double seg = std::acos(0.5) - 0.5 * std::sqrt(0.75);
    EXPECT_NEAR(disc_in_rectangle_area(1.0, 0.5, 3, -3, 3), seg, 1e-14);
    EXPECT_NEAR(disc_in_rectangle_area(1.0, -3, 0.5, -3, 3), pi - seg, 1e-14);
}

TEST(Volumes, SphereCutByBoxFacesEdgesAndCorners) {
    const BoxRegion box{{0, 0, 0}, {10, 10, 10}};
    const double r = 1.0, v = ball(r);
    EXPECT_NEAR(sphere_volume_inside(box, {5, 5, 5}, r), v, 1e-12);
    EXPECT_NEAR(sphere_volume_inside(box, {0, 5, 5}, r), v / 2, 1e-9 * v);
    EXPECT_NEAR(sphere_volume_inside(box, {0, 0, 5}, r), v / 4, 1e-9 * v);
    EXPECT_NEAR(sphere_volume_inside(box, {0, 0, 0}, r), v / 8, 1e-9 * v);
    EXPECT_NEAR(sphere_volume_inside(box, {5, 5, 9.5}, r), v - cap_volume(r, 0.5), 1e-12);
    // A cap cut by a side face: the same cap volume as through the bottom.
    EXPECT_NEAR(sphere_volume_inside(box, {9.7, 5, 5}, r), v - cap_volume(r, 0.7), 1e-9 * v);
    // Across an edge, 0.3 beyond both faces: inclusion–exclusion of the two caps and the doubly
    // cut part {x > 0.3, y > 0.3}, which is what a box keeps of a sphere centred 0.3 outside
    // its edge (two integrations with different pieces).
    const double both = sphere_volume_inside(box, {9.7, 9.7, 5}, r);
    const double corner_part = sphere_volume_inside(box, {-0.3, -0.3, 5}, r);
    EXPECT_NEAR(both, v - 2 * cap_volume(r, 0.7) + corner_part, 1e-9 * v);
    EXPECT_NEAR(corner_part, reference_outside_edge(0.3, 0.3), 1e-5 * v);
}

TEST(Volumes, SphereCutByCylinder) {
    const double r = 1.0, v = ball(r);
    // Coaxial, infinite-like cylinder of radius a < r: V = 4/3 π (r³ − (r² − a²)^{3/2}).
    const double a = 0.6;
    const CylinderRegion coaxial{{0, 0, -5}, {0, 0, 1}, a, 10};
    EXPECT_NEAR(sphere_volume_inside(coaxial, {0, 0, 0}, r),
                4.0 / 3.0 * pi * (1 - std::pow(1 - a * a, 1.5)), 1e-9 * v);
    // Centred on an end face of a wide cylinder: half.
    const CylinderRegion wide{{0, 0, 0}, {0, 0, 1}, 50, 10};
    EXPECT_NEAR(sphere_volume_inside(wide, {3, 4, 0}, r), v / 2, 1e-12);
    // On the side of a very wide cylinder: half, less the curvature (order r/Rc).
    const CylinderRegion huge{{0, 0, -5}, {0, 0, 1}, 1e4, 10};
    EXPECT_NEAR(sphere_volume_inside(huge, {1e4, 0, 0}, r), v / 2, 1e-4 * v);
    // Same result along an oblique axis.
    const Vec3 ax = Vec3{1, 2, 2} * (1.0 / 3.0);
    const CylinderRegion tilted{Vec3{0, 0, 0} - 5.0 * ax, ax, a, 10};
    EXPECT_NEAR(sphere_volume_inside(tilted, {0, 0, 0}, r),
                sphere_volume_inside(coaxial, {0, 0, 0}, r), 1e-9 * v);
    // A sphere overlapping the concave wall by 0.1 r: more than a flat cap lies outside (the
    // wall wraps around it); against an independent 2-D quadrature.
    const CylinderRegion c{{0, 0, 0}, {0, 0, 1}, 20, 10};
    const double inside = sphere_volume_inside(c, {19.1, 0, 5}, r);
    EXPECT_LT(inside, v - cap_volume(r, 0.1));
    EXPECT_NEAR(inside, reference_inside_cylinder(20, 19.1), 1e-5 * v);
}
