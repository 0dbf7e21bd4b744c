// The rolling-resistance and Hertz–Mindlin models against analytic solutions
// (docs/contact-models.md).

#include "helpers.hpp"

#include <gtest/gtest.h>

using namespace grainlab::test;

TEST(RollingResistance, RollingSphereDeceleratesAtTheAnalyticRateAndStopsWherePredicted) {
    // A sphere rolling without slip on a plane against a resisting moment M = μr R Fn,
    // Fn = mg: m a = f, I α = −f R − M, a = Rα  ⇒  a = −M/(R(m + I/R²)) = −(5/7) μr g.
    // It stops after s = v0²/(2|a|) = 7 v0²/(10 μr g).
    const double r = 0.01, rho = 2650.0, g = 9.81, mu_r = 0.1, v0 = 0.5, kn = 1e7;
    LinearParams lin = LinearParams::from_stiffness(kn, kn, 0.5);
    lin.damp_normal = 0.3; // settles the vertical bounce of the placement
    World w = make_world(ContactModel::rolling_linear(lin, mu_r), 0.2 * r, rho);
    w.settings().gravity = {0, 0, -g};
    w.settings().domain = Box{{-1, -1, -1}, {1, 1, 1}};
    w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, 1));
    const double m = sphere_mass(r, rho);
    w.add_sphere({0, 0, r - m * g / kn}, r, 0);
    w.particles().vel[0] = {v0, 0, 0};
    w.particles().angvel[0] = {0, v0 / r, 0};
    w.prepare();
    const double a = -5.0 / 7.0 * mu_r * g;
    auto speed_at = [&](double t) {
        while (w.time() < t) w.step();
        return w.particles().vel[0].x;
    };
    const double t1 = 0.1, t2 = 0.5;
    const double v1 = speed_at(t1), v2 = speed_at(t2);
    EXPECT_NEAR((v2 - v1) / (t2 - t1) / a, 1.0, 0.01);
    // Rolls on until the velocity changes sign (the rolling spring then rocks it back a little).
    double x_stop = 0.0;
    for (int k = 0; k < 1000000; ++k) {
        w.step();
        if (w.particles().vel[0].x <= 0.0) {
            x_stop = w.particles().pos[0].x;
            break;
        }
    }
    EXPECT_NEAR(x_stop / (7.0 * v0 * v0 / (10.0 * mu_r * g)), 1.0, 0.01);
    // And stays there: the moment is held elastically below its limit.
    w.run(20000);
    EXPECT_NEAR(w.particles().pos[0].x, x_stop, 1e-3 * x_stop);
}

namespace {
/// ∫₀¹ dx/√(1 − x^{5/2}), the Hertz impact-time integral, by Simpson's rule after x = 1 − u²
/// (which removes the end-point singularity).
double hertz_time_integral() {
    const int n = 20000;
    auto f = [](double u) {
        if (u == 0.0) return 2.0 / std::sqrt(2.5);
        return 2.0 * u / std::sqrt(1.0 - std::pow(1.0 - u * u, 2.5));
    };
    double s = f(0.0) + f(1.0);
    for (int k = 1; k < n; ++k) s += (k % 2 ? 4.0 : 2.0) * f(static_cast<double>(k) / n);
    return s / (3.0 * n);
}
} // namespace

TEST(HertzMindlin, ImpactDurationMaximumOverlapAndForceMatchHertzTheory) {
    // Two equal spheres meet head-on at relative speed V. Hertz: F = (4/3)E*√R* δ^{3/2} with
    // E* = E/(2(1 − ν²)), R* = R/2, m* = m/2; δmax = (15 m* V²/(16 E* √R*))^{2/5},
    // Fmax = (4/3)E*√R* δmax^{3/2}, duration 2 (δmax/V) ∫₀¹ dx/√(1 − x^{5/2}).
    const double r = 0.005, rho = 2500.0, e_mod = 7e10, nu = 0.25, v0 = 0.1, V = 2 * v0;
    World w = make_world(ContactModel::hertz_mindlin({e_mod, nu, 1.0, 0.5}), 0.5 * r, rho);
    const double e_star = e_mod / (2 * (1 - nu * nu)), r_star = r / 2;
    const double m_star = sphere_mass(r, rho) / 2;
    const double k_h = 4.0 / 3.0 * e_star * std::sqrt(r_star);
    const double d_max = std::pow(15.0 * m_star * V * V / (16.0 * e_star * std::sqrt(r_star)), 0.4);
    const double f_max = k_h * std::pow(d_max, 1.5);
    const double t_c = 2.0 * d_max / V * hertz_time_integral();
    use_fixed_step(w, t_c / 5000.0);
    w.add_sphere({-r - 1e-7, 0, 0}, r, 0);
    w.add_sphere({r + 1e-7, 0, 0}, r, 0);
    w.particles().vel[0] = {v0, 0, 0};
    w.particles().vel[1] = {-v0, 0, 0};
    w.prepare();
    double t_start = -1, t_end = -1, overlap = 0, force = 0;
    for (int k = 0; k < 100000 && t_end < 0; ++k) {
        const double t_before = w.time();
        w.step();
        const auto& p = w.particles();
        overlap = std::max(overlap, 2 * r - grainlab::math::norm(p.pos[1] - p.pos[0]));
        force = std::max(force, grainlab::math::norm(w.contact_force(1)));
        if (t_start < 0 && w.contact_count() == 1) t_start = 0.5 * (t_before + w.time());
        if (t_start >= 0 && w.contact_count() == 0) t_end = 0.5 * (t_before + w.time());
    }
    EXPECT_NEAR((t_end - t_start) / t_c, 1.0, 0.01);
    EXPECT_NEAR(overlap / d_max, 1.0, 0.01);
    EXPECT_NEAR(force / f_max, 1.0, 0.01);
    // Undamped: elastic.
    const auto& p = w.particles();
    EXPECT_NEAR((p.vel[p.index_of(1)].x - p.vel[p.index_of(0)].x) / V, 1.0, 1e-3);
}
