#pragma once
// Re-sorting structure-of-arrays stores (particles, clumps) for memory locality.

#include <cstdint>
#include <span>
#include <vector>

namespace grainlab::engine {

/// Reorders v so that new index k holds old index order[k]; an empty (unused) array stays empty.
template <class T>
void apply_order(std::vector<T>& v, std::span<const std::uint32_t> order) {
    if (v.empty()) return;
    std::vector<T> out(v.size());
    for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
    v.swap(out);
}

} // namespace grainlab::engine
