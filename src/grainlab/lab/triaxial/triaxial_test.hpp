#pragma once
// The triaxial test (docs/triaxial.md): a specimen between two rigid platens inside
// a cylindrical wall (or between six rigid walls of a box), stages
//   consolidation — every wall servo-controlled to σ3 until the stated criteria hold;
//   shearing       — the platens close at a constant axial strain rate, the lateral walls
//                    either servo-held at σ3 (drained) or moved to keep the volume (undrained,
//                    constant-volume method; Δu = σ3,target − σ3,measured).
// Strains and stresses are compression positive; a dry assembly's stresses are effective.

#include "grainlab/engine/world.hpp"
#include "grainlab/lab/staged_test.hpp"
#include "grainlab/lab/triaxial/apparatus.hpp"
#include "grainlab/lab/triaxial/history_row.hpp"
#include "grainlab/prep/container.hpp"

#include <cstdint>
#include <istream>
#include <ostream>
#include <string>

namespace grainlab::lab {

/// The monotonic test: the platens close at a constant axial strain rate.
struct TriaxialSpec : TriaxialCellSpec {
    double strain_rate = 0.5;     ///< axial, engineering [1/s]
    double final_strain = 0.20;   ///< axial
    double record_strain = 0.001; ///< one history row per this axial strain while shearing
    /// The platens accelerate linearly over this axial strain (a sudden start sends a stress
    /// wave through stiff specimens that the lateral servo cannot follow)
    double ramp_strain = 0.005;
};

struct TriaxialOutcome : TestOutcome {
    double porosity_consolidated = 0.0;
    double worst_confining_error = 0.0; ///< drained shearing, over all rows
    template <class IO, class Self>
    static void fields(IO& io, Self& o) {
        io.pod(o.porosity_consolidated), io.pod(o.worst_confining_error);
    }
};

class TriaxialTest : public StagedTest<HistoryRow, TriaxialOutcome> {
  public:
    /// `world` holds the specimen and the container's walls (prep::Container::add_walls).
    TriaxialTest(engine::World& world, prep::Container container, const TriaxialSpec& spec,
                 TestObserver<HistoryRow> observer = {});

    /// Writes the test's own state (stage, counters, servo integrals, history, outcome); with
    /// World::save_state it makes a checkpoint. restore() reads it back into a test built the
    /// same way on the restored world.
    void save(std::ostream& os) const;
    void restore(std::istream& is, const std::string& what);
    /// The lateral boundary and platens the test shears through.
    const control::TriaxialBoundary& boundary() const { return boundary_; }
    void save_layout(std::ostream& os) const override { boundary_.save_layout(w_, os); }
    void restore_layout(std::istream& is, const std::string& what) override {
        boundary_.restore_layout(w_, is, what);
    }

  private:
    void advance_consolidation() override;
    void advance_shear() override;
    HistoryRow measure_row(const std::string& stage) override;
    bool consolidation_done(const HistoryRow& end) override;
    void start_shear();
    HistoryRow measure(const std::string& stage);
    /// The shearing's steps: the ramp's and those at the full rate after it.
    double shear_steps() const;

    /// "; about N steps, T at the … steps/s of the consolidation" (its speed in this process).
    std::string shear_estimate() const;

    TriaxialSpec spec_;
    TriaxialApparatus cell_;
    control::TriaxialBoundary& boundary_; ///< cell_'s
    // shearing
    double h0_ = 0.0, v0_ = 0.0; ///< height and volume at the start of shearing
    double next_record_ = 0.0, sigma3_sum_ = 0.0;
    std::uint64_t ramp_steps_ = 1; ///< steps of the platens' acceleration
    std::uint64_t sigma3_samples_ = 0;
    HistoryRow prev_;
    std::int64_t started_ms_ = 0;     ///< wall time [ms] when this process built or restored it
    std::uint64_t started_steps_ = 0; ///< outcome_.steps then
    StepClock clock_;                 ///< the shearing's, from its first step in this process
};

} // namespace grainlab::lab
