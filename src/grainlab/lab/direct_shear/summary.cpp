#include "grainlab/lab/direct_shear/summary.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/lab/line_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace grainlab::lab {

ShearSummary summarise(const std::vector<ShearRow>& history, const DirectShearSpec& spec,
                       const ShearOutcome& o) {
    ShearSummary s;
    s.normal_stress = spec.normal_stress;
    s.control = to_string(spec.control);
    s.consolidated = o.consolidated;
    s.sphere_porosity_consolidated = o.sphere_porosity_consolidated;
    s.contacts_consolidated = o.contacts_consolidated;
    s.worst_normal_error = o.worst_normal_error;
    s.max_inertial_number = o.max_inertial_number;
    std::vector<const ShearRow*> rows;
    for (const auto& r : history)
        if (r.stage == "shear") rows.push_back(&r);
    if (rows.empty()) return s;
    const auto friction = [](double tau, double sigma) {
        return sigma > 0.0 ? std::atan(tau / sigma) * 180.0 / std::numbers::pi : 0.0;
    };
    const ShearRow* peak = *std::max_element(
        rows.begin(), rows.end(), [](auto a, auto b) { return a->shear_stress < b->shear_stress; });
    s.peak_shear_stress = peak->shear_stress;
    s.displacement_at_peak = peak->displacement;
    s.normal_stress_at_peak = peak->normal_stress;
    s.friction_peak_deg = friction(peak->shear_stress, peak->normal_stress);
    const double end = rows.back()->displacement;
    const double from = end - spec.residual_window * spec.max_displacement;
    double tau = 0.0, sigma = 0.0;
    int n = 0;
    for (const ShearRow* r : rows)
        if (r->displacement >= from - 1e-12) tau += r->shear_stress, sigma += r->normal_stress, ++n;
    s.residual_shear_stress = tau / n;
    s.residual_normal_stress = sigma / n;
    s.friction_residual_deg = friction(s.residual_shear_stress, s.residual_normal_stress);
    // dδv/dδh: least-squares slope over ±window around each row.
    // At least three rows in each window, whatever the recording interval.
    const double half =
        std::fmax(spec.dilatancy_window * spec.max_displacement, 1.5 * spec.record_displacement);
    s.max_dilatancy_rate = -std::numeric_limits<double>::infinity();
    std::vector<std::pair<double, double>> window;
    for (const ShearRow* c : rows) {
        window.clear();
        for (const ShearRow* r : rows)
            if (std::fabs(r->displacement - c->displacement) <= half + 1e-12)
                window.push_back({r->displacement, r->vertical_displacement});
        const Line l = least_squares_line(window);
        if (window.size() >= 3 && l.valid)
            s.max_dilatancy_rate = std::fmax(s.max_dilatancy_rate, l.slope);
    }
    if (!std::isfinite(s.max_dilatancy_rate)) s.max_dilatancy_rate = 0.0;
    s.max_dilatancy_deg = std::atan(s.max_dilatancy_rate) * 180.0 / std::numbers::pi;
    s.final_vertical_displacement = rows.back()->vertical_displacement;
    s.contacts_final = rows.back()->contacts;
    if (s.contacts_consolidated > 0)
        s.contact_change =
            (static_cast<double>(s.contacts_final) - static_cast<double>(s.contacts_consolidated)) /
            static_cast<double>(s.contacts_consolidated);
    return s;
}

MohrCoulomb fit_shear_envelope(const std::vector<ShearSummary>& tests, bool residual) {
    std::vector<std::pair<double, double>> pts; // (σ_n, τ)
    for (const auto& t : tests)
        pts.push_back(residual ? std::pair{t.residual_normal_stress, t.residual_shear_stress}
                               : std::pair{t.normal_stress_at_peak, t.peak_shear_stress});
    if (tests.size() < 2)
        throw SetupError("a Mohr–Coulomb envelope needs at least two normal stresses");
    const Line l = least_squares_line(pts);
    MohrCoulomb mc;
    mc.friction_deg = std::atan(l.slope) * 180.0 / std::numbers::pi;
    mc.cohesion = l.intercept;
    mc.r2 = l.r2;
    return mc;
}

} // namespace grainlab::lab
