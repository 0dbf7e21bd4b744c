#include "grainlab/prep/packing_limits.hpp"

#include <cmath>

namespace grainlab::prep {

double gradation_number_moment(const Gradation& g, int p) {
    // Number share of range k ∝ its mass fraction / its mean particle volume.
    double sum_w = 0.0, sum = 0.0;
    for (std::size_t k = 0; k < g.ranges().size(); ++k) {
        const double w = g.ranges()[k].fraction / g.mean_volume(k);
        sum_w += w;
        sum += w * g.number_moment(k, p);
    }
    return sum / sum_w;
}

PorosityLimits porosity_limits(const Gradation& g) {
    const double m1 = gradation_number_moment(g, 1), m2 = gradation_number_moment(g, 2),
                 m3 = gradation_number_moment(g, 3);
    const double var = std::fmax(0.0, m2 - m1 * m1), sd = std::sqrt(var);
    PorosityLimits out;
    out.polydispersity = sd / m1;
    out.skewness = sd > 0.0 ? (m3 - 3.0 * m1 * m2 + 2.0 * m1 * m1 * m1) / (sd * sd * sd) : 0.0;
    const double d = out.polydispersity;
    const double phi_rcp = 0.634 + 0.0658 * d + 0.0857 * out.skewness * d * d;
    out.densest = 1.0 - phi_rcp;
    // Polydispersity densifies close packings much more than loose ones; the loosest stable
    // random packing is taken as the monodisperse one, or just above the densest estimate.
    out.loosest = std::fmax(1.0 - 0.555, out.densest + 0.02);
    return out;
}

} // namespace grainlab::prep
