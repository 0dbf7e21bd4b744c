#include "grainlab/lab/triaxial.hpp"

#include "grainlab/engine/errors.hpp"
#include "grainlab/measure/porosity.hpp"
#include "grainlab/prep/gradation.hpp"

#include <algorithm>
#include <chrono>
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

std::int64_t now_ms() {
    return std::chrono::duration_cast<std::chrono::milliseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}
} // namespace

TriaxialTest::TriaxialTest(World& world, prep::Container container, const TriaxialSpec& spec,
                           TriaxialObserver observer)
    : w_(world), c_(container), spec_(spec), obs_(std::move(observer)),
      cell_(c_, spec.servo, 0.002 * smallest_radius(world)), last_tick_(now_ms()) {
    const auto& p = w_.particles();
    if (p.size() == 0) throw SetupError("triaxial test: the specimen has no particles");
    std::vector<double> d(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) d[i] = 2.0 * p.radius[i];
    d50_ = prep::stats_of_sizes(d).d50; // by mass, as a sieve analysis
    density_ = w_.contact_models().material(p.material[0]).density;
    w_.settings().local_damping = spec_.local_damping;
}

double TriaxialTest::inertial_number(double shear_rate, double p) const {
    return p > 0.0 ? std::fabs(shear_rate) * d50_ * std::sqrt(density_ / p) : 0.0;
}

void TriaxialTest::say(const std::string& s) const {
    if (obs_.message) obs_.message(s);
}

bool TriaxialTest::tick() {
    const std::int64_t t = now_ms();
    if (t - last_tick_ < 2000) return false;
    last_tick_ = t;
    return true;
}

void TriaxialTest::step() {
    if (obs_.stop && obs_.stop->load(std::memory_order_relaxed))
        throw TestInterrupted("test interrupted");
    w_.step();
    ++outcome_.steps;
}

HistoryRow TriaxialTest::measure(const std::string& stage, const prep::CellStresses& s,
                                 double shear_rate) {
    HistoryRow r;
    r.stage = stage;
    r.time = w_.time();
    r.step = w_.step_count();
    const double h = c_.height, v = c_.volume();
    const double h_ref = h0_ > 0.0 ? h0_ : h, v_ref = v0_ > 0.0 ? v0_ : v;
    r.axial_strain = (h_ref - h) / h_ref;
    r.volumetric_strain = (v_ref - v) / v_ref;
    r.radial_strain = 0.5 * (r.volumetric_strain - r.axial_strain); // physics.md §11.2
    r.sigma1 = s.axial();
    r.sigma3 = s.radial();
    r.q = r.sigma1 - r.sigma3;
    r.p_eff = (r.sigma1 + 2.0 * r.sigma3) / 3.0;
    r.excess_pore_pressure =
        spec_.drainage == Drainage::undrained && h0_ > 0.0 ? spec_.confining - r.sigma3 : 0.0;
    r.p = r.p_eff + r.excess_pore_pressure;
    const auto n = measure::porosity(w_, c_.region());
    r.porosity = n.porosity;
    r.void_ratio = n.void_ratio;
    r.coordination = measure::coordination_number(w_);
    r.mechanical_coordination = measure::mechanical_coordination_number(w_);
    r.unbalanced_force_ratio = w_.contact_count() ? w_.unbalanced_force_ratio() : 0.0;
    r.inertial_number = inertial_number(shear_rate, r.p_eff);
    r.force_top = w_.wall("top").normal_force();
    r.force_bottom = w_.wall("bottom").normal_force();
    for (std::size_t k = 0; k < cell_.lateral_count(); ++k)
        r.force_lateral += s.lateral[k] * (c_.shape == prep::ContainerShape::cylinder
                                               ? std::numbers::pi * c_.diameter * c_.height
                                               : (k < 2 ? c_.size.y : c_.size.x) * c_.height);
    return r;
}

void TriaxialTest::record(HistoryRow row) {
    if (obs_.row) obs_.row(row);
    history_.push_back(std::move(row));
}

void TriaxialTest::consolidate() {
    const auto& cc = spec_.consolidation;
    const double target = spec_.confining;
    say(fmt::format("consolidation to {:.4g} kPa: every wall within {:.2g} % and an "
                    "unbalanced-force ratio below {:.1e}",
                    target / 1e3, 100 * cc.stress_tolerance, cc.unbalanced_force_ratio));
    std::vector<double> sums;
    int samples = 0;
    prep::CellStresses last;
    for (std::uint64_t k = 1;; ++k) {
        last = cell_.servo_all(w_, target);
        std::vector<double> all{last.top, last.bottom};
        all.insert(all.end(), last.lateral.begin(), last.lateral.end());
        sums.resize(all.size(), 0.0);
        for (std::size_t j = 0; j < all.size(); ++j) sums[j] += all[j];
        ++samples;
        step();
        if (k % static_cast<std::uint64_t>(spec_.record_steps) == 0)
            record(measure("consolidation", cell_.stresses(w_), 0.0));
        if (k % static_cast<std::uint64_t>(cc.check_interval) != 0) continue;
        double worst = 0.0;
        for (double& s : sums) {
            worst = std::fmax(worst, std::fabs(s / samples - target) / target);
            s = 0.0;
        }
        samples = 0;
        const double ufr = w_.contact_count() ? w_.unbalanced_force_ratio() : 1.0;
        const bool done = worst <= cc.stress_tolerance && ufr <= cc.unbalanced_force_ratio;
        if (tick() || done)
            say(fmt::format("consolidation: step {}, wall stress error {:.2f} %, unbalanced-force "
                            "ratio {:.2e}",
                            w_.step_count(), 100 * worst, ufr));
        if (done) {
            outcome_.consolidated = true;
            break;
        }
        if (k >= cc.max_steps) {
            outcome_.warnings.push_back(fmt::format(
                "consolidation: the criteria were not met within {} steps (wall stress error "
                "{:.2f} %, unbalanced-force ratio {:.2e})",
                cc.max_steps, 100 * worst, ufr));
            say("warning: " + outcome_.warnings.back());
            break;
        }
    }
    cell_.stop(w_);
    const HistoryRow end = measure("consolidation", cell_.stresses(w_), 0.0);
    outcome_.porosity_consolidated = end.porosity;
    record(end);
}

void TriaxialTest::shear() {
    c_.update_from_walls(w_);
    h0_ = c_.height;
    v0_ = c_.volume();
    const bool drained = spec_.drainage == Drainage::drained;
    const double i0 = inertial_number(1.5 * spec_.strain_rate, spec_.confining);
    say(fmt::format("{} shearing at {:.3g} %/s to {:.3g} % axial strain (inertial number about "
                    "{:.1e} at the start; quasi-static below {:.0e})",
                    to_string(spec_.drainage), 100 * spec_.strain_rate, 100 * spec_.final_strain,
                    i0, spec_.inertial_limit));
    if (i0 > spec_.inertial_limit) {
        outcome_.warnings.push_back(fmt::format(
            "shearing at {:.3g} %/s gives an inertial number of {:.1e}, above the quasi-static "
            "bound {:.0e}: lower test.strain_rate for results",
            100 * spec_.strain_rate, i0, spec_.inertial_limit));
        say("warning: " + outcome_.warnings.back());
    }
    record(measure("shear", cell_.stresses(w_), 0.0));
    double next = spec_.record_strain, sigma3_sum = 0.0;
    std::uint64_t samples = 0;
    HistoryRow prev = history_.back();
    for (;;) {
        const prep::CellStresses s =
            drained ? cell_.shear_drained(w_, spec_.strain_rate, h0_, spec_.confining)
                    : cell_.shear_undrained(w_, spec_.strain_rate, h0_, v0_);
        sigma3_sum += s.radial();
        ++samples;
        step();
        c_.update_from_walls(w_);
        const double strain = (h0_ - c_.height) / h0_;
        if (strain + 1e-12 < next && strain < spec_.final_strain) continue;
        next += spec_.record_strain;
        // The rates of the row's interval give the shear rate |ε̇1 − ε̇3|.
        HistoryRow r = measure("shear", cell_.stresses(w_), 0.0);
        const double dt = r.time - prev.time;
        const double rate =
            dt > 0
                ? ((r.axial_strain - prev.axial_strain) - (r.radial_strain - prev.radial_strain)) /
                      dt
                : 0.0;
        r.inertial_number = inertial_number(rate, r.p_eff);
        if (drained) {
            r.confining_error = std::fabs(sigma3_sum / samples - spec_.confining) / spec_.confining;
            outcome_.worst_confining_error =
                std::fmax(outcome_.worst_confining_error, r.confining_error);
        }
        outcome_.max_inertial_number = std::fmax(outcome_.max_inertial_number, r.inertial_number);
        sigma3_sum = 0.0;
        samples = 0;
        if (tick())
            say(fmt::format("shear: {:.0f} %, axial strain {:.2f} %, q {:.4g} kPa, volumetric "
                            "strain {:.2f} %{}",
                            100 * r.axial_strain / spec_.final_strain, 100 * r.axial_strain,
                            r.q / 1e3, 100 * r.volumetric_strain,
                            drained
                                ? fmt::format(", σ3 error {:.2f} %", 100 * r.confining_error)
                                : fmt::format(", Δu {:.4g} kPa", r.excess_pore_pressure / 1e3)));
        prev = r;
        record(std::move(r));
        if (prev.axial_strain >= spec_.final_strain - 1e-12) break;
    }
    cell_.stop(w_);
    if (drained && outcome_.worst_confining_error > spec_.confining_tolerance) {
        outcome_.warnings.push_back(fmt::format(
            "the confining stress left its tolerance: worst error {:.2f} % (tolerance {:.2g} %)",
            100 * outcome_.worst_confining_error, 100 * spec_.confining_tolerance));
        say("warning: " + outcome_.warnings.back());
    }
}

const char* to_string(Drainage d) {
    return d == Drainage::drained ? "drained" : "undrained";
}

} // namespace grainlab::lab
