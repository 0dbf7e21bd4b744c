#pragma once
// What a laboratory reports from a direct shear test, computed from the shearing rows of its
// history.

#include "grainlab/lab/direct_shear/direct_shear_test.hpp"
#include "grainlab/lab/mohr_coulomb.hpp"

#include <string>
#include <vector>

namespace grainlab::lab {

/// What a laboratory reports from a direct shear test (shearing rows): the peak and residual
/// (mean over the last residual_window) shear stress, the friction angles with c = 0,
/// tan φ = τ/σ_n, the largest dilatancy rate dδv/dδh (slope over ±dilatancy_window) and its
/// angle, and the change of the contact number over the shearing, α = (m2 − m1)/m1.
struct ShearSummary {
    double normal_stress = 0.0; ///< target σ_n [Pa]
    std::string control;
    double peak_shear_stress = 0.0, displacement_at_peak = 0.0, normal_stress_at_peak = 0.0;
    double residual_shear_stress = 0.0, residual_normal_stress = 0.0;
    double friction_peak_deg = 0.0, friction_residual_deg = 0.0;
    double max_dilatancy_rate = 0.0, max_dilatancy_deg = 0.0;
    double final_vertical_displacement = 0.0;
    std::uint64_t contacts_consolidated = 0, contacts_final = 0;
    double contact_change = 0.0; ///< α
    double sphere_porosity_consolidated = 0.0;
    double worst_normal_error = 0.0, max_inertial_number = 0.0;
    bool consolidated = false;
};
ShearSummary summarise(const std::vector<ShearRow>& history, const DirectShearSpec& spec,
                       const ShearOutcome& outcome);

/// The Mohr–Coulomb line τ = c + σ_n tan φ through several tests' peak (or residual) states,
/// by least squares.
MohrCoulomb fit_shear_envelope(const std::vector<ShearSummary>& tests, bool residual);

} // namespace grainlab::lab
