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

namespace {
double smallest_radius(const World& w) {
    const auto& r = w.particles().radius;
    return r.empty() ? 0.0 : *std::min_element(r.begin(), r.end());
}
} // namespace

TriaxialTest::TriaxialTest(World& world, prep::Container container, const TriaxialSpec& spec,
                           TestObserver<HistoryRow> observer)
    : StagedTest(world, std::move(observer), spec, "triaxial test"), c_(container), spec_(spec),
      started_ms_(last_tick_) {
    const double max_step = 0.002 * smallest_radius(world);
    if (spec.boundary == LateralBoundary::membrane) {
        auto sleeve = std::make_unique<MembraneCell>(c_, world, spec.servo, max_step, spec.sleeve);
        sleeve_ = sleeve.get();
        boundary_ = std::move(sleeve);
    } else {
        boundary_ = std::make_unique<prep::Cell>(c_, world, spec.servo, max_step);
    } // The measurement spheres, from the specimen's centre; each must
      // lie inside the specimen.
    const Vec3 centre{0.0, 0.0, c_.bottom + 0.5 * c_.height};
    for (std::size_t k = 0; k < spec_.measure_spheres.size(); ++k) {
        const measure::SphereRegion& m = spec_.measure_spheres[k];
        const double lateral =
            c_.shape == prep::ContainerShape::cylinder
                ? std::hypot(m.centre.x, m.centre.y) + m.radius - 0.5 * c_.diameter
                : std::max(std::fabs(m.centre.x) - 0.5 * c_.size.x,
                           std::fabs(m.centre.y) - 0.5 * c_.size.y) +
                      m.radius;
        if (!(m.radius > 0.0) || lateral > 0.0 ||
            std::fabs(m.centre.z) + m.radius > 0.5 * c_.height)
            throw SetupError(fmt::format(
                "test.measure_spheres[{}]: the sphere at ({:.4g}, {:.4g}, {:.4g}) mm from the "
                "specimen's centre, radius {:.4g} mm, does not lie inside the {:.4g} mm high "
                "specimen; accepted: radius > 0 and the whole sphere inside",
                k, 1e3 * m.centre.x, 1e3 * m.centre.y, 1e3 * m.centre.z, 1e3 * m.radius,
                1e3 * c_.height));
        spheres_.push_back({centre + m.centre, m.radius});
    }
}

std::string TriaxialTest::shear_estimate() const {
    const double steps =
        static_cast<double>(ramp_steps_) +
        std::max(0.0, spec_.final_strain - spec_.ramp_strain) / (spec_.strain_rate * w_.timestep());
    const double seconds = 1e-3 * static_cast<double>(now_ms() - started_ms_);
    const double taken = static_cast<double>(outcome_.steps - started_steps_);
    if (seconds < 1.0 || taken < 100) return fmt::format("; about {:.3g} steps", steps);
    const double left = steps * seconds / taken;
    return fmt::format("; about {:.3g} steps, {} at the {:.0f} steps/s of the consolidation", steps,
                       duration_text(left), taken / seconds);
}

std::string TriaxialTest::eta(double strain) const {
    const double done = (strain - shear_clock_strain_) / (spec_.final_strain - shear_clock_strain_);
    if (!(done > 1e-3) || done >= 1.0) return {};
    const double left = 1e-3 * static_cast<double>(now_ms() - shear_clock_) * (1.0 - done) / done;
    return fmt::format(", about {} left", duration_text(left));
}

HistoryRow TriaxialTest::measure(const std::string& stage, const control::TriaxialStresses& s,
                                 double shear_rate) {
    HistoryRow r;
    r.stage = stage;
    r.time = w_.time();
    r.step = w_.step_count();
    const double h = boundary_->height(w_), v = boundary_->volume(w_);
    const double h_ref = h0_ > 0.0 ? h0_ : h, v_ref = v0_ > 0.0 ? v0_ : v;
    r.axial_strain = (h_ref - h) / h_ref;
    r.volumetric_strain = (v_ref - v) / v_ref;
    r.radial_strain = 0.5 * (r.volumetric_strain - r.axial_strain); // docs/triaxial.md
    r.sigma1 = s.axial();
    r.sigma3 = s.lateral;
    r.q = r.sigma1 - r.sigma3;
    const measure::Tensor3 love = measure::average_stress(w_, v);
    r.sigma1_contacts = love(2, 2);
    r.sigma3_contacts = 0.5 * (love(0, 0) + love(1, 1));
    r.p_eff = (r.sigma1 + 2.0 * r.sigma3) / 3.0;
    r.excess_pore_pressure =
        spec_.drainage == Drainage::undrained && h0_ > 0.0 ? spec_.confining - r.sigma3 : 0.0;
    r.p = r.p_eff + r.excess_pore_pressure;
    const auto n = measure::porosity(w_, boundary_->region(w_));
    r.porosity = n.porosity;
    r.void_ratio = n.void_ratio;
    r.coordination = measure::coordination_number(w_);
    r.mechanical_coordination = measure::mechanical_coordination_number(w_);
    const measure::ContactClasses cc = measure::contact_classes(w_);
    r.contacts_ss = cc.sphere_sphere.contacts, r.fn_ss = cc.sphere_sphere.mean_normal;
    r.contacts_sc = cc.sphere_clump.contacts, r.fn_sc = cc.sphere_clump.mean_normal;
    r.contacts_cc = cc.clump_clump.contacts, r.fn_cc = cc.clump_clump.mean_normal;
    r.unbalanced_force_ratio = w_.contact_count() ? w_.unbalanced_force_ratio() : 0.0;
    r.inertial_number = inertial_number(shear_rate, r.p_eff);
    r.force_top = s.top_force;
    r.force_bottom = s.bottom_force;
    r.force_lateral = s.lateral_force;
    r.bonds = w_.intact_bond_count();
    const auto& cracks = w_.cracks();
    r.cracks = cracks.size();
    r.cracks_tensile = static_cast<std::uint64_t>(std::count_if(
        cracks.begin(), cracks.end(), [](const engine::Crack& c) { return c.tensile; }));
    r.cracks_shear = r.cracks - r.cracks_tensile;
    r.energy = w_.energy();
    if (sleeve_ && sleeve_->placed(w_)) {
        const SleeveMeasures m = sleeve_->measures(w_);
        r.cell_pressure = m.pressure;
        r.sleeve_hoop_stress = m.hoop_stress, r.sleeve_axial_stress = m.axial_stress;
        r.q_load_cell = r.q + m.axial_force / m.end_area;
        r.radial_displacement_max =
            *std::max_element(m.radial_displacement.begin(), m.radial_displacement.end());
        r.radial_displacement_mid = m.radial_displacement[m.radial_displacement.size() / 2];
        for (std::size_t j = 0; j < m.ring_height.size(); ++j)
            r.rings.push_back({m.ring_height[j], m.radial_displacement[j]});
    } else if (sleeve_) { // the same columns in every row
        r.rings.assign(sleeve_->ring_count(w_), {});
    }
    for (const measure::SphereRegion& sphere : spheres_) {
        const measure::Tensor3 t = measure::average_stress(w_, sphere);
        r.spheres.push_back({measure::porosity(w_, sphere).porosity,
                             measure::coordination_number(w_, sphere), t(2, 2),
                             0.5 * (t(0, 0) + t(1, 1))});
    }
    return r;
}

void TriaxialTest::advance_consolidation() {
    const auto& cc = spec_.consolidation;
    const double target = spec_.confining;
    if (k_ == 0)
        say(fmt::format("consolidation to {:.4g} kPa: every wall within {:.2g} % and an "
                        "unbalanced-force ratio below {:.1e}",
                        target / 1e3, 100 * cc.stress_tolerance, cc.unbalanced_force_ratio));
    consolidate(*boundary_, target, spec_, "wall stress");
}

HistoryRow TriaxialTest::measure_row(const std::string& stage) {
    return measure(stage, boundary_->stresses(w_), 0.0);
}

bool TriaxialTest::consolidation_done(const HistoryRow& end) {
    outcome_.porosity_consolidated = end.porosity;
    if (!sleeve_ || !sleeve_->take_placement()) return true;
    say(fmt::format("the sleeve is placed on the specimen ({} nodes, {:.4g} kPa): consolidation "
                    "goes on through it",
                    sleeve_->node_count(w_), sleeve_->measures(w_).pressure / 1e3));
    return false;
}

void TriaxialTest::start_shear() {
    h0_ = boundary_->height(w_);
    v0_ = boundary_->volume(w_);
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
    record(measure("shear", boundary_->stresses(w_), 0.0));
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
        drained ? boundary_->shear_drained(w_, rate, h0_, spec_.confining)
                : boundary_->shear_undrained(w_, rate, h0_, v0_);
    sigma3_sum_ += s.lateral;
    ++sigma3_samples_;
    step();
    const double strain = (h0_ - boundary_->height(w_)) / h0_;
    if (shear_clock_ < 0) shear_clock_ = now_ms(), shear_clock_strain_ = strain;
    if (strain + 1e-12 < next_record_ && strain < spec_.final_strain) {
        // Between history rows too (rows of a large specimen can be minutes apart).
        if (k_ % 256 == 0 && tick(last_tick_, 10000)) {
            say(fmt::format("shear: {:.1f} %, axial strain {:.3f} %, step {}{}",
                            100 * strain / spec_.final_strain, 100 * strain, w_.step_count(),
                            eta(strain)));
        }
        return;
    }
    next_record_ += spec_.record_strain;
    HistoryRow r = measure("shear", boundary_->stresses(w_), 0.0);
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
    if (tick(last_tick_))
        say(fmt::format("shear: {:.0f} %, axial strain {:.2f} %, q {:.4g} kPa, volumetric strain "
                        "{:.2f} %{}{}",
                        100 * r.axial_strain / spec_.final_strain, 100 * r.axial_strain, r.q / 1e3,
                        100 * r.volumetric_strain,
                        drained ? fmt::format(", σ3 error {:.2f} %", 100 * r.confining_error)
                                : fmt::format(", Δu {:.4g} kPa", r.excess_pore_pressure / 1e3),
                        eta(r.axial_strain)));
    prev_ = r;
    record(std::move(r));
    if (prev_.axial_strain < spec_.final_strain - 1e-12) return;
    boundary_->stop(w_);
    shearing_done(drained, "confining stress", outcome_.worst_confining_error,
                  spec_.confining_tolerance);
}

namespace {
constexpr std::uint64_t test_magic = 0x36584952544c47ull; // "GLTRIX6"
} // namespace

void TriaxialTest::save(std::ostream& os) const {
    BinaryWriter w(os);
    save_stage(w, test_magic);
    w.pod(h0_), w.pod(v0_), w.pod(next_record_), w.pod(sigma3_sum_), w.pod(sigma3_samples_);
    w.pod(ramp_steps_);
    w.vec(boundary_->servo_state());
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
    boundary_->set_servo_state(servo);
    LoadColumns row(r);
    HistoryRow::columns(row, prev_);
    load_results(is, what, history_, outcome_);
    boundary_->height(w_);                                   // the container follows the walls
    started_ms_ = now_ms(), started_steps_ = outcome_.steps; // speed from here on
}

const char* to_string(Drainage d) {
    return d == Drainage::drained ? "drained" : "undrained";
}

const char* to_string(LateralBoundary b) {
    return b == LateralBoundary::rigid ? "rigid" : "membrane";
}

} // namespace grainlab::lab
