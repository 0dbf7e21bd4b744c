#include "grainlab/engine/models/contact_bond.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/engine/models/require.hpp"

#include <cmath>
#include <fmt/format.h>

namespace grainlab::engine {

void validate(const ContactBondParams& b, const std::string& where) {
    require_range(where, "bond_tensile", b.tensile, 0.0, true,
                  b.unit == ContactBondParams::Unit::force ? "> 0 N" : "> 0 Pa");
    require_range(where, "bond_shear", b.shear, 0.0, true,
                  b.unit == ContactBondParams::Unit::force ? "> 0 N" : "> 0 Pa");
}

} // namespace grainlab::engine
