#pragma once
// The contact models the assignment table can hold (docs/contact-models.md), as one plain value
// type:
//   linear          PFC `linear`: springs, Coulomb friction, dashpots (linear_model.hpp);
//   rolling_linear  PFC `rrlinear`: linear plus a rolling-resistance moment
//   (docs/contact-models.md); hertz_mindlin   Hertz normal and incremental Mindlin shear stiffness
//   with restitution
//                   damping (docs/contact-models.md);
//   contact_bond    PFC `linearcbond`: linear, and while bonded tension is carried and slip is
//                   suppressed up to tensile and shear strengths given as forces
//                   (docs/contact-models.md);
//   parallel_bond   PFC `linearpbond`: linear in parallel with a cement patch that carries force
//                   and moment up to Mohr–Coulomb strengths with a tension cut-off
//                   (docs/contact-models.md).
// A bond model acts as its linear part until bonds are installed (World::install_bonds) and
// again once the bond has broken.
//
// Every model resolves, per contact, to the constants of the linear force law (LinearConstants);
// Hertz–Mindlin does so from the current overlap. The rolling moment and the parallel bond are
// evaluated after the linear law, for the contacts that have them (contact_laws.hpp). Models are
// selected by a switch on `kind`, never by a virtual call.

#include "grainlab/engine/linear_model.hpp"
#include "grainlab/engine/models/contact_bond.hpp"
#include "grainlab/engine/models/hertz_mindlin.hpp"
#include "grainlab/engine/models/parallel_bond.hpp"
#include "grainlab/engine/models/rolling_linear.hpp"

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
inline constexpr std::size_t model_kinds = 5;

struct ContactModel;

/// One row per model: its keyword (PFC's name: the scenario's `material.model`, the resolved
/// scenario, checkpoints), whether it has the linear springs (all but Hertz–Mindlin), and the
/// check of its own parameters (models/). Reading and writing a model's keys is
/// io/model_keys.cpp's table, row for row; the batch evaluation dispatches on `kind`.
struct ModelRow {
    ModelKind kind;
    const char* keyword;
    bool linear_springs;
    /// Throws SetupError naming `where`, the parameter and its accepted range.
    void (*validate)(const ContactModel& m, const std::string& where);
};
const ModelRow& model_row(ModelKind kind);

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
