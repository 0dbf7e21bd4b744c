#pragma once
// The micro-parameters a calibration varies: scenario keys, each over a range in the unit the
// calibration file gives it in, searched in the unit cube u ∈ [0, 1]^k (linearly or by the
// logarithm of the value), and the keys tied to one of them by a fixed factor.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace grainlab::calibrate {

/// Which scenario a key belongs to: the run's (the shared specimen is reused) or the
/// preparation's (every candidate makes its own specimen).
enum class Scenario { run, preparation };

struct Parameter {
    std::string key;  ///< dotted scenario key, "material.friction"
    std::string unit; ///< the unit of lo and hi as given ("MPa"), "" for a plain number
    double lo = 0.0, hi = 1.0;
    bool log = false; ///< searched in log(value)
    Scenario scenario = Scenario::run;
    /// The value at u ∈ [0, 1], in `unit`.
    double value(double u) const;
    /// The inverse of value(): where `v` lies in [0, 1].
    double coordinate(double v) const;
};

/// A key set to `factor` × the value of a varied parameter (ks = kn/2: factor 0.5), in its unit.
struct Tie {
    std::string key;
    std::size_t follows = 0; ///< index of the parameter
    double factor = 1.0;
};

/// The --set overrides of one candidate for `scenario`: "key=value unit" for every parameter and
/// tie of that scenario at u. Values are written with 17 significant digits, so that a point
/// read back from the journal sets the same bits.
std::vector<std::string> settings(const std::vector<Parameter>& parameters,
                                  const std::vector<Tie>& ties, const std::vector<double>& u,
                                  Scenario scenario);

} // namespace grainlab::calibrate
