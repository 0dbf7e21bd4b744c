#pragma once
// What a cyclic triaxial test asks of its platens over one cycle (docs/cyclic-triaxial.md):
// the deviator stress (stress control, the platens servo-controlled) or the axial strain
// (strain control, the platens moved), as a function of the phase φ = t/T ∈ [0, 1):
//   semi_sine  x = (x0/2)(1 − cos 2πφ/f0) for φ ≤ f0, then 0 until the cycle's end (f0 = t0/T;
//              the intermittent semi-sine of the embankment-fill study, 2020, its eq. 3;
//              f0 = 1 is the continuous haversine from 0 to x0);
//   sine       x = x_mean + x_cyc sin 2πφ (two-way about x_mean, reached over the first
//              cycle; strain control: about the consolidated state);
//   table      x linear between the points (φ_k, x_k) of a user's cycle, from φ = 0 to 1 and
//              back where it began (x_0), x_0 reached over the first cycle.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace grainlab::lab {

enum class Control { stress, strain };
enum class Waveform { semi_sine, sine, table };

struct LoadProgramme {
    Control control = Control::stress;
    Waveform waveform = Waveform::semi_sine;
    /// semi_sine: the peak x0; sine: x_cyc. Stress control: a deviator [Pa]; strain
    /// control: an axial strain [-].
    double amplitude = 25e3;
    double mean = 0.0;          ///< sine: x_mean (stress control only) [Pa]
    double load_fraction = 1.0; ///< semi_sine: t0/T, (0, 1]
    /// table: the phases φ_k (0 first, 1 last, increasing) and the targets x_k there.
    std::vector<double> phases, values;

    /// A table of (time, target) rows over one laboratory cycle, from time 0 to its period:
    /// the phases are the times over the last one, and `amplitude` half the targets' range.
    void set_table(const std::vector<std::vector<double>>& rows) {
        waveform = Waveform::table;
        phases.clear(), values.clear();
        for (const auto& r : rows) phases.push_back(r[0] / rows.back()[0]), values.push_back(r[1]);
        const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
        amplitude = 0.5 * (*hi - *lo);
    }
    /// The target (deviator [Pa] or axial strain) at phase `phase` of cycle `cycle` (from 0).
    double target(double phase, double cycle) const {
        constexpr double two_pi = 2.0 * std::numbers::pi;
        const double ramp = std::fmin(1.0, cycle + phase); // 0 to 1 over the first cycle
        switch (waveform) {
        case Waveform::semi_sine:
            return phase <= load_fraction
                       ? 0.5 * amplitude * (1.0 - std::cos(two_pi * phase / load_fraction))
                       : 0.0;
        case Waveform::sine:
            return mean * ramp + amplitude * std::sin(two_pi * phase);
        case Waveform::table: {
            const std::size_t k = static_cast<std::size_t>(
                std::upper_bound(phases.begin() + 1, phases.end() - 1, phase) - phases.begin());
            const double f = (phase - phases[k - 1]) / (phases[k] - phases[k - 1]);
            return values[k - 1] + f * (values[k] - values[k - 1]) - (1.0 - ramp) * values[0];
        }
        }
        return 0.0;
    }
    /// The cyclic amplitude, half the target's range (q_cyc or ε_cyc).
    double cyclic_amplitude() const {
        return waveform == Waveform::semi_sine ? 0.5 * amplitude : amplitude;
    }
    /// Stress control: the cyclic stress ratio CSR = q_cyc / (2 σ′3c); strain control: 0.
    double csr(double confining) const {
        return control == Control::stress ? cyclic_amplitude() / (2.0 * confining) : 0.0;
    }
};

const char* to_string(Control c);
const char* to_string(Waveform w);

} // namespace grainlab::lab
