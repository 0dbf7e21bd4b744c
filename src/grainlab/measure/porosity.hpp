#pragma once
// Porosity of a region (physics.md §11.4, PFC's measurement logic): n = 1 − V_solid/V_region,
// V_solid = Σ (part of each sphere inside the region) − Σ (overlap lenses of touching pairs
// whose contact point lies in the region). Exact volumes (measure/volumes.hpp), no sampling.

#include "grainlab/engine/world.hpp"
#include "grainlab/measure/volumes.hpp"

#include <optional>

namespace grainlab::measure {

struct PorosityResult {
    double porosity = 0.0;
    double void_ratio = 0.0;    ///< e = n / (1 − n)
    double solid_volume = 0.0;  ///< [m³]
    double region_volume = 0.0; ///< [m³]
    std::size_t particles = 0;  ///< spheres with some volume inside
    /// D_r = (e_max − e)/(e_max − e_min) when both limits are given.
    std::optional<double> relative_density;
};

struct VoidRatioLimits {
    double e_min = 0.0, e_max = 0.0;
};

PorosityResult porosity(const engine::World& world, const Region& region,
                        std::optional<VoidRatioLimits> limits = std::nullopt);

/// Mean number of particle–particle contacts per particle, Z = 2 N_c / N (physics.md §11.5).
double coordination_number(const engine::World& world);
/// Mechanical coordination number without rattlers (Thornton 2000; physics.md §11.5):
/// Z_m = (2 N_c − N_1)/(N_b − N_0 − N_1), N_0 and N_1 the particles with no and one
/// particle contact (wall contacts not counted).
double mechanical_coordination_number(const engine::World& world);

} // namespace grainlab::measure
