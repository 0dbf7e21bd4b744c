#pragma once
// The parallel bond of PFC linearpbond (Potyondy & Cundall 2004; docs/contact-models.md): its
// parameters.

#include "grainlab/engine/linear_model.hpp"

#include <string>

namespace grainlab::engine {

/// Potyondy & Cundall (2004) parallel bond, docs/contact-models.md.
struct ParallelBondParams {
    double radius_multiplier = 1.0;                             ///< λ̄: R̄ = λ̄ min(R1, R2)
    StiffnessMethod stiffness = StiffnessMethod::deformability; ///< k̄n, k̄s direct or from Ē*
    double kn = 0.0;                                            ///< k̄n [Pa/m] (direct)
    double ks = 0.0;                                            ///< k̄s [Pa/m] (direct)
    double emod = 0.0;           ///< Ē* [Pa]: k̄n = Ē*/(R1 + R2) (deformability)
    double kratio = 0.0;         ///< k̄n/k̄s (deformability)
    double tensile = 0.0;        ///< σ̄c [Pa]
    double cohesion = 0.0;       ///< c̄ [Pa]
    double friction_angle = 0.0; ///< φ̄ [degrees]
    double moment_factor = 1.0;  ///< β̄ ∈ [0, 1]
};

/// Throws SetupError naming `where`, the parameter and its accepted range.
void validate(const ParallelBondParams& b, const std::string& where);

} // namespace grainlab::engine
