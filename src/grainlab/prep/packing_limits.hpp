#pragma once
// Which porosities random packings of spheres of a given gradation can reach.
//
// Densest: random close packing from the size distribution's polydispersity δ and skewness S
// (number-weighted radii), φ_rcp ≈ 0.634 + 0.0658 δ + 0.0857 S δ² (Desmond & Weeks 2014, an
// empirical fit, used beyond its fitted range for wide gradations, where it overestimates the
// density: the bound then stays on the safe side of an error). Loosest: random loose packing of
// frictional spheres, φ ≈ 0.555 (Onoda & Liniger 1990). Walls only loosen a packing, so a target
// below the densest bound is unreachable in any container; one above it may still be out of
// reach in a small container, which the preparation then reports.

#include "grainlab/prep/gradation.hpp"

#include <string>

namespace grainlab::prep {

struct PorosityLimits {
    double densest = 0.0;        ///< lowest reachable porosity (random close packing)
    double loosest = 0.0;        ///< highest porosity of a stable frictional packing
    double polydispersity = 0.0; ///< δ = std(R)/mean(R), by number
    double skewness = 0.0;       ///< S of R, by number
};

PorosityLimits porosity_limits(const Gradation& g);

/// Number-weighted moment E[d^p] of the whole gradation.
double gradation_number_moment(const Gradation& g, int p);

} // namespace grainlab::prep
