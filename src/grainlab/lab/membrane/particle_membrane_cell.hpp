#pragma once
// The triaxial boundary with a membrane of bonded spheres (docs/particle-membrane.md): the
// specimen consolidates in the rigid cell (prep::Cell) as always; when that consolidation
// ends, the membrane's lattice is built around it (its end rings touching the platens), bonded,
// loaded with the confining stress the cylinder carried, and the cylinder is moved out of
// reach in the same step. The end rings are tied to the platens (they move with them). The
// consolidation then goes on through the membrane until its own criteria hold, and shearing
// closes the platens while the pressure on the membrane is servo-adjusted so that the soil's
// lateral stress on it is σ3 (or, undrained, so that the enclosed volume stays).

#include "grainlab/control/boundary.hpp"
#include "grainlab/io/keys.hpp"
#include "grainlab/lab/membrane/particle_membrane.hpp"
#include "grainlab/lab/membrane/sleeve.hpp"
#include "grainlab/prep/cell.hpp"

#include <optional>
#include <vector>

namespace grainlab::lab {

struct ParticleMembraneSpec {
    /// The spheres' radius [m]; 0: the soil's smallest radius (a lattice hole then passes
    /// nothing larger than 0.155 of it).
    double radius = 0.0;
    /// The rubber the membrane stands for (E·t by the lattice's strain energy): latex, 1.4 MPa,
    /// 0.5 mm thick, as the sleeve's.
    double young = 1.4e6, thickness = 0.5e-3;
    double shear_ratio = 1.0; ///< k_s / k_n of the bonds
    /// The bonds' stiffnesses given directly [N/m]; 0: from young, thickness and shear_ratio.
    double kn = 0.0, ks = 0.0;
    double friction = 0.0; ///< Coulomb friction between the membrane's spheres and the soil
    /// Of the spheres [kg/m³]; 0: as light as keeps the time step the soil's.
    double density = 0.0;
    /// Local damping of the spheres (PFC's per-ball `damp`); none: the test's local_damping.
    std::optional<double> local_damping;
    PressureControl pressure;

    /// k_n and k_s of the bonds [N/m].
    std::pair<double, double> bond_stiffness() const;
    /// The largest sphere radius whose spheres hold at the confining stress p [Pa]: a sphere
    /// over a void between soil grains carries p on its share of the lattice, 2√3 r², against
    /// the shear of its six bonds, so it sinks δ = p 2√3 r² / (6 k_s); δ ≤ r/10 for r at most
    /// √3 k_s / (10 p) [m].
    double holding_radius(double p) const;

    template <class K, class Self>
    static void keys(K& k, Self& s) {
        using io::Dimension;
        k.number("radius", s.radius, Dimension::length, 0.0, 1.0, "0 (auto) or (0, 1] m",
                 "the spheres' radius, about (within 10 %: the rings fill the height exactly); "
                 "0: the soil's smallest radius or the largest that holds at σ3, whichever is "
                 "less (docs/particle-membrane.md)");
        k.number("young", s.young, Dimension::stress, 1e3, 1e12, "[1 kPa, 1e12 Pa]",
                 "Young's modulus E of the rubber the membrane stands for");
        k.number("thickness", s.thickness, Dimension::length, 1e-6, 1.0, "[1 µm, 1 m]",
                 "the rubber's thickness t (the bonds give the lattice its E·t)");
        k.number("shear_ratio", s.shear_ratio, Dimension::none, 0.0, 1.0, "[0, 1]",
                 "k_s / k_n of the bonds (ν of the lattice: (1 − r)/(3 + r))");
        k.number("kn", s.kn, Dimension::stiffness, 0.0, 1e12, "0 or (0, 1e12] N/m",
                 "the bonds' normal stiffness directly (with ks); 0: from young and thickness");
        k.number("ks", s.ks, Dimension::stiffness, 0.0, 1e12, "[0, 1e12] N/m",
                 "the bonds' shear stiffness directly (with kn)");
        k.number("friction", s.friction, Dimension::none, 0.0, 10.0, "[0, 10]",
                 "friction between the membrane's spheres and the soil");
        k.number("density", s.density, Dimension::density, 0.0, 1e9, "0 (auto) or (0, 1e9]",
                 "the spheres' density; 0: as light as keeps the soil's time step");
        k.optional("local_damping", s.local_damping, Dimension::none, 0.0, 0.99, "[0, 0.99]",
                   "local damping of the spheres alone, as PFC's per-ball damp (a soft membrane "
                   "damped harder than the soil it holds); none: the test's local_damping");
        PressureControl::keys(k, s.pressure);
    }
};

/// The material of the membrane's spheres in a test's world.
inline constexpr const char* membrane_material = "membrane";

/// Adds the membrane's material to `world` (a specimen of one material in the container's
/// walls) with its models: unbreakable contact bonds between its spheres, and against the soil
/// and the walls the soil–wall model (unbonded) with the membrane's friction. Throws
/// SetupError for a box.
void add_membrane_material(engine::World& world, const prep::Container& container,
                           const ParticleMembraneSpec& spec);

/// What the membrane measures at a history row.
struct ParticleMembraneMeasures {
    double pressure = 0.0;    ///< applied on its outside [Pa]
    double axial_force = 0.0; ///< its top ring's push on the top platen [N]
    double end_area = 0.0;    ///< inside its top ring [m²]
    /// The mean radial displacement of the rings since placement, interpolated at the middle
    /// heights above the bottom platen of profile_bands bands of equal height [m].
    std::vector<double> radial_displacement, band_height;
};

class ParticleMembraneCell : public control::TriaxialBoundary {
  public:
    /// The bulging profile's bands over the height.
    static constexpr std::size_t profile_bands = 20;

    /// Refuses, before any work, a membrane that could not close round the specimen, that
    /// would let its smallest particles through, or whose spheres would sink between the
    /// soil's grains at σ3 = `confining` (holding_radius); a radius of 0 becomes the soil's
    /// smallest or the holding radius, whichever is less.
    ParticleMembraneCell(prep::Container& container, const engine::World& world,
                         control::ServoSettings servo, double max_step,
                         const ParticleMembraneSpec& spec, double confining);

    bool placed() const { return membrane_.has_value(); }
    /// True once: the last stop() placed the membrane.
    bool take_placement() {
        const bool p = placed_now_;
        placed_now_ = false;
        return p;
    }
    std::size_t sphere_count() const { return placed() ? membrane_->ids().size() : 0; }
    const ParticleMembrane* membrane() const { return placed() ? &*membrane_ : nullptr; }

    control::HeldStresses hold(engine::World& w, double target) override;
    /// Everything at rest; at the end of the rigid consolidation, places the membrane.
    void stop(engine::World& w) override;
    double volume(const engine::World& w) override;
    double height(const engine::World& w) override;
    std::vector<double> servo_state() const override;
    void set_servo_state(const std::vector<double>& s) override;
    void save_layout(const engine::World& w, std::ostream& os) const override;
    void restore_layout(engine::World& w, std::istream& is, const std::string& what) override;
    control::TriaxialStresses stresses(const engine::World& w) override;
    control::TriaxialStresses shear_drained(engine::World& w, double strain_rate, double h0,
                                            double confining) override;
    control::TriaxialStresses shear_undrained(engine::World& w, double strain_rate, double h0,
                                              double volume) override;
    /// The cylinder of the enclosed volume between the platens.
    measure::Region region(const engine::World& w) override;

    ParticleMembraneMeasures measures(const engine::World& w);

  private:
    void place(engine::World& w);
    /// The spheres' masses for the density key, or as light as keeps the soil's step `dt`.
    void set_masses(engine::World& w, double dt);
    /// The bonds between the spheres, and the end rings' ties.
    void bond(engine::World& w);
    /// The end rings at their platen's velocity for the next step.
    void tie_ends(engine::World& w);
    /// The soil's lateral stress on the membrane [Pa] and force [N]; `contacts` their count.
    std::pair<double, double> lateral(const engine::World& w, std::size_t* contacts = nullptr);
    double end_area(const engine::World& w);
    void sync(const engine::World& w);
    void control_pressure(double target, double lateral);
    /// Applies the pressure for the next step and ties the ends.
    void load(engine::World& w);

    prep::Cell cell_;
    ParticleMembraneSpec spec_;
    engine::MaterialIndex material_ = 0, soil_ = 0;
    std::optional<ParticleMembrane> membrane_;
    double pressure_ = 0.0;
    double contact_stiffness_ = 0.0; ///< of one membrane–soil contact [N/m]
    double end_offset_ = 0.0;        ///< from each platen to its end ring's centres [m]
    bool placed_now_ = false;
};

} // namespace grainlab::lab
