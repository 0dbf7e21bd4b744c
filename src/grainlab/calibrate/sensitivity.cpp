#include "grainlab/calibrate/sensitivity.hpp"

#include <cmath>

namespace grainlab::calibrate {

namespace {
/// The normalised distance between two samples of a target (a missing value counts 1).
double distance(const std::vector<double>& a, const std::vector<double>& b,
                const std::vector<double>& scale) {
    double sum = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const double e =
            std::isfinite(a[i]) && std::isfinite(b[i]) ? (b[i] - a[i]) / scale[i] : 1.0;
        sum += e * e;
    }
    return a.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(a.size()));
}
} // namespace

std::vector<std::vector<Effect>>
morris_effects(const MorrisDesign& d, std::size_t parameters, const std::vector<Target>& targets,
               const std::vector<std::vector<std::vector<double>>>& samples) {
    const std::size_t per = parameters + 1, r = d.points.size() / per;
    std::vector<std::vector<Effect>> out(targets.size(), std::vector<Effect>(parameters));
    for (std::size_t t = 0; t < targets.size(); ++t) {
        std::vector<double> scale = targets[t].scales();
        if (!targets[t].is_curve() && !targets[t].value) {
            double mean = 0.0;
            for (const auto& s : samples)
                mean += std::abs(s[t][0]) / static_cast<double>(samples.size());
            scale = {mean > 0.0 ? mean : 1.0};
        }
        std::vector<std::vector<double>> effects(parameters);
        for (std::size_t j = 0; j < r; ++j)
            for (std::size_t s = 0; s < parameters; ++s) {
                const std::size_t a = j * per + s, b = a + 1;
                const double step = d.points[b][d.changed[j * parameters + s]] -
                                    d.points[a][d.changed[j * parameters + s]];
                const double ee =
                    targets[t].is_curve()
                        ? distance(samples[a][t], samples[b][t], scale) / std::abs(step)
                        : (samples[b][t][0] - samples[a][t][0]) / scale[0] / step;
                effects[d.changed[j * parameters + s]].push_back(ee);
            }
        for (std::size_t p = 0; p < parameters; ++p) {
            const std::vector<double>& e = effects[p];
            const auto n = static_cast<double>(e.size());
            double mean = 0.0, mean_abs = 0.0;
            for (const double v : e) mean += v / n, mean_abs += std::abs(v) / n;
            double var = 0.0, var_abs = 0.0;
            for (const double v : e) {
                var += (v - mean) * (v - mean);
                var_abs += (std::abs(v) - mean_abs) * (std::abs(v) - mean_abs);
            }
            const double dof = n > 1.0 ? n - 1.0 : 1.0;
            out[t][p] = {mean_abs, std::sqrt(var / dof), std::sqrt(var_abs / dof / n)};
        }
    }
    return out;
}

} // namespace grainlab::calibrate
