#include "grainlab/engine/contact_model.hpp"

#include "grainlab/engine/errors.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>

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

double hertz_damping(double restitution) {
    const double log_e = std::log(restitution);
    const double beta = log_e / std::sqrt(log_e * log_e + std::numbers::pi * std::numbers::pi);
    return -2.0 * std::sqrt(5.0 / 6.0) * beta;
}

LinearConstants resolve_hertz(const HertzParams& h, double r1, double r2, double inv_m1,
                              double inv_m2, double overlap) {
    const double nu = h.poisson, e = h.youngs_modulus;
    // Both pieces of one material; a wall (r2 = 0) is rigid and adds no compliance.
    const double pieces = r2 > 0.0 ? 2.0 : 1.0;
    const double e_star = e / (pieces * (1.0 - nu * nu));
    const double g_star = e / (pieces * 2.0 * (2.0 - nu) * (1.0 + nu));
    const double r_star = r2 > 0.0 ? r1 * r2 / (r1 + r2) : r1;
    const double root = std::sqrt(r_star * (overlap > 0.0 ? overlap : 0.0));
    const double s_n = 2.0 * e_star * root, s_t = 8.0 * g_star * root;
    const double m_star = 1.0 / (inv_m1 + inv_m2);
    const double damp = h.damping >= 0.0 ? h.damping : hertz_damping(h.restitution);
    return {(4.0 / 3.0) * e_star * root,
            s_t,
            damp * std::sqrt(s_n * m_star),
            damp * std::sqrt(s_t * m_star),
            h.friction,
            1.0, // no attraction at the end of an impact (LIGGGHTS limitForce)
            0.0,
            0.0};
}

} // namespace grainlab::engine
