#include "grainlab/engine/contact_model.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/engine/models/require.hpp"

#include <cmath>
#include <fmt/format.h>
#include <iterator>

namespace grainlab::engine {

void LinearParams::validate(const std::string& where) const {
    if (stiffness == StiffnessMethod::direct) {
        require_range(where, "kn", kn, 0.0, true, "> 0 N/m");
        require_range(where, "ks", ks, 0.0, false, ">= 0 N/m");
    } else {
        require_range(where, "emod", emod, 0.0, true, "> 0 Pa");
        require_range(where, "kratio", kratio, 0.0, true, "> 0");
    }
    require_range(where, "friction", friction, 0.0, false, ">= 0");
    require_range(where, "damp_normal", damp_normal, 0.0, false, ">= 0 (critical-damping ratio)");
    require_range(where, "damp_shear", damp_shear, 0.0, false, ">= 0 (critical-damping ratio)");
    require_range(where, "visc_normal", visc_normal, 0.0, false, ">= 0 N s/m");
    require_range(where, "visc_shear", visc_shear, 0.0, false, ">= 0 N s/m");
}

ContactModel ContactModel::rolling_linear(const LinearParams& p, double rolling_friction) {
    ContactModel m(p);
    m.kind = ModelKind::rolling_linear;
    m.rolling.friction = rolling_friction;
    return m;
}

ContactModel ContactModel::hertz_mindlin(const HertzParams& h) {
    ContactModel m;
    m.kind = ModelKind::hertz_mindlin;
    m.hertz = h;
    return m;
}

ContactModel ContactModel::linear_contact_bond(const LinearParams& p, const ContactBondParams& b) {
    ContactModel m(p);
    m.kind = ModelKind::contact_bond;
    m.contact_bond = b;
    return m;
}

ContactModel ContactModel::linear_parallel_bond(const LinearParams& p,
                                                const ParallelBondParams& b) {
    ContactModel m(p);
    m.kind = ModelKind::parallel_bond;
    m.parallel_bond = b;
    return m;
}

const ModelRow& model_row(ModelKind kind) {
    // Each model's own parameters are checked in its own file (models/).
    static constexpr ModelRow rows[] = {
        {ModelKind::linear, "linear", true, [](const ContactModel&, const std::string&) {}},
        {ModelKind::rolling_linear, "rrlinear", true,
         [](const ContactModel& m, const std::string& w) { validate(m.rolling, m.linear, w); }},
        {ModelKind::hertz_mindlin, "hertz", false,
         [](const ContactModel& m, const std::string& w) { validate(m.hertz, w); }},
        {ModelKind::contact_bond, "linearcbond", true,
         [](const ContactModel& m, const std::string& w) { validate(m.contact_bond, w); }},
        {ModelKind::parallel_bond, "linearpbond", true,
         [](const ContactModel& m, const std::string& w) { validate(m.parallel_bond, w); }},
    };
    static_assert(std::size(rows) == model_kinds);
    return rows[static_cast<std::size_t>(kind)];
}

const char* ContactModel::name() const {
    return model_row(kind).keyword;
}

void ContactModel::validate(const std::string& where) const {
    const ModelRow& row = model_row(kind);
    if (row.linear_springs) linear.validate(where);
    row.validate(*this, where);
}

} // namespace grainlab::engine
