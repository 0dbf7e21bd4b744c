#pragma once
// The contact models the assignment table can hold (physics.md §3–7), as one plain value type:
//   linear          PFC `linear`: springs, Coulomb friction, dashpots (linear_model.hpp);
//   rolling_linear  PFC `rrlinear`: linear plus a rolling-resistance moment (§6.1);
//   hertz_mindlin   Hertz normal and incremental Mindlin shear stiffness with restitution
//                   damping (§7);
//   contact_bond    PFC `linearcbond`: linear, and while bonded tension is carried and slip is
//                   suppressed up to tensile and shear strengths given as forces (§4);
//   parallel_bond   PFC `linearpbond`: linear in parallel with a cement patch that carries force
//                   and moment up to Mohr–Coulomb strengths with a tension cut-off (§5).
// A bond model acts as its linear part until bonds are installed (World::install_bonds) and
// again once the bond has broken.
//
// Every model resolves, per contact, to the constants of the linear force law (LinearConstants);
// Hertz–Mindlin does so from the current overlap. The rolling moment and the parallel bond are
// evaluated after the linear law, for the contacts that have them (contact_laws.hpp). Models are
// selected by a switch on `kind`, never by a virtual call.

#include "grainlab/engine/linear_model.hpp"

#include <cstdint>
#include <string>

namespace grainlab::engine {

enum class ModelKind : std::uint8_t {
    linear,
    rolling_linear,
    hertz_mindlin,
    contact_bond,
    parallel_bond
};

/// PFC rrlinear: k_r = k_s R̄², |M_r| ≤ μ_r R̄ F_n (physics.md §6.1), optionally with the viscous
/// rolling damper of Ai et al. (2011)'s type C (§6.2), a fraction η_r of its critical value.
struct RollingParams {
    double friction = 0.0; ///< rolling-resistance coefficient μ_r [-]
    double damping = 0.0;  ///< rolling damping ratio η_r [-], [0, 1]: 0 is PFC's rrlinear
};

/// Hertz–Mindlin (physics.md §7). Each piece has its own elastic constants: the first are the
/// particle's (of both particles unless `youngs_modulus_2` is given), the second the other
/// particle's or the wall's; a wall without them is rigid. The damping is the Tsuji et al. (1992)
/// dashpot γ = 2√(5/6)β√(S m*); `restitution` is the coefficient an impact then really has
/// (β found from it, hertz_damping_ratio), or `damping_ratio` gives β directly.
struct HertzParams {
    double youngs_modulus = 0.0;   ///< E of the (first) particle [Pa]
    double poisson = 0.0;          ///< ν of the (first) particle, [0, 0.5)
    double restitution = 1.0;      ///< normal coefficient of restitution e, (0, 1]
    double friction = 0.0;         ///< Coulomb μ
    double youngs_modulus_2 = 0.0; ///< E of the other particle or of the wall [Pa]; 0: see above
    double poisson_2 = 0.0;        ///< ν of the other particle or of the wall
    double damping_ratio = -1.0;   ///< β of the dashpot, [0, 1); negative: from `restitution`

    /// Derived by derive(), not inputs: the dashpot factor 2√(5/6)β and E*, G* of particle
    /// pairs and of particle–wall contacts.
    double damping = -1.0;
    double e_star_pair = 0.0, g_star_pair = 0.0, e_star_wall = 0.0, g_star_wall = 0.0;
    /// Sets the derived constants (the contact-model table calls it on assignment).
    void derive();
};

/// β of the Tsuji dashpot for which a Hertz impact rebounds with restitution e. The impact with
/// no tension is a one-parameter ODE once scaled (contact-models.md): e(β) is found by
/// integrating it and inverted by bisection, to 1e-6 in e.
double hertz_damping_ratio(double restitution);
/// The restitution a Hertz impact with the Tsuji dashpot of ratio β really has.
double hertz_restitution(double damping_ratio);

/// Strengths of a contact bond: forces, or stresses on A = π r_min² (ball–wall π R1²), §4.
struct ContactBondParams {
    enum class Unit { force, stress };
    double tensile = 0.0; ///< T_F [N] or σ_t [Pa]
    double shear = 0.0;   ///< S_F [N] or τ_s [Pa]
    Unit unit = Unit::force;
};

/// Potyondy & Cundall (2004) parallel bond, §5.1–5.2.
struct ParallelBondParams {
    double radius_multiplier = 1.0;                             ///< λ̄: R̄ = λ̄ min(R1, R2)
    StiffnessMethod stiffness = StiffnessMethod::deformability; ///< k̄n, k̄s direct or from Ē*
    double kn = 0.0;                                            ///< k̄n [Pa/m] (direct)
    double ks = 0.0;                                            ///< k̄s [Pa/m] (direct)
    double emod = 0.0;           ///< Ē* [Pa]: k̄n = Ē*/(R1 + R2) (deformability)
    double kratio = 0.0;         ///< k̄n/k̄s (deformability)
    double tensile = 0.0;        ///< σ̄c [Pa]
    double cohesion = 0.0;       ///< c̄ [Pa]
    double friction_angle = 0.0; ///< φ̄ [degrees]
    double moment_factor = 1.0;  ///< β̄ ∈ [0, 1]
};

struct ContactModel {
    ModelKind kind = ModelKind::linear;
    LinearParams linear; ///< every model but Hertz–Mindlin: its springs, friction, dashpots
    RollingParams rolling;
    HertzParams hertz;
    ContactBondParams contact_bond;
    ParallelBondParams parallel_bond;

    ContactModel() = default;
    ContactModel(const LinearParams& p) : linear(p) {} // NOLINT: a linear model is a model

    static ContactModel rolling_linear(const LinearParams& p, double rolling_friction);
    static ContactModel hertz_mindlin(const HertzParams& h);
    static ContactModel linear_contact_bond(const LinearParams& p, const ContactBondParams& b);
    static ContactModel linear_parallel_bond(const LinearParams& p, const ParallelBondParams& b);

    /// Whether a normal or shear dashpot acts (Hertz: e < 1, after HertzParams::derive).
    bool has_dashpots() const {
        if (kind == ModelKind::hertz_mindlin) return hertz.damping > 0.0;
        return linear.damp_normal > 0.0 || linear.damp_shear > 0.0 || linear.visc_normal > 0.0 ||
               linear.visc_shear > 0.0;
    }
    bool is_bond() const {
        return kind == ModelKind::contact_bond || kind == ModelKind::parallel_bond;
    }
    /// The model's name as in PFC (linear, rrlinear, hertz, linearcbond, linearpbond).
    const char* name() const;
    /// Coulomb friction coefficient of the unbonded law.
    double friction() const {
        return kind == ModelKind::hertz_mindlin ? hertz.friction : linear.friction;
    }
    void set_friction(double mu) {
        (kind == ModelKind::hertz_mindlin ? hertz.friction : linear.friction) = mu;
    }

    /// Throws SetupError naming `where`, the parameter and its accepted range.
    void validate(const std::string& where) const;
};

/// Hertz–Mindlin constants at overlap δ (physics.md §7), cast into the linear law: secant
/// k_n = (4/3)E*√(R*δ) so that k_n δ = (4/3)E*√R* δ^{3/2}; k_t = 8G*√(R*δ); dashpots
/// γ = −2√(5/6) β √(S m*) with β = ln e/√(ln²e + π²). r2 = 0 stands for a rigid wall.
LinearConstants resolve_hertz(const HertzParams& h, double r1, double r2, double inv_m1,
                              double inv_m2, double overlap);

/// separation_dashpot (linear_model.hpp) of a contact of `m` between radii r1, r2 (r2 = 0: a
/// wall) along n; none for Hertz–Mindlin, whose dashpot vanishes at δ = 0.
inline Vec3 separation_pull_along(const ContactModel& m, double r1, double r2, double inv_m1,
                                  double inv_m2, double gap, double vn, const Vec3& n, double dt) {
    if (m.kind == ModelKind::hertz_mindlin) return {};
    return separation_dashpot(resolve(m.linear, r1, r2, inv_m1, inv_m2), gap, vn, dt) * n;
}

/// The linear-law constants of one contact of `m` at overlap δ (δ matters for Hertz only).
inline LinearConstants resolve(const ContactModel& m, double r1, double r2, double inv_m1,
                               double inv_m2, double overlap) {
    if (m.kind == ModelKind::hertz_mindlin)
        return resolve_hertz(m.hertz, r1, r2, inv_m1, inv_m2, overlap);
    return resolve(m.linear, r1, r2, inv_m1, inv_m2);
}

/// Normal stiffness that sets the stability limit: the tangent dF/dδ (Hertz: 3/2 the secant).
inline double tangent_normal_stiffness(const ContactModel& m, const LinearConstants& c) {
    return m.kind == ModelKind::hertz_mindlin ? 1.5 * c.kn : c.kn;
}

/// Overlap at which a Hertz contact's stiffness is judged when no contact exists yet (the free
/// flight and density-scaling floors): 1 % of the contact radius R*.
constexpr double hertz_reference_overlap = 0.01;

} // namespace grainlab::engine
