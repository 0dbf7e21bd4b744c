#pragma once
// The parts of a contact law evaluated after the linear force (contact_model.hpp): the rolling
// resistance moment (physics.md §6.1) and the bonds (§4, §5). Scalar and inlined; only the
// contacts that have them pay for them.

#include "grainlab/engine/bonds.hpp"
#include "grainlab/math/vec3.hpp"

#include <cmath>

namespace grainlab::engine {

using math::Vec3;

/// Relative rotation increment Δθ = (ω2 − ω1)Δt split into twist (along n) and bend.
struct RotationIncrement {
    double twist;
    Vec3 bend;
};
inline RotationIncrement split_rotation(const Vec3& dtheta, const Vec3& n) {
    const double t = math::dot(dtheta, n);
    return {t, dtheta - t * n};
}

/// PFC rrlinear (physics.md §6.1): M_r ← M_r − k_r Δθ_b, |M_r| ≤ μ_r R̄ F_n. `mr` is the stored
/// moment on piece 2, already carried into the current contact plane; updated in place.
/// Returns the energy the rolling slip dissipated in this increment (≥ 0).
inline double rolling_resistance(Vec3& mr, double kr, double limit, const Vec3& dtheta_bend) {
    const Vec3 before = mr;
    mr -= kr * dtheta_bend;
    const double m2 = math::norm2(mr);
    if (m2 <= limit * limit) return 0.0;
    mr *= limit / std::sqrt(m2);
    // Work of the mean moment over the slip part of the rotation (as for friction, §3.3).
    const Vec3 slip = dtheta_bend + (mr - before) * (1.0 / kr);
    return -0.5 * math::dot(before + mr, slip);
}

enum class BondCheck { holds, tension, shear };

/// Contact bond (§4): the linear spring's elastic normal force `fn` (compression positive) and
/// shear force `fs` against the bond's strengths; tension is checked first.
inline BondCheck contact_bond_check(const Bond& b, double fn, const Vec3& fs) {
    if (-fn >= b.tensile_force) return BondCheck::tension;
    if (math::norm2(fs) >= b.shear_force * b.shear_force) return BondCheck::shear;
    return BondCheck::holds;
}

/// Parallel bond (§5.3–5.4): increments the bond force and moment by the relative displacement
/// `du` of the contact point and the relative rotation `dtheta` (both piece 2 relative to 1),
/// with `n` the current normal; F̄s and M̄ were carried into the current frame by the caller.
/// Then compares the peripheral stresses with the strengths, tension first.
inline BondCheck parallel_bond_step(Bond& b, const Vec3& n, const Vec3& du, const Vec3& dtheta) {
    const double dn = math::dot(du, n); // opening positive
    const Vec3 ds = du - dn * n;
    const RotationIncrement rot = split_rotation(dtheta, n);
    const double polar = 2.0 * b.inertia; // J̄
    b.force_n -= b.kn * b.area * dn;
    b.force_s -= (b.ks * b.area) * ds;
    double twist = math::dot(b.moment, n) - b.ks * polar * rot.twist;
    const Vec3 bend = (b.moment - math::dot(b.moment, n) * n) - (b.kn * b.inertia) * rot.bend;
    b.moment = twist * n + bend;

    const double sigma_n = -b.force_n / b.area; // tension positive
    const double sigma = sigma_n + b.moment_factor * math::norm(bend) * b.radius / b.inertia;
    const double tau =
        math::norm(b.force_s) / b.area + b.moment_factor * std::fabs(twist) * b.radius / polar;
    if (sigma >= b.tensile) return BondCheck::tension;
    // Mohr–Coulomb with the tension cut-off: compression raises the shear strength.
    const double tau_c = b.cohesion - (sigma_n < b.tensile ? sigma_n : b.tensile) * b.tan_friction;
    if (tau >= tau_c) return BondCheck::shear;
    return BondCheck::holds;
}

} // namespace grainlab::engine
