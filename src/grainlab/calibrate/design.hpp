#pragma once
// Where a calibration runs its candidates before it optimises, and where a sensitivity study
// runs them: points of the unit cube [0, 1]^k from a seed, the same on every machine (the
// generator is std::mt19937_64, whose sequence the standard fixes; no std:: distribution, whose
// results it does not).

#include <cstdint>
#include <vector>

namespace grainlab::calibrate {

using Point = std::vector<double>;

/// A Latin hypercube of n points in k dimensions: every dimension's n equal slices hold one
/// point each; of `tries` such designs, the one whose closest two points lie farthest apart
/// (maximin).
std::vector<Point> latin_hypercube(std::size_t n, std::size_t k, std::uint64_t seed,
                                   int tries = 64);

/// Morris's elementary-effects design (Morris 1991): r trajectories of k + 1 points each on a
/// grid of `levels` levels; along a trajectory each coordinate changes once, by ±Δ with
/// Δ = levels/(2 (levels − 1)). Trajectory t is points [t (k + 1), (t + 1)(k + 1)); which
/// coordinate changed between consecutive points is in `changed` (k per trajectory).
struct MorrisDesign {
    std::vector<Point> points;
    std::vector<std::size_t> changed;
    double delta = 0.0;
};
MorrisDesign morris_design(std::size_t r, std::size_t k, int levels, std::uint64_t seed);

} // namespace grainlab::calibrate
