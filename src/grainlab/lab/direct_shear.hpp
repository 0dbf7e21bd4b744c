#pragma once
// The direct shear test (physics.md §9.2; seed 003's medium shear box): a box of L × B × H in
// two halves, each five facet walls (a floor or the loading platen, four sides) of two facets
// each, and two baffles of length b at the shear plane, as in seed 003's Figure 3:
//   lower box  "lower-bottom", "lower-x-", "lower-x+", "lower-y-", "lower-y+" and
//              "baffle-x-" (outside x−, under the upper box's opening) move at the shear speed;
//   upper box  "top" (the platen), "upper-x-", "upper-x+", "upper-y-", "upper-y+" and
//              "baffle-x+" (outside x+, over the lower box's opening) stay.
// A gap g opens between the halves' side walls at mid-height. Stages:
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

#include "grainlab/control/servo.hpp"
#include "grainlab/engine/world.hpp"
#include "grainlab/lab/summary.hpp"
#include "grainlab/lab/triaxial.hpp"
#include "grainlab/measure/volumes.hpp"

#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

namespace grainlab::lab {

enum class NormalControl { load, stress, volume };
const char* to_string(NormalControl c);

/// The shear box around a specimen standing on z = bottom.
struct ShearBox {
    double length = 0.2, width = 0.2, height = 0.2; ///< L (along the shear), B, H [m]
    double bottom = 0.0;                            ///< z of the lower box's floor [m]
    double centre_x = 0.0, centre_y = 0.0;          ///< of its plan [m]
    double gap = 0.0;                               ///< between the halves' side walls [m]
    double baffle = 0.06;                           ///< length of each baffle [m]
    double shear_plane() const { return bottom + 0.5 * height; }
    /// The box that fits the particles of `world` in plan (a servo-compressed specimen's side
    /// walls need not have moved symmetrically) between z = bottom and bottom + height.
    static ShearBox around(const engine::World& world, double bottom, double height);
    /// Throws SetupError naming the dimension and its accepted range.
    void validate(double smallest_diameter) const;
    /// Adds the twelve walls (names above), each a mesh of two facets.
    void add_walls(engine::World& world, engine::MaterialIndex material) const;
};

struct DirectShearSpec {
    double normal_stress = 100e3; ///< σ_n [Pa]
    NormalControl control = NormalControl::load;
    double speed = 1e-3;               ///< of the lower box [m/s]
    double max_displacement = 0.02;    ///< [m]
    double record_displacement = 2e-4; ///< one history row per this displacement [m]
    double ramp_displacement = 5e-4;   ///< the lower box accelerates linearly over this [m]
    int record_steps = 1000;           ///< one history row per this many steps (consolidation)
    double local_damping = 0.7;        ///< PFC local damping during the test
    double normal_tolerance = 0.02;    ///< shearing: the held stress within this, row mean
    double inertial_limit = 1e-3;      ///< quasi-static bound of the inertial number (§1.4)
    double measure_radius = 0.0;    ///< measurement sphere at the centre [m]; 0: 0.2 min(L, B, H)
    double residual_window = 0.2;   ///< the last fraction of max_displacement
    double dilatancy_window = 0.05; ///< of max_displacement, each side, for dδv/dδh
    bool energy = false;            ///< track the energy budget (physics.md §13)
    ConsolidationCriteria consolidation;
    control::ServoSettings servo{0.5, 0.0, 200};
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
};

struct ShearOutcome {
    bool consolidated = false;
    double sphere_porosity_consolidated = 0.0;
    std::uint64_t contacts_consolidated = 0; ///< m1
    double worst_normal_error = 0.0;
    double max_inertial_number = 0.0;
    std::uint64_t steps = 0;
    std::vector<std::string> warnings;
};

class DirectShearTest {
  public:
    /// `world` holds the specimen and the box's walls (ShearBox::add_walls).
    DirectShearTest(engine::World& world, const ShearBox& box, const DirectShearSpec& spec,
                    TestObserver<ShearRow> observer = {});

    void run(); ///< from where the test stands to the end
    bool finished() const { return stage_ == Stage::done; }
    void save(std::ostream& os) const;
    void restore(std::istream& is, const std::string& what);

    const ShearOutcome& outcome() const { return outcome_; }
    const std::vector<ShearRow>& history() const { return history_; }
    measure::SphereRegion measurement_sphere() const;

  private:
    enum class Stage : std::uint8_t { consolidation, shear, done };
    void advance_consolidation();
    void advance_shear();
    void start_shear();
    double platen_speed(double target_force);
    ShearRow measure(const std::string& stage);
    void record(ShearRow row);
    void say(const std::string& s) const;
    double displacement() const;
    double area() const;
    double target_force() const;

    engine::World& w_;
    ShearBox box_;
    DirectShearSpec spec_;
    TestObserver<ShearRow> obs_;
    double d50_ = 0.0, density_ = 0.0, max_step_ = 0.0;
    std::vector<std::size_t> lower_, upper_; ///< wall indices of the moving and fixed halves
    std::size_t top_ = 0;
    Stage stage_ = Stage::consolidation;
    std::uint64_t k_ = 0;
    control::Servo servo_;
    double stress_sum_ = 0.0;
    std::uint64_t samples_ = 0;
    double x0_ = 0.0, z0_ = 0.0; ///< lower box and platen positions when shearing began
    double next_record_ = 0.0;
    std::uint64_t ramp_steps_ = 1;
    ShearOutcome outcome_;
    std::vector<ShearRow> history_;
    std::int64_t last_tick_ = 0;
};

/// What a laboratory reports from a direct shear test (shearing rows): the peak and residual
/// (mean over the last residual_window) shear stress, the friction angles with c = 0,
/// tan φ = τ/σ_n, the largest dilatancy rate dδv/dδh (slope over ±dilatancy_window) and its
/// angle, and the change of the contact number over the shearing, α = (m2 − m1)/m1.
struct ShearSummary {
    double normal_stress = 0.0; ///< target σ_n [Pa]
    std::string control;
    double peak_shear_stress = 0.0, displacement_at_peak = 0.0, normal_stress_at_peak = 0.0;
    double residual_shear_stress = 0.0, residual_normal_stress = 0.0;
    double friction_peak_deg = 0.0, friction_residual_deg = 0.0;
    double max_dilatancy_rate = 0.0, max_dilatancy_deg = 0.0;
    double final_vertical_displacement = 0.0;
    std::uint64_t contacts_consolidated = 0, contacts_final = 0;
    double contact_change = 0.0; ///< α
    double sphere_porosity_consolidated = 0.0;
    double worst_normal_error = 0.0, max_inertial_number = 0.0;
    bool consolidated = false;
};
ShearSummary summarise(const std::vector<ShearRow>& history, const DirectShearSpec& spec,
                       const ShearOutcome& outcome);

/// The Mohr–Coulomb line τ = c + σ_n tan φ through several tests' peak (or residual) states,
/// by least squares.
MohrCoulomb fit_shear_envelope(const std::vector<ShearSummary>& tests, bool residual);

void save_results(std::ostream& os, const std::vector<ShearRow>& history,
                  const ShearOutcome& outcome);
void load_results(std::istream& is, const std::string& what, std::vector<ShearRow>& history,
                  ShearOutcome& outcome);

} // namespace grainlab::lab
