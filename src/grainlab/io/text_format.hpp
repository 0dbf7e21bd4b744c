#pragma once
// Small pieces of text shared by the files grainlab writes (TOML and JSON).

#include "grainlab/engine/contact_model.hpp"

#include <string>

namespace grainlab::io {

/// `s` with `"`, `\` and control characters escaped as TOML and JSON basic strings write them
/// (\n, \t, \r, \u00XX): one line, whatever it holds.
std::string escaped(const std::string& s);
/// escaped(s) in double quotes: a string valid in TOML and JSON.
std::string quoted(const std::string& s);

/// One line of a JSON object, `indent"key": value,` (no comma when `last`); a value that is
/// not finite is written null (JSON has no NaN).
std::string json_number_line(const char* indent, const char* key, double value, bool last = false);

/// The TOML lines of a linear contact: emod, kratio, friction, damp_normal, damp_shear,
/// dashpot_mode.
std::string contact_toml(const engine::LinearParams& p);

} // namespace grainlab::io
