#pragma once
// The triaxial test (physics.md §9.2, §11, §12.1): a specimen between two rigid platens inside
// a cylindrical wall (or between six rigid walls of a box), stages
//   consolidation — every wall servo-controlled to σ3 until the stated criteria hold;
//   shearing       — the platens close at a constant axial strain rate, the lateral walls
//                    either servo-held at σ3 (drained) or moved to keep the volume (undrained,
//                    constant-volume method; Δu = σ3,target − σ3,measured).
// Strains and stresses are compression positive; a dry assembly's stresses are effective.

#include "grainlab/control/servo.hpp"
#include "grainlab/engine/world.hpp"
#include "grainlab/prep/cell.hpp"
#include "grainlab/prep/container.hpp"

#include <atomic>
#include <cstdint>
#include <functional>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace grainlab::lab {

enum class Drainage { drained, undrained };

struct ConsolidationCriteria {
    double stress_tolerance = 0.005;      ///< every wall, mean over the check interval
    double unbalanced_force_ratio = 1e-3; ///< mean |resultant| / mean |contact force|
    int check_interval = 100;             ///< steps
    std::uint64_t max_steps = 500000;     ///< reaching it is a warning, not hidden
};

/// One check of a consolidation: when both criteria hold, sets `consolidated` and returns
/// true; when they do not and `steps` reached max_steps, adds a warning naming `what` (the
/// stress checked) and returns true too (the consolidation ends, not hidden); otherwise false.
/// Reports the check through `say` when `report` or when it ends.
bool consolidation_ends(const ConsolidationCriteria& cc, std::uint64_t steps, double stress_error,
                        double unbalanced_force_ratio, std::uint64_t step, const char* what,
                        bool report, const std::function<void(const std::string&)>& say,
                        bool& consolidated, std::vector<std::string>& warnings);

struct TriaxialSpec {
    double confining = 100e3; ///< σ3 [Pa]
    Drainage drainage = Drainage::drained;
    double strain_rate = 0.5;     ///< axial, engineering [1/s]
    double final_strain = 0.20;   ///< axial
    double record_strain = 0.001; ///< one history row per this axial strain while shearing
    /// The platens accelerate linearly over this axial strain (a sudden start sends a stress
    /// wave through stiff specimens that the lateral servo cannot follow)
    double ramp_strain = 0.005;
    int record_steps = 1000;    ///< one history row per this many steps while consolidating
    double local_damping = 0.7; ///< PFC local damping during the test
    /// Shearing: the confining stress, averaged over each history row, within this fraction
    /// of its target (seed 001's criterion); drained only.
    double confining_tolerance = 0.01;
    double inertial_limit = 1e-3; ///< quasi-static bound of the inertial number (§1.4)
    /// Track the energy budget from the start of the test (physics.md §13).
    bool energy = true;
    ConsolidationCriteria consolidation;
    /// PFC measurement spheres (seed 004 uses five): centres from the specimen's centre at the
    /// start of the test, fixed in space; each row gives their porosity, coordination and stress.
    std::vector<measure::SphereRegion> measure_spheres;
    /// max_speed 0: 0.002 of the smallest radius per step. A short integral time: shearing
    /// a stiff specimen changes its lateral load within a few hundred steps.
    control::ServoSettings servo{0.5, 0.0, 200};
};

/// Progress lines, recorded rows, a flag that stops the test between steps, and checkpoints:
/// between two steps, `checkpoint_due` is asked and, when it says yes (and before stopping),
/// `checkpoint` is called; it may save the world and the test (its save()).
/// Thrown when TestObserver::stop became true (after a checkpoint; the history is kept).
struct TestInterrupted : std::runtime_error {
    using std::runtime_error::runtime_error;
};

template <class Row>
struct TestObserver {
    std::function<void(const std::string&)> message;
    std::function<void(const Row&)> row;
    const std::atomic<bool>* stop = nullptr;
    std::function<bool()> checkpoint_due;
    std::function<void()> checkpoint;

    /// Called by a test between two steps: checkpoints when due or before stopping, then
    /// throws TestInterrupted if asked to stop.
    void between_steps() const {
        const bool stopping = stop && stop->load(std::memory_order_relaxed);
        if ((stopping || (checkpoint_due && checkpoint_due())) && checkpoint) checkpoint();
        if (stopping) throw TestInterrupted("test interrupted");
    }
};
struct HistoryRow;
using TriaxialObserver = TestObserver<HistoryRow>;

/// What a measurement sphere holds at a row: porosity, coordination number, and the Love–Weber
/// stress of its contacts, axial σ_zz and radial (σ_xx + σ_yy)/2 [Pa].
struct SphereMeasure {
    double porosity = 0.0, coordination = 0.0, sigma_axial = 0.0, sigma_radial = 0.0;
};

/// One row of history.csv.
struct HistoryRow {
    std::string stage;
    double time = 0.0;
    std::uint64_t step = 0;
    double axial_strain = 0.0, radial_strain = 0.0, volumetric_strain = 0.0;
    double sigma1 = 0.0, sigma3 = 0.0; ///< effective (measured on the walls) [Pa]
    /// The same from the contacts: the specimen's Love–Weber tensor over its volume, σ_zz and
    /// the mean of σ_xx and σ_yy (measure/stress.hpp); equal to the walls' in equilibrium [Pa]
    double sigma1_contacts = 0.0, sigma3_contacts = 0.0;
    double q = 0.0, p = 0.0; ///< p: total mean stress, p' + Δu [Pa]
    double p_eff = 0.0, excess_pore_pressure = 0.0;
    double porosity = 0.0, void_ratio = 0.0;
    double coordination = 0.0, mechanical_coordination = 0.0;
    double unbalanced_force_ratio = 0.0, inertial_number = 0.0;
    double force_top = 0.0, force_bottom = 0.0, force_lateral = 0.0; ///< normal [N]
    double confining_error = 0.0; ///< |mean σ3 over the row − target| / target (drained shear)
    std::uint64_t bonds = 0;      ///< intact bonds
    std::uint64_t cracks = 0, cracks_tensile = 0, cracks_shear = 0; ///< bond failures so far
    /// Contacts and mean normal force by class (seed 002's Figure 13): sphere–sphere,
    /// sphere–clump and clump–clump (sand–sand, sand–gravel, gravel–gravel).
    std::uint64_t contacts_ss = 0, contacts_sc = 0, contacts_cc = 0;
    double fn_ss = 0.0, fn_sc = 0.0, fn_cc = 0.0; ///< [N]
    engine::EnergyBudget energy;        ///< since the start of the test (zero unless tracked)
    std::vector<SphereMeasure> spheres; ///< one per TriaxialSpec::measure_spheres
};

struct TriaxialOutcome {
    bool consolidated = false;
    double porosity_consolidated = 0.0;
    double worst_confining_error = 0.0; ///< drained shearing, over all rows
    double max_inertial_number = 0.0;
    std::uint64_t steps = 0;
    std::vector<std::string> warnings;
};

class TriaxialTest {
  public:
    /// `world` holds the specimen and the container's walls (prep::Container::add_walls).
    TriaxialTest(engine::World& world, prep::Container container, const TriaxialSpec& spec,
                 TriaxialObserver observer = {});

    /// Runs the stages from where the test stands (the start, or a restored checkpoint) to
    /// the end.
    void run();
    bool finished() const { return stage_ == Stage::done; }

    /// Writes the test's own state (stage, counters, servo integrals, history, outcome); with
    /// World::save_state it makes a checkpoint. restore() reads it back into a test built the
    /// same way on the restored world.
    void save(std::ostream& os) const;
    void restore(std::istream& is, const std::string& what);

    const TriaxialOutcome& outcome() const { return outcome_; }
    const std::vector<HistoryRow>& history() const { return history_; }
    double d50() const { return d50_; }
    double grain_density() const { return density_; }

    /// Inertial number I = γ̇ d50 √(ρ/p) (physics.md §1.4) of a strain rate at a stress.
    double inertial_number(double shear_rate, double p) const;

  private:
    enum class Stage : std::uint8_t { consolidation, shear, done };
    void advance_consolidation();
    void advance_shear();
    void start_shear();
    void step();
    HistoryRow measure(const std::string& stage, const prep::CellStresses& s, double shear_rate);
    void record(HistoryRow row);
    void say(const std::string& s) const;
    /// ", about … left" from the wall time and strain since shearing started in this process.
    std::string eta(double strain) const;
    /// "; about N steps, T at the … steps/s of the consolidation" (its speed in this process).
    std::string shear_estimate() const;

    engine::World& w_;
    prep::Container c_;
    TriaxialSpec spec_;
    TriaxialObserver obs_;
    prep::Cell cell_;
    double d50_ = 0.0, density_ = 0.0;
    std::vector<measure::SphereRegion> spheres_; ///< the measurement spheres, placed
    Stage stage_ = Stage::consolidation;
    std::uint64_t k_ = 0; ///< steps taken in the current stage
    // consolidation: wall stresses summed over the check interval
    std::vector<double> sums_;
    int samples_ = 0;
    // shearing
    double h0_ = 0.0, v0_ = 0.0; ///< height and volume at the start of shearing
    double next_record_ = 0.0, sigma3_sum_ = 0.0;
    std::uint64_t ramp_steps_ = 1; ///< steps of the platens' acceleration
    std::uint64_t sigma3_samples_ = 0;
    HistoryRow prev_;
    TriaxialOutcome outcome_;
    std::vector<HistoryRow> history_;
    std::int64_t last_tick_ = 0;
    std::int64_t started_ms_ = 0;     ///< wall time [ms] when this process built or restored it
    std::uint64_t started_steps_ = 0; ///< outcome_.steps then
    std::int64_t shear_clock_ = -1;   ///< wall time [ms] of the first shear step in this process
    double shear_clock_strain_ = 0.0;
};

const char* to_string(Drainage d);

/// The results of a test (its history and outcome), for checkpoints of several tests.
void save_results(std::ostream& os, const std::vector<HistoryRow>& history,
                  const TriaxialOutcome& outcome);
void load_results(std::istream& is, const std::string& what, std::vector<HistoryRow>& history,
                  TriaxialOutcome& outcome);

} // namespace grainlab::lab
