#include "grainlab/io/run_output.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/io/text_format.hpp"

#include <cmath>
#include <fmt/format.h>

namespace grainlab::io {

std::string history_csv(const std::vector<lab::HistoryRow>& rows) {
    std::string out =
        "stage,time [s],step,axial_strain [-],radial_strain [-],volumetric_strain [-],"
        "sigma1 [Pa],sigma3 [Pa],q [Pa],p [Pa],p_eff [Pa],excess_pore_pressure [Pa],"
        "porosity [-],void_ratio [-],coordination [-],mechanical_coordination [-],"
        "unbalanced_force_ratio [-],inertial_number [-],force_top [N],force_bottom [N],"
        "force_lateral [N],confining_error [-],bonds [-],cracks [-],cracks_tensile [-],"
        "cracks_shear [-],contacts_sphere_sphere [-],contacts_sphere_clump [-],"
        "contacts_clump_clump [-],fn_sphere_sphere [N],fn_sphere_clump [N],fn_clump_clump [N],"
        "sigma1_contacts [Pa],sigma3_contacts [Pa],energy_boundary [J],energy_body "
        "[J],energy_kinetic [J],"
        "energy_strain [J],energy_bond_strain [J],energy_rolling_strain [J],energy_slip [J],"
        "energy_dashpot [J],energy_damping [J],energy_rolling_slip [J],energy_broken [J],"
        "energy_imbalance [J]";
    // The measurement spheres' columns, numbered from 1 as in the scenario's list.
    const std::size_t spheres = rows.empty() ? 0 : rows.front().spheres.size();
    for (std::size_t k = 1; k <= spheres; ++k)
        out += fmt::format(",sphere{0}_porosity [-],sphere{0}_coordination [-],"
                           "sphere{0}_sigma_axial [Pa],sphere{0}_sigma_radial [Pa]",
                           k);
    out += '\n';
    out.reserve(rows.size() * (520 + 60 * spheres));
    for (const auto& r : rows) {
        const engine::EnergyBudget& e = r.energy;
        out += fmt::format("{},{:.9g},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},"
                           "{:.9g},{:.9g},{:.9g},{:.6g},{:.6g},{:.6g},{:.6g},{:.9g},{:.9g},{:.9g},"
                           "{:.6g},{},{},{},{},",
                           r.stage, r.time, r.step, r.axial_strain, r.radial_strain,
                           r.volumetric_strain, r.sigma1, r.sigma3, r.q, r.p, r.p_eff,
                           r.excess_pore_pressure, r.porosity, r.void_ratio, r.coordination,
                           r.mechanical_coordination, r.unbalanced_force_ratio, r.inertial_number,
                           r.force_top, r.force_bottom, r.force_lateral, r.confining_error, r.bonds,
                           r.cracks, r.cracks_tensile, r.cracks_shear);
        out += fmt::format("{},{},{},{:.6g},{:.6g},{:.6g},{:.9g},{:.9g},", r.contacts_ss,
                           r.contacts_sc, r.contacts_cc, r.fn_ss, r.fn_sc, r.fn_cc,
                           r.sigma1_contacts, r.sigma3_contacts);
        out += fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},"
                           "{:.9g},{:.6g}",
                           e.boundary, e.body, e.kinetic, e.strain, e.bond_strain, e.rolling_strain,
                           e.slip, e.dashpot, e.damping, e.rolling_slip, e.broken, e.imbalance());
        for (const lab::SphereMeasure& m : r.spheres)
            out += fmt::format(",{:.6g},{:.6g},{:.9g},{:.9g}", m.porosity, m.coordination,
                               m.sigma_axial, m.sigma_radial);
        out += '\n';
    }
    return out;
}

std::string cracks_csv(const std::vector<engine::Crack>& cracks,
                       const std::vector<lab::HistoryRow>& rows,
                       const std::vector<engine::Wall>& walls) {
    std::string out = "time [s],step,axial_strain [-],x [m],y [m],z [m],nx [-],ny [-],nz [-],"
                      "mode,bond,id1,id2,wall,size [m]\n";
    out.reserve(cracks.size() * 200);
    std::size_t k = 0;
    for (const engine::Crack& c : cracks) {
        // Axial strain at the crack's step, linear between the history rows around it.
        while (k + 1 < rows.size() && rows[k + 1].step < c.step) ++k;
        double strain = rows.empty() ? 0.0 : rows[k].axial_strain;
        if (k + 1 < rows.size() && rows[k + 1].step > rows[k].step && c.step >= rows[k].step) {
            const double f = static_cast<double>(c.step - rows[k].step) /
                             static_cast<double>(rows[k + 1].step - rows[k].step);
            strain += f * (rows[k + 1].axial_strain - rows[k].axial_strain);
        }
        // A particle–wall bond names its wall and leaves id2 empty.
        const bool wall = c.wall >= 0 && static_cast<std::size_t>(c.wall) < walls.size();
        out += fmt::format(
            "{:.9g},{},{:.6g},{:.9g},{:.9g},{:.9g},{:.6f},{:.6f},{:.6f},{},{},{},{},{},"
            "{:.6g}\n",
            c.time, c.step, strain, c.position.x, c.position.y, c.position.z, c.normal.x,
            c.normal.y, c.normal.z, c.tensile ? "tensile" : "shear",
            c.parallel ? "parallel" : "contact", c.id1,
            wall ? std::string() : std::to_string(c.id2),
            wall ? walls[static_cast<std::size_t>(c.wall)].name() : std::string(), c.size);
    }
    return out;
}

namespace {
std::string summary_fields(const lab::TriaxialSummary& s, const char* indent) {
    auto f = [&](const char* k, double v, bool last = false) {
        return json_number_line(indent, k, v, last);
    };
    return fmt::format("{}\"drainage\": {},\n{}\"consolidated\": {},\n", indent, quoted(s.drainage),
                       indent, s.consolidated) +
           f("confining_Pa", s.confining) +
           f("porosity_after_consolidation", s.porosity_consolidated) + f("peak_q_Pa", s.peak_q) +
           f("axial_strain_at_peak", s.strain_at_peak) + f("sigma1_at_peak_Pa", s.sigma1_peak) +
           f("sigma3_at_peak_Pa", s.sigma3_peak) + f("residual_q_Pa", s.residual_q) +
           f("E50_Pa", s.e50) + f("initial_tangent_modulus_Pa", s.initial_modulus) +
           f("peak_friction_angle_deg", s.friction_peak_deg) +
           f("residual_friction_angle_deg", s.friction_residual_deg) +
           f("max_dilatancy_angle_deg", s.max_dilatancy_deg) +
           f("final_volumetric_strain", s.final_volumetric_strain) +
           f("max_excess_pore_pressure_Pa", s.max_excess_pore_pressure) +
           f("final_excess_pore_pressure_Pa", s.final_excess_pore_pressure) +
           f("worst_confining_error", s.worst_confining_error) +
           f("max_inertial_number", s.max_inertial_number, true);
}
} // namespace

std::string summary_json(const lab::TriaxialSummary& s, const std::vector<std::string>& warnings,
                         bool interrupted) {
    std::string w;
    for (const auto& x : warnings) w += (w.empty() ? "" : ", ") + quoted(x);
    return fmt::format("{{\n  \"test\": \"triaxial\",\n  \"interrupted\": {},\n  \"warnings\": "
                       "[{}],\n{}}}\n",
                       interrupted, w, summary_fields(s, "  "));
}

std::string combined_json(const std::vector<lab::TriaxialSummary>& tests,
                          const lab::MohrCoulomb& peak) {
    std::string list;
    for (std::size_t i = 0; i < tests.size(); ++i)
        list += fmt::format("    {{\n{}    }}{}\n", summary_fields(tests[i], "      "),
                            i + 1 < tests.size() ? "," : "");
    return fmt::format("{{\n  \"test\": \"triaxial\",\n  \"mohr_coulomb_peak\": {{\"friction_angle_"
                       "deg\": {:.9g}, \"cohesion_Pa\": {:.9g}, \"r2\": {:.9g}}},\n  \"tests\": "
                       "[\n{}  ]\n}}\n",
                       peak.friction_deg, peak.cohesion, peak.r2, list);
}

} // namespace grainlab::io
