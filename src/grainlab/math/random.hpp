#pragma once
// Seeded random numbers that give the same sequence on every platform and library version
// (std::mt19937_64 is specified bit-exactly; the std distributions are not, so they are not used).

#include <cstdint>
#include <random>

namespace grainlab::math {

class Random {
  public:
    explicit Random(std::uint64_t seed) : engine_(seed) {}
    /// Uniform in [0, 1) with 53 random bits.
    double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  private:
    std::mt19937_64 engine_;
};

} // namespace grainlab::math
