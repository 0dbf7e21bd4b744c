#pragma once
// The JSON envelope of every test's summary.json: the test's name, whether it was interrupted,
// its warnings and its fields; several tests of one run: each one's fields and the
// Mohr–Coulomb lines through them. A test writes its fields as `indent"key": value` lines
// (io::json_number_line), the last without a comma.

#include "grainlab/lab/mohr_coulomb.hpp"

#include <string>
#include <utility>
#include <vector>

namespace grainlab::lab {

std::string summary_json(const char* test, const std::string& fields,
                         const std::vector<std::string>& warnings, bool interrupted);

/// `fields` of each test written with an indent of six spaces; `lines` named as their keys
/// ("mohr_coulomb_peak"); `curves`, further `  "key": value,` lines of the kind's own.
std::string combined_json(const char* test,
                          const std::vector<std::pair<const char*, MohrCoulomb>>& lines,
                          const std::vector<std::string>& fields, const std::string& curves = "");

} // namespace grainlab::lab
