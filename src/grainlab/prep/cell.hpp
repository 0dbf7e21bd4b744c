#pragma once
// The walls of a container driven as a test cell: boundary stresses (docs/triaxial.md) and the
// wall motions of isotropic compression, axial strain control, a servo-held confining stress
// (docs/triaxial.md) and constant volume (docs/triaxial.md). It lives beside Container because it
// knows that container's walls ("bottom", "top", "lateral" or "x-" … "y+"); preparation and the lab
// tests both drive their specimens through it.

#include "grainlab/control/boundary.hpp"
#include "grainlab/control/servo.hpp"
#include "grainlab/engine/world.hpp"
#include "grainlab/prep/container.hpp"

#include <array>
#include <vector>

namespace grainlab::prep {

/// One value per lateral wall (cylinder: the lateral wall; box: x-, x+, y-, y+); fixed size,
/// so that the per-step control allocates nothing.
struct LateralValues {
    std::array<double, 4> v{};
    std::size_t n = 0;
    double operator[](std::size_t k) const { return v[k]; }
    double& operator[](std::size_t k) { return v[k]; }
};

/// Compressive wall stresses [Pa] over the loaded areas of the current geometry.
struct CellStresses {
    double top = 0.0, bottom = 0.0;
    LateralValues lateral;
    double axial() const { return 0.5 * (top + bottom); }
    double radial() const; ///< mean of the lateral walls
    /// All walls: top, bottom, then the lateral ones.
    std::size_t wall_count() const { return 2 + lateral.n; }
    double wall(std::size_t k) const { return k == 0 ? top : k == 1 ? bottom : lateral[k - 2]; }
};

/// The rigid cell of the boundary family (control/boundary.hpp).
class Cell : public control::TriaxialBoundary {
  public:
    /// `container` is kept up to date from its walls in `world` by every call below. A servo
    /// speed cap of 0 in `servo` means `max_step` [m] per time step.
    Cell(Container& container, const engine::World& world, control::ServoSettings servo,
         double max_step);

    Container& container() { return c_; }
    const ContainerWalls& walls() const { return walls_; }
    /// Reads the geometry back from the walls and measures their stresses, wall by wall.
    CellStresses wall_stresses(const engine::World& w);
    /// The same for a triaxial test: platens, lateral mean, normal forces.
    control::TriaxialStresses stresses(const engine::World& w) override;
    measure::Region region(const engine::World& w) override;
    /// Lateral stresses of a box, by wall: x-, x+, y-, y+ (cylinder: the one wall).
    std::size_t lateral_count() const;

    /// Every wall servo-controlled to `target` (isotropic compression). Returns the stresses
    /// the control used.
    CellStresses servo_all(engine::World& w, double target);
    /// servo_all, the stresses of top, bottom and the lateral walls in that order.
    control::HeldStresses hold(engine::World& w, double target) override;
    double volume(const engine::World& w) override;
    double height(const engine::World& w) override;
    /// Platens close at the speed of an engineering axial strain rate of the height h0, half
    /// each; the lateral walls are servo-controlled to `confining`.
    control::TriaxialStresses shear_drained(engine::World& w, double strain_rate, double h0,
                                            double confining) override;
    /// A box: platens as above, the x walls servo-held at `sigma_x` and the y walls at
    /// `sigma_y`, or at rest where it is NaN (plane strain). True triaxial and plane strain.
    control::TriaxialStresses shear_drained_sides(engine::World& w, double strain_rate, double h0,
                                                  double sigma_x, double sigma_y);
    /// Platens as above; the lateral walls move so that the volume stays `volume`.
    control::TriaxialStresses shear_undrained(engine::World& w, double strain_rate, double h0,
                                              double volume) override;
    /// All walls at rest; the servos forget their integral terms.
    void stop(engine::World& w) override;

    // For a boundary that replaces the lateral walls (a membrane) and keeps the platens:
    /// The platens servo-controlled to `target`; the stresses read to do so.
    CellStresses hold_platens(engine::World& w, double target);
    /// The platens servo-controlled together to the mean axial stress `target`, closing or
    /// opening half each (no rigid drift where something besides the platens, a membrane tied
    /// to them, carries part of the soil's axial load); the stresses read to do so.
    CellStresses hold_platens_together(engine::World& w, double target);
    /// The platens close at the speed of an engineering axial strain rate of the height h0,
    /// half each; local damping is then relative to the cell's deformation
    /// (docs/contact-models.md).
    void close_platens(engine::World& w, double strain_rate, double h0);
    /// Moves the lateral walls outward by `distance` now (out of reach of the particles) and
    /// leaves every lateral wall at rest.
    void move_lateral_out(engine::World& w, double distance);
    /// The area the platens' stresses are taken over, once the lateral walls no longer
    /// bound the specimen [m²].
    void set_end_area(double a) { end_area_ = a; }
    /// The servos' integral terms (checkpoints restore them).
    std::vector<double> servo_state() const override;
    void set_servo_state(const std::vector<double>& s) override;

  private:
    void set_axial(engine::World& w, double v_top, double v_bottom);
    void set_lateral(engine::World& w, const LateralValues& outward);
    /// The platens closing as close_platens, without publishing the mean motion.
    void set_closing(engine::World& w, double strain_rate, double h0);
    /// While shearing: the walls' homogeneous deformation, which local damping is then relative
    /// to (World::set_mean_motion; docs/contact-models.md).
    void publish_mean_motion(engine::World& w) const;
    LateralValues lateral_areas() const;
    control::TriaxialStresses triaxial(const CellStresses& s, const engine::World& w) const;
    double end_area() const;
    control::ServoSettings settings(const engine::World& w) const;

    Container& c_;
    ContainerWalls walls_;
    control::ServoSettings settings_;
    double max_step_;
    double end_area_ = 0.0;                  ///< 0: the container's
    std::array<control::Servo, 6> servos_{}; ///< top, bottom, lateral walls
};

} // namespace grainlab::prep
