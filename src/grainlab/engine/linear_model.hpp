#pragma once
// PFC's linear contact model (docs/contact-models.md): springs kn, ks (given directly or from an
// effective modulus by the deformability method, docs/contact-models.md), Coulomb friction,
// optional normal and shear dashpots (docs/contact-models.md), incremental shear force. A plain
// value type: the force law below is inlined into the contact loops, never called through a
// pointer.

#include "grainlab/math/vec3.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace grainlab::engine {

using math::Vec3;

enum class StiffnessMethod {
    direct,       ///< kn, ks in N/m
    deformability ///< kn = A E*/L, ks = kn/kratio (PFC `contact method deformability`)
};

/// PFC dp_mode 0–3 (docs/contact-models.md): whether the normal dashpot may pull the pieces
/// together (no_tension, both) and whether the shear dashpot gives way to friction (slip_cut,
/// both): it is removed while the contact slides, and no step's total tangential force exceeds the
/// Coulomb limit (PFC's mode 2 removes it while sliding only, so a sticking step may exceed the
/// limit). With full and no_tension the shear dashpot acts on top of the limit, as in PFC.
enum class DashpotMode { full, no_tension, slip_cut, both };
/// The modes' names in scenarios, in the enum's order (PFC's dp_mode 0–3).
inline constexpr const char* dashpot_mode_names[] = {"full", "no_tension", "slip_cut", "both"};
/// The mode of one of those names (the readers accept no other); slip_cut for any other.
inline DashpotMode dashpot_mode_named(const std::string& name) {
    for (int k = 0; k < 4; ++k)
        if (name == dashpot_mode_names[k]) return static_cast<DashpotMode>(k);
    return DashpotMode::slip_cut;
}

/// Which normal force bounds the shear force. PFC applies μ to the elastic normal force;
/// LIGGGHTS and LAMMPS to |elastic + viscous| (used by the peer benchmark).
enum class SlipLimit { elastic, elastic_plus_viscous };

struct LinearParams {
    StiffnessMethod stiffness = StiffnessMethod::direct;
    double kn = 0.0;     ///< normal stiffness [N/m] (direct)
    double ks = 0.0;     ///< shear stiffness [N/m] (direct)
    double emod = 0.0;   ///< effective modulus E* [Pa] (deformability)
    double kratio = 0.0; ///< kn/ks [-] (deformability)
    double friction = 0.0;
    double damp_normal = 0.0; ///< normal critical-damping ratio β_n (PFC dp_nratio)
    double damp_shear = 0.0;  ///< shear critical-damping ratio β_s (PFC dp_sratio)
    double visc_normal = 0.0; ///< absolute normal dashpot coefficient [N s/m], added to β_n's
    double visc_shear = 0.0;  ///< absolute shear dashpot coefficient [N s/m], added to β_s's
    DashpotMode dashpot_mode = DashpotMode::slip_cut;
    SlipLimit slip_limit = SlipLimit::elastic;

    static LinearParams from_stiffness(double kn, double ks, double friction) {
        LinearParams p;
        p.kn = kn, p.ks = ks, p.friction = friction;
        return p;
    }
    static LinearParams from_modulus(double emod, double kratio, double friction) {
        LinearParams p;
        p.stiffness = StiffnessMethod::deformability;
        p.emod = emod, p.kratio = kratio, p.friction = friction;
        return p;
    }

    /// Throws SetupError naming `where`, the parameter and its accepted range.
    void validate(const std::string& where) const;
};

/// The constants of one contact, resolved from the parameters and the pieces' sizes; the modes
/// are numbers so that a batch of contacts can be evaluated in SIMD lanes.
struct LinearConstants {
    double kn, ks, cn, cs;
    double friction;
    double no_tension;  ///< 1: the normal force never pulls (no_tension, both), 0: it may
    double limit_total; ///< 1: SlipLimit::elastic_plus_viscous, 0: elastic
    double bonded; ///< 1: an intact contact bond: tension carried, no slip (docs/contact-models.md)
    /// 1: the shear dashpot gives way to friction (slip_cut, both; Hertz), 0: it never does
    double shear_capped = 0.0;
};

/// Radii r1, r2 of the pieces; r2 = 0 stands for a wall (zero curvature). The dashpots use the
/// contact's inertial mass m_c = 1/(1/m1 + 1/m2), against a wall (1/m2 = 0) the body's mass.
inline LinearConstants resolve(const LinearParams& p, double r1, double r2, double inv_m1,
                               double inv_m2) {
    const bool no_tension =
        p.dashpot_mode == DashpotMode::no_tension || p.dashpot_mode == DashpotMode::both;
    const bool slip_cut =
        p.dashpot_mode == DashpotMode::slip_cut || p.dashpot_mode == DashpotMode::both;
    LinearConstants c{p.kn,
                      p.ks,
                      p.visc_normal,
                      p.visc_shear,
                      p.friction,
                      no_tension ? 1.0 : 0.0,
                      p.slip_limit == SlipLimit::elastic_plus_viscous ? 1.0 : 0.0,
                      0.0,
                      slip_cut ? 1.0 : 0.0};
    if (p.stiffness == StiffnessMethod::deformability) {
        // docs/contact-models.md: ball–ball A = π min(R)², L = R1 + R2; ball–wall A = π R1², L =
        // R1.
        const double r = r2 > 0.0 && r2 < r1 ? r2 : r1; // (not std::fmin: a libm call)
        const double len = r1 + r2;
        c.kn = std::numbers::pi * r * r * p.emod / len;
        c.ks = c.kn / p.kratio;
    }
    if (p.damp_normal > 0.0 || p.damp_shear > 0.0) {
        const double m_c = 1.0 / (inv_m1 + inv_m2);
        c.cn += 2.0 * p.damp_normal * std::sqrt(m_c * c.kn);
        c.cs += 2.0 * p.damp_shear * std::sqrt(m_c * c.ks);
    }
    return c;
}

/// Stiffness that sets the stability limit of a damped spring, k/s² with s = √(1+(gβ)²) − gβ:
/// the critical step is (2/ω) s. `gain` g is 1 for a dashpot on the half-step velocity (PFC's
/// updateEffectiveStiffness) and 2 for the on-step estimate v⁺ + ½(v⁺ − v⁻), which doubles the
/// velocity of the mode that goes unstable, the one that alternates every step
/// (docs/contact-models.md, "Stability with dashpots").
inline double effective_stiffness(double k, double c, double m_c, double gain) {
    if (c <= 0.0 || k <= 0.0) return k;
    const double beta = gain * c / (2.0 * std::sqrt(m_c * k));
    const double s = std::sqrt(1.0 + beta * beta) - beta;
    return k / (s * s);
}

/// Kinematics of one active contact, seen from piece 1 towards piece 2.
struct ContactKinematics {
    Vec3 n;         ///< unit normal from piece 1 to piece 2
    double overlap; ///< δ > 0
    Vec3 vrel;      ///< velocity of the contact point on 2 relative to 1 [m/s]
    double dt;      ///< increment duration: Δδ = vrel·dt (0 on the very first evaluation)
    /// The dashpots' velocity: vrel estimated at the step (DashpotVelocity::on_step; read only
    /// by linear_force<·, true>).
    Vec3 vrel_step{};
};

struct LinearForce {
    Vec3 force; ///< on piece 2 (piece 1 receives −force) [N]
    double fn;  ///< normal component, elastic + viscous, compression positive [N]
};

/// The energy of one evaluation of a contact (docs/contact-models.md). The forces are paired with
/// the displacement between this evaluation and the last, as the leapfrog step applies each force
/// over the half steps on both sides of it, so the works add up to the particles' kinetic
/// energy change exactly.
struct ContactDissipation {
    double slip = 0.0;    ///< out: friction, −½(F_s,old + F_s,new)·ΔU_slip [J]
    double dashpot = 0.0; ///< out: dashpots, −½(F_d,old + F_d,new)·ΔU [J]
    Vec3 dashpot_force{}; ///< in: the dashpot force of the last evaluation; out: this one's [N]
    Vec3 elastic_force{}; ///< in: the spring force of the last evaluation; out: this one's [N]
    double stored = 0.0;  ///< in/out: the springs' work less slip, their strain energy [J]
};

/// Force–displacement law, docs/contact-models.md. `fs` is the shear spring force on piece 2,
/// already rotated into the current contact plane; it is updated in place. Branch-free (selects
/// only), so that a loop over a batch of contacts vectorises. A bonded contact (c.bonded,
/// docs/contact-models.md) may have a negative overlap: its normal spring then pulls, and its shear
/// spring never slips. With c.shear_capped, a sliding contact's tangential force is the spring's,
/// exactly μ times the limiting normal force, and no step's exceeds it. With `Energy`, also writes
/// what the increment dissipated into `*diss`. With `OnStep` the dashpots act with k.vrel_step and
/// over the part of the step in contact: from the touch, δ/|v_n| before the step, to half a step
/// after it; and when the pieces part within half a step, from half a step before it to δ/v_n after
/// (the rest of a separation is added by the first evaluation apart, separation_dashpot). Second
/// order in the step.
template <bool Energy = false, bool OnStep = false>
inline LinearForce linear_force(const LinearConstants& c, const ContactKinematics& k, Vec3& fs,
                                ContactDissipation* diss = nullptr) {
    const double vn = math::dot(k.vrel, k.n);
    const Vec3 vs = k.vrel - vn * k.n;
    // Only the part of the increment after first touch counts (docs/contact-models.md step 1): f =
    // δ/(−Δδ_n) when the pieces approached by more than they now overlap.
    const double approach = -vn * k.dt;
    const bool new_contact = approach > k.overlap && c.bonded == 0.0;
    const double f = new_contact ? k.overlap / (new_contact ? approach : 1.0) : 1.0;

    const Vec3 vd = OnStep ? k.vrel_step : k.vrel;
    const double vn_d = OnStep ? math::dot(vd, k.n) : vn;
    const Vec3 vs_d = OnStep ? vd - vn_d * k.n : vs;
    double in_contact = 1.0; // the part of the step the dashpots act over
    if constexpr (OnStep) {
        const double parting = vn_d * k.dt;
        const bool parts = c.bonded == 0.0 && parting > 2.0 * k.overlap;
        in_contact =
            new_contact ? 0.5 + f : (parts ? 0.5 + k.overlap / (parts ? parting : 1.0) : 1.0);
    }

    const double fn_el = c.kn * k.overlap;
    const double fn_visc0 = -(in_contact * c.cn) * vn_d;
    const double fn_visc = (c.no_tension != 0.0 && fn_el + fn_visc0 < 0.0) ? -fn_el : fn_visc0;
    const double fn = fn_el + fn_visc;

    const Vec3 fs_old = fs;
    fs -= (f * c.ks * k.dt) * vs;
    const double limit = c.friction * (c.limit_total != 0.0 ? std::fabs(fn) : fn_el);
    const double fs2 = math::norm2(fs);
    const bool slip = fs2 > limit * limit && c.bonded == 0.0;
    const Vec3 trial = fs;
    fs *= slip ? limit / std::sqrt(slip ? fs2 : 1.0) : 1.0;

    // Tangential force: the spring and the shear dashpot. Capped, the dashpot is cut while the
    // spring slides, and where spring and dashpot together exceed the limit the sum is scaled
    // back onto it (the dashpot gives way, the spring keeps its value). Without a shear dashpot
    // the spring alone is the force, bit for bit. `&`, not `&&`: in the plain kernel all three
    // are the same for the whole batch, and GCC turns `&&` into a branch that stops the loop
    // from vectorising (tests/vectorised_kernels.sh).
    const bool capped = (c.shear_capped != 0.0) & (c.cs > 0.0) & (c.bonded == 0.0);
    Vec3 ft = fs - (capped && slip ? 0.0 : in_contact * c.cs) * vs_d;
    const double ft2 = math::norm2(ft);
    const bool cap = capped && ft2 > limit * limit;
    ft *= cap ? limit / std::sqrt(cap ? ft2 : 1.0) : 1.0;

    if constexpr (Energy) {
        // The trial spring holds the elastic increment; what clipping removed slipped:
        // ΔU_slip = −(trial − fs)/ks, so −½(fs_old + fs)·ΔU_slip = ½(fs_old + fs)·(trial − fs)/ks.
        const double slip_work = 0.5 * math::dot(fs_old + fs, trial - fs);
        diss->slip = c.ks > 0.0 ? slip_work / (c.ks > 0.0 ? c.ks : 1.0) : 0.0;
        const Vec3 dashpot_force = fn_visc * k.n + (ft - fs);
        diss->dashpot = -0.5 * k.dt * math::dot(diss->dashpot_force + dashpot_force, k.vrel);
        diss->dashpot_force = dashpot_force;
        const Vec3 elastic_force = fn_el * k.n + fs;
        diss->stored +=
            -0.5 * k.dt * math::dot(diss->elastic_force + elastic_force, k.vrel) - diss->slip;
        diss->elastic_force = elastic_force;
    }
    return {fn * k.n + ft, fn};
}

/// The normal dashpot's force on piece 2 in the first evaluation after the pieces parted at
/// gap g > 0 with normal speed v_n > 0 (DashpotVelocity::on_step): what the dashpot did between
/// the last evaluation's half step and the separation, c_n(½v_nΔt − g)/Δt, pulling the pieces
/// together; zero where the separation came before that half step, and where the normal force
/// may not pull (no_tension, both, bonds) or no dashpot acts.
inline double separation_dashpot(const LinearConstants& c, double gap, double vn, double dt) {
    const double rest = 0.5 * vn * dt - gap;
    if (!(rest > 0.0) || !(dt > 0.0) || c.cn <= 0.0 || c.no_tension != 0.0) return 0.0;
    return -c.cn * rest / dt;
}

} // namespace grainlab::engine
