#include "grainlab/lab/triaxial/triaxial_test.hpp"

#include "grainlab/base/binary_io.hpp"
#include "grainlab/base/errors.hpp"
#include "grainlab/measure/porosity.hpp"
#include "grainlab/measure/stress.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace grainlab::lab {

using namespace engine;

TriaxialTest::TriaxialTest(World& world, prep::Container container, const TriaxialSpec& spec,
                           TestObserver<HistoryRow> observer)
    : StagedTest(world, std::move(observer), spec, "triaxial test"), spec_(spec),
      cell_(world, container, spec), boundary_(cell_.boundary()), started_ms_(now_ms()) {}

double TriaxialTest::shear_steps() const {
    return static_cast<double>(ramp_steps_) +
           std::max(0.0, spec_.final_strain - spec_.ramp_strain) /
               (spec_.strain_rate * w_.timestep());
}

std::string TriaxialTest::shear_estimate() const {
    const double steps = shear_steps();
    const double seconds = 1e-3 * static_cast<double>(now_ms() - started_ms_);
    const double taken = static_cast<double>(outcome_.steps - started_steps_);
    if (seconds < 1.0 || taken < 100) return fmt::format("; about {:.3g} steps", steps);
    const double left = steps * seconds / taken;
    return fmt::format("; about {:.3g} steps, {} at the {:.0f} steps/s of the consolidation", steps,
                       duration_text(left), taken / seconds);
}

HistoryRow TriaxialTest::measure(const std::string& stage) {
    return cell_.measure(w_, stage, boundary_.stresses(w_), h0_, v0_);
}

void TriaxialTest::advance_consolidation() {
    consolidate(boundary_, spec_.confining, spec_, "wall stress", "every wall");
}

HistoryRow TriaxialTest::measure_row(const std::string& stage) {
    return measure(stage);
}

bool TriaxialTest::consolidation_done(const HistoryRow& end) {
    outcome_.porosity_consolidated = end.porosity;
    return cell_.consolidation_done(w_, [this](const std::string& m) { say(m); });
}

void TriaxialTest::start_shear() {
    h0_ = boundary_.height(w_);
    v0_ = boundary_.volume(w_);
    const double i0 = inertial_number(1.5 * spec_.strain_rate, spec_.confining);
    // A linear ramp covers ramp_strain in 2 ramp_strain / ε̇ of time.
    ramp_steps_ = std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(
               std::ceil(2.0 * spec_.ramp_strain / (spec_.strain_rate * w_.timestep()))));
    say(fmt::format("{} shearing at {:.3g} %/s to {:.3g} % axial strain (inertial number about "
                    "{:.1e} at the start; quasi-static below {:.0e}){}",
                    to_string(spec_.drainage), 100 * spec_.strain_rate, 100 * spec_.final_strain,
                    i0, spec_.inertial_limit, shear_estimate()));
    check_quasi_static(i0, spec_.inertial_limit, fmt::format("{:.3g} %/s", 100 * spec_.strain_rate),
                       "strain_rate");
    record(measure("shear"));
    next_record_ = spec_.record_strain;
    sigma3_sum_ = 0.0;
    sigma3_samples_ = 0;
    prev_ = history_.back();
}

void TriaxialTest::advance_shear() {
    const bool drained = spec_.drainage == Drainage::drained;
    if (k_ == 0) start_shear();
    const double rate =
        spec_.strain_rate * std::fmin(1.0, static_cast<double>(k_ + 1) / ramp_steps_);
    const control::TriaxialStresses s =
        drained ? boundary_.shear_drained(w_, rate, h0_, spec_.confining)
                : boundary_.shear_undrained(w_, rate, h0_, v0_);
    sigma3_sum_ += s.lateral;
    ++sigma3_samples_;
    step();
    const double strain = (h0_ - boundary_.height(w_)) / h0_;
    clock_.start(k_);
    if (strain + 1e-12 < next_record_ && strain < spec_.final_strain) {
        // Between history rows too (rows of a large specimen can be minutes apart).
        if (k_ % 256 == 0 && progress_due(10000)) {
            show_progress(fmt::format("shear: {:.1f} %, axial strain {:.3f} %, step {}{}",
                                      100 * strain / spec_.final_strain, 100 * strain,
                                      w_.step_count(), clock_.left(k_, shear_steps())));
        }
        return;
    }
    next_record_ += spec_.record_strain;
    HistoryRow r = measure("shear");
    // The strain increments of the row's interval give the shear rate |ε̇1 − ε̇3|.
    const double dt = r.time - prev_.time;
    const double shear_rate =
        dt > 0
            ? ((r.axial_strain - prev_.axial_strain) - (r.radial_strain - prev_.radial_strain)) / dt
            : 0.0;
    r.inertial_number = inertial_number(shear_rate, r.p_eff);
    if (drained) {
        r.confining_error =
            std::fabs(sigma3_sum_ / static_cast<double>(sigma3_samples_) - spec_.confining) /
            spec_.confining;
        outcome_.worst_confining_error =
            std::fmax(outcome_.worst_confining_error, r.confining_error);
    }
    outcome_.max_inertial_number = std::fmax(outcome_.max_inertial_number, r.inertial_number);
    sigma3_sum_ = 0.0;
    sigma3_samples_ = 0;
    if (progress_due())
        show_progress(
            fmt::format("shear: {:.0f} %, axial strain {:.2f} %, q {:.4g} kPa, volumetric strain "
                        "{:.2f} %{}{}",
                        100 * r.axial_strain / spec_.final_strain, 100 * r.axial_strain, r.q / 1e3,
                        100 * r.volumetric_strain,
                        drained ? fmt::format(", σ3 error {:.2f} %", 100 * r.confining_error)
                                : fmt::format(", Δu {:.4g} kPa", r.excess_pore_pressure / 1e3),
                        clock_.left(k_, shear_steps())));
    prev_ = r;
    record(std::move(r));
    if (prev_.axial_strain < spec_.final_strain - 1e-12) return;
    boundary_.stop(w_);
    shearing_done(drained, "confining stress", outcome_.worst_confining_error,
                  spec_.confining_tolerance);
}

namespace {
constexpr std::uint64_t test_magic = 0x37584952544c47ull; // "GLTRIX7"
} // namespace

void TriaxialTest::save(std::ostream& os) const {
    BinaryWriter w(os);
    save_stage(w, test_magic);
    w.pod(h0_), w.pod(v0_), w.pod(next_record_), w.pod(sigma3_sum_), w.pod(sigma3_samples_);
    w.pod(ramp_steps_);
    w.vec(boundary_.servo_state());
    SaveColumns row(w);
    HistoryRow::columns(row, prev_);
    save_results(os, history_, outcome_);
}

void TriaxialTest::restore(std::istream& is, const std::string& what) {
    BinaryReader r(is, what);
    restore_stage(r, test_magic, "triaxial test");
    r.pod(h0_), r.pod(v0_), r.pod(next_record_), r.pod(sigma3_sum_), r.pod(sigma3_samples_);
    r.pod(ramp_steps_);
    std::vector<double> servo;
    r.vec(servo);
    boundary_.set_servo_state(servo);
    LoadColumns row(r);
    HistoryRow::columns(row, prev_);
    load_results(is, what, history_, outcome_);
    boundary_.height(w_);                                    // the container follows the walls
    started_ms_ = now_ms(), started_steps_ = outcome_.steps; // speed from here on
}

} // namespace grainlab::lab
