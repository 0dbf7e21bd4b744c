#pragma once
// Exact volumes of spheres cut by regions (docs/triaxial.md): the porosity of a specimen or of a
// measurement region counts the part of each sphere inside it, minus the overlap lenses.
//
// Sphere–sphere and sphere–plane volumes are closed forms. A sphere cut by a cylinder or a box
// is integrated slice by slice along the axis: each slice is a disc whose area inside the
// region's cross-section is exact (circle–circle lens, disc–rectangle by quadrants), and the
// integral over the height runs on pieces between the heights where the slice's outline
// touches a corner or edge of the region, with Gauss–Legendre quadrature (relative error below
// 1e-9 of the sphere's volume, checked against closed forms in the tests). No sampling.

#include "grainlab/math/vec3.hpp"

#include <variant>

namespace grainlab::measure {

using math::Vec3;

/// Volume of a spherical cap of height h (0 ≤ h ≤ 2R).
double cap_volume(double radius, double h);
/// Intersection volume of two spheres of radii r1, r2 with centres d apart.
double lens_volume(double r1, double r2, double d);
/// Intersection area of two discs of radii r1, r2 with centres d apart.
double disc_lens_area(double r1, double r2, double d);
/// Area of the disc of radius r centred at the origin inside [x0, x1] × [y0, y1].
double disc_in_rectangle_area(double r, double x0, double x1, double y0, double y1);

struct SphereRegion {
    Vec3 centre;
    double radius;
};
struct CylinderRegion {
    Vec3 base; ///< centre of the bottom face
    Vec3 axis; ///< unit
    double radius, height;
};
struct BoxRegion {
    Vec3 lo, hi; ///< axis-aligned
};
using Region = std::variant<SphereRegion, CylinderRegion, BoxRegion>;

double region_volume(const Region& r);
bool region_contains(const Region& r, const Vec3& x);
/// Volume of the sphere (centre c, radius R) lying inside the region.
double sphere_volume_inside(const Region& r, const Vec3& c, double radius);

} // namespace grainlab::measure
