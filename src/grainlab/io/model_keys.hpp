#pragma once
// The contact models' keys of a [material] table (docs/contact-models.md), one row per model
// beside engine::model_row: the keys only it reads, how it reads them and how it writes them
// back into a resolved scenario.

#include "grainlab/engine/contact_model.hpp"
#include "grainlab/io/keys.hpp"
#include "grainlab/io/toml_reader.hpp"

#include <string>

namespace grainlab::io {

/// The keys of the linear part of a contact model (keys.hpp): its springs by PFC's
/// deformability method (emod, kratio) or given directly (kn, ks: PFC's `property kn ks`, the
/// stiffnesses YADE users know), friction and dashpots (docs/contact-models.md).
template <class K, class P>
void linear_contact_keys(K& k, P& p) {
    using engine::DashpotMode;
    using engine::StiffnessMethod;
    const auto& names = engine::dashpot_mode_names;
    // The table's own keys choose the method; without either, the default's (a run: the
    // specimen's) holds.
    if constexpr (std::decay_t<K>::reading)
        if (!k.collecting()) {
            const TomlReader& t = k.toml();
            if (t.has("kn") && (t.has("emod") || t.has("kratio")))
                t.fail(t.has("emod") ? "emod" : "kratio",
                       "and kn are two ways to give the springs: give kn and ks, or emod and "
                       "kratio");
            if (t.has("kn") != t.has("ks") &&
                (t.has("kn") || p.stiffness != StiffnessMethod::direct))
                t.fail(t.has("kn") ? "ks" : "kn", "comes with the other: give kn and ks together");
            if (t.has("kn")) p.stiffness = StiffnessMethod::direct;
            if (t.has("emod") || t.has("kratio")) p.stiffness = StiffnessMethod::deformability;
        }
    const bool direct = p.stiffness == StiffnessMethod::direct;
    k.when("kn and ks (the springs given directly)", direct, [&](auto& d) {
        d.number("kn", p.kn, Dimension::stiffness, 1e-6, 1e15, "(0, 1e15] N/m",
                 "normal stiffness k_n of every contact, instead of emod and kratio");
        d.number("ks", p.ks, Dimension::stiffness, 0.0, 1e15, "[0, 1e15] N/m",
                 "shear stiffness k_s of every contact");
    });
    k.when("no kn (PFC's deformability method)", !direct, [&](auto& d) {
        d.number("emod", p.emod, Dimension::stress, 1.0, 1e13, "(0, 1e13] Pa",
                 "effective modulus E*: k_n = π r_min² E*/(R1 + R2) (a wall: R2 = 0)");
        d.number("kratio", p.kratio, Dimension::none, 1e-3, 1e3, "[0.001, 1000]", "k_n/k_s");
    });
    k.number("friction", p.friction, Dimension::none, 0.0, 10.0, "[0, 10]",
             "friction coefficient μ");
    k.number("damp_normal", p.damp_normal, Dimension::none, 0.0, 1.0, "[0, 1]",
             "critical-damping ratio of the normal dashpot (PFC's dp_nratio)");
    k.number("damp_shear", p.damp_shear, Dimension::none, 0.0, 1.0, "[0, 1]",
             "critical-damping ratio of the shear dashpot (PFC's dp_sratio)");
    k.choice("dashpot_mode", p.dashpot_mode,
             {{names[0], DashpotMode::full},
              {names[1], DashpotMode::no_tension},
              {names[2], DashpotMode::slip_cut},
              {names[3], DashpotMode::both}},
             "PFC's dp_mode 0–3: whether the normal dashpot may pull and the shear dashpot "
             "gives way to friction");
}

/// A contact model read from the keys of `t` beyond its linear part: `model` (a keyword of
/// engine::model_row), and the keys of that model (`rolling_friction`, `rolling_damping`; the
/// tables `hertz` and `bond`); a key of another model is an error. `linear` is the linear
/// part, already read from t.
engine::ContactModel read_model(const TomlReader& t, const engine::LinearParams& linear);
/// `model` and every key a model reads beyond its linear part, each once.
std::vector<std::string> model_key_names();
/// The Markdown reference of each model's own keys (docs/scenario-keys.md).
std::string model_key_reference();
/// The bond installation gap of `t` (its table `bond`, key `gap`; default 0).
double read_bond_gap(const TomlReader& t);
/// Contact-bond strengths from a moisture content: `content` and a `table` of
/// [moisture, tensile, shear] rows (moisture increasing, strengths as stresses), linear between
/// rows.
engine::ContactBondParams moisture_strengths(const TomlReader& t);
/// `model = …` and the model's keys as TOML lines (the tables `hertz` and `bond` inline).
std::string model_toml(const engine::ContactModel& m, double bond_gap);

} // namespace grainlab::io
