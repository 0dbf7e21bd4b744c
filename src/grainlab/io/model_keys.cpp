#include "grainlab/io/model_keys.hpp"

#include "grainlab/io/text_format.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <vector>

namespace grainlab::io {

using engine::ContactModel;
using engine::ModelKind;

engine::ContactBondParams moisture_strengths(const TomlReader& t) {
    t.only({"content", "table"});
    const auto rows = t.rows("table", {Dimension::fraction, Dimension::stress, Dimension::stress});
    if (rows.size() < 2) t.fail("table", "needs at least two rows [moisture, tensile, shear]");
    for (std::size_t i = 1; i < rows.size(); ++i)
        if (!(rows[i][0] > rows[i - 1][0]))
            t.fail(fmt::format("table[{}]", i), "moisture contents must increase row to row");
    for (std::size_t i = 0; i < rows.size(); ++i)
        if (!(rows[i][1] > 0.0 && rows[i][2] > 0.0))
            t.fail(fmt::format("table[{}]", i), "strengths must be > 0 Pa");
    const double lo = rows.front()[0], hi = rows.back()[0];
    const double w =
        t.number("content", Dimension::fraction, {}, lo, hi,
                 fmt::format("[{:g} %, {:g} %] (the table's span)", 100 * lo, 100 * hi).c_str());
    std::size_t k = 1;
    while (k + 1 < rows.size() && rows[k][0] < w) ++k;
    const double f = (w - rows[k - 1][0]) / (rows[k][0] - rows[k - 1][0]);
    engine::ContactBondParams b;
    b.unit = engine::ContactBondParams::Unit::stress;
    b.tensile = rows[k - 1][1] + f * (rows[k][1] - rows[k - 1][1]);
    b.shear = rows[k - 1][2] + f * (rows[k][2] - rows[k - 1][2]);
    return b;
}

namespace {
/// What a model reads beyond its linear part, and writes back into the resolved scenario.
struct ModelKeys {
    ModelKind kind;                ///< its row of engine::model_row (the keyword)
    std::vector<const char*> keys; ///< the keys of [material] only it reads
    ContactModel (*read)(const TomlReader& t, const engine::LinearParams& linear);
    std::string (*write)(const ContactModel& m, double bond_gap);
};

ContactModel read_linear(const TomlReader&, const engine::LinearParams& linear) {
    return linear;
}

ContactModel read_rolling(const TomlReader& t, const engine::LinearParams& linear) {
    ContactModel m = ContactModel::rolling_linear(
        linear, t.number("rolling_friction", Dimension::none, {}, 0.0, 10.0, "[0, 10]"));
    m.rolling.damping = t.number("rolling_damping", Dimension::none, 0.0, 0.0, 1.0, "[0, 1]");
    return m;
}

ContactModel read_hertz(const TomlReader& t, const engine::LinearParams& linear) {
    const TomlReader ht = t.table("hertz");
    ht.only({"youngs_modulus", "poisson", "restitution", "damping_ratio"});
    engine::HertzParams h;
    h.youngs_modulus =
        ht.number("youngs_modulus", Dimension::stress, {}, 1.0, 1e13, "(0, 1e13] Pa");
    h.poisson = ht.number("poisson", Dimension::none, 0.25, 0.0, 0.499, "[0, 0.499]");
    // The restitution an impact really has; or the dashpot's ratio β itself (physics.md §7).
    if (ht.has("damping_ratio") && ht.has("restitution"))
        ht.fail("damping_ratio", "sets the damping that restitution gives: give one of them");
    h.restitution = ht.number("restitution", Dimension::none, 0.5, 1e-3, 1.0, "[0.001, 1]");
    if (ht.has("damping_ratio"))
        h.damping_ratio = ht.number("damping_ratio", Dimension::none, {}, 0.0, 0.999, "[0, 0.999]");
    h.friction = linear.friction;
    return ContactModel::hertz_mindlin(h);
}

ContactModel read_contact_bond(const TomlReader& t, const engine::LinearParams& linear) {
    const TomlReader bt = t.table("bond");
    bt.only({"tensile", "shear", "gap", "moisture"});
    engine::ContactBondParams b;
    if (bt.has("moisture")) {
        if (bt.has("tensile") || bt.has("shear"))
            bt.fail("moisture", "gives the strengths: leave out tensile and shear");
        b = moisture_strengths(bt.table("moisture"));
    } else {
        // Strengths as forces ("10 N") or as stresses on π r_min² ("150 kPa", numbers).
        auto is_force = [&](const char* key) {
            if (!bt.has(key)) return false;
            const auto* str = bt.node(key).as_string();
            return str && str->get().size() > 1 && str->get().back() == 'N';
        };
        const bool force = is_force("tensile");
        if (is_force("shear") != force)
            bt.fail("shear", "give tensile and shear both as forces (N) or both as stresses (Pa)");
        const Dimension dim = force ? Dimension::force : Dimension::stress;
        const char* range = force ? "(0, 1e12] N" : "(0, 1e12] Pa";
        b.unit = force ? engine::ContactBondParams::Unit::force
                       : engine::ContactBondParams::Unit::stress;
        b.tensile = bt.number("tensile", dim, {}, 1e-12, 1e12, range);
        b.shear = bt.number("shear", dim, {}, 1e-12, 1e12, range);
    }
    return ContactModel::linear_contact_bond(linear, b);
}

ContactModel read_parallel_bond(const TomlReader& t, const engine::LinearParams& linear) {
    const TomlReader bt = t.table("bond");
    bt.only({"radius_multiplier", "emod", "kratio", "tensile", "cohesion", "friction_angle",
             "moment_factor", "gap"});
    engine::ParallelBondParams b;
    b.radius_multiplier =
        bt.number("radius_multiplier", Dimension::none, 1.0, 1e-3, 10.0, "[0.001, 10]");
    b.emod = bt.number("emod", Dimension::stress, linear.emod, 1.0, 1e13, "(0, 1e13] Pa");
    b.kratio = bt.number("kratio", Dimension::none, linear.kratio, 1e-3, 1e3, "[0.001, 1000]");
    b.tensile = bt.number("tensile", Dimension::stress, {}, 1e-6, 1e13, "(0, 1e13] Pa");
    b.cohesion = bt.number("cohesion", Dimension::stress, {}, 1e-6, 1e13, "(0, 1e13] Pa");
    b.friction_angle =
        bt.number("friction_angle", Dimension::none, 0.0, 0.0, 89.9, "[0, 89.9] degrees");
    b.moment_factor = bt.number("moment_factor", Dimension::none, 1.0, 0.0, 1.0, "[0, 1]");
    return ContactModel::linear_parallel_bond(linear, b);
}

std::string write_nothing(const ContactModel&, double) {
    return {};
}

std::string write_rolling(const ContactModel& m, double) {
    return fmt::format("rolling_friction = {}\nrolling_damping = {}\n", m.rolling.friction,
                       m.rolling.damping);
}

std::string write_hertz(const ContactModel& m, double) {
    return fmt::format("hertz = {{ youngs_modulus = {}, poisson = {}, {} = {} }}\n",
                       m.hertz.youngs_modulus, m.hertz.poisson,
                       m.hertz.damping_ratio >= 0.0 ? "damping_ratio" : "restitution",
                       m.hertz.damping_ratio >= 0.0 ? m.hertz.damping_ratio : m.hertz.restitution);
}

std::string write_contact_bond(const ContactModel& m, double bond_gap) {
    const bool force = m.contact_bond.unit == engine::ContactBondParams::Unit::force;
    auto strength = [force](double v) {
        return force ? quoted(fmt::format("{} N", v)) : fmt::format("{}", v);
    };
    return fmt::format("bond = {{ tensile = {}, shear = {}, gap = {} }}\n",
                       strength(m.contact_bond.tensile), strength(m.contact_bond.shear), bond_gap);
}

std::string write_parallel_bond(const ContactModel& m, double bond_gap) {
    const engine::ParallelBondParams& b = m.parallel_bond;
    return fmt::format("bond = {{ radius_multiplier = {}, emod = {}, kratio = {}, tensile = {}, "
                       "cohesion = {}, friction_angle = {}, moment_factor = {}, gap = {} }}\n",
                       b.radius_multiplier, b.emod, b.kratio, b.tensile, b.cohesion,
                       b.friction_angle, b.moment_factor, bond_gap);
}

/// One row per model, in engine::ModelKind order.
const std::vector<ModelKeys>& model_keys() {
    static const std::vector<ModelKeys> rows = {
        {ModelKind::linear, {}, read_linear, write_nothing},
        {ModelKind::rolling_linear,
         {"rolling_friction", "rolling_damping"},
         read_rolling,
         write_rolling},
        {ModelKind::hertz_mindlin, {"hertz"}, read_hertz, write_hertz},
        {ModelKind::contact_bond, {"bond"}, read_contact_bond, write_contact_bond},
        {ModelKind::parallel_bond, {"bond"}, read_parallel_bond, write_parallel_bond},
    };
    return rows;
}

const ModelKeys& keys_of(ModelKind kind) {
    return model_keys()[static_cast<std::size_t>(kind)];
}
} // namespace

std::vector<std::string> model_key_names() {
    std::vector<std::string> out{"model"};
    for (const ModelKeys& row : model_keys())
        for (const char* key : row.keys)
            if (std::find(out.begin(), out.end(), key) == out.end()) out.push_back(key);
    return out;
}

ContactModel read_model(const TomlReader& t, const engine::LinearParams& linear) {
    std::vector<std::string> keywords;
    for (const ModelKeys& row : model_keys())
        keywords.push_back(engine::model_row(row.kind).keyword);
    const std::string keyword = t.choice("model", keywords, keywords.front());
    const ModelKeys* chosen = nullptr;
    for (const ModelKeys& row : model_keys())
        if (keyword == engine::model_row(row.kind).keyword) chosen = &row;
    // A key of another model is an error naming the models that read it.
    for (const ModelKeys& row : model_keys())
        for (const char* key : row.keys) {
            const auto& mine = chosen->keys;
            if (!t.has(key) || std::find_if(mine.begin(), mine.end(), [&](const char* k) {
                                   return std::string(k) == key;
                               }) != mine.end())
                continue;
            std::string by;
            for (const ModelKeys& other : model_keys())
                for (const char* k : other.keys)
                    if (std::string(k) == key)
                        by += fmt::format("{}\"{}\"", by.empty() ? "" : " or ",
                                          engine::model_row(other.kind).keyword);
            t.fail(key, fmt::format("is used by model = {} only", by));
        }
    ContactModel m = chosen->read(t, linear);
    m.validate(fmt::format("{}: [{}]", t.file(), t.prefix()));
    return m;
}

double read_bond_gap(const TomlReader& t) {
    return t.table("bond").number("gap", Dimension::length, 0.0, 0.0, 1.0, "[0, 1] m");
}

std::string model_toml(const ContactModel& m, double bond_gap) {
    return fmt::format("model = {}\n", quoted(m.name())) + keys_of(m.kind).write(m, bond_gap);
}

} // namespace grainlab::io
