#pragma once
// What each loading stage of a triaxial test gives (docs/triaxial-stages.md), from its rows of
// the history (the first is the state it starts from). A value of another stage type is NaN.
//   isotropic       the compression index Cc = −Δe/Δlog10 p′ (loading) or the swelling index
//                   Cs (unloading), between its first and last rows;
//   k0              K0 = σ3/σ1 at its end and the incremental K0 = Δσ3/Δσ1 over the second half
//                   of its σ1 change; the constrained modulus Δσ1/Δε_a; the largest lateral
//                   strain since its start;
//   shear           the peak q; the peak friction angle, sin φ = (σ1 − σ3)/(σ1 + σ3) at its
//                   largest, σ3 the x walls' in a plane strain or true triaxial stage, and there
//                   b = (σ2 − σ3)/(σ1 − σ3) at that row, σ2 the y walls'; drained, the largest
//                   error of p′ from its path (p′0 + (q − q0)/(dq/dp′)) over p′0;
//   unload_reload   E_ur, the secant through the loop's tips (its start and its turning
//                   point, the least axial strain), and the reloading branch's secant from the
//                   turning point to its end (lower where the specimen strains plastically while
//                   the loop runs);
//   hold            the axial and volumetric strains over it (creep).

#include "grainlab/lab/triaxial/history_row.hpp"
#include "grainlab/lab/triaxial/stage.hpp"

#include <string>
#include <vector>

namespace grainlab::lab {

struct StageResult {
    std::string stage; ///< its label in the stage column
    StageType type = StageType::shear;
    std::size_t rows = 0;
    /// At its first and last rows: axial and volumetric strain, p′, q, void ratio [-, Pa]
    double start_axial_strain = 0.0, end_axial_strain = 0.0;
    double start_volumetric_strain = 0.0, end_volumetric_strain = 0.0;
    double start_p = 0.0, end_p = 0.0, start_q = 0.0, end_q = 0.0;
    double start_void_ratio = 0.0, end_void_ratio = 0.0;
    double compression_index, swelling_index;                         ///< isotropic
    double k0, k0_increment, constrained_modulus, max_lateral_strain; ///< k0 [-, -, Pa, -]
    double peak_q, max_path_error;                                    ///< shear [Pa, -]
    double peak_friction_deg, intermediate_ratio_b;                   ///< shear [°, -]
    double unload_reload_modulus, reload_modulus;                     ///< unload_reload [Pa]
    double creep_axial_strain, creep_volumetric_strain;               ///< hold
    StageResult();
};

/// The results of `stages` (the scenario's programme) from the test's history.
std::vector<StageResult> stage_results(const std::vector<HistoryRow>& history,
                                       const std::vector<TriaxialStage>& stages);

/// The stages' results as the JSON array of summary.json, its lines indented by `indent`.
std::string stage_results_json(const std::vector<StageResult>& results, const char* indent);

/// The log's words for the stages' results ("k0: K0 0.54 (increment 0.49); …").
std::string stage_results_text(const std::vector<StageResult>& results);

} // namespace grainlab::lab
