#include "grainlab/lab/direct_shear/direct_shear_test.hpp"

#include "grainlab/base/binary_io.hpp"
#include "grainlab/base/errors.hpp"
#include "grainlab/measure/porosity.hpp"
#include "grainlab/measure/stress.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <memory>
#include <numbers>

namespace grainlab::lab {

using namespace engine;

namespace {
double max_platen_step(const World& w) {
    const std::vector<double> sizes = measure::body_diameters(w);
    return 0.002 * 0.5 * *std::min_element(sizes.begin(), sizes.end());
}
} // namespace

DirectShearTest::DirectShearTest(World& world, const ShearBox& box, const DirectShearSpec& spec,
                                 TestObserver<ShearRow> observer)
    : StagedTest(world, std::move(observer), spec, "direct shear test"), spec_(spec),
      box_(world, box, spec.servo, max_platen_step(world)) {
    if (spec_.max_displacement > box.baffle)
        throw SetupError(fmt::format(
            "direct shear test: max_displacement = {:.4g} mm exceeds the baffles' length {:.4g} "
            "mm; particles would fall out of the box's openings",
            1e3 * spec_.max_displacement, 1e3 * box.baffle));
    if (spec_.max_displacement >= box.length)
        throw SetupError("direct shear test: max_displacement must be below the box's length");
    const double smallest = std::min({box.length, box.width, box.height});
    if (spec_.measure_radius <= 0.0) spec_.measure_radius = 0.2 * smallest;
    if (spec_.measure_radius > 0.5 * smallest)
        throw SetupError(fmt::format(
            "direct shear test: measure_radius = {:.4g} mm exceeds half the box's smallest side "
            "({:.4g} mm); the sphere would reach beyond the specimen and count the space outside "
            "as voids; accepted range: 0 (a fifth of that side) or (0, {:.4g} mm]",
            1e3 * spec_.measure_radius, 1e3 * smallest, 0.5e3 * smallest));
}

measure::SphereRegion DirectShearTest::measurement_sphere() const {
    const ShearBox& b = box_.box();
    return {{b.centre_x, b.centre_y, b.shear_plane()}, spec_.measure_radius};
}

ShearRow DirectShearTest::measure_row(const std::string& stage) {
    ShearRow r;
    r.stage = stage;
    r.time = w_.time();
    r.step = w_.step_count();
    r.displacement = box_.displacement(w_);
    r.vertical_displacement = box_.rise(w_);
    r.area = box_.area(w_);
    for (WallHandle k : box_.walls().upper) r.shear_force += w_.wall(k).force().x;
    r.normal_force = w_.wall(box_.walls().top).normal_force();
    r.shear_stress = r.shear_force / r.area;
    r.normal_stress = r.normal_force / r.area;
    r.stress_ratio = r.normal_stress > 0.0 ? r.shear_stress / r.normal_stress : 0.0;
    r.contacts = w_.contact_count();
    r.coordination = measure::coordination_number(w_);
    const measure::SphereRegion sphere = measurement_sphere();
    r.sphere_porosity = measure::porosity(w_, sphere).porosity;
    r.sphere_coordination = measure::coordination_number(w_, sphere);
    const measure::Tensor3 love = measure::average_stress(w_, sphere);
    r.sphere_normal_stress = love(2, 2);
    r.sphere_shear_stress = love(0, 2);
    const measure::Tensor3 whole = measure::average_stress(w_, box_.volume(w_));
    r.specimen_normal_stress = whole(2, 2);
    r.specimen_shear_stress = whole(0, 2);
    r.unbalanced_force_ratio = w_.contact_count() ? w_.unbalanced_force_ratio() : 0.0;
    // Shear rate: the speed over a shear band of about ten median diameters.
    r.inertial_number =
        box_.shearing() ? inertial_number(spec_.speed / (10.0 * d50()), r.normal_stress) : 0.0;
    r.energy = w_.energy();
    return r;
}

void DirectShearTest::advance_consolidation() {
    consolidate(box_, spec_.normal_stress, spec_, "normal stress", "σ_n on the platen");
}

bool DirectShearTest::consolidation_done(const ShearRow& end) {
    outcome_.sphere_porosity_consolidated = end.sphere_porosity;
    outcome_.contacts_consolidated = end.contacts;
    return true;
}

double DirectShearTest::shear_steps() const {
    return static_cast<double>(ramp_steps_) +
           std::max(0.0, spec_.max_displacement - spec_.ramp_displacement) /
               (spec_.speed * w_.timestep());
}

void DirectShearTest::start_shear() {
    box_.start_shear(w_);
    ramp_steps_ = std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(
               std::ceil(2.0 * spec_.ramp_displacement / (spec_.speed * w_.timestep()))));
    const double steps = shear_steps();
    const double i0 = 0.1 * spec_.speed * std::sqrt(grain_density() / spec_.normal_stress);
    say(fmt::format("shearing at {:.3g} mm/s to {:.3g} mm under {} (inertial number about "
                    "{:.1e}; quasi-static below {:.0e}); about {:.3g} steps",
                    1e3 * spec_.speed, 1e3 * spec_.max_displacement, to_string(spec_.control), i0,
                    spec_.inertial_limit, steps));
    check_quasi_static(i0, spec_.inertial_limit, fmt::format("{:.3g} mm/s", 1e3 * spec_.speed),
                       "speed");
    record(measure_row("shear"));
    next_record_ = spec_.record_displacement;
    stress_sum_ = 0.0, samples_ = 0;
}

void DirectShearTest::advance_shear() {
    if (k_ == 0) start_shear();
    const double v = spec_.speed * std::fmin(1.0, static_cast<double>(k_ + 1) / ramp_steps_);
    if (const auto held = box_.shear(w_, v, spec_.control, spec_.normal_stress)) {
        stress_sum_ += *held;
        ++samples_;
    }
    step();
    clock_.start(k_);
    const double d = box_.displacement(w_);
    if (d + 1e-12 < next_record_ && d < spec_.max_displacement) {
        if (k_ % 256 == 0 && progress_due(10000))
            show_progress(fmt::format("shear: {:.1f} %, displacement {:.3f} mm, step {}{}",
                                      100 * d / spec_.max_displacement, 1e3 * d, w_.step_count(),
                                      clock_.left(k_, shear_steps())));
        return;
    }
    next_record_ += spec_.record_displacement;
    ShearRow r = measure_row("shear");
    if (samples_ > 0) {
        r.normal_error =
            std::fabs(stress_sum_ / static_cast<double>(samples_) - spec_.normal_stress) /
            spec_.normal_stress;
        outcome_.worst_normal_error = std::fmax(outcome_.worst_normal_error, r.normal_error);
    }
    stress_sum_ = 0.0, samples_ = 0;
    outcome_.max_inertial_number = std::fmax(outcome_.max_inertial_number, r.inertial_number);
    if (progress_due())
        show_progress(
            fmt::format("shear: {:.0f} %, displacement {:.2f} mm, τ {:.4g} kPa, σ_n {:.4g} kPa, "
                        "δv {:+.3f} mm{}",
                        100 * r.displacement / spec_.max_displacement, 1e3 * r.displacement,
                        r.shear_stress / 1e3, r.normal_stress / 1e3, 1e3 * r.vertical_displacement,
                        clock_.left(k_, shear_steps())));
    const bool last = r.displacement >= spec_.max_displacement - 1e-12;
    record(std::move(r));
    if (!last) return;
    box_.stop(w_);
    shearing_done(spec_.control != NormalControl::volume, "normal stress",
                  outcome_.worst_normal_error, spec_.normal_tolerance);
}

namespace {
constexpr std::uint64_t test_magic = 0x34485344544c47ull; // "GLTDSH4"
} // namespace

void DirectShearTest::save(std::ostream& os) const {
    BinaryWriter w(os);
    save_stage(w, test_magic);
    w.vec(box_.servo_state()), w.pod(box_.origin());
    w.pod(stress_sum_), w.pod(samples_), w.pod(next_record_), w.pod(ramp_steps_);
    save_results(os, history_, outcome_);
}

void DirectShearTest::restore(std::istream& is, const std::string& what) {
    BinaryReader r(is, what);
    restore_stage(r, test_magic, "direct shear test");
    std::vector<double> servo;
    r.vec(servo);
    box_.set_servo_state(servo);
    box_.set_origin(r.pod<ShearBoxLoading::Origin>());
    r.pod(stress_sum_), r.pod(samples_), r.pod(next_record_), r.pod(ramp_steps_);
    load_results(is, what, history_, outcome_);
}

} // namespace grainlab::lab
