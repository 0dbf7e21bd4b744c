#pragma once
// The contact bond of PFC linearcbond (docs/contact-models.md): its strengths.

#include "grainlab/engine/linear_model.hpp"

#include <string>

namespace grainlab::engine {

/// Strengths of a contact bond: forces, or stresses on A = π r_min² (ball–wall π R1²),
/// docs/contact-models.md.
struct ContactBondParams {
    enum class Unit { force, stress };
    double tensile = 0.0; ///< T_F [N] or σ_t [Pa]
    double shear = 0.0;   ///< S_F [N] or τ_s [Pa]
    Unit unit = Unit::force;
};

/// Throws SetupError naming `where`, the parameter and its accepted range.
void validate(const ContactBondParams& b, const std::string& where);

} // namespace grainlab::engine
