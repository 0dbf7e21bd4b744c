#include "grainlab/lab/direct_shear/kind.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/lab/test_world.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <limits>

namespace grainlab::lab {

DirectShearKind::Setup DirectShearKind::setup(const io::RunSettings& run, const Scenario& s,
                                              const io::SpecimenData& specimen) {
    const prep::Container& c = specimen.container;
    if (c.shape != prep::ContainerShape::box)
        throw SetupError(fmt::format(
            "{}: the direct shear test needs a specimen made in a box (container.shape = "
            "\"box\"), and {} was made in a cylinder",
            run.file, run.specimen_folder));
    const engine::World bare =
        io::make_world(specimen, test_world_settings(specimen, 0.0), nullptr, false);
    ShearBox b = ShearBox::around(bare, c.bottom, c.height);
    b.gap = s.gap, b.baffle = s.baffle;
    double d_min = std::numeric_limits<double>::infinity();
    for (double r : specimen.radius) d_min = std::min(d_min, 2.0 * r);
    for (const auto& cl : specimen.clumps)
        for (double r : cl.radius) d_min = std::min(d_min, 2.0 * r);
    b.validate(d_min);
    return b;
}

engine::World DirectShearKind::world(const Setup& box, const Spec& spec,
                                     const io::SpecimenData& specimen, const io::RunSettings& run) {
    engine::World w = io::make_world(
        specimen,
        test_world_settings(specimen, spec.local_damping, spec.max_displacement + box.baffle),
        &run.particle_model, false);
    box.add_walls(w, w.contact_models().material_index("wall"));
    return w;
}

std::string DirectShearKind::title(const Spec& spec) {
    return fmt::format("direct shear test, σ_n = {:.4g} kPa, {}", spec.normal_stress / 1e3,
                       to_string(spec.control));
}

std::string DirectShearKind::apparatus(const Setup& box) {
    return fmt::format(" in a {:g} × {:g} × {:g} mm box (gap {:g} mm, baffles {:g} mm)",
                       1e3 * box.length, 1e3 * box.width, 1e3 * box.height, 1e3 * box.gap,
                       1e3 * box.baffle);
}

std::string DirectShearKind::shearing(const Spec& spec) {
    return fmt::format("shearing to {:g} mm at {:g} mm/s", 1e3 * spec.max_displacement,
                       1e3 * spec.speed);
}

double DirectShearKind::shear_steps(const Spec& spec, double dt) {
    return spec.max_displacement / spec.speed / dt;
}

std::optional<double> DirectShearKind::snapshot_label(const Row& row, const Spec&) {
    if (row.stage != "shear") return std::nullopt;
    return 1e3 * row.displacement; // the shear displacement in mm, the .pvd's time
}

std::string DirectShearKind::result(const Summary& s, const Spec&) {
    return fmt::format(
        "peak τ {:.4g} kPa at {:.3g} mm (φ_peak {:.1f}°), residual τ {:.4g} kPa (φ_res {:.1f}°), "
        "max dilatancy rate {:.3f} ({:.1f}°), final δv {:+.3f} mm, contacts {} → {} (α = "
        "{:+.2f} %), measurement-sphere porosity {:.4f} after consolidation; normal stress "
        "within {:.2f} % of its target",
        s.peak_shear_stress / 1e3, 1e3 * s.displacement_at_peak, s.friction_peak_deg,
        s.residual_shear_stress / 1e3, s.friction_residual_deg, s.max_dilatancy_rate,
        s.max_dilatancy_deg, 1e3 * s.final_vertical_displacement, s.contacts_consolidated,
        s.contacts_final, 100 * s.contact_change, s.sphere_porosity_consolidated,
        100 * s.worst_normal_error);
}

Combined DirectShearKind::combine(const std::vector<Summary>& tests) {
    const MohrCoulomb peak = fit_shear_envelope(tests, false);
    const MohrCoulomb res = fit_shear_envelope(tests, true);
    return {combined_json(tests, peak, res),
            fmt::format("Mohr–Coulomb lines τ = c + σ_n tan φ: peak φ = {:.2f}°, c = {:.4g} kPa "
                        "(R² = {:.4f}); residual φ = {:.2f}°, c = {:.4g} kPa (R² = {:.4f})",
                        peak.friction_deg, peak.cohesion / 1e3, peak.r2, res.friction_deg,
                        res.cohesion / 1e3, res.r2)};
}

std::string DirectShearKind::loading(const Scenario& s) {
    return fmt::format("{:.3g} mm/s", 1e3 * s.test.speed);
}

} // namespace grainlab::lab
