#include "grainlab/engine/materials.hpp"

#include "grainlab/base/errors.hpp"

#include <fmt/format.h>

namespace grainlab::engine {

MaterialIndex ContactModelTable::add_material(const std::string& name, double density) {
    for (const auto& m : materials_)
        if (m.name == name) throw SetupError(fmt::format("material '{}' defined twice", name));
    if (materials_.size() >= 65535) throw SetupError("too many materials (at most 65535)");
    materials_.push_back({name, density});
    grow();
    return static_cast<MaterialIndex>(materials_.size() - 1);
}

MaterialIndex ContactModelTable::material_index(const std::string& name) const {
    for (std::size_t i = 0; i < materials_.size(); ++i)
        if (materials_[i].name == name) return static_cast<MaterialIndex>(i);
    std::string known;
    for (const auto& m : materials_) known += (known.empty() ? "" : ", ") + m.name;
    throw SetupError(
        fmt::format("unknown material '{}'; defined: {}", name, known.empty() ? "(none)" : known));
}

void ContactModelTable::grow() {
    const std::size_t n = materials_.size();
    std::vector<std::int32_t> slot(n * n, -1);
    for (std::size_t a = 0; a < stride_; ++a)
        for (std::size_t b = 0; b < stride_; ++b) slot[a * n + b] = slot_[a * stride_ + b];
    slot_.swap(slot);
    stride_ = n;
}

void ContactModelTable::assign(const std::string& a, const std::string& b,
                               const ContactModel& model) {
    const MaterialIndex ia = material_index(a), ib = material_index(b);
    model.validate(fmt::format("contact model {}–{}", a, b));
    ContactModel stored = model;
    if (stored.kind == ModelKind::hertz_mindlin) stored.hertz.derive();
    std::int32_t& s = slot_[ia * stride_ + ib];
    if (s < 0) {
        s = static_cast<std::int32_t>(models_.size());
        models_.push_back(stored);
    } else {
        models_[s] = stored;
    }
    slot_[ib * stride_ + ia] = s;
}

bool ContactModelTable::has(MaterialIndex a, MaterialIndex b) const {
    return a < stride_ && b < stride_ && slot_[a * stride_ + b] >= 0;
}

void ContactModelTable::require(MaterialIndex a, MaterialIndex b) const {
    if (!has(a, b))
        throw SetupError(fmt::format("no contact model assigned between materials '{}' and '{}'",
                                     materials_.at(a).name, materials_.at(b).name));
}

bool ContactModelTable::uses(ModelKind kind) const {
    for (const ContactModel& m : models_)
        if (m.kind == kind) return true;
    return false;
}

bool ContactModelTable::uses_dashpots() const {
    for (const ContactModel& m : models_)
        if (m.has_dashpots()) return true;
    return false;
}

} // namespace grainlab::engine
