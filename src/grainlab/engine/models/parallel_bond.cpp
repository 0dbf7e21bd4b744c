#include "grainlab/engine/models/parallel_bond.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/engine/models/require.hpp"

#include <cmath>
#include <fmt/format.h>

namespace grainlab::engine {

void validate(const ParallelBondParams& b, const std::string& where) {
    require_range(where, "pb_radius_multiplier", b.radius_multiplier, 0.0, true, "> 0");
    if (b.stiffness == StiffnessMethod::direct) {
        require_range(where, "pb_kn", b.kn, 0.0, true, "> 0 Pa/m");
        require_range(where, "pb_ks", b.ks, 0.0, false, ">= 0 Pa/m");
    } else {
        require_range(where, "pb_emod", b.emod, 0.0, true, "> 0 Pa");
        require_range(where, "pb_kratio", b.kratio, 0.0, true, "> 0");
    }
    require_range(where, "pb_tensile", b.tensile, 0.0, true, "> 0 Pa");
    require_range(where, "pb_cohesion", b.cohesion, 0.0, true, "> 0 Pa");
    require_range(where, "pb_friction_angle", b.friction_angle, 0.0, false, "[0, 90) degrees");
    require_at_most(where, "pb_friction_angle", b.friction_angle, 90.0, true, "[0, 90) degrees");
    require_range(where, "pb_moment_factor", b.moment_factor, 0.0, false, "[0, 1]");
    require_at_most(where, "pb_moment_factor", b.moment_factor, 1.0, false, "[0, 1]");
}

} // namespace grainlab::engine
