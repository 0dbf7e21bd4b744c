#include "grainlab/io/text_format.hpp"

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

std::string contact_toml(const engine::LinearParams& p) {
    return fmt::format("emod = {}\nkratio = {}\nfriction = {}\ndamp_normal = {}\n", p.emod,
                       p.kratio, p.friction, p.damp_normal);
}

} // namespace grainlab::io
