#include "grainlab/io/text_format.hpp"

#include <cmath>
#include <fmt/format.h>

namespace grainlab::io {

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

std::string json_number_line(const char* indent, const char* key, double value, bool last) {
    return std::isfinite(value)
               ? fmt::format("{}\"{}\": {:.9g}{}\n", indent, key, value, last ? "" : ",")
               : fmt::format("{}\"{}\": null{}\n", indent, key, last ? "" : ",");
}

std::string contact_toml(const engine::LinearParams& p) {
    return fmt::format("emod = {}\nkratio = {}\nfriction = {}\ndamp_normal = {}\n"
                       "damp_shear = {}\ndashpot_mode = {}\n",
                       p.emod, p.kratio, p.friction, p.damp_normal, p.damp_shear,
                       quoted(engine::dashpot_mode_names[static_cast<int>(p.dashpot_mode)]));
}

std::string model_toml(const engine::ContactModel& m, double bond_gap) {
    using engine::ModelKind;
    std::string out = fmt::format("model = {}\n", quoted(m.name()));
    switch (m.kind) {
    case ModelKind::linear:
        break;
    case ModelKind::rolling_linear:
        out += fmt::format("rolling_friction = {}\nrolling_damping = {}\n", m.rolling.friction,
                           m.rolling.damping);
        break;
    case ModelKind::hertz_mindlin:
        out += fmt::format(
            "hertz = {{ youngs_modulus = {}, poisson = {}, {} = {} }}\n", m.hertz.youngs_modulus,
            m.hertz.poisson, m.hertz.damping_ratio >= 0.0 ? "damping_ratio" : "restitution",
            m.hertz.damping_ratio >= 0.0 ? m.hertz.damping_ratio : m.hertz.restitution);
        break;
    case ModelKind::contact_bond: {
        const bool force = m.contact_bond.unit == engine::ContactBondParams::Unit::force;
        out += fmt::format("bond = {{ tensile = {}, shear = {}, gap = {} }}\n",
                           force ? quoted(fmt::format("{} N", m.contact_bond.tensile))
                                 : fmt::format("{}", m.contact_bond.tensile),
                           force ? quoted(fmt::format("{} N", m.contact_bond.shear))
                                 : fmt::format("{}", m.contact_bond.shear),
                           bond_gap);
        break;
    }
    case ModelKind::parallel_bond: {
        const engine::ParallelBondParams& b = m.parallel_bond;
        out +=
            fmt::format("bond = {{ radius_multiplier = {}, emod = {}, kratio = {}, tensile = {}, "
                        "cohesion = {}, friction_angle = {}, moment_factor = {}, gap = {} }}\n",
                        b.radius_multiplier, b.emod, b.kratio, b.tensile, b.cohesion,
                        b.friction_angle, b.moment_factor, bond_gap);
        break;
    }
    }
    return out;
}

} // namespace grainlab::io
