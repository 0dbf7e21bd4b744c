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

const char* to_string(NormalControl c) {
    switch (c) {
    case NormalControl::load:
        return "constant normal load";
    case NormalControl::stress:
        return "constant normal stress";
    case NormalControl::volume:
        return "constant volume";
    }
    return "";
}

namespace {
Vec3 offset_of(const Wall& w) {
    return std::get<MeshWall>(w.shape()).offset;
}
} // namespace

DirectShearTest::DirectShearTest(World& world, const ShearBox& box, const DirectShearSpec& spec,
                                 TestObserver<ShearRow> observer)
    : StagedTest(world, std::move(observer), spec, "direct shear test"), box_(box), spec_(spec),
      walls_(ShearBoxWalls::in(world)) {
    if (spec_.max_displacement > box_.baffle)
        throw SetupError(fmt::format(
            "direct shear test: max_displacement = {:.4g} mm exceeds the baffles' length {:.4g} "
            "mm; particles would fall out of the box's openings",
            1e3 * spec_.max_displacement, 1e3 * box_.baffle));
    if (spec_.max_displacement >= box_.length)
        throw SetupError("direct shear test: max_displacement must be below the box's length");
    const std::vector<double> sizes = measure::body_diameters(w_);
    max_step_ = 0.002 * 0.5 * *std::min_element(sizes.begin(), sizes.end());
    if (spec_.measure_radius <= 0.0)
        spec_.measure_radius = 0.2 * std::min({box_.length, box_.width, box_.height});
}

measure::SphereRegion DirectShearTest::measurement_sphere() const {
    return {{box_.centre_x, box_.centre_y, box_.shear_plane()}, spec_.measure_radius};
}

double DirectShearTest::displacement() const {
    return offset_of(w_.wall(walls_.lower[0])).x - x0_;
}

double DirectShearTest::area() const {
    const double d = stage_ == Stage::consolidation ? 0.0 : displacement();
    return box_.width * (box_.length - std::fabs(d));
}

double DirectShearTest::target_force() const {
    const double a0 = box_.length * box_.width;
    return spec_.normal_stress * (spec_.control == NormalControl::stress ? area() : a0);
}

double DirectShearTest::platen_speed(double target) {
    const Wall& top = w_.wall(walls_.top);
    control::ServoSettings s = spec_.servo;
    if (s.max_speed <= 0.0) s.max_speed = max_step_ / w_.timestep();
    const double a0 = box_.length * box_.width;
    // The servo's stress is the platen force over A0, its target the force over A0 likewise.
    return servo_.speed(top.normal_force() / a0, target / a0, a0, top.stiffness(), w_.timestep(),
                        s);
}

ShearRow DirectShearTest::measure(const std::string& stage) {
    ShearRow r;
    r.stage = stage;
    r.time = w_.time();
    r.step = w_.step_count();
    const bool shearing = stage_ != Stage::consolidation;
    r.displacement = shearing ? displacement() : 0.0;
    r.vertical_displacement = shearing ? offset_of(w_.wall(walls_.top)).z - z0_ : 0.0;
    r.area = area();
    for (WallHandle k : walls_.upper) r.shear_force += w_.wall(k).force().x;
    r.normal_force = w_.wall(walls_.top).normal_force();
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
    const double volume =
        box_.length * box_.width * (box_.height + offset_of(w_.wall(walls_.top)).z);
    const measure::Tensor3 whole = measure::average_stress(w_, volume);
    r.specimen_normal_stress = whole(2, 2);
    r.specimen_shear_stress = whole(0, 2);
    r.unbalanced_force_ratio = w_.contact_count() ? w_.unbalanced_force_ratio() : 0.0;
    // Shear rate: the speed over a shear band of about ten median diameters.
    r.inertial_number =
        shearing ? inertial_number(spec_.speed / (10.0 * d50()), r.normal_stress) : 0.0;
    r.energy = w_.energy();
    return r;
}

void DirectShearTest::advance_consolidation() {
    const auto& cc = spec_.consolidation;
    if (k_ == 0)
        say(fmt::format("consolidation to σ_n = {:.4g} kPa by the platen: within {:.2g} % and an "
                        "unbalanced-force ratio below {:.1e}",
                        spec_.normal_stress / 1e3, 100 * cc.stress_tolerance,
                        cc.unbalanced_force_ratio));
    Wall& top = w_.wall(walls_.top);
    top.set_velocity({0, 0, platen_speed(target_force())});
    stress_sum_ += top.normal_force() / area();
    ++samples_;
    step();
    if (k_ % static_cast<std::uint64_t>(spec_.record_steps) == 0) record(measure("consolidation"));
    if (k_ % static_cast<std::uint64_t>(cc.check_interval) != 0) return;
    const double err =
        std::fabs(stress_sum_ / static_cast<double>(samples_) - spec_.normal_stress) /
        spec_.normal_stress;
    stress_sum_ = 0.0, samples_ = 0;
    if (!consolidation_checked(cc, err, "normal stress")) return;
    top.set_velocity({});
    const ShearRow end = measure("consolidation");
    outcome_.sphere_porosity_consolidated = end.sphere_porosity;
    outcome_.contacts_consolidated = end.contacts;
    record(end);
    consolidated();
}

void DirectShearTest::start_shear() {
    x0_ = offset_of(w_.wall(walls_.lower[0])).x;
    z0_ = offset_of(w_.wall(walls_.top)).z;
    servo_.reset();
    ramp_steps_ = std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(
               std::ceil(2.0 * spec_.ramp_displacement / (spec_.speed * w_.timestep()))));
    const double steps = static_cast<double>(ramp_steps_) +
                         std::max(0.0, spec_.max_displacement - spec_.ramp_displacement) /
                             (spec_.speed * w_.timestep());
    const double i0 = 0.1 * spec_.speed * std::sqrt(grain_density() / spec_.normal_stress);
    say(fmt::format("shearing at {:.3g} mm/s to {:.3g} mm under {} (inertial number about "
                    "{:.1e}; quasi-static below {:.0e}); about {:.3g} steps",
                    1e3 * spec_.speed, 1e3 * spec_.max_displacement, to_string(spec_.control), i0,
                    spec_.inertial_limit, steps));
    check_quasi_static(i0, spec_.inertial_limit, fmt::format("{:.3g} mm/s", 1e3 * spec_.speed),
                       "speed");
    record(measure("shear"));
    next_record_ = spec_.record_displacement;
    stress_sum_ = 0.0, samples_ = 0;
}

void DirectShearTest::advance_shear() {
    if (k_ == 0) start_shear();
    const double v = spec_.speed * std::fmin(1.0, static_cast<double>(k_ + 1) / ramp_steps_);
    for (WallHandle k : walls_.lower) w_.wall(k).set_velocity({v, 0, 0});
    Wall& top = w_.wall(walls_.top);
    if (spec_.control != NormalControl::volume) {
        top.set_velocity({0, 0, platen_speed(target_force())});
        // The held quantity: the platen force over the area its target is set on.
        const double held_area =
            spec_.control == NormalControl::stress ? area() : box_.length * box_.width;
        stress_sum_ += top.normal_force() / held_area;
        ++samples_;
    }
    step();
    const double d = displacement();
    if (d + 1e-12 < next_record_ && d < spec_.max_displacement) {
        if (k_ % 256 == 0 && tick(last_tick_, 10000))
            say(fmt::format("shear: {:.1f} %, displacement {:.3f} mm, step {}",
                            100 * d / spec_.max_displacement, 1e3 * d, w_.step_count()));
        return;
    }
    next_record_ += spec_.record_displacement;
    ShearRow r = measure("shear");
    if (samples_ > 0) {
        r.normal_error =
            std::fabs(stress_sum_ / static_cast<double>(samples_) - spec_.normal_stress) /
            spec_.normal_stress;
        outcome_.worst_normal_error = std::fmax(outcome_.worst_normal_error, r.normal_error);
    }
    stress_sum_ = 0.0, samples_ = 0;
    outcome_.max_inertial_number = std::fmax(outcome_.max_inertial_number, r.inertial_number);
    if (tick(last_tick_))
        say(fmt::format("shear: {:.0f} %, displacement {:.2f} mm, τ {:.4g} kPa, σ_n {:.4g} kPa, "
                        "δv {:+.3f} mm",
                        100 * r.displacement / spec_.max_displacement, 1e3 * r.displacement,
                        r.shear_stress / 1e3, r.normal_stress / 1e3,
                        1e3 * r.vertical_displacement));
    const bool last = r.displacement >= spec_.max_displacement - 1e-12;
    record(std::move(r));
    if (!last) return;
    for (WallHandle k : walls_.lower) w_.wall(k).set_velocity({});
    top.set_velocity({});
    if (spec_.control != NormalControl::volume &&
        outcome_.worst_normal_error > spec_.normal_tolerance)
        warn(fmt::format(
            "the normal stress left its tolerance: worst error {:.2f} % (tolerance {:.2g} %)",
            100 * outcome_.worst_normal_error, 100 * spec_.normal_tolerance));
    stage_ = Stage::done;
}

namespace {
constexpr std::uint64_t test_magic = 0x33485344544c47ull; // "GLTDSH3"
} // namespace

void DirectShearTest::save(std::ostream& os) const {
    BinaryWriter w(os);
    w.pod(test_magic);
    save_stage(w);
    w.pod(servo_.integral()), w.pod(stress_sum_), w.pod(samples_);
    w.pod(x0_), w.pod(z0_), w.pod(next_record_), w.pod(ramp_steps_);
    save_results(os, history_, outcome_);
}

void DirectShearTest::restore(std::istream& is, const std::string& what) {
    BinaryReader r(is, what);
    if (r.pod<std::uint64_t>() != test_magic) r.fail("not a direct shear test's state");
    restore_stage(r);
    servo_.set_integral(r.pod<double>());
    r.pod(stress_sum_), r.pod(samples_);
    r.pod(x0_), r.pod(z0_), r.pod(next_record_), r.pod(ramp_steps_);
    load_results(is, what, history_, outcome_);
}

} // namespace grainlab::lab
