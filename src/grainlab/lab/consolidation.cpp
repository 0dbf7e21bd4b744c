#include "grainlab/lab/consolidation.hpp"

#include <fmt/format.h>

namespace grainlab::lab {

bool consolidation_ends(const ConsolidationCriteria& cc, std::uint64_t steps, double stress_error,
                        double unbalanced_force_ratio, std::uint64_t step, const char* what,
                        const std::function<void(const std::string&)>& progress,
                        const std::function<void(const std::string&)>& say, bool& consolidated,
                        std::vector<std::string>& warnings) {
    const bool done =
        stress_error <= cc.stress_tolerance && unbalanced_force_ratio <= cc.unbalanced_force_ratio;
    const bool given_up = !done && steps >= cc.max_steps;
    const auto& show = done || given_up ? say : progress;
    if (show)
        show(fmt::format("consolidation: step {}, {} error {:.2f} %, unbalanced-force ratio {:.2e}",
                         step, what, 100 * stress_error, unbalanced_force_ratio));
    if (done) consolidated = true;
    if (given_up) {
        warnings.push_back(fmt::format("consolidation: the criteria were not met within {} steps "
                                       "({} error {:.2f} %, unbalanced-force ratio {:.2e})",
                                       cc.max_steps, what, 100 * stress_error,
                                       unbalanced_force_ratio));
        if (say) say("warning: " + warnings.back());
    }
    return done || given_up;
}

} // namespace grainlab::lab
