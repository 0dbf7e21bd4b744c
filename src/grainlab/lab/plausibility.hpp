#pragma once
// Results a laboratory would not believe: a warning when a test's peak friction angle is outside
// what sands and gravels show, or its stress is below 1 kPa (a unit forgotten). Their peak angles
// lie between about 30° (loose) and 50–55° (very dense, low stress): Bolton's (1986) φ′_peak =
// φ′_cv + 3 I_R with φ′_cv of 30–37° and a relative dilatancy index I_R of at most 4–5. A DEM
// result far outside it says more of the micro-parameters than of the soil.

#include <fmt/format.h>
#include <optional>
#include <string>

namespace grainlab::lab {

inline constexpr double plausible_peak_friction_deg[2] = {15.0, 60.0};

/// A warning for a peak friction angle outside [15°, 60°], or none.
inline std::optional<std::string> implausible_peak_friction(double phi_deg) {
    const auto [lo, hi] = plausible_peak_friction_deg;
    if (!(phi_deg < lo || phi_deg > hi)) return std::nullopt;
    return fmt::format("the peak friction angle {:.1f}° is outside what sands and gravels show in "
                       "the laboratory (about 30–55°): check the micro-parameters (friction, "
                       "rolling resistance, porosity) before reading the results as a soil's",
                       phi_deg);
}

/// A warning for a test's stress below 1 kPa, or none: a bare number in a scenario is in Pa, so
/// `confining = 100` is 100 Pa, where a laboratory's stresses are tens to thousands of kPa.
inline std::optional<std::string> implausible_stress(const char* key, double pa) {
    if (!(pa < 1e3)) return std::nullopt;
    return fmt::format("{} = {:.4g} Pa is below 1 kPa, far below a laboratory's: a bare number "
                       "is in Pa (write \"{:.4g} kPa\" for kilopascals)",
                       key, pa, pa);
}

} // namespace grainlab::lab
