#include "grainlab/lab/summary_json.hpp"

#include "grainlab/io/text_format.hpp"

#include <fmt/format.h>

namespace grainlab::lab {

std::string summary_json(const char* test, const std::string& fields,
                         const std::vector<std::string>& warnings, bool interrupted) {
    std::string w;
    for (const auto& x : warnings) w += (w.empty() ? "" : ", ") + io::quoted(x);
    return fmt::format("{{\n  \"test\": \"{}\",\n  \"interrupted\": {},\n  \"warnings\": [{}],\n"
                       "{}}}\n",
                       test, interrupted, w, fields);
}

std::string combined_json(const char* test,
                          const std::vector<std::pair<const char*, MohrCoulomb>>& lines,
                          const std::vector<std::string>& fields, const std::string& curves) {
    std::string out = fmt::format("{{\n  \"test\": \"{}\",\n", test);
    for (const auto& [key, m] : lines)
        out += fmt::format("  \"{}\": {{\"friction_angle_deg\": {:.9g}, \"cohesion_Pa\": {:.9g}, "
                           "\"r2\": {:.9g}}},\n",
                           key, m.friction_deg, m.cohesion, m.r2);
    out += curves + "  \"tests\": [\n";
    for (std::size_t i = 0; i < fields.size(); ++i)
        out += fmt::format("    {{\n{}    }}{}\n", fields[i], i + 1 < fields.size() ? "," : "");
    return out + "  ]\n}\n";
}

} // namespace grainlab::lab
