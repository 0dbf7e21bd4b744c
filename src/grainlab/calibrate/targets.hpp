#pragma once
// What a calibration compares: laboratory curves (a CSV file whose first column is the abscissa,
// history columns with their units in the header, as `grainlab report --lab` reads) and single
// results of summary.json, and the misfit between a run and them. Each target's error is
// normalised (a curve's by the range of each of its laboratory columns, a result by its value),
// so that targets of different units can be weighted against each other.

#include "grainlab/io/lab_curve.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace grainlab::calibrate {

struct Target {
    std::string name;     ///< the curve's file name, or the result's key
    double weight = 1.0;  ///< its share of the objective
    std::size_t test = 0; ///< which test of the scenario (0: the first)
    /// A curve: column 0 is the abscissa (axial strain, shear displacement, cycle, …), compared
    /// over [x_lo, x_hi] (SI).
    std::optional<io::LabCurve> curve;
    double x_lo = 0.0, x_hi = 0.0;
    /// A result: a key of the test's summary.json ("peak_q_Pa") and its laboratory value (SI;
    /// none when only a sensitivity is asked of it).
    std::string result;
    std::optional<double> value;

    bool is_curve() const { return curve.has_value(); }
    /// A curve's abscissae compared (those within [x_lo, x_hi]).
    std::vector<double> abscissae() const;
    /// The laboratory values compared, point after point, column after column (for a result: its
    /// value, or nothing).
    std::vector<double> reference() const;
    /// The scale each compared value is divided by (the range of its laboratory column over the
    /// compared points; for a result, its value's magnitude).
    std::vector<double> scales() const;
};

/// The model's values at the target's points from the run folder of one test (`dir`): a
/// curve's columns interpolated linearly at its abscissae in history.csv (the rows of its last
/// stage: the shearing, not the consolidation) or in cycles.csv, whichever has them, and
/// extrapolated by at most one row beyond its ends; a result from summary.json. NaN where the
/// run did not reach a point or lacks the result.
std::vector<double> sample(const Target& t, const std::filesystem::path& dir);

/// The keys of a test's summary.json (in `dir`) that hold numbers: what a result target may name.
std::vector<std::string> summary_numbers(const std::filesystem::path& dir);

/// The target's normalised error: the root mean square of (model − reference)/scale over its
/// values; a value one of them lacks (NaN: the run did not reach the point) counts as an error of
/// 1 (the whole range), one both lack as none. Two runs' samples compared so give the noise
/// between them.
double error(const Target& t, const std::vector<double>& model,
             const std::vector<double>& reference);

/// The objective: Σ wᵢ eᵢ² / Σ wᵢ over the targets' errors e.
double objective(const std::vector<Target>& targets, const std::vector<double>& errors);

} // namespace grainlab::calibrate
