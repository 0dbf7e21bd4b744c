#include "grainlab/engine/contact_model.hpp"

#include "grainlab/base/errors.hpp"

#include <cmath>
#include <fmt/format.h>

namespace grainlab::engine {

namespace {
void require_range(const std::string& where, const char* key, double v, double lo, bool lo_open,
                   const char* range) {
    const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo);
    if (!ok) throw SetupError(fmt::format("{}: {} = {}; accepted range: {}", where, key, v, range));
}
void require_at_most(const std::string& where, const char* key, double v, double hi, bool hi_open,
                     const char* range) {
    if (hi_open ? !(v < hi) : !(v <= hi))
        throw SetupError(fmt::format("{}: {} = {}; accepted range: {}", where, key, v, range));
}
} // namespace

void LinearParams::validate(const std::string& where) const {
    if (stiffness == StiffnessMethod::direct) {
        require_range(where, "kn", kn, 0.0, true, "> 0 N/m");
        require_range(where, "ks", ks, 0.0, false, ">= 0 N/m");
    } else {
        require_range(where, "emod", emod, 0.0, true, "> 0 Pa");
        require_range(where, "kratio", kratio, 0.0, true, "> 0");
    }
    require_range(where, "friction", friction, 0.0, false, ">= 0");
    require_range(where, "damp_normal", damp_normal, 0.0, false, ">= 0 (critical-damping ratio)");
    require_range(where, "damp_shear", damp_shear, 0.0, false, ">= 0 (critical-damping ratio)");
    require_range(where, "visc_normal", visc_normal, 0.0, false, ">= 0 N s/m");
    require_range(where, "visc_shear", visc_shear, 0.0, false, ">= 0 N s/m");
}

ContactModel ContactModel::rolling_linear(const LinearParams& p, double rolling_friction) {
    ContactModel m(p);
    m.kind = ModelKind::rolling_linear;
    m.rolling.friction = rolling_friction;
    return m;
}

ContactModel ContactModel::hertz_mindlin(const HertzParams& h) {
    ContactModel m;
    m.kind = ModelKind::hertz_mindlin;
    m.hertz = h;
    return m;
}

ContactModel ContactModel::linear_contact_bond(const LinearParams& p, const ContactBondParams& b) {
    ContactModel m(p);
    m.kind = ModelKind::contact_bond;
    m.contact_bond = b;
    return m;
}

ContactModel ContactModel::linear_parallel_bond(const LinearParams& p,
                                                const ParallelBondParams& b) {
    ContactModel m(p);
    m.kind = ModelKind::parallel_bond;
    m.parallel_bond = b;
    return m;
}

const char* ContactModel::name() const {
    switch (kind) {
    case ModelKind::linear:
        return "linear";
    case ModelKind::rolling_linear:
        return "rrlinear";
    case ModelKind::hertz_mindlin:
        return "hertz";
    case ModelKind::contact_bond:
        return "linearcbond";
    case ModelKind::parallel_bond:
        return "linearpbond";
    }
    return "?";
}

void ContactModel::validate(const std::string& where) const {
    if (kind != ModelKind::hertz_mindlin) linear.validate(where);
    switch (kind) {
    case ModelKind::linear:
        break;
    case ModelKind::rolling_linear:
        require_range(where, "rolling_friction", rolling.friction, 0.0, false, ">= 0");
        require_range(where, "rolling_damping", rolling.damping, 0.0, false, "[0, 1]");
        require_at_most(where, "rolling_damping", rolling.damping, 1.0, false, "[0, 1]");
        if (linear.ks <= 0.0 && linear.stiffness == StiffnessMethod::direct)
            throw SetupError(fmt::format(
                "{}: rrlinear needs ks > 0 (its rolling stiffness is ks R̄²); accepted range: > 0 "
                "N/m",
                where));
        break;
    case ModelKind::hertz_mindlin:
        require_range(where, "youngs_modulus", hertz.youngs_modulus, 0.0, true, "> 0 Pa");
        require_range(where, "poisson", hertz.poisson, 0.0, false, "[0, 0.5)");
        require_at_most(where, "poisson", hertz.poisson, 0.5, true, "[0, 0.5)");
        require_range(where, "restitution", hertz.restitution, 0.0, true, "(0, 1]");
        require_at_most(where, "restitution", hertz.restitution, 1.0, false, "(0, 1]");
        require_at_most(where, "damping_ratio", hertz.damping_ratio, 1.0, true, "[0, 1)");
        if (hertz.youngs_modulus_2 != 0.0) {
            require_range(where, "youngs_modulus_2", hertz.youngs_modulus_2, 0.0, true, "> 0 Pa");
            require_range(where, "poisson_2", hertz.poisson_2, 0.0, false, "[0, 0.5)");
            require_at_most(where, "poisson_2", hertz.poisson_2, 0.5, true, "[0, 0.5)");
        }
        require_range(where, "friction", hertz.friction, 0.0, false, ">= 0");
        break;
    case ModelKind::contact_bond:
        require_range(where, "bond_tensile", contact_bond.tensile, 0.0, true,
                      contact_bond.unit == ContactBondParams::Unit::force ? "> 0 N" : "> 0 Pa");
        require_range(where, "bond_shear", contact_bond.shear, 0.0, true,
                      contact_bond.unit == ContactBondParams::Unit::force ? "> 0 N" : "> 0 Pa");
        break;
    case ModelKind::parallel_bond: {
        const ParallelBondParams& b = parallel_bond;
        require_range(where, "pb_radius_multiplier", b.radius_multiplier, 0.0, true, "> 0");
        if (b.stiffness == StiffnessMethod::direct) {
            require_range(where, "pb_kn", b.kn, 0.0, true, "> 0 Pa/m");
            require_range(where, "pb_ks", b.ks, 0.0, false, ">= 0 Pa/m");
        } else {
            require_range(where, "pb_emod", b.emod, 0.0, true, "> 0 Pa");
            require_range(where, "pb_kratio", b.kratio, 0.0, true, "> 0");
        }
        require_range(where, "pb_tensile", b.tensile, 0.0, true, "> 0 Pa");
        require_range(where, "pb_cohesion", b.cohesion, 0.0, true, "> 0 Pa");
        require_range(where, "pb_friction_angle", b.friction_angle, 0.0, false, "[0, 90) degrees");
        require_at_most(where, "pb_friction_angle", b.friction_angle, 90.0, true,
                        "[0, 90) degrees");
        require_range(where, "pb_moment_factor", b.moment_factor, 0.0, false, "[0, 1]");
        require_at_most(where, "pb_moment_factor", b.moment_factor, 1.0, false, "[0, 1]");
        break;
    }
    }
}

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
    // physics.md §7: 1/E* = Σ(1 − ν²)/E, 1/G* = Σ 2(2 − ν)(1 + ν)/E over the two pieces.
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

} // namespace grainlab::engine
