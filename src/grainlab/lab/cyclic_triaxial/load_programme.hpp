#pragma once
// What a cyclic triaxial test asks of its platens over one cycle (docs/cyclic-triaxial.md):
// the deviator stress (stress control, the platens servo-controlled) or the axial strain
// (strain control, the platens moved), as a function of the phase φ = t/T ∈ [0, 1):
//   semi_sine  x = (x0/2)(1 − cos 2πφ/f0) for φ ≤ f0, then 0 until the cycle's end (f0 = t0/T;
//              the intermittent semi-sine of the embankment-fill study, 2020, its eq. 3;
//              f0 = 1 is the continuous haversine from 0 to x0);
//   sine       x = x_mean + x_cyc sin 2πφ (two-way about x_mean, reached over the first
//              cycle; strain control: about the consolidated state).

#include <cmath>
#include <numbers>

namespace grainlab::lab {

enum class Control { stress, strain };
enum class Waveform { semi_sine, sine };

struct LoadProgramme {
    Control control = Control::stress;
    Waveform waveform = Waveform::semi_sine;
    /// semi_sine: the peak x0; sine: x_cyc. Stress control: a deviator [Pa]; strain
    /// control: an axial strain [-].
    double amplitude = 25e3;
    double mean = 0.0;          ///< sine: x_mean (stress control only) [Pa]
    double load_fraction = 1.0; ///< semi_sine: t0/T, (0, 1]

    /// The target (deviator [Pa] or axial strain) at phase `phase` of cycle `cycle` (from 0).
    double target(double phase, double cycle) const {
        constexpr double two_pi = 2.0 * std::numbers::pi;
        if (waveform == Waveform::semi_sine)
            return phase <= load_fraction
                       ? 0.5 * amplitude * (1.0 - std::cos(two_pi * phase / load_fraction))
                       : 0.0;
        return mean * std::fmin(1.0, cycle + phase) + amplitude * std::sin(two_pi * phase);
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
