#pragma once
// Small pieces of text shared by the files grainlab writes (TOML and JSON).

#include "grainlab/engine/contact_model.hpp"

#include <string>

namespace grainlab::io {

/// A double-quoted string with `"` and `\` escaped (valid in TOML and JSON).
std::string quoted(const std::string& s);

/// One line of a JSON object, `indent"key": value,` (no comma when `last`); a value that is
/// not finite is written null (JSON has no NaN).
std::string json_number_line(const char* indent, const char* key, double value, bool last = false);

/// The TOML lines of a linear contact: emod, kratio, friction, damp_normal, damp_shear,
/// dashpot_mode.
std::string contact_toml(const engine::LinearParams& p);

} // namespace grainlab::io
