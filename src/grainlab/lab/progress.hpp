#pragma once
// Wall-clock helpers of the tests' progress lines.

#include <chrono>
#include <cstdint>
#include <fmt/format.h>
#include <string>

namespace grainlab::lab {

/// Monotonic wall time [ms].
inline std::int64_t now_ms() {
    return std::chrono::duration_cast<std::chrono::milliseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

/// True (and `last` reset to now) once `interval_ms` have passed since `last`.
inline bool tick(std::int64_t& last, std::int64_t interval_ms = 2000) {
    const std::int64_t t = now_ms();
    if (t - last < interval_ms) return false;
    last = t;
    return true;
}

/// "42 s" below two minutes, else "17 min".
inline std::string duration_text(double seconds) {
    return seconds < 120 ? fmt::format("{:.0f} s", seconds)
                         : fmt::format("{:.0f} min", seconds / 60);
}

} // namespace grainlab::lab
