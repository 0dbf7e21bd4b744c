#pragma once
// The contact models' keys of a [material] table (docs/contact-models.md), one row per model
// beside engine::model_row: the keys only it reads, how it reads them and how it writes them
// back into a resolved scenario.

#include "grainlab/engine/contact_model.hpp"
#include "grainlab/io/toml_reader.hpp"

#include <string>

namespace grainlab::io {

/// A contact model read from the keys of `t` beyond its linear part: `model` (a keyword of
/// engine::model_row), and the keys of that model (`rolling_friction`, `rolling_damping`; the
/// tables `hertz` and `bond`); a key of another model is an error. `linear` is the linear
/// part, already read from t.
engine::ContactModel read_model(const TomlReader& t, const engine::LinearParams& linear);
/// The bond installation gap of `t` (its table `bond`, key `gap`; default 0).
double read_bond_gap(const TomlReader& t);
/// Contact-bond strengths from a moisture content: `content` and a `table` of
/// [moisture, tensile, shear] rows (moisture increasing, strengths as stresses), linear between
/// rows.
engine::ContactBondParams moisture_strengths(const TomlReader& t);
/// `model = …` and the model's keys as TOML lines (the tables `hertz` and `bond` inline).
std::string model_toml(const engine::ContactModel& m, double bond_gap);

} // namespace grainlab::io
