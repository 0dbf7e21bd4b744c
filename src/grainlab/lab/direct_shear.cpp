#include "grainlab/lab/direct_shear.hpp"

#include "grainlab/base/binary_io.hpp"
#include "grainlab/base/errors.hpp"
#include "grainlab/lab/line_fit.hpp"
#include "grainlab/lab/progress.hpp"
#include "grainlab/measure/porosity.hpp"
#include "grainlab/measure/stress.hpp"
#include "grainlab/prep/gradation.hpp"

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

void ShearBox::validate(double smallest_diameter) const {
    auto positive = [](const char* key, double v) {
        if (!(v > 0.0) || !std::isfinite(v))
            throw SetupError(fmt::format("shear box: {} = {} m; accepted range: > 0", key, v));
    };
    positive("length", length), positive("width", width), positive("height", height);
    if (!(gap >= 0.0 && gap < smallest_diameter))
        throw SetupError(fmt::format("shear box: gap = {:.4g} mm; accepted range: [0, {:.4g} mm) "
                                     "(below the smallest particle's diameter, or particles "
                                     "escape between the halves)",
                                     1e3 * gap, 1e3 * smallest_diameter));
    if (!(baffle >= 0.0 && baffle <= length))
        throw SetupError(fmt::format("shear box: baffle = {:.4g} mm; accepted range: [0, length "
                                     "= {:.4g} mm]",
                                     1e3 * baffle, 1e3 * length));
}

ShearBox ShearBox::around(const World& world, double bottom, double height) {
    const auto& p = world.particles();
    if (p.size() == 0) throw SetupError("shear box: the specimen has no particles");
    Vec3 lo = p.pos[0], hi = p.pos[0];
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3 r{p.radius[i], p.radius[i], p.radius[i]};
        lo = math::min(lo, p.pos[i] - r), hi = math::max(hi, p.pos[i] + r);
    }
    ShearBox b;
    b.length = hi.x - lo.x, b.width = hi.y - lo.y;
    b.centre_x = 0.5 * (lo.x + hi.x), b.centre_y = 0.5 * (lo.y + hi.y);
    b.bottom = bottom, b.height = height;
    return b;
}

void ShearBox::add_walls(World& world, MaterialIndex material) const {
    const double hx = 0.5 * length, hy = 0.5 * width, z0 = bottom, zm = shear_plane();
    const double lower_top = zm - 0.5 * gap, upper_bottom = zm + 0.5 * gap;
    const double upper_top = bottom + 1.5 * height; // room for the platen to rise
    const double hl = lower_top - z0, hu = upper_top - upper_bottom;
    auto add = [&](const std::string& name, const Vec3& corner, const Vec3& u, const Vec3& v) {
        world.add_wall(
            Wall(name,
                 MeshWall{std::make_shared<const FacetMesh>(rectangle_mesh(
                     corner + Vec3{centre_x, centre_y, 0}, u, v, "shear box wall '" + name + "'"))},
                 material));
    };
    const Vec3 ex{length, 0, 0}, ey{0, width, 0};
    add("lower-bottom", {-hx, -hy, z0}, ex, ey);
    add("lower-x-", {-hx, -hy, z0}, ey, {0, 0, hl});
    add("lower-x+", {hx, -hy, z0}, ey, {0, 0, hl});
    add("lower-y-", {-hx, -hy, z0}, ex, {0, 0, hl});
    add("lower-y+", {-hx, hy, z0}, ex, {0, 0, hl});
    add("baffle-x-", {-hx - baffle, -hy, lower_top}, {baffle, 0, 0}, ey);
    add("top", {-hx, -hy, bottom + height}, ex, ey);
    add("upper-x-", {-hx, -hy, upper_bottom}, ey, {0, 0, hu});
    add("upper-x+", {hx, -hy, upper_bottom}, ey, {0, 0, hu});
    add("upper-y-", {-hx, -hy, upper_bottom}, ex, {0, 0, hu});
    add("upper-y+", {-hx, hy, upper_bottom}, ex, {0, 0, hu});
    add("baffle-x+", {hx, -hy, upper_bottom}, {baffle, 0, 0}, ey);
}

namespace {
std::size_t wall_index(const World& w, const std::string& name) {
    for (std::size_t k = 0; k < w.walls().size(); ++k)
        if (w.walls()[k].name() == name) return k;
    throw SetupError(fmt::format("direct shear test: the world has no wall '{}' (ShearBox::"
                                 "add_walls makes them)",
                                 name));
}
const char* const lower_walls[] = {"lower-bottom", "lower-x-", "lower-x+",
                                   "lower-y-",     "lower-y+", "baffle-x-"};
const char* const upper_walls[] = {"top",      "upper-x-", "upper-x+",
                                   "upper-y-", "upper-y+", "baffle-x+"};
Vec3 offset_of(const Wall& w) {
    return std::get<MeshWall>(w.shape()).offset;
}
} // namespace

DirectShearTest::DirectShearTest(World& world, const ShearBox& box, const DirectShearSpec& spec,
                                 TestObserver<ShearRow> observer)
    : w_(world), box_(box), spec_(spec), obs_(std::move(observer)), last_tick_(now_ms()) {
    const auto& p = w_.particles();
    if (p.size() == 0) throw SetupError("direct shear test: the specimen has no particles");
    if (spec_.max_displacement > box_.baffle)
        throw SetupError(fmt::format(
            "direct shear test: max_displacement = {:.4g} mm exceeds the baffles' length {:.4g} "
            "mm; particles would fall out of the box's openings",
            1e3 * spec_.max_displacement, 1e3 * box_.baffle));
    if (spec_.max_displacement >= box_.length)
        throw SetupError("direct shear test: max_displacement must be below the box's length");
    for (const char* n : lower_walls) lower_.push_back(wall_index(w_, n));
    for (const char* n : upper_walls) upper_.push_back(wall_index(w_, n));
    top_ = wall_index(w_, "top");
    const std::vector<double> sizes = measure::body_diameters(w_);
    d50_ = prep::stats_of_sizes(sizes).d50;
    const measure::BodyMasses m = measure::body_masses(w_);
    density_ = w_.contact_models().material(p.material[0]).density * m.inertial / m.real;
    max_step_ = 0.002 * 0.5 * *std::min_element(sizes.begin(), sizes.end());
    if (spec_.measure_radius <= 0.0)
        spec_.measure_radius = 0.2 * std::min({box_.length, box_.width, box_.height});
    w_.settings().local_damping = spec_.local_damping;
    if (spec_.energy) w_.start_energy_tracking();
}

measure::SphereRegion DirectShearTest::measurement_sphere() const {
    return {{box_.centre_x, box_.centre_y, box_.shear_plane()}, spec_.measure_radius};
}

void DirectShearTest::say(const std::string& s) const {
    if (obs_.message) obs_.message(s);
}

double DirectShearTest::displacement() const {
    return offset_of(w_.walls()[lower_.front()]).x - x0_;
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
    const Wall& top = w_.walls()[top_];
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
    r.vertical_displacement = shearing ? offset_of(w_.walls()[top_]).z - z0_ : 0.0;
    r.area = area();
    for (std::size_t k : upper_) r.shear_force += w_.walls()[k].force().x;
    r.normal_force = w_.walls()[top_].normal_force();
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
    const double volume = box_.length * box_.width * (box_.height + offset_of(w_.walls()[top_]).z);
    const measure::Tensor3 whole = measure::average_stress(w_, volume);
    r.specimen_normal_stress = whole(2, 2);
    r.specimen_shear_stress = whole(0, 2);
    r.unbalanced_force_ratio = w_.contact_count() ? w_.unbalanced_force_ratio() : 0.0;
    // Shear rate: the speed over a shear band of about ten median diameters.
    const double band = 10.0 * d50_;
    r.inertial_number = shearing && r.normal_stress > 0.0
                            ? spec_.speed / band * d50_ * std::sqrt(density_ / r.normal_stress)
                            : 0.0;
    r.energy = w_.energy();
    return r;
}

void DirectShearTest::record(ShearRow row) {
    if (obs_.row) obs_.row(row);
    history_.push_back(std::move(row));
}

void DirectShearTest::run() {
    while (stage_ != Stage::done) {
        obs_.between_steps();
        if (stage_ == Stage::consolidation)
            advance_consolidation();
        else
            advance_shear();
    }
}

void DirectShearTest::advance_consolidation() {
    const auto& cc = spec_.consolidation;
    if (k_ == 0)
        say(fmt::format("consolidation to σ_n = {:.4g} kPa by the platen: within {:.2g} % and an "
                        "unbalanced-force ratio below {:.1e}",
                        spec_.normal_stress / 1e3, 100 * cc.stress_tolerance,
                        cc.unbalanced_force_ratio));
    Wall& top = w_.walls()[top_];
    top.set_velocity({0, 0, platen_speed(target_force())});
    stress_sum_ += top.normal_force() / area();
    ++samples_;
    w_.step();
    ++outcome_.steps;
    ++k_;
    if (k_ % static_cast<std::uint64_t>(spec_.record_steps) == 0) record(measure("consolidation"));
    if (k_ % static_cast<std::uint64_t>(cc.check_interval) != 0) return;
    const double err =
        std::fabs(stress_sum_ / static_cast<double>(samples_) - spec_.normal_stress) /
        spec_.normal_stress;
    stress_sum_ = 0.0, samples_ = 0;
    const double ufr = w_.contact_count() ? w_.unbalanced_force_ratio() : 1.0;
    if (!consolidation_ends(cc, k_, err, ufr, w_.step_count(), "normal stress", tick(last_tick_),
                            obs_.message, outcome_.consolidated, outcome_.warnings))
        return;
    top.set_velocity({});
    const ShearRow end = measure("consolidation");
    outcome_.sphere_porosity_consolidated = end.sphere_porosity;
    outcome_.contacts_consolidated = end.contacts;
    record(end);
    stage_ = Stage::shear;
    k_ = 0;
}

void DirectShearTest::start_shear() {
    x0_ = offset_of(w_.walls()[lower_.front()]).x;
    z0_ = offset_of(w_.walls()[top_]).z;
    servo_.reset();
    ramp_steps_ = std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(
               std::ceil(2.0 * spec_.ramp_displacement / (spec_.speed * w_.timestep()))));
    const double steps = static_cast<double>(ramp_steps_) +
                         std::max(0.0, spec_.max_displacement - spec_.ramp_displacement) /
                             (spec_.speed * w_.timestep());
    const double i0 = 0.1 * spec_.speed * std::sqrt(density_ / spec_.normal_stress);
    say(fmt::format("shearing at {:.3g} mm/s to {:.3g} mm under {} (inertial number about "
                    "{:.1e}; quasi-static below {:.0e}); about {:.3g} steps",
                    1e3 * spec_.speed, 1e3 * spec_.max_displacement, to_string(spec_.control), i0,
                    spec_.inertial_limit, steps));
    if (i0 > spec_.inertial_limit) {
        outcome_.warnings.push_back(fmt::format(
            "shearing at {:.3g} mm/s gives an inertial number of {:.1e}, above the quasi-static "
            "bound {:.0e}: lower test.speed for results",
            1e3 * spec_.speed, i0, spec_.inertial_limit));
        say("warning: " + outcome_.warnings.back());
    }
    record(measure("shear"));
    next_record_ = spec_.record_displacement;
    stress_sum_ = 0.0, samples_ = 0;
}

void DirectShearTest::advance_shear() {
    if (k_ == 0) start_shear();
    const double v = spec_.speed * std::fmin(1.0, static_cast<double>(k_ + 1) / ramp_steps_);
    for (std::size_t k : lower_) w_.walls()[k].set_velocity({v, 0, 0});
    Wall& top = w_.walls()[top_];
    if (spec_.control != NormalControl::volume) {
        top.set_velocity({0, 0, platen_speed(target_force())});
        // The held quantity: the platen force over the area its target is set on.
        const double held_area =
            spec_.control == NormalControl::stress ? area() : box_.length * box_.width;
        stress_sum_ += top.normal_force() / held_area;
        ++samples_;
    }
    w_.step();
    ++outcome_.steps;
    ++k_;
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
    for (std::size_t k : lower_) w_.walls()[k].set_velocity({});
    top.set_velocity({});
    if (spec_.control != NormalControl::volume &&
        outcome_.worst_normal_error > spec_.normal_tolerance) {
        outcome_.warnings.push_back(fmt::format(
            "the normal stress left its tolerance: worst error {:.2f} % (tolerance {:.2g} %)",
            100 * outcome_.worst_normal_error, 100 * spec_.normal_tolerance));
        say("warning: " + outcome_.warnings.back());
    }
    stage_ = Stage::done;
}

namespace {
template <class IO, class Row>
void row_numbers(IO& io, Row& r) {
    io.pod(r.time), io.pod(r.step), io.pod(r.displacement), io.pod(r.vertical_displacement);
    io.pod(r.area), io.pod(r.shear_force), io.pod(r.normal_force), io.pod(r.shear_stress);
    io.pod(r.normal_stress), io.pod(r.stress_ratio), io.pod(r.normal_error), io.pod(r.contacts);
    io.pod(r.coordination), io.pod(r.sphere_porosity), io.pod(r.sphere_coordination);
    io.pod(r.sphere_normal_stress), io.pod(r.sphere_shear_stress);
    io.pod(r.specimen_normal_stress), io.pod(r.specimen_shear_stress);
    io.pod(r.unbalanced_force_ratio), io.pod(r.inertial_number), io.pod(r.energy);
}
constexpr std::uint64_t test_magic = 0x32485344544c47ull; // "GLTDSH2"
} // namespace

void save_results(std::ostream& os, const std::vector<ShearRow>& history, const ShearOutcome& o) {
    BinaryWriter w(os);
    w.pod(static_cast<std::uint64_t>(history.size()));
    for (const auto& r : history) {
        w.str(r.stage);
        row_numbers(w, r);
    }
    w.pod(o.consolidated), w.pod(o.sphere_porosity_consolidated), w.pod(o.contacts_consolidated);
    w.pod(o.worst_normal_error), w.pod(o.max_inertial_number), w.pod(o.steps);
    w.pod(static_cast<std::uint64_t>(o.warnings.size()));
    for (const auto& x : o.warnings) w.str(x);
}

void load_results(std::istream& is, const std::string& what, std::vector<ShearRow>& history,
                  ShearOutcome& o) {
    BinaryReader r(is, what);
    history.resize(r.pod<std::uint64_t>());
    for (auto& x : history) {
        x.stage = r.str();
        row_numbers(r, x);
    }
    r.pod(o.consolidated), r.pod(o.sphere_porosity_consolidated), r.pod(o.contacts_consolidated);
    r.pod(o.worst_normal_error), r.pod(o.max_inertial_number), r.pod(o.steps);
    o.warnings.resize(r.pod<std::uint64_t>());
    for (auto& x : o.warnings) x = r.str();
}

void DirectShearTest::save(std::ostream& os) const {
    BinaryWriter w(os);
    w.pod(test_magic);
    w.pod(stage_), w.pod(k_), w.pod(servo_.integral()), w.pod(stress_sum_), w.pod(samples_);
    w.pod(x0_), w.pod(z0_), w.pod(next_record_), w.pod(ramp_steps_);
    save_results(os, history_, outcome_);
}

void DirectShearTest::restore(std::istream& is, const std::string& what) {
    BinaryReader r(is, what);
    if (r.pod<std::uint64_t>() != test_magic) r.fail("not a direct shear test's state");
    r.pod(stage_), r.pod(k_);
    servo_.set_integral(r.pod<double>());
    r.pod(stress_sum_), r.pod(samples_);
    r.pod(x0_), r.pod(z0_), r.pod(next_record_), r.pod(ramp_steps_);
    load_results(is, what, history_, outcome_);
}

ShearSummary summarise(const std::vector<ShearRow>& history, const DirectShearSpec& spec,
                       const ShearOutcome& o) {
    ShearSummary s;
    s.normal_stress = spec.normal_stress;
    s.control = to_string(spec.control);
    s.consolidated = o.consolidated;
    s.sphere_porosity_consolidated = o.sphere_porosity_consolidated;
    s.contacts_consolidated = o.contacts_consolidated;
    s.worst_normal_error = o.worst_normal_error;
    s.max_inertial_number = o.max_inertial_number;
    std::vector<const ShearRow*> rows;
    for (const auto& r : history)
        if (r.stage == "shear") rows.push_back(&r);
    if (rows.empty()) return s;
    const auto friction = [](double tau, double sigma) {
        return sigma > 0.0 ? std::atan(tau / sigma) * 180.0 / std::numbers::pi : 0.0;
    };
    const ShearRow* peak = *std::max_element(
        rows.begin(), rows.end(), [](auto a, auto b) { return a->shear_stress < b->shear_stress; });
    s.peak_shear_stress = peak->shear_stress;
    s.displacement_at_peak = peak->displacement;
    s.normal_stress_at_peak = peak->normal_stress;
    s.friction_peak_deg = friction(peak->shear_stress, peak->normal_stress);
    const double end = rows.back()->displacement;
    const double from = end - spec.residual_window * spec.max_displacement;
    double tau = 0.0, sigma = 0.0;
    int n = 0;
    for (const ShearRow* r : rows)
        if (r->displacement >= from - 1e-12) tau += r->shear_stress, sigma += r->normal_stress, ++n;
    s.residual_shear_stress = tau / n;
    s.residual_normal_stress = sigma / n;
    s.friction_residual_deg = friction(s.residual_shear_stress, s.residual_normal_stress);
    // dδv/dδh: least-squares slope over ±window around each row.
    // At least three rows in each window, whatever the recording interval.
    const double half =
        std::fmax(spec.dilatancy_window * spec.max_displacement, 1.5 * spec.record_displacement);
    s.max_dilatancy_rate = -std::numeric_limits<double>::infinity();
    std::vector<std::pair<double, double>> window;
    for (const ShearRow* c : rows) {
        window.clear();
        for (const ShearRow* r : rows)
            if (std::fabs(r->displacement - c->displacement) <= half + 1e-12)
                window.push_back({r->displacement, r->vertical_displacement});
        const Line l = least_squares_line(window);
        if (window.size() >= 3 && l.valid)
            s.max_dilatancy_rate = std::fmax(s.max_dilatancy_rate, l.slope);
    }
    if (!std::isfinite(s.max_dilatancy_rate)) s.max_dilatancy_rate = 0.0;
    s.max_dilatancy_deg = std::atan(s.max_dilatancy_rate) * 180.0 / std::numbers::pi;
    s.final_vertical_displacement = rows.back()->vertical_displacement;
    s.contacts_final = rows.back()->contacts;
    if (s.contacts_consolidated > 0)
        s.contact_change =
            (static_cast<double>(s.contacts_final) - static_cast<double>(s.contacts_consolidated)) /
            static_cast<double>(s.contacts_consolidated);
    return s;
}

MohrCoulomb fit_shear_envelope(const std::vector<ShearSummary>& tests, bool residual) {
    std::vector<std::pair<double, double>> pts; // (σ_n, τ)
    for (const auto& t : tests)
        pts.push_back(residual ? std::pair{t.residual_normal_stress, t.residual_shear_stress}
                               : std::pair{t.normal_stress_at_peak, t.peak_shear_stress});
    if (tests.size() < 2)
        throw SetupError("a Mohr–Coulomb envelope needs at least two normal stresses");
    const Line l = least_squares_line(pts);
    MohrCoulomb mc;
    mc.friction_deg = std::atan(l.slope) * 180.0 / std::numbers::pi;
    mc.cohesion = l.intercept;
    mc.r2 = l.r2;
    return mc;
}

} // namespace grainlab::lab
