#pragma once
// Clump templates from closed surfaces: the solid filled with overlapping spheres, each touching
// the surface from inside, and a report of how well the pebbles' envelope follows the surface.
//
// Candidates are the nodes of a grid inside the surface; a candidate's sphere is the largest
// that fits there (radius = its distance to the surface). Largest first, a candidate becomes a
// pebble unless its sphere lies inside an earlier pebble or cuts one too deeply: two pebbles'
// surfaces must meet at an angle θ ≥ 180° − distance between their radii at the circle where
// they cross (distance 0: pebbles may only touch; near 180: they may overlap almost wholly),
// which is the role of PFC's roundness 'distance' (0–180; PFC's own algorithm is not published
// in detail, so this is grainlab's rule). Candidates smaller than ratio × the largest are
// skipped, and at most max_pebbles are kept. Each pebble set is a prefix of the one a larger
// budget gives, so fidelity can only improve with the budget.

#include "grainlab/shapes/mesh.hpp"

#include <vector>

namespace grainlab::shapes {

struct FillSettings {
    double distance = 150.0; ///< roundness [°], [0, 180)
    double ratio = 0.3;      ///< smallest / largest pebble radius, (0, 1]
    int max_pebbles = 50;    ///< ≥ 1
    int resolution = 40;     ///< candidate grid nodes along the longest edge of the box, ≥ 8
};

/// How closely pebbles reproduce a surface: the union's volume over the solid's, and the
/// distance from the surface to the pebbles' envelope, sampled over the surface by area.
struct Fidelity {
    std::size_t pebbles = 0;
    double volume_ratio = 0.0;
    double mean_distance = 0.0, max_distance = 0.0; ///< [m]
    double equivalent_diameter = 0.0;               ///< of the solid, for scale [m]
};

struct FilledShape {
    std::vector<Vec3> centre;
    std::vector<double> radius;
    Fidelity fidelity;
};

/// Throws SetupError naming the setting and its range for bad settings, or if no pebble fits.
/// `fidelity` false skips the fidelity report (it costs more than the filling).
FilledShape fill_with_spheres(const TriangleMesh& solid, const FillSettings& s,
                              bool fidelity = true);

Fidelity measure_fidelity(const TriangleMesh& solid, const std::vector<Vec3>& centre,
                          const std::vector<double>& radius, int samples = 4000);

/// Throws SetupError naming `where` and the setting outside its range.
void validate(const FillSettings& s, const std::string& where);

} // namespace grainlab::shapes
