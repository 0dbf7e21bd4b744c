#pragma once
// The sub-folder of one test of a run of several, named by the stress it differs in ("100kPa").

#include <fmt/format.h>
#include <string>

namespace grainlab::lab {

inline std::string stress_folder(double stress) {
    return fmt::format("{:g}kPa", stress / 1e3);
}

} // namespace grainlab::lab
