#pragma once
// PFC rrlinear: the rolling-resistance parameters of the linear model (docs/contact-models.md).

#include "grainlab/engine/linear_model.hpp"

#include <string>

namespace grainlab::engine {

/// PFC rrlinear: k_r = k_s R̄², |M_r| ≤ μ_r R̄ F_n (docs/contact-models.md), optionally with the
/// viscous rolling damper of Ai et al. (2011)'s type C (docs/contact-models.md), a fraction η_r of
/// its critical value.
struct RollingParams {
    double friction = 0.0; ///< rolling-resistance coefficient μ_r [-]
    double damping = 0.0;  ///< rolling damping ratio η_r [-], [0, 1]: 0 is PFC's rrlinear
};

/// Throws SetupError naming `where`, the parameter and its accepted range; `linear` is the
/// model's linear part (its rolling stiffness is ks R̄²).
void validate(const RollingParams& r, const LinearParams& linear, const std::string& where);

} // namespace grainlab::engine
