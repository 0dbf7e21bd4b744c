#pragma once
// The cyclic triaxial test's own files of a run folder (docs/cyclic-triaxial.md): cycles.csv
// (one row per cycle, from CycleRow::columns) and summary.json.

#include "grainlab/lab/cyclic_triaxial/summary.hpp"

#include <string>
#include <vector>

namespace grainlab::lab {

/// One test's summary as JSON (SI units), with its warnings and whether it was interrupted.
std::string summary_json(const CyclicSummary& s, const std::vector<std::string>& warnings,
                         bool interrupted);

/// Several tests: each one's summary, after the curves through them (curves_json).
std::string combined_json(const std::vector<CyclicSummary>& tests);

/// The curves through several tests, as lines of the combined summary: the cyclic resistance
/// curve of those that liquefied (two or more), and under strain control the secant modulus
/// (over the largest at the same confining pressure) and damping ratio of each.
std::string curves_json(const std::vector<CyclicSummary>& tests);

} // namespace grainlab::lab
