#pragma once
// How well the targets fix a parameter: the objective near the best point, probed at two
// offsets along the parameter, is fitted by a parabola J(δ) = J0 + g δ + ½ H δ²; the parameter
// is fixed within ±√(2 ΔJ / H) of the parabola's lowest point, where the objective has risen by
// ΔJ (the noise between two runs that differ only by chance). The parameter is identifiable when
// the probes raise the objective by more than ΔJ on average (the targets see it above the noise)
// and the half-width is below a quarter of its range; a curvature not above zero fixes nothing:
// the targets do not see the parameter, or it trades off against another (a ridge).

#include <optional>
#include <utility>

namespace grainlab::calibrate {

struct Probe {
    double offset = 0.0;    ///< from the best point, in units of the range
    double objective = 0.0; ///< there
};

/// The half-width, in units of the range, of the region whose objective lies within `rise` of
/// the parabola's lowest point; none when the parabola does not open upwards.
std::optional<double> half_width(double best, const Probe& a, const Probe& b, double rise);

/// Identifiable: the mean rise of the probes above `best` exceeds `rise`, and the half-width is
/// below `most` (units of the range).
bool identifiable(double best, const Probe& a, const Probe& b, double rise, double most = 0.25);

/// The offsets to probe at from u ∈ [0, 1] with step h: ±h, or two on the side away from a
/// bound (h and 2h).
std::pair<double, double> probe_offsets(double u, double h);

} // namespace grainlab::calibrate
