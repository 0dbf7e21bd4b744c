#pragma once
// Materials and the contact-model assignment table (as PFC's contact model assignment): every
// particle and every wall belongs to a material; the table says which model, with which
// parameters, acts between each pair of materials. A missing pair is an error at set-up.
// The models themselves are in contact_model.hpp.

#include "grainlab/engine/contact_model.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace grainlab::engine {

using MaterialIndex = std::uint16_t;

struct Material {
    std::string name;
    double density = 0.0; ///< [kg/m³]; unused for wall materials
};

class ContactModelTable {
  public:
    /// Adds a material; its name must be new. Density is checked when a particle uses it.
    MaterialIndex add_material(const std::string& name, double density);
    MaterialIndex material_index(const std::string& name) const;
    const Material& material(MaterialIndex m) const { return materials_.at(m); }
    std::size_t material_count() const { return materials_.size(); }

    /// Sets the model acting between materials a and b (either order). Validates it.
    void assign(const std::string& a, const std::string& b, const ContactModel& model);

    /// The model for a pair; valid only after require() succeeded for the pair.
    const ContactModel& model(MaterialIndex a, MaterialIndex b) const {
        return models_[slot_[a * stride_ + b]];
    }
    /// Every assigned model (each pair once).
    const std::vector<ContactModel>& models() const { return models_; }
    /// Whether some assigned model is of `kind`.
    bool uses(ModelKind kind) const;
    /// Whether some assigned model has a normal or shear dashpot.
    bool uses_dashpots() const;
    bool has(MaterialIndex a, MaterialIndex b) const;

    /// Throws SetupError naming both materials if the pair has no model.
    void require(MaterialIndex a, MaterialIndex b) const;

  private:
    void grow();
    std::vector<Material> materials_;
    std::vector<ContactModel> models_;
    std::vector<std::int32_t> slot_; ///< stride_ × stride_, −1 = unassigned
    std::size_t stride_ = 0;
};

} // namespace grainlab::engine
