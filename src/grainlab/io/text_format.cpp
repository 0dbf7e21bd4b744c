#include "grainlab/io/text_format.hpp"

#include "grainlab/io/keys.hpp"
#include "grainlab/io/model_keys.hpp"

#include <cmath>
#include <fmt/format.h>

namespace grainlab::io {

std::string escaped(const std::string& s) {
    std::string out;
    for (const char c : s) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\')
            out += '\\', out += c;
        else if (c == '\n')
            out += "\\n";
        else if (c == '\t')
            out += "\\t";
        else if (c == '\r')
            out += "\\r";
        else if (u < 0x20 || u == 0x7f)
            out += fmt::format("\\u{:04X}", u);
        else
            out += c;
    }
    return out;
}

std::string quoted(const std::string& s) {
    std::string out = "\"";
    out += escaped(s);
    out += '"';
    return out;
}

std::string json_number_line(const char* indent, const char* key, double value, bool last) {
    return std::isfinite(value)
               ? fmt::format("{}\"{}\": {:.9g}{}\n", indent, key, value, last ? "" : ",")
               : fmt::format("{}\"{}\": null{}\n", indent, key, last ? "" : ",");
}

std::string contact_toml(const engine::LinearParams& p) {
    KeyWriter w("");
    linear_contact_keys(w, p);
    return w.lines();
}

} // namespace grainlab::io
