#pragma once
// When a consolidation ends (docs/triaxial.md): the stresses a test holds, averaged over a check
// interval, within a tolerance of their target, and the unbalanced-force ratio below a bound.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace grainlab::lab {

struct ConsolidationCriteria {
    double stress_tolerance = 0.005;      ///< every held stress, mean over the check interval
    double unbalanced_force_ratio = 1e-3; ///< mean |resultant| / mean |contact force|
    int check_interval = 100;             ///< steps
    std::uint64_t max_steps = 500000;     ///< reaching it is a warning, not hidden
};

/// One check of a consolidation: when both criteria hold, sets `consolidated` and returns
/// true; when they do not and `steps` reached max_steps, adds a warning naming `what` (the
/// stress checked) and returns true too (the consolidation ends, not hidden); otherwise false.
/// Reports the check through `say` when it ends, else through `progress` when that is set (a
/// progress line is due).
bool consolidation_ends(const ConsolidationCriteria& cc, std::uint64_t steps, double stress_error,
                        double unbalanced_force_ratio, std::uint64_t step, const char* what,
                        const std::function<void(const std::string&)>& progress,
                        const std::function<void(const std::string&)>& say, bool& consolidated,
                        std::vector<std::string>& warnings);

} // namespace grainlab::lab
