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

} // namespace grainlab::io
