#include "grainlab/engine/models/rolling_linear.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/engine/models/require.hpp"

#include <cmath>
#include <fmt/format.h>

namespace grainlab::engine {

void validate(const RollingParams& r, const LinearParams& linear, const std::string& where) {
    require_range(where, "rolling_friction", r.friction, 0.0, false, ">= 0");
    require_range(where, "rolling_damping", r.damping, 0.0, false, "[0, 1]");
    require_at_most(where, "rolling_damping", r.damping, 1.0, false, "[0, 1]");
    if (linear.ks <= 0.0 && linear.stiffness == StiffnessMethod::direct)
        throw SetupError(fmt::format(
            "{}: rrlinear needs ks > 0 (its rolling stiffness is ks R̄²); accepted range: > 0 "
            "N/m",
            where));
}

} // namespace grainlab::engine
