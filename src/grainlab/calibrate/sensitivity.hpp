#pragma once
// Morris's screening from the runs of a MorrisDesign: for each parameter and each target, the
// mean of the absolute elementary effects μ* (how much it matters), their standard deviation σ
// (how much its effect depends on the others: non-linearity or interaction) and the standard
// error of μ* over the trajectories, in the target's normalised units per unit of the
// parameter's range.

#include "grainlab/calibrate/design.hpp"
#include "grainlab/calibrate/targets.hpp"

#include <vector>

namespace grainlab::calibrate {

struct Effect {
    double mu_star = 0.0;       ///< mean |elementary effect|
    double sigma = 0.0;         ///< standard deviation of the elementary effects
    double mu_star_error = 0.0; ///< standard error of μ* (σ of |EE| / √r)
};

/// effects[target][parameter] from `samples[point][target]` (sample() of each run of the
/// design). A result's elementary effect is its change over Δ divided by its scale (its
/// laboratory value, else the mean magnitude over the runs); a curve's, the normalised root mean
/// square distance between the two curves over Δ (no sign: a curve does not go up or down).
std::vector<std::vector<Effect>>
morris_effects(const MorrisDesign& d, std::size_t parameters, const std::vector<Target>& targets,
               const std::vector<std::vector<std::vector<double>>>& samples);

} // namespace grainlab::calibrate
