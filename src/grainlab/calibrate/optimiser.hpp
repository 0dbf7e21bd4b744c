#pragma once
// The search after the design: NLopt's BOBYQA (Powell 2009), a derivative-free trust-region
// method that fits a quadratic model to the objective's values within the bounds. A DEM run
// has no gradient, costs seconds to hours and is slightly noisy; BOBYQA asks few evaluations per
// iteration (2k + 1 to start, then about one) and stops once the objective is down to the noise
// measured between two runs that differ only by chance (a rough objective stops it otherwise
// too early: one iteration that gains nothing is no sign of a minimum).

#include "grainlab/calibrate/design.hpp"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace grainlab::calibrate {

struct Search {
    Point start;                  ///< in [0, 1]^k
    double initial_step = 0.1;    ///< of the trust region, in units of the ranges
    int evaluations = 20;         ///< at most
    double floor = 0.0;           ///< stop once the objective is at or below this
    double step_tolerance = 1e-3; ///< stop once the step is below this (unit ranges)
};

struct SearchResult {
    Point best;
    double objective = 0.0;
    int evaluations = 0;
    std::string stopped; ///< why, in words
};

/// Where several searches start: the best of `points` (by `objective`, ascending; ties to the
/// earlier), then the next best at least `separation` (max-norm, unit ranges) from every start
/// chosen, up to `count` of them; their indices. Points far apart start in different basins where
/// parameters trade off along a valley (friction against rolling friction).
std::vector<std::size_t> search_starts(const std::vector<Point>& points,
                                       const std::vector<double>& objective, std::size_t count,
                                       double separation);

/// Minimises `f` over [0, 1]^k from s.start. An exception `f` throws (an interrupt) stops the
/// search and is rethrown.
SearchResult minimise(const std::function<double(const Point&)>& f, const Search& s);

} // namespace grainlab::calibrate
