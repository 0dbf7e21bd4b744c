#pragma once
// A Mohr–Coulomb line fitted through the states of several tests of one run.

namespace grainlab::lab {

struct MohrCoulomb {
    double friction_deg = 0.0, cohesion = 0.0; ///< φ′ [°], c′ [Pa]
    double r2 = 0.0;                           ///< of the fit
};

} // namespace grainlab::lab
