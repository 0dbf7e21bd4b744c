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
/// The installation gap of a bond model's [material.bond] table.
template <class K>
void bond_gap_key(K& k, double& gap) {
    k.number("gap", gap, Dimension::length, 0.0, 1.0, "[0, 1] m",
             "pairs (and particle–wall contacts) at most this far apart are bonded (PFC's bond "
             "gap)");
}

// Each model's keys beyond its linear part, declared once (keys.hpp): `Params` holds them,
// start() gives their defaults, make() the model, params() a model's values to write back.

struct LinearKeys {
    static constexpr ModelKind kind = ModelKind::linear;
    struct Params {};
    static Params start(const engine::LinearParams&) { return {}; }
    template <class K, class P>
    static void keys(K&, P&, double&) {}
    static ContactModel make(const engine::LinearParams& l, const Params&) { return l; }
    static Params params(const ContactModel&) { return {}; }
};

struct RollingKeys {
    static constexpr ModelKind kind = ModelKind::rolling_linear;
    using Params = engine::RollingParams;
    static Params start(const engine::LinearParams&) { return {}; }
    template <class K, class P>
    static void keys(K& k, P& r, double&) {
        k.required("rolling_friction", r.friction, Dimension::none, 0.0, 10.0, "[0, 10]",
                   "rolling-resistance coefficient μ_r: |M_r| ≤ μ_r R̄ F_n");
        k.number("rolling_damping", r.damping, Dimension::none, 0.0, 1.0, "[0, 1]",
                 "critical-damping ratio of the rolling dashpot (0: PFC's rrlinear)");
    }
    static ContactModel make(const engine::LinearParams& l, const Params& r) {
        ContactModel m = ContactModel::rolling_linear(l, r.friction);
        m.rolling.damping = r.damping;
        return m;
    }
    static Params params(const ContactModel& m) { return m.rolling; }
};

struct HertzKeys {
    static constexpr ModelKind kind = ModelKind::hertz_mindlin;
    using Params = engine::HertzParams;
    static Params start(const engine::LinearParams&) {
        Params h;
        h.poisson = 0.25, h.restitution = 0.5;
        return h;
    }
    template <class K, class P>
    static void keys(K& k, P& h, double&) {
        k.table("hertz", "Hertz–Mindlin contacts (their friction is material.friction)",
                [&](auto& t) {
                    t.required("youngs_modulus", h.youngs_modulus, Dimension::stress, 1.0, 1e13,
                               "(0, 1e13] Pa", "Young's modulus E of the grains");
                    t.number("poisson", h.poisson, Dimension::none, 0.0, 0.499, "[0, 0.499]",
                             "Poisson's ratio ν of the grains");
                    // The restitution an impact really has, or the dashpot's ratio β itself.
                    if constexpr (std::decay_t<decltype(t)>::reading)
                        if (!t.collecting() && t.toml().has("damping_ratio") &&
                            t.toml().has("restitution"))
                            t.toml().fail("damping_ratio", "sets the damping that restitution "
                                                           "gives: give one of them");
                    std::optional<double> beta;
                    if (h.damping_ratio >= 0.0) beta = h.damping_ratio;
                    t.optional("damping_ratio", beta, Dimension::none, 0.0, 0.999, "[0, 0.999]",
                               "critical-damping ratio β of the normal dashpot itself");
                    if constexpr (std::decay_t<decltype(t)>::reading)
                        h.damping_ratio = beta.value_or(-1.0);
                    t.when("no damping_ratio", !beta, [&](auto& w) {
                        w.number("restitution", h.restitution, Dimension::none, 1e-3, 1.0,
                                 "[0.001, 1]", "normal coefficient of restitution e of an impact");
                    });
                });
    }
    static ContactModel make(const engine::LinearParams& l, Params h) {
        h.friction = l.friction;
        return ContactModel::hertz_mindlin(h);
    }
    static Params params(const ContactModel& m) { return m.hertz; }
};

struct ContactBondKeys {
    static constexpr ModelKind kind = ModelKind::contact_bond;
    using Params = engine::ContactBondParams;
    static Params start(const engine::LinearParams&) { return {}; }
    template <class K, class P>
    static void keys(K& k, P& cb, double& gap) {
        using Unit = engine::ContactBondParams::Unit;
        k.table("bond", "contact bonds (PFC's linearcbond)", [&](auto& b) {
            constexpr bool reading = std::decay_t<decltype(b)>::reading;
            bool moisture = false;
            if constexpr (reading)
                if (!b.collecting()) {
                    moisture = b.toml().has("moisture");
                    if (moisture && (b.toml().has("tensile") || b.toml().has("shear")))
                        b.toml().fail("moisture",
                                      "gives the strengths: leave out tensile and shear");
                }
            b.when("no moisture", !moisture, [&](auto& w) {
                bool tensile_force = cb.unit == Unit::force, shear_force = tensile_force;
                w.strength("tensile", cb.tensile, tensile_force,
                           "tensile strength: a force, or a stress on π r_min²");
                w.strength("shear", cb.shear, shear_force,
                           "shear strength, a force or a stress as tensile");
                if constexpr (reading)
                    if (!w.collecting()) {
                        if (tensile_force != shear_force)
                            w.toml().fail("shear", "give tensile and shear both as forces (N) or "
                                                   "both as stresses (Pa)");
                        cb.unit = tensile_force ? Unit::force : Unit::stress;
                    }
            });
            b.external("moisture", "strengths from a moisture content: `content` and a `table` "
                                   "of [moisture, tensile, shear] rows (docs/contact-models.md)");
            if constexpr (reading)
                if (!b.collecting() && moisture)
                    cb = moisture_strengths(b.toml().table("moisture"));
            bond_gap_key(b, gap);
        });
    }
    static ContactModel make(const engine::LinearParams& l, const Params& cb) {
        return ContactModel::linear_contact_bond(l, cb);
    }
    static Params params(const ContactModel& m) { return m.contact_bond; }
};

struct ParallelBondKeys {
    static constexpr ModelKind kind = ModelKind::parallel_bond;
    using Params = engine::ParallelBondParams;
    static Params start(const engine::LinearParams& l) {
        Params b; // the material's modulus, which springs given directly do not have
        if (l.stiffness == engine::StiffnessMethod::deformability)
            b.emod = l.emod, b.kratio = l.kratio;
        return b;
    }
    template <class K, class P>
    static void keys(K& k, P& p, double& gap) {
        k.table("bond", "parallel bonds (PFC's linearpbond)", [&](auto& b) {
            b.number("radius_multiplier", p.radius_multiplier, Dimension::none, 1e-3, 10.0,
                     "[0.001, 10]", "λ̄: the bond's radius is λ̄ min(R1, R2)");
            // Springs given directly (kn, ks) leave no material.emod and kratio to default to.
            if constexpr (std::decay_t<decltype(b)>::reading)
                for (const char* key : {"emod", "kratio"})
                    if (!b.collecting() && !b.toml().has(key) && !(p.emod > 0.0))
                        b.toml().fail(key, "is required with the material's kn and ks (the "
                                           "bond's stiffness has no material.emod to follow)");
            b.computed("emod", p.emod, Dimension::stress, 1.0, 1e13, "(0, 1e13] Pa",
                       "material.emod", "the bond's modulus Ē*: k̄n = Ē*/(R1 + R2)");
            b.computed("kratio", p.kratio, Dimension::none, 1e-3, 1e3, "[0.001, 1000]",
                       "material.kratio", "k̄n/k̄s");
            b.required("tensile", p.tensile, Dimension::stress, 1e-6, 1e13, "(0, 1e13] Pa",
                       "tensile strength σ̄c");
            b.required("cohesion", p.cohesion, Dimension::stress, 1e-6, 1e13, "(0, 1e13] Pa",
                       "cohesion c̄ of the shear strength");
            b.number("friction_angle", p.friction_angle, Dimension::none, 0.0, 89.9,
                     "[0, 89.9] degrees", "friction angle φ̄ of the shear strength");
            b.number("moment_factor", p.moment_factor, Dimension::none, 0.0, 1.0, "[0, 1]",
                     "β̄: the share of the moment the bond's stresses count");
            bond_gap_key(b, gap);
        });
    }
    static ContactModel make(const engine::LinearParams& l, const Params& p) {
        return ContactModel::linear_parallel_bond(l, p);
    }
    static Params params(const ContactModel& m) { return m.parallel_bond; }
};

/// What a model reads beyond its linear part, writes back and lists, from its declaration.
struct ModelKeys {
    ModelKind kind;                 ///< its row of engine::model_row (the keyword)
    std::vector<std::string> names; ///< the keys of [material] only it reads
    ContactModel (*read)(const TomlReader& t, const engine::LinearParams& linear);
    std::string (*write)(const ContactModel& m, double bond_gap);
    std::string (*reference)();
};

template <class M>
ModelKeys row_of() {
    static const toml::table none;
    KeyReader known = KeyReader::names_of(TomlReader("", none, ""));
    auto p = M::start({});
    double gap = 0.0;
    M::keys(known, p, gap);
    return {M::kind, known.names(),
            [](const TomlReader& t, const engine::LinearParams& linear) {
                auto params = M::start(linear);
                double g = 0.0;
                KeyReader k(t);
                M::keys(k, params, g);
                return M::make(linear, params);
            },
            [](const ContactModel& m, double bond_gap) {
                KeyWriter w("material");
                auto params = M::params(m);
                M::keys(w, params, bond_gap);
                return w.lines() + w.tables();
            },
            [] {
                KeyReference r("material",
                               fmt::format("`[material]` of a run scenario with `model = \"{}\"`",
                                           engine::model_row(M::kind).keyword));
                const engine::LinearParams linear =
                    engine::LinearParams::from_modulus(1e8, 1.5, 0.5);
                auto params = M::start(linear);
                double g = 0.0;
                M::keys(r, params, g);
                return r.text();
            }};
}

/// One row per model, in engine::ModelKind order.
const std::vector<ModelKeys>& model_keys() {
    static const std::vector<ModelKeys> rows = {row_of<LinearKeys>(), row_of<RollingKeys>(),
                                                row_of<HertzKeys>(), row_of<ContactBondKeys>(),
                                                row_of<ParallelBondKeys>()};
    return rows;
}

const ModelKeys& keys_of(ModelKind kind) {
    return model_keys()[static_cast<std::size_t>(kind)];
}
} // namespace

std::vector<std::string> model_key_names() {
    std::vector<std::string> out{"model"};
    for (const ModelKeys& row : model_keys())
        for (const std::string& key : row.names)
            if (std::find(out.begin(), out.end(), key) == out.end()) out.push_back(key);
    return out;
}

std::string model_key_reference() {
    std::string out;
    for (const ModelKeys& row : model_keys())
        if (!row.names.empty()) out += fmt::format("\n{}", row.reference());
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
        for (const std::string& key : row.names) {
            const auto& mine = chosen->names;
            if (!t.has(key) || std::find(mine.begin(), mine.end(), key) != mine.end()) continue;
            std::string by;
            for (const ModelKeys& other : model_keys())
                if (std::find(other.names.begin(), other.names.end(), key) != other.names.end())
                    by += fmt::format("{}\"{}\"", by.empty() ? "" : " or ",
                                      engine::model_row(other.kind).keyword);
            t.fail(key, fmt::format("is used by model = {} only", by));
        }
    ContactModel m = chosen->read(t, linear);
    m.validate(fmt::format("{}: [{}]", t.file(), t.prefix()));
    return m;
}

double read_bond_gap(const TomlReader& t) {
    double gap = 0.0;
    KeyReader k(t.table("bond"));
    bond_gap_key(k, gap);
    return gap;
}

std::string model_toml(const ContactModel& m, double bond_gap) {
    return fmt::format("model = {}\n", quoted(m.name())) + keys_of(m.kind).write(m, bond_gap);
}

} // namespace grainlab::io
