#include "grainlab/lab/cyclic_triaxial/kind.hpp"

#include "grainlab/base/atomic_file.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace grainlab::lab {

CyclicTriaxialKind::Setup CyclicTriaxialKind::setup(const io::RunSettings&, const Scenario& s,
                                                    const io::SpecimenData& specimen) {
    check_apparatus(s.test, specimen);
    return specimen.container;
}

engine::World CyclicTriaxialKind::world(const Setup&, const Spec& spec,
                                        const io::SpecimenData& specimen,
                                        const io::RunSettings& run) {
    return apparatus_world(spec, specimen, run);
}

std::string CyclicTriaxialKind::title(const Spec& spec) {
    return fmt::format(
        "cyclic triaxial test, {}, σ3 = {:.4g} kPa, {}", to_string(spec.drainage),
        spec.confining / 1e3,
        spec.load.control == Control::stress
            ? fmt::format("CSR {:.3g}", spec.load.csr(spec.confining))
            : fmt::format("axial strain amplitude {:.3g} %", 100 * spec.load.cyclic_amplitude()));
}

std::string CyclicTriaxialKind::shearing(const Spec& spec) {
    return fmt::format("{} cycles of {} steps", spec.cycles, spec.steps_per_cycle);
}

std::optional<double> CyclicTriaxialKind::snapshot_label(const Row& row, const Spec&) {
    if (row.stage != "shear" || row.cycle != std::floor(row.cycle)) return std::nullopt;
    return row.cycle;
}

std::optional<double> CyclicTriaxialKind::end_label(const Row& row, const Spec&) {
    if (row.stage != "shear") return std::nullopt;
    return row.cycle;
}

std::string CyclicTriaxialKind::result(const Summary& s, const Spec& spec) {
    const bool stress = spec.load.control == Control::stress;
    return fmt::format(
        "porosity after consolidation {:.4f}; {} cycles: {}, damping ratio {:.3f}{}; {} within "
        "{:.2f} % of its programme's range",
        s.porosity_consolidated, s.cycles,
        stress ? fmt::format("permanent axial strain {:.4f} %, volumetric {:.4f} %, resilient "
                             "modulus {:.4g} MPa",
                             100 * s.permanent_strain, 100 * s.permanent_volumetric_strain,
                             s.resilient_modulus / 1e6)
               : fmt::format("secant modulus {:.4g} MPa, permanent volumetric strain {:.4f} %",
                             s.secant_modulus / 1e6, 100 * s.permanent_volumetric_strain),
        s.damping_ratio,
        (spec.drainage == Drainage::undrained
             ? fmt::format(", largest R_u {:.3f}", s.max_pore_pressure_ratio)
             : std::string()) +
            (s.ended_by.empty()
                 ? std::string()
                 : fmt::format(", ended by the {} in cycle {:.3f}", s.ended_by, s.ended_in_cycle)),
        stress ? "deviator" : "axial strain", 100 * s.worst_tracking_error);
}

Combined CyclicTriaxialKind::combine(const std::vector<Summary>& tests) {
    std::string line = "the tests:";
    std::vector<double> csr, cycles;
    for (const Summary& s : tests) {
        line += s.control == "strain"
                    ? fmt::format(" {:.4g} kPa, ε_cyc {:.3g} %: secant modulus {:.4g} MPa, damping "
                                  "ratio {:.3f};",
                                  s.confining / 1e3, 100 * s.strain_amplitude,
                                  s.secant_modulus / 1e6, s.damping_ratio)
                    : fmt::format(" {:.4g} kPa, CSR {:.3g}: {} cycles{};", s.confining / 1e3, s.csr,
                                  s.ended_by.empty() ? fmt::format("{}", s.cycles)
                                                     : fmt::format("{:.3f}", s.ended_in_cycle),
                                  s.ended_by.empty() ? "" : ", ended by the " + s.ended_by);
        if (s.liquefied) csr.push_back(s.csr), cycles.push_back(s.ended_in_cycle);
    }
    line.pop_back();
    if (const ResistanceCurve c = resistance_curve(csr, cycles); c.a > 0)
        line += fmt::format(
            "; cyclic resistance through {} liquefied tests: CSR = {:.3g} N^−{:.3g} over N = "
            "{:.3g}–{:.3g}{}{}",
            c.points, c.a, c.b, c.n_min, c.n_max,
            std::isfinite(c.at_15()) ? fmt::format(", CSR {:.3g} at 15 cycles", c.at_15())
                                     : std::string(", 15 cycles outside them"),
            std::isfinite(c.r2) ? fmt::format(", r² {:.3f}", c.r2) : "");
    return {combined_json(tests), line};
}

void CyclicTriaxialKind::speed_up(Scenario& s, double factor) {
    auto& t = s.test;
    t.steps_per_cycle = std::max(100, static_cast<int>(std::lround(t.steps_per_cycle / factor)));
    t.rows_per_cycle = std::min(t.rows_per_cycle, t.steps_per_cycle);
}

std::string CyclicTriaxialKind::loading(const Scenario& s) {
    return fmt::format("{} steps per cycle", s.test.steps_per_cycle);
}

void CyclicTriaxialKind::write_files(const std::filesystem::path& dir, const Test& test,
                                     const engine::World&, const io::RunSettings&) {
    write_atomic((dir / table_file).string(), history_csv(test.cycles()));
}

} // namespace grainlab::lab
