#pragma once
// The parts of a contact law evaluated beside the linear force (contact_model.hpp): the rolling
// resistance moment and the bonds (docs/contact-models.md). Branch-free (selects only) and
// inlined, so that the batch loops over contacts vectorise; the particle–wall contacts call the
// same functions one at a time.

#include "grainlab/math/vec3.hpp"

#include <cmath>

namespace grainlab::engine {

using math::Vec3;

/// Carries the stored shear force into the current contact plane (docs/contact-models.md): rotates
/// it by the rotation vector `tilt` (n_prev × n, the turn of the normal over the step) plus the
/// pair's twist about n, ½Δt(ω1+ω2)·n, as YADE's ScGeom::rotate does — but with the orthogonal
/// Cayley transform, so the magnitude is kept exactly — then drops the round-off normal part.
inline Vec3 follow_contact_plane(const Vec3& fs, const Vec3& tilt, const Vec3& n, double twist) {
    const Vec3 r = math::rotate_by(fs, tilt + twist * n);
    return r - math::dot(r, n) * n;
}

/// PFC rrlinear (docs/contact-models.md): M_r ← M_r − k_r Δθ_b, |M_r| ≤ `limit` = μ_r R̄ F_n. `mr`
/// is the stored moment on piece 2, already carried into the current contact plane, `bend` the
/// bending part of the relative rotation increment, `rate` that of the relative angular velocity;
/// updated in place. With a damper c_r > 0, Ai et al. (2011)'s type C adds the viscous moment
/// `damper` = −c_r ω_b while the spring holds (none at full mobilisation, docs/contact-models.md).
/// Returns the moment that acts on piece 2 (spring and damper) and, in `slipped`, the energy the
/// rolling slip dissipated (≥ 0): the mean moment's work over the slip part of the rotation, as for
/// friction.
inline Vec3 rolling_resistance(Vec3& mr, double kr, double limit, const Vec3& bend, double cr,
                               const Vec3& rate, double& slipped, Vec3& damper) {
    const Vec3 before = mr;
    mr -= kr * bend;
    const double m2 = math::norm2(mr);
    const bool slips = m2 > limit * limit;
    mr *= slips ? limit / std::sqrt(slips ? m2 : 1.0) : 1.0;
    const double inv_kr = 1.0 / (kr > 0.0 ? kr : 1.0);
    damper = (slips ? 0.0 : -cr) * rate;
    slipped = slips ? -0.5 * math::dot(before + mr, bend + (mr - before) * inv_kr) : 0.0;
    return mr + damper;
}

/// The rolling damper of Ai et al. (2011): c_r = η_r · 2√(I_r k_r), I_r the pair's moment of
/// inertia about the contact point, 1/I_r = 1/(I1 + m1R1²) + 1/(I2 + m2R2²) = (1/1.4)(1/(m1R1²) +
/// 1/(m2R2²)) for spheres; a wall (inv_m2 = 0) adds nothing.
inline double rolling_damper(double eta, double kr, double r1, double inv_m1, double r2,
                             double inv_m2) {
    const double inv_ir = (inv_m1 / (r1 * r1) + (r2 > 0.0 ? inv_m2 / (r2 * r2) : 0.0)) / 1.4;
    return eta > 0.0 ? 2.0 * eta * std::sqrt(kr / inv_ir) : 0.0;
}

/// Failure codes of a bond check: numbers, so that a batch of checks vectorises.
inline constexpr double bond_holds = 0.0, bond_fails_in_tension = 1.0, bond_fails_in_shear = 2.0;

/// Contact bond (docs/contact-models.md): the linear spring's elastic normal force `fn`
/// (compression positive) and shear force `fs` against the strengths T_F and S_F, tension first.
inline double contact_bond_check(double tensile_force, double shear_force, double fn,
                                 const Vec3& fs) {
    return -fn >= tensile_force                           ? bond_fails_in_tension
           : math::norm2(fs) >= shear_force * shear_force ? bond_fails_in_shear
                                                          : bond_holds;
}

/// What a parallel bond is made of (docs/contact-models.md): stiffnesses k̄nĀ, k̄sĀ, k̄nĪ, k̄sJ̄ (J̄ =
/// 2Ī), area, moment of inertia, radius, moment-contribution factor and strengths.
struct ParallelBondProps {
    double kn_a, ks_a, kn_i, ks_j;
    double area, inertia, radius, beta;
    double tensile, cohesion, tan_phi;
};

/// Parallel bond (docs/contact-models.md): increments the force F̄ = fn n + fs and the moment M̄ on
/// piece 2 (already carried into the current frame) by the relative displacement `du` of the
/// contact point and the relative rotation `dtheta` (piece 2 relative to 1), `n` the current
/// normal. Then compares the peripheral stresses with the strengths, tension first; returns the
/// code.
inline double parallel_bond_update(double& fn, Vec3& fs, Vec3& moment, const ParallelBondProps& p,
                                   const Vec3& n, const Vec3& du, const Vec3& dtheta) {
    const double dn = math::dot(du, n), rot_t = math::dot(dtheta, n); // opening positive
    const Vec3 ds = du - dn * n, rot_b = dtheta - rot_t * n;
    const double twist0 = math::dot(moment, n);
    fn -= p.kn_a * dn;
    fs -= p.ks_a * ds;
    const double mt = twist0 - p.ks_j * rot_t;
    const Vec3 mb = (moment - twist0 * n) - p.kn_i * rot_b;
    moment = mt * n + mb;

    const double rb = p.beta * p.radius;
    const double sigma_n = -fn / p.area; // tension positive
    const double sigma = sigma_n + rb * std::sqrt(math::norm2(mb)) / p.inertia;
    const double tau =
        std::sqrt(math::norm2(fs)) / p.area + rb * (mt < 0.0 ? -mt : mt) / (2.0 * p.inertia);
    // Mohr–Coulomb with the tension cut-off: compression raises the shear strength.
    const double tau_c = p.cohesion - (sigma_n < p.tensile ? sigma_n : p.tensile) * p.tan_phi;
    return sigma >= p.tensile ? bond_fails_in_tension
           : tau >= tau_c     ? bond_fails_in_shear
                              : bond_holds;
}

/// Strain energy of a parallel bond, ½[F̄n²/(k̄nĀ) + |F̄s|²/(k̄sĀ) + M̄t²/(k̄sJ̄) + |M̄b|²/(k̄nĪ)]
/// (docs/contact-models.md); a zero stiffness contributes nothing.
inline double parallel_bond_energy(double fn, const Vec3& fs, const Vec3& moment,
                                   const ParallelBondProps& p, const Vec3& n) {
    const double twist = math::dot(moment, n);
    const Vec3 bend = moment - twist * n;
    auto part = [](double x2, double k) { return k > 0.0 ? x2 / (k > 0.0 ? k : 1.0) : 0.0; };
    return 0.5 * (part(fn * fn, p.kn_a) + part(math::norm2(fs), p.ks_a) +
                  part(twist * twist, p.ks_j) + part(math::norm2(bend), p.kn_i));
}

} // namespace grainlab::engine
