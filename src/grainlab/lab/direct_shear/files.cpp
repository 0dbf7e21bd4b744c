#include "grainlab/lab/direct_shear/files.hpp"

#include "grainlab/io/text_format.hpp"
#include "grainlab/lab/summary_json.hpp"

#include <cmath>
#include <fmt/format.h>

namespace grainlab::lab {

namespace {
std::string fields(const ShearSummary& s, const char* indent) {
    auto f = [&](const char* k, double v, bool last = false) {
        return io::json_number_line(indent, k, v, last);
    };
    return fmt::format("{}\"control\": {},\n{}\"consolidated\": {},\n", indent,
                       io::quoted(s.control), indent, s.consolidated) +
           f("normal_stress_Pa", s.normal_stress) +
           f("sphere_porosity_after_consolidation", s.sphere_porosity_consolidated) +
           f("peak_shear_stress_Pa", s.peak_shear_stress) +
           f("shear_displacement_at_peak_m", s.displacement_at_peak) +
           f("normal_stress_at_peak_Pa", s.normal_stress_at_peak) +
           f("residual_shear_stress_Pa", s.residual_shear_stress) +
           f("residual_normal_stress_Pa", s.residual_normal_stress) +
           f("peak_friction_angle_deg", s.friction_peak_deg) +
           f("residual_friction_angle_deg", s.friction_residual_deg) +
           f("max_dilatancy_rate", s.max_dilatancy_rate) +
           f("max_dilatancy_angle_deg", s.max_dilatancy_deg) +
           f("final_vertical_displacement_m", s.final_vertical_displacement) +
           f("contacts_after_consolidation", static_cast<double>(s.contacts_consolidated)) +
           f("contacts_at_end", static_cast<double>(s.contacts_final)) +
           f("contact_change_alpha", s.contact_change) +
           f("worst_normal_error", s.worst_normal_error) +
           f("max_inertial_number", s.max_inertial_number, true);
}

} // namespace

std::string summary_json(const ShearSummary& s, const std::vector<std::string>& warnings,
                         bool interrupted) {
    return summary_json("direct_shear", fields(s, "  "), warnings, interrupted);
}

std::string combined_json(const std::vector<ShearSummary>& tests, const MohrCoulomb& peak,
                          const MohrCoulomb& residual) {
    std::vector<std::string> each;
    for (const auto& t : tests) each.push_back(fields(t, "      "));
    return combined_json("direct_shear",
                         {{"mohr_coulomb_peak", peak}, {"mohr_coulomb_residual", residual}}, each);
}

} // namespace grainlab::lab
