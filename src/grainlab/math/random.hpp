#pragma once
// Seeded random numbers that give the same sequence on every platform and library version
// (std::mt19937_64 is specified bit-exactly; the std distributions are not, so they are not used).

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace grainlab::math {

class Random {
  public:
    explicit Random(std::uint64_t seed) : engine_(seed) {}
    /// Uniform in [0, 1) with 53 random bits.
    double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// Standard normal (Box–Muller, one value per call; the other is discarded so that every call
    /// consumes exactly two uniforms).
    double normal() {
        const double u1 = 1.0 - uniform(); // (0, 1]: log is finite
        const double u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }

  private:
    std::mt19937_64 engine_;
};

} // namespace grainlab::math
