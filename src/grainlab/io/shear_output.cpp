#include "grainlab/io/shear_output.hpp"

#include "grainlab/io/text_format.hpp"

#include <cmath>
#include <fmt/format.h>

namespace grainlab::io {

std::string shear_history_csv(const std::vector<lab::ShearRow>& rows) {
    std::string out =
        "stage,time [s],step,shear_displacement [m],vertical_displacement [m],area [m2],"
        "shear_force [N],normal_force [N],shear_stress [Pa],normal_stress [Pa],"
        "stress_ratio [-],normal_error [-],contacts [-],coordination [-],sphere_porosity [-],"
        "sphere_coordination [-],sphere_normal_stress [Pa],sphere_shear_stress [Pa],"
        "specimen_normal_stress [Pa],specimen_shear_stress [Pa],"
        "unbalanced_force_ratio [-],inertial_number [-],"
        "energy_boundary [J],energy_body [J],energy_kinetic [J],energy_strain [J],"
        "energy_slip [J],energy_dashpot [J],energy_damping [J],energy_rolling_slip [J],"
        "energy_imbalance [J]\n";
    out.reserve(rows.size() * 320);
    for (const auto& r : rows) {
        const engine::EnergyBudget& e = r.energy;
        out += fmt::format("{},{:.9g},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.6g},"
                           "{:.6g},{},{:.6g},{:.6g},{:.6g},{:.9g},{:.9g},{:.9g},{:.9g},{:.6g},"
                           "{:.6g},",
                           r.stage, r.time, r.step, r.displacement, r.vertical_displacement, r.area,
                           r.shear_force, r.normal_force, r.shear_stress, r.normal_stress,
                           r.stress_ratio, r.normal_error, r.contacts, r.coordination,
                           r.sphere_porosity, r.sphere_coordination, r.sphere_normal_stress,
                           r.sphere_shear_stress, r.specimen_normal_stress, r.specimen_shear_stress,
                           r.unbalanced_force_ratio, r.inertial_number);
        out += fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.6g}\n",
                           e.boundary, e.body, e.kinetic, e.strain, e.slip, e.dashpot, e.damping,
                           e.rolling_slip, e.imbalance());
    }
    return out;
}

namespace {
std::string fields(const lab::ShearSummary& s, const char* indent) {
    auto f = [&](const char* k, double v, bool last = false) {
        return json_number_line(indent, k, v, last);
    };
    return fmt::format("{}\"control\": {},\n{}\"consolidated\": {},\n", indent, quoted(s.control),
                       indent, s.consolidated) +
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

std::string line_json(const lab::MohrCoulomb& m) {
    return fmt::format(
        "{{\"friction_angle_deg\": {:.9g}, \"cohesion_Pa\": {:.9g}, \"r2\": {:.9g}}}",
        m.friction_deg, m.cohesion, m.r2);
}
} // namespace

std::string shear_summary_json(const lab::ShearSummary& s, const std::vector<std::string>& warnings,
                               bool interrupted) {
    std::string w;
    for (const auto& x : warnings) w += (w.empty() ? "" : ", ") + quoted(x);
    return fmt::format("{{\n  \"test\": \"direct_shear\",\n  \"interrupted\": {},\n  \"warnings\": "
                       "[{}],\n{}}}\n",
                       interrupted, w, fields(s, "  "));
}

std::string shear_combined_json(const std::vector<lab::ShearSummary>& tests,
                                const lab::MohrCoulomb& peak, const lab::MohrCoulomb& residual) {
    std::string list;
    for (std::size_t i = 0; i < tests.size(); ++i)
        list += fmt::format("    {{\n{}    }}{}\n", fields(tests[i], "      "),
                            i + 1 < tests.size() ? "," : "");
    return fmt::format("{{\n  \"test\": \"direct_shear\",\n  \"mohr_coulomb_peak\": {},\n  "
                       "\"mohr_coulomb_residual\": {},\n  \"tests\": [\n{}  ]\n}}\n",
                       line_json(peak), line_json(residual), list);
}

} // namespace grainlab::io
