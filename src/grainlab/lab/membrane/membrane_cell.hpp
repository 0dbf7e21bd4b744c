#pragma once
// The triaxial boundary with a flexible sleeve (docs/membrane.md): the specimen consolidates in
// the rigid cell (prep::Cell) as always; when that consolidation ends, the sleeve is placed on
// it, its facets tangent to the cylinder, carrying the confining stress, and the cylinder is
// moved out of reach in the same step, so that each particle goes from the wall's load to the
// sleeve's at the same stress. The consolidation then goes on through the sleeve until its own
// criteria hold, and shearing closes the platens while the sleeve keeps σ3.

#include "grainlab/control/boundary.hpp"
#include "grainlab/lab/membrane/sleeve.hpp"
#include "grainlab/prep/cell.hpp"

#include <vector>

namespace grainlab::lab {

/// What the sleeve measures at a history row.
struct SleeveMeasures {
    double pressure = 0.0;     ///< applied on its outside [Pa]
    double hoop_stress = 0.0;  ///< area-weighted mean of the elements' σ_θθ [Pa]
    double axial_stress = 0.0; ///< the same of σ_zz [Pa]
    double axial_force = 0.0;  ///< its push on the top platen (a load cell reads it too) [N]
    double end_area = 0.0;     ///< inside its top ring [m²]
    /// Mean radial displacement of each node ring since placement, bottom to top [m].
    std::vector<double> radial_displacement;
    /// Mean height of each node ring above the bottom one (on the bottom platen) [m].
    std::vector<double> ring_height;
};

class MembraneCell : public control::TriaxialBoundary {
  public:
    /// `world` holds the container's walls and the parked sleeve (add_sleeve).
    MembraneCell(prep::Container& container, const engine::World& world,
                 control::ServoSettings servo, double max_step, const SleeveSpec& spec);

    /// Whether the sleeve holds the specimen (placed at the end of the rigid consolidation).
    bool placed(const engine::World& w) const;
    /// True once: the last stop() placed the sleeve, and the consolidation goes on through it.
    bool take_placement() {
        const bool p = placed_now_;
        placed_now_ = false;
        return p;
    }

    control::HeldStresses hold(engine::World& w, double target) override;
    /// Everything at rest; at the end of the rigid consolidation, places the sleeve.
    void stop(engine::World& w) override;
    double volume(const engine::World& w) override;
    double height(const engine::World& w) override;
    std::vector<double> servo_state() const override { return cell_.servo_state(); }
    void set_servo_state(const std::vector<double>& s) override { cell_.set_servo_state(s); }
    control::TriaxialStresses stresses(const engine::World& w) override;
    control::TriaxialStresses shear_drained(engine::World& w, double strain_rate, double h0,
                                            double confining) override;
    /// The platens close at the strain rate; the sleeve's pressure is servo-adjusted so that
    /// the enclosed volume stays `volume` (the constant-volume method with a membrane).
    control::TriaxialStresses shear_undrained(engine::World& w, double strain_rate, double h0,
                                              double volume) override;
    /// The cylinder of the sleeve's enclosed volume between the platens.
    measure::Region region(const engine::World& w) override;

    SleeveMeasures measures(const engine::World& w) const;
    std::size_t node_count(const engine::World& w) const;
    /// Node rings from platen to platen.
    std::size_t ring_count(const engine::World& w) const { return node_count(w) / bottom_.size(); }

  private:
    void place(engine::World& w);
    /// The area inside the sleeve's top ring (tied to the platen, so constant) [m²].
    double end_area(const engine::World& w) const;
    /// The platens' stresses over the sleeve's end area, once it is placed.
    void sync(const engine::World& w);
    /// The stresses now; then the platens close at the strain rate for the next step.
    control::TriaxialStresses close_platens(engine::World& w, double strain_rate, double h0);
    /// Sets the sleeve's pressure for the next step from the stress the particles put on it.
    void control_pressure(engine::World& w, double target, double lateral);
    const engine::Membrane& membrane(const engine::World& w) const;

    prep::Cell cell_;
    SleeveSpec spec_;
    engine::WallHandle sleeve_;
    std::vector<std::uint32_t> bottom_, top_; ///< the end rings, counter-clockwise
    bool placed_now_ = false;
};

} // namespace grainlab::lab
