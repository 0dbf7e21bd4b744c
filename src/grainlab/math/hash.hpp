#pragma once
// FNV-1a, 64 bit: a stable, dependency-free hash of raw bytes, used to fingerprint engine
// state (positions and velocities) so that determinism can be checked from outside a run.

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace grainlab::math {

class Fnv1a {
  public:
    void add_bytes(const void* data, std::size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 1099511628211ull;
    }
    void add(double v) { add_bytes(&v, sizeof v); }
    void add(std::uint64_t v) { add_bytes(&v, sizeof v); }
    std::uint64_t value() const { return h_; }

  private:
    std::uint64_t h_ = 1469598103934665603ull;
};

} // namespace grainlab::math
