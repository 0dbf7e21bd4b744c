#include "grainlab/prep/gradation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace grainlab::prep {

namespace {
/// Simpson's rule in log(d) over [lo, hi]: smooth for the power laws of the distributions.
template <class F>
double integrate_log(double lo, double hi, F f) {
    constexpr int n = 256; // even
    const double a = std::log(lo), b = std::log(hi), h = (b - a) / n;
    double s = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double d = std::exp(a + i * h);
        const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        s += w * f(d) * d;
    }
    return s * h / 3.0;
}

/// Diameter at which a non-decreasing function of diameter reaches `target` (bisection).
template <class F>
double invert(double lo, double hi, double target, F f) {
    for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) < target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}
} // namespace

Gradation::Gradation(std::vector<SizeRange> ranges, WithinRange within, double gauss_sigma)
    : ranges_(std::move(ranges)), within_(within), gauss_sigma_(gauss_sigma) {
    std::sort(ranges_.begin(), ranges_.end(),
              [](const SizeRange& a, const SizeRange& b) { return a.d_lo < b.d_lo; });
}

double Gradation::number_density(std::size_t k, double d) const {
    const SizeRange& r = ranges_[k];
    switch (within_) {
    case WithinRange::uniform_diameter:
        return 1.0;
    case WithinRange::uniform_volume:
        return 1.0 / (d * d * d);
    case WithinRange::gaussian: {
        const double m = 0.5 * (r.d_lo + r.d_hi), s = gauss_sigma_ * (r.d_hi - r.d_lo);
        return std::exp(-0.5 * (d - m) * (d - m) / (s * s));
    }
    }
    return 1.0;
}

double Gradation::range_mass_below(std::size_t k, double d) const {
    const SizeRange& r = ranges_[k];
    if (d <= r.d_lo) return 0.0;
    if (d >= r.d_hi) return 1.0;
    auto mass = [&](double x) { return number_density(k, x) * x * x * x; };
    return integrate_log(r.d_lo, d, mass) / integrate_log(r.d_lo, r.d_hi, mass);
}

double Gradation::passing(double d) const {
    double p = 0.0;
    for (std::size_t k = 0; k < ranges_.size(); ++k)
        p += ranges_[k].fraction * range_mass_below(k, d);
    return std::clamp(p, 0.0, 1.0);
}

double Gradation::size_at(double fraction) const {
    return invert(d_min(), d_max(), fraction, [&](double d) { return passing(d); });
}

GradingStats Gradation::stats() const {
    return {size_at(0.1), size_at(0.3), size_at(0.5), size_at(0.6)};
}

double Gradation::number_moment(std::size_t k, int p) const {
    const SizeRange& r = ranges_[k];
    if (r.d_hi <= r.d_lo) return std::pow(r.d_lo, p);
    auto n = [&](double x) { return number_density(k, x); };
    auto np = [&](double x) { return number_density(k, x) * std::pow(x, p); };
    return integrate_log(r.d_lo, r.d_hi, np) / integrate_log(r.d_lo, r.d_hi, n);
}

double Gradation::mean_volume(std::size_t k) const {
    return std::numbers::pi / 6.0 * number_moment(k, 3);
}

double Gradation::expected_count(double solid_volume) const {
    double n = 0.0;
    for (std::size_t k = 0; k < ranges_.size(); ++k)
        n += ranges_[k].fraction * solid_volume / mean_volume(k);
    return n;
}

double Gradation::draw(std::size_t k, math::Random& rng) const {
    const SizeRange& r = ranges_[k];
    if (r.d_hi <= r.d_lo) return r.d_lo;
    switch (within_) {
    case WithinRange::uniform_diameter:
        return rng.uniform(r.d_lo, r.d_hi);
    case WithinRange::uniform_volume: {
        // Number density ∝ d⁻³: inverse of its cumulative distribution.
        const double a = 1.0 / (r.d_lo * r.d_lo), b = 1.0 / (r.d_hi * r.d_hi);
        return 1.0 / std::sqrt(a - rng.uniform() * (a - b));
    }
    case WithinRange::gaussian: {
        const double m = 0.5 * (r.d_lo + r.d_hi), s = gauss_sigma_ * (r.d_hi - r.d_lo);
        for (;;) { // truncated: redraw outside the range
            const double d = m + s * rng.normal();
            if (d >= r.d_lo && d <= r.d_hi) return d;
        }
    }
    }
    return r.d_lo;
}

double passing_of_sizes(const std::vector<double>& diameters, double d) {
    double below = 0.0, total = 0.0;
    for (double x : diameters) {
        const double m = x * x * x;
        total += m;
        if (x < d) below += m;
    }
    return total > 0.0 ? below / total : 0.0;
}

GradingStats stats_of_sizes(std::vector<double> diameters) {
    std::sort(diameters.begin(), diameters.end());
    std::vector<double> cum(diameters.size());
    double total = 0.0;
    for (std::size_t i = 0; i < diameters.size(); ++i)
        total += diameters[i] * diameters[i] * diameters[i], cum[i] = total;
    auto at = [&](double f) {
        // Smallest size whose cumulative mass reaches the fraction.
        const auto it = std::lower_bound(cum.begin(), cum.end(), f * total);
        return diameters.empty()
                   ? 0.0
                   : diameters[std::min<std::size_t>(it - cum.begin(), diameters.size() - 1)];
    };
    return {at(0.1), at(0.3), at(0.5), at(0.6)};
}

const char* to_string(WithinRange w) {
    switch (w) {
    case WithinRange::uniform_diameter:
        return "uniform_diameter";
    case WithinRange::uniform_volume:
        return "uniform_volume";
    case WithinRange::gaussian:
        return "gaussian";
    }
    return "?";
}

} // namespace grainlab::prep
