#include "grainlab/engine/models/require.hpp"

#include "grainlab/base/errors.hpp"

#include <cmath>
#include <fmt/format.h>

namespace grainlab::engine {

void require_range(const std::string& where, const char* key, double v, double lo, bool lo_open,
                   const char* range) {
    const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo);
    if (!ok) throw SetupError(fmt::format("{}: {} = {}; accepted range: {}", where, key, v, range));
}
void require_at_most(const std::string& where, const char* key, double v, double hi, bool hi_open,
                     const char* range) {
    if (hi_open ? !(v < hi) : !(v <= hi))
        throw SetupError(fmt::format("{}: {} = {}; accepted range: {}", where, key, v, range));
}

} // namespace grainlab::engine
