#pragma once
// The range checks of the models' parameters: SetupError naming where, the key, the value and
// the accepted range.

#include <string>

namespace grainlab::engine {

/// v ≥ lo (v > lo when `lo_open`), finite.
void require_range(const std::string& where, const char* key, double v, double lo, bool lo_open,
                   const char* range);
/// v ≤ hi (v < hi when `hi_open`).
void require_at_most(const std::string& where, const char* key, double v, double hi, bool hi_open,
                     const char* range);

} // namespace grainlab::engine
