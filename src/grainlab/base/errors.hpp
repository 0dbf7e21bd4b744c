#pragma once
// The two ways grainlab refuses to go on, for every layer. Both carry a complete, human-readable
// message; the library never prints or exits by itself.

#include <stdexcept>
#include <string>

namespace grainlab {

/// Invalid input found at set-up, before any step is taken: names the parameter, the value and
/// the accepted range.
class SetupError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// The simulation became unphysical (NaN, excessive overlap, a particle leaving the domain):
/// names the particle ID, its position, the step and the likely cause.
class SimulationError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

} // namespace grainlab
