#pragma once
// The direct shear test (docs/direct-shear.md) in a shear box (shear_box.hpp). Stages:
//   consolidation — the platen, servo-controlled, brings the normal stress to σ_n until the
//                   stated criteria hold;
//   shearing      — the lower box moves along +x at a constant speed (ramped up over the first
//                   ramp_displacement) to the maximum displacement, the platen held at constant
//                   normal load (N = σ_n A0), constant normal stress (N = σ_n A(d)) or fixed
//                   (constant volume).
// Areas: A0 = L B; the halves overlap on A(d) = B (L − d), over which both stresses are
// reported (the area correction). The shear force is the x-force of the particles on the
// upper box's walls (platen included); the vertical displacement is the platen's rise since
// shearing began (dilation positive). The platen does not rotate.

#include "grainlab/lab/direct_shear/shear_box.hpp"
#include "grainlab/lab/energy_columns.hpp"
#include "grainlab/lab/staged_test.hpp"
#include "grainlab/measure/volumes.hpp"

#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

namespace grainlab::lab {

struct DirectShearSpec : TestSettings {
    DirectShearSpec() { energy = false; }
    double normal_stress = 100e3; ///< σ_n [Pa]
    NormalControl control = NormalControl::load;
    double speed = 1e-3;               ///< of the lower box [m/s]
    double max_displacement = 0.02;    ///< [m]
    double record_displacement = 2e-4; ///< one history row per this displacement [m]
    double ramp_displacement = 5e-4;   ///< the lower box accelerates linearly over this [m]
    double normal_tolerance = 0.02;    ///< shearing: the held stress within this, row mean
    double measure_radius = 0.0;    ///< measurement sphere at the centre [m]; 0: 0.2 min(L, B, H)
    double residual_window = 0.2;   ///< the last fraction of max_displacement
    double dilatancy_window = 0.05; ///< of max_displacement, each side, for dδv/dδh
};

/// One row of a direct shear test's history.csv.
struct ShearRow {
    std::string stage;
    double time = 0.0;
    std::uint64_t step = 0;
    double displacement = 0.0;                      ///< shear displacement δh of the lower box [m]
    double vertical_displacement = 0.0;             ///< platen rise δv since shearing began [m]
    double area = 0.0;                              ///< A(d) [m²]
    double shear_force = 0.0, normal_force = 0.0;   ///< on the upper box, on the platen [N]
    double shear_stress = 0.0, normal_stress = 0.0; ///< τ = F_s / A(d), σ_n = N / A(d) [Pa]
    double stress_ratio = 0.0;                      ///< τ / σ_n
    double normal_error = 0.0;  ///< |row mean of the held stress − target| / target (shearing)
    std::uint64_t contacts = 0; ///< touching particle pairs
    double coordination = 0.0;  ///< Z of the whole specimen (bodies)
    double sphere_porosity = 0.0, sphere_coordination = 0.0; ///< in the measurement sphere
    /// The Love–Weber stress in the measurement sphere (measure/stress.hpp): σ_zz and σ_xz,
    /// compression positive, the sign of τ on the walls [Pa]
    double sphere_normal_stress = 0.0, sphere_shear_stress = 0.0;
    /// The same for the whole specimen, over the box's volume L·B·H (H from the floor to the
    /// platen; the halves' offset leaves it unchanged) [Pa]
    double specimen_normal_stress = 0.0, specimen_shear_stress = 0.0;
    double unbalanced_force_ratio = 0.0, inertial_number = 0.0;
    engine::EnergyBudget energy;

    /// The columns of history.csv, in order (columns.hpp).
    template <class V, class Self>
    static void columns(V& v, Self& r) {
        v.text("stage", r.stage, "consolidation or shear");
        v.real("time", "s", r.time, 9, "simulated time");
        v.count("step", "", r.step, "time steps since the specimen was made");
        v.real("shear_displacement", "m", r.displacement, 9,
               "δh of the lower box since shearing began");
        v.real("vertical_displacement", "m", r.vertical_displacement, 9,
               "δv, the platen's rise since shearing began (dilation positive)");
        v.real("area", "m2", r.area, 9, "A(d) = B (L − d), where the halves overlap");
        v.real("shear_force", "N", r.shear_force, 9,
               "x-force of the particles on the upper box's walls");
        v.real("normal_force", "N", r.normal_force, 9, "normal force on the platen");
        v.real("shear_stress", "Pa", r.shear_stress, 9, "τ = F_s / A(d)");
        v.real("normal_stress", "Pa", r.normal_stress, 9, "σ_n = N / A(d)");
        v.real("stress_ratio", "-", r.stress_ratio, 6, "τ / σ_n");
        v.real("normal_error", "-", r.normal_error, 6,
               "shearing: |row mean of the held stress − target| / target");
        v.count("contacts", "-", r.contacts, "touching particle pairs");
        v.real("coordination", "-", r.coordination, 6,
               "Z = 2 Nc / N over bodies (a clump counts once)");
        v.real("sphere_porosity", "-", r.sphere_porosity, 6,
               "porosity in the measurement sphere at the box's centre");
        v.real("sphere_coordination", "-", r.sphere_coordination, 6,
               "coordination of the bodies whose centre is in it");
        v.real("sphere_normal_stress", "Pa", r.sphere_normal_stress, 9,
               "Love–Weber σ_zz of the contacts in it");
        v.real("sphere_shear_stress", "Pa", r.sphere_shear_stress, 9,
               "Love–Weber σ_xz of the contacts in it (the sign of τ)");
        v.real("specimen_normal_stress", "Pa", r.specimen_normal_stress, 9,
               "Love–Weber σ_zz of all contacts over L B H");
        v.real("specimen_shear_stress", "Pa", r.specimen_shear_stress, 9,
               "Love–Weber σ_xz of all contacts over L B H");
        v.real("unbalanced_force_ratio", "-", r.unbalanced_force_ratio, 6,
               "mean |resultant| over mean |contact force|");
        v.real("inertial_number", "-", r.inertial_number, 6,
               "I = γ̇ d50 √(ρ/p′), γ̇ = |ε̇1 − ε̇3| over the row");
        energy_columns(v, r.energy, {.bonds = false, .membrane = false});
    }
};

struct ShearOutcome : TestOutcome {
    double sphere_porosity_consolidated = 0.0;
    std::uint64_t contacts_consolidated = 0; ///< m1
    double worst_normal_error = 0.0;
    template <class IO, class Self>
    static void fields(IO& io, Self& o) {
        io.pod(o.sphere_porosity_consolidated), io.pod(o.contacts_consolidated);
        io.pod(o.worst_normal_error);
    }
};

class DirectShearTest : public StagedTest<ShearRow, ShearOutcome> {
  public:
    /// `world` holds the specimen and the box's walls (ShearBox::add_walls).
    DirectShearTest(engine::World& world, const ShearBox& box, const DirectShearSpec& spec,
                    TestObserver<ShearRow> observer = {});

    void save(std::ostream& os) const;
    void restore(std::istream& is, const std::string& what);

    measure::SphereRegion measurement_sphere() const;

  private:
    void advance_consolidation() override;
    void advance_shear() override;
    ShearRow measure_row(const std::string& stage) override;
    bool consolidation_done(const ShearRow& end) override;
    void start_shear();
    /// The shearing's steps: the ramp's and those at the full speed after it.
    double shear_steps() const;

    DirectShearSpec spec_;
    ShearBoxLoading box_;
    double stress_sum_ = 0.0; ///< shearing: the held stress summed over the row
    std::uint64_t samples_ = 0;
    double next_record_ = 0.0;
    std::uint64_t ramp_steps_ = 1;
    StepClock clock_; ///< the shearing's, from its first step in this process
};

} // namespace grainlab::lab
