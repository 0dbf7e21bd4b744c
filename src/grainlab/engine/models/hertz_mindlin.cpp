#include "grainlab/engine/models/hertz_mindlin.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/engine/models/require.hpp"

#include <cmath>
#include <fmt/format.h>

namespace grainlab::engine {

namespace {
/// One impact of the scaled Hertz–Tsuji law with no tension: s'' = min(0, −s^{3/2} − a s^{1/4} s')
/// from s = 0, s' = 1, where s = δ/δ₀, τ = t v₀/δ₀ with δ₀ = (m* v₀²/K)^{2/5}, K = (4/3)E*√R*, and
/// a = √(3/2)·2√(5/6)β = √5 β (the dashpot γ√(S_n m*) with S_n = (3/2)Kδ^{1/2}). Returns the
/// rebound speed −s' when the pieces part (s back to 0, or the force reaching zero, after which
/// it stays zero since the spring falls faster than the dashpot). Classical RK4 in τ.
double scaled_hertz_rebound(double a) {
    auto accel = [a](double s, double v) {
        const double root = std::sqrt(s > 0.0 ? s : 0.0);
        const double f = -s * root - a * std::sqrt(root) * v;
        return f < 0.0 ? f : 0.0;
    };
    const double h = 2e-4;
    double s = 0.0, v = 1.0;
    for (int step = 0; step < 1000000; ++step) {
        const double k1s = v, k1v = accel(s, v);
        const double k2s = v + 0.5 * h * k1v, k2v = accel(s + 0.5 * h * k1s, k2s);
        const double k3s = v + 0.5 * h * k2v, k3v = accel(s + 0.5 * h * k2s, k3s);
        const double k4s = v + h * k3v, k4v = accel(s + h * k3s, k4s);
        const double s_next = s + h / 6.0 * (k1s + 2.0 * k2s + 2.0 * k3s + k4s);
        const double v_next = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        if (s_next <= 0.0) { // parted within the step: the speed where s crosses 0, linearly
            const double w = s / (s - s_next);
            return -(v + w * (v_next - v));
        }
        if (v_next < 0.0 && accel(s_next, v_next) == 0.0) return -v_next; // the force let go
        s = s_next, v = v_next;
    }
    return 0.0; // did not part: critically damped in the limit
}
} // namespace

double hertz_restitution(double damping_ratio) {
    return scaled_hertz_rebound(std::sqrt(5.0) * damping_ratio);
}

double hertz_damping_ratio(double restitution) {
    if (restitution >= 1.0) return 0.0;
    double lo = 0.0, hi = 1.0; // e(β) falls from 1 at β = 0; e(1) ≈ 0.07
    while (hertz_restitution(hi) > restitution) lo = hi, hi *= 2.0;
    while (hi - lo > 1e-9 * hi) {
        const double mid = 0.5 * (lo + hi);
        (hertz_restitution(mid) > restitution ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

void HertzParams::derive() {
    const double beta = damping_ratio >= 0.0 ? damping_ratio : hertz_damping_ratio(restitution);
    damping = 2.0 * std::sqrt(5.0 / 6.0) * beta;
    // docs/contact-models.md: 1/E* = Σ(1 − ν²)/E, 1/G* = Σ 2(2 − ν)(1 + ν)/E over the two pieces.
    auto e_part = [](double e, double nu) { return (1.0 - nu * nu) / e; };
    auto g_part = [](double e, double nu) { return 2.0 * (2.0 - nu) * (1.0 + nu) / e; };
    const double e1 = e_part(youngs_modulus, poisson), g1 = g_part(youngs_modulus, poisson);
    const bool other = youngs_modulus_2 > 0.0;
    const double e2 = other ? e_part(youngs_modulus_2, poisson_2) : e1;
    const double g2 = other ? g_part(youngs_modulus_2, poisson_2) : g1;
    e_star_pair = 1.0 / (e1 + e2), g_star_pair = 1.0 / (g1 + g2);
    e_star_wall = 1.0 / (e1 + (other ? e2 : 0.0)); // without its constants a wall is rigid
    g_star_wall = 1.0 / (g1 + (other ? g2 : 0.0));
}

LinearConstants resolve_hertz(const HertzParams& h, double r1, double r2, double inv_m1,
                              double inv_m2, double overlap) {
    const bool wall = r2 <= 0.0;
    const double e_star = wall ? h.e_star_wall : h.e_star_pair;
    const double g_star = wall ? h.g_star_wall : h.g_star_pair;
    const double r_star = wall ? r1 : r1 * r2 / (r1 + r2);
    const double root = std::sqrt(r_star * (overlap > 0.0 ? overlap : 0.0));
    const double s_n = 2.0 * e_star * root, s_t = 8.0 * g_star * root;
    const double m_star = 1.0 / (inv_m1 + inv_m2);
    return {(4.0 / 3.0) * e_star * root,
            s_t,
            h.damping * std::sqrt(s_n * m_star),
            h.damping * std::sqrt(s_t * m_star),
            h.friction,
            1.0, // no attraction at the end of an impact (LIGGGHTS limitForce)
            1.0, // Coulomb on the whole normal force, as LIGGGHTS
            0.0,
            1.0}; // the shear dashpot gives way to friction (as LIGGGHTS caps it)
}

void validate(const HertzParams& h, const std::string& where) {
    require_range(where, "youngs_modulus", h.youngs_modulus, 0.0, true, "> 0 Pa");
    require_range(where, "poisson", h.poisson, 0.0, false, "[0, 0.5)");
    require_at_most(where, "poisson", h.poisson, 0.5, true, "[0, 0.5)");
    require_range(where, "restitution", h.restitution, 0.0, true, "(0, 1]");
    require_at_most(where, "restitution", h.restitution, 1.0, false, "(0, 1]");
    require_at_most(where, "damping_ratio", h.damping_ratio, 1.0, true, "[0, 1)");
    if (h.youngs_modulus_2 != 0.0) {
        require_range(where, "youngs_modulus_2", h.youngs_modulus_2, 0.0, true, "> 0 Pa");
        require_range(where, "poisson_2", h.poisson_2, 0.0, false, "[0, 0.5)");
        require_at_most(where, "poisson_2", h.poisson_2, 0.5, true, "[0, 0.5)");
    }
    require_range(where, "friction", h.friction, 0.0, false, ">= 0");
}

} // namespace grainlab::engine
