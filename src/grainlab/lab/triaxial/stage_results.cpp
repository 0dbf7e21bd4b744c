#include "grainlab/lab/triaxial/stage_results.hpp"

#include "grainlab/io/text_format.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>

namespace grainlab::lab {

namespace {
constexpr double none = std::numeric_limits<double>::quiet_NaN();

void isotropic(StageResult& s) {
    const double decades = std::log10(s.end_p / s.start_p);
    if (!(s.start_p > 0.0 && s.end_p > 0.0) || decades == 0.0) return;
    const double index = -(s.end_void_ratio - s.start_void_ratio) / decades;
    (decades > 0.0 ? s.compression_index : s.swelling_index) = index;
}

void k0(StageResult& s, const std::vector<const HistoryRow*>& rows) {
    const HistoryRow &a = *rows.front(), &b = *rows.back();
    s.k0 = b.sigma1 > 0.0 ? b.sigma3 / b.sigma1 : none;
    const double mid = 0.5 * (a.sigma1 + b.sigma1);
    const auto half = std::find_if(rows.begin(), rows.end(), [&](const HistoryRow* r) {
        return b.sigma1 >= a.sigma1 ? r->sigma1 >= mid : r->sigma1 <= mid;
    });
    if (half != rows.end() && (*half)->sigma1 != b.sigma1)
        s.k0_increment = (b.sigma3 - (*half)->sigma3) / (b.sigma1 - (*half)->sigma1);
    if (b.axial_strain != a.axial_strain)
        s.constrained_modulus = (b.sigma1 - a.sigma1) / (b.axial_strain - a.axial_strain);
    // The radius from the start, exactly: r² ∝ V/H = (1 − ε_v)/(1 − ε_a) times the reference's
    // (the rows' ε_r = (ε_v − ε_a)/2 is the small-strain one, which drifts by ε_r0 Δε_a).
    const auto section = [](const HistoryRow& r) {
        return (1.0 - r.volumetric_strain) / (1.0 - r.axial_strain);
    };
    s.max_lateral_strain = 0.0;
    for (const HistoryRow* r : rows)
        s.max_lateral_strain =
            std::fmax(s.max_lateral_strain, std::fabs(1.0 - std::sqrt(section(*r) / section(a))));
}

void shear(StageResult& s, const TriaxialStage& st, const std::vector<const HistoryRow*>& rows) {
    s.peak_q = 0.0;
    for (const HistoryRow* r : rows) s.peak_q = std::fmax(s.peak_q, r->q);
    // The mobilised friction at its largest; with the box's sides apart, σ3 is the x walls'.
    const bool sides = st.intermediate != Intermediate::axisymmetric;
    double best = -1.0;
    for (const HistoryRow* r : rows) {
        if (sides && r->sides.size() != 4) continue;
        const double s3 = sides ? 0.5 * (r->sides[0].stress + r->sides[1].stress) : r->sigma3;
        const double ratio = r->sigma1 + s3 > 0.0 ? (r->sigma1 - s3) / (r->sigma1 + s3) : -1.0;
        if (ratio <= best) continue;
        best = ratio;
        s.peak_friction_deg = std::asin(std::clamp(ratio, -1.0, 1.0)) * 180.0 / std::numbers::pi;
        if (sides && r->sigma1 != s3)
            s.intermediate_ratio_b =
                (0.5 * (r->sides[2].stress + r->sides[3].stress) - s3) / (r->sigma1 - s3);
    }
    if (st.drainage != Drainage::drained || sides || !(s.start_p > 0.0)) return;
    const double slope = st.path == StressPath::constant_p        ? 0.0
                         : st.path == StressPath::constant_sigma3 ? 1.0 / 3.0
                                                                  : 1.0 / st.dq_dp;
    s.max_path_error = 0.0;
    for (const HistoryRow* r : rows)
        s.max_path_error =
            std::fmax(s.max_path_error,
                      std::fabs(r->p_eff - (s.start_p + slope * (r->q - s.start_q))) / s.start_p);
}

void unload_reload(StageResult& s, const std::vector<const HistoryRow*>& rows) {
    // The turning point: where the unloading ends and the strain reverses (a loose specimen
    // can go on losing q while it reloads, so the lowest q need not be there).
    const HistoryRow* low =
        *std::min_element(rows.begin(), rows.end(), [](const auto* a, const auto* b) {
            return a->axial_strain < b->axial_strain;
        });
    const HistoryRow &top = *rows.front(), &end = *rows.back();
    if (top.axial_strain > low->axial_strain)
        s.unload_reload_modulus = (top.q - low->q) / (top.axial_strain - low->axial_strain);
    if (end.axial_strain > low->axial_strain)
        s.reload_modulus = (end.q - low->q) / (end.axial_strain - low->axial_strain);
}
} // namespace

StageResult::StageResult()
    : compression_index(none), swelling_index(none), k0(none), k0_increment(none),
      constrained_modulus(none), max_lateral_strain(none), peak_q(none), max_path_error(none),
      peak_friction_deg(none), intermediate_ratio_b(none), unload_reload_modulus(none),
      reload_modulus(none), creep_axial_strain(none), creep_volumetric_strain(none) {}

std::vector<StageResult> stage_results(const std::vector<HistoryRow>& history,
                                       const std::vector<TriaxialStage>& stages) {
    const std::vector<std::string> labels = stage_labels(stages);
    std::vector<StageResult> out;
    for (std::size_t i = 0; i < stages.size(); ++i) {
        std::vector<const HistoryRow*> rows;
        for (const HistoryRow& r : history)
            if (r.stage == labels[i]) rows.push_back(&r);
        StageResult s;
        s.stage = labels[i], s.type = stages[i].type, s.rows = rows.size();
        if (rows.size() < 2) { // interrupted before it had a row of its own
            out.push_back(std::move(s));
            continue;
        }
        const HistoryRow &a = *rows.front(), &b = *rows.back();
        s.start_axial_strain = a.axial_strain, s.end_axial_strain = b.axial_strain;
        s.start_volumetric_strain = a.volumetric_strain,
        s.end_volumetric_strain = b.volumetric_strain;
        s.start_p = a.p_eff, s.end_p = b.p_eff, s.start_q = a.q, s.end_q = b.q;
        s.start_void_ratio = a.void_ratio, s.end_void_ratio = b.void_ratio;
        switch (s.type) {
        case StageType::isotropic:
            isotropic(s);
            break;
        case StageType::k0:
            k0(s, rows);
            break;
        case StageType::shear:
            shear(s, stages[i], rows);
            break;
        case StageType::unload_reload:
            unload_reload(s, rows);
            break;
        case StageType::hold:
            s.creep_axial_strain = b.axial_strain - a.axial_strain;
            s.creep_volumetric_strain = b.volumetric_strain - a.volumetric_strain;
            break;
        }
        out.push_back(std::move(s));
    }
    return out;
}

std::string stage_results_json(const std::vector<StageResult>& results, const char* indent) {
    const std::string in = std::string(indent) + "    ";
    std::string out = fmt::format("{}\"stages\": [\n", indent);
    for (std::size_t i = 0; i < results.size(); ++i) {
        const StageResult& s = results[i];
        std::vector<std::pair<const char*, double>> v{
            {"rows", static_cast<double>(s.rows)},
            {"start_axial_strain", s.start_axial_strain},
            {"end_axial_strain", s.end_axial_strain},
            {"start_volumetric_strain", s.start_volumetric_strain},
            {"end_volumetric_strain", s.end_volumetric_strain},
            {"start_p_eff_Pa", s.start_p},
            {"end_p_eff_Pa", s.end_p},
            {"start_q_Pa", s.start_q},
            {"end_q_Pa", s.end_q},
            {"start_void_ratio", s.start_void_ratio},
            {"end_void_ratio", s.end_void_ratio}};
        const auto add = [&](const char* k, double x) { v.emplace_back(k, x); };
        switch (s.type) {
        case StageType::isotropic:
            add("compression_index", s.compression_index), add("swelling_index", s.swelling_index);
            break;
        case StageType::k0:
            add("k0", s.k0), add("k0_increment", s.k0_increment);
            add("constrained_modulus_Pa", s.constrained_modulus);
            add("max_lateral_strain", s.max_lateral_strain);
            break;
        case StageType::shear:
            add("peak_q_Pa", s.peak_q), add("max_path_error", s.max_path_error);
            add("peak_friction_angle_deg", s.peak_friction_deg);
            add("intermediate_ratio_b", s.intermediate_ratio_b);
            break;
        case StageType::unload_reload:
            add("unload_reload_modulus_Pa", s.unload_reload_modulus);
            add("reload_modulus_Pa", s.reload_modulus);
            break;
        case StageType::hold:
            add("creep_axial_strain", s.creep_axial_strain);
            add("creep_volumetric_strain", s.creep_volumetric_strain);
            break;
        }
        out += fmt::format("{}  {{\n{}\"stage\": {},\n{}\"type\": {},\n", indent, in,
                           io::quoted(s.stage), in, io::quoted(to_string(s.type)));
        for (std::size_t k = 0; k < v.size(); ++k)
            out += io::json_number_line(in.c_str(), v[k].first, v[k].second, k + 1 == v.size());
        out += fmt::format("{}  }}{}\n", indent, i + 1 < results.size() ? "," : "");
    }
    return out + fmt::format("{}]", indent);
}

std::string stage_results_text(const std::vector<StageResult>& results) {
    std::string out;
    for (const StageResult& s : results) {
        std::string r;
        switch (s.type) {
        case StageType::isotropic:
            r = std::isfinite(s.compression_index)
                    ? fmt::format("compression index {:.4g}", s.compression_index)
                    : fmt::format("swelling index {:.4g}", s.swelling_index);
            break;
        case StageType::k0:
            r = fmt::format("K0 {:.3f} (increment {:.3f}), lateral strain at most {:.1e}", s.k0,
                            s.k0_increment, s.max_lateral_strain);
            break;
        case StageType::shear:
            r = fmt::format("peak q {:.4g} kPa, φ_peak {:.1f}°", s.peak_q / 1e3,
                            s.peak_friction_deg);
            if (std::isfinite(s.intermediate_ratio_b))
                r += fmt::format(" (b = {:.2f} at it)", s.intermediate_ratio_b);
            if (std::isfinite(s.max_path_error))
                r += fmt::format(", p′ within {:.2f} % of its path", 100 * s.max_path_error);
            break;
        case StageType::unload_reload:
            r = fmt::format("E_ur {:.4g} MPa (reloading {:.4g} MPa)", s.unload_reload_modulus / 1e6,
                            s.reload_modulus / 1e6);
            break;
        case StageType::hold:
            r = fmt::format("creep {:.3g} % axial, {:.3g} % volumetric", 100 * s.creep_axial_strain,
                            100 * s.creep_volumetric_strain);
            break;
        }
        out += fmt::format("{}{}: {}", out.empty() ? "" : "; ", s.stage, r);
    }
    return out;
}

} // namespace grainlab::lab
