#pragma once
// The bending stiffness of a flat triangle as a Discrete Kirchhoff Triangle (Batoz, Bathe & Ho,
// "A study of three-node triangular plate bending elements", International Journal for
// Numerical Methods in Engineering 15 (1980) 1771–1812): the rotations of the normal are
// quadratic over the element, tied to the corner slopes by the Kirchhoff condition at the
// corners and the edge midpoints, so that only w and two rotations per corner remain; the
// curvatures are linear, and three Gauss points integrate the energy exactly (docs/membrane.md).

#include <array>

namespace grainlab::engine {

/// The 9×9 bending stiffness, row-major, of the triangle (0, 0), (x2, 0), (x3, y3) with y3 > 0
/// in its own plane, for the plate rigidity D = E t³ / (12 (1 − ν²)) [N m] and ν. The degrees of
/// freedom are, corner by corner, the deflection w along the normal and the rotations θx, θy
/// about the in-plane axes (right-hand rule: θx = ∂w/∂y, θy = −∂w/∂x).
std::array<double, 81> dkt_stiffness(double x2, double x3, double y3, double rigidity,
                                     double poisson);

} // namespace grainlab::engine
