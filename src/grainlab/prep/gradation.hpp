#pragma once
// Grading curves (docs/specimens.md): size ranges with mass fractions and a distribution of sizes
// within each range. Sizes are diameters in metres; fractions are by mass (equal to volume
// fractions for one grain density).

#include "grainlab/math/random.hpp"

#include <string>
#include <vector>

namespace grainlab::prep {

/// How sizes are spread inside one range.
enum class WithinRange {
    uniform_diameter, ///< number uniform in diameter (PFC `ball generate radius lo hi`)
    uniform_volume,   ///< mass uniform in diameter: the cumulative curve is straight in the range
    gaussian          ///< number gaussian in diameter, truncated to the range (PFC `gauss`)
};

struct SizeRange {
    double d_lo = 0.0, d_hi = 0.0; ///< [m], d_lo < d_hi (equal: one size)
    double fraction = 0.0;         ///< mass fraction of the whole, (0, 1]
};

/// Characteristic sizes of a grading curve (diameters [m] at 10/30/50/60 % passing by mass).
struct GradingStats {
    double d10 = 0, d30 = 0, d50 = 0, d60 = 0;
    double cu() const { return d60 / d10; }               ///< coefficient of uniformity
    double cc() const { return d30 * d30 / (d10 * d60); } ///< coefficient of curvature
};

class Gradation {
  public:
    Gradation() = default;
    /// Ranges in any order; fractions must sum to 1 (checked by the caller with the key name).
    Gradation(std::vector<SizeRange> ranges, WithinRange within, double gauss_sigma = 1.0 / 6.0);

    const std::vector<SizeRange>& ranges() const { return ranges_; } ///< ascending sizes
    WithinRange within() const { return within_; }
    /// Standard deviation of a gaussian range as a fraction of its width.
    double gauss_sigma() const { return gauss_sigma_; }
    double d_min() const { return ranges_.front().d_lo; }
    double d_max() const { return ranges_.back().d_hi; }

    /// Mass fraction finer than d (the cumulative curve, 0…1).
    double passing(double d) const;
    /// Diameter at which `fraction` (0…1) of the mass passes.
    double size_at(double fraction) const;
    GradingStats stats() const;

    /// Expected volume of one particle drawn from range k [m³], and E[d^p] by number.
    double mean_volume(std::size_t k) const;
    double number_moment(std::size_t k, int p) const;
    /// Expected particle count to fill a solid volume [m³].
    double expected_count(double solid_volume) const;

    /// Draws one diameter from range k.
    double draw(std::size_t k, math::Random& rng) const;

    /// Mass fraction of range k lying below d (0…1 of the range's own mass).
    double range_mass_below(std::size_t k, double d) const;

  private:
    double number_density(std::size_t k, double d) const; ///< unnormalised, in the range
    std::vector<SizeRange> ranges_;
    WithinRange within_ = WithinRange::uniform_diameter;
    double gauss_sigma_ = 1.0 / 6.0;
};

/// D10…D60 of a set of particle diameters, by mass (the generated specimen's curve).
GradingStats stats_of_sizes(std::vector<double> diameters);
/// Mass fraction of the given diameters finer than d.
double passing_of_sizes(const std::vector<double>& diameters, double d);

const char* to_string(WithinRange w);

} // namespace grainlab::prep
