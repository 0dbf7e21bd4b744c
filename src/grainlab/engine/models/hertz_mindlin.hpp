#pragma once
// Hertz–Mindlin contacts (docs/contact-models.md): parameters, restitution and the linear-law
// constants.

#include "grainlab/engine/linear_model.hpp"

#include <string>

namespace grainlab::engine {

/// Hertz–Mindlin (docs/contact-models.md). Each piece has its own elastic constants: the first are
/// the particle's (of both particles unless `youngs_modulus_2` is given), the second the other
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

/// Hertz–Mindlin constants at overlap δ (docs/contact-models.md), cast into the linear law: secant
/// k_n = (4/3)E*√(R*δ) so that k_n δ = (4/3)E*√R* δ^{3/2}; k_t = 8G*√(R*δ); dashpots
/// γ = −2√(5/6) β √(S m*) with β = ln e/√(ln²e + π²). r2 = 0 stands for a rigid wall.
LinearConstants resolve_hertz(const HertzParams& h, double r1, double r2, double inv_m1,
                              double inv_m2, double overlap);

/// Throws SetupError naming `where`, the parameter and its accepted range.
void validate(const HertzParams& h, const std::string& where);

} // namespace grainlab::engine
