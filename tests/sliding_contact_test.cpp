// Friction with dashpots, Hertz restitution and rolling damping against closed-form mechanics:
// rigid-body oblique impacts (e_t = 1 − μ(1+e)cot θ, ω' = (5/2)μ(1+e)v cos θ/R), the measured
// restitution against the input, sliding to rolling at 5/7 v0, and a damped rocking sphere.

#include "helpers.hpp"

#include <gtest/gtest.h>

using namespace grainlab::test;

namespace {

/// Seed of the oblique-impact reproduction: a 2.5 mm alumina-like sphere on a rigid plane.
constexpr double radius = 0.0025, density = 4000.0, speed = 3.9, mu = 0.092;

HertzParams alumina(double restitution) {
    HertzParams h;
    h.youngs_modulus = 3.8e11, h.poisson = 0.23, h.restitution = restitution, h.friction = mu;
    return h;
}

/// Hertz contact time of a sphere hitting a rigid plane at speed v without damping:
/// t_c = 2.86827 (m²/(R E*² v))^{1/5} (the scaled impact s'' = −s^{3/2} lasts 3.21807).
double hertz_contact_time(const HertzParams& h, double m, double r, double v) {
    const double e_star = h.youngs_modulus / (1.0 - h.poisson * h.poisson);
    return 2.86827 * std::pow(m * m / (r * e_star * e_star * v), 0.2);
}

struct Rebound {
    double normal_restitution; ///< −v_n'/v_n
    double tangential_ratio;   ///< v_t'/v_t (centre)
    double spin;               ///< ω_y' [rad/s]
    double worst_excess;       ///< largest |F_t| − μ F_n over the contact, relative to max F_n
    double impulse_ratio;      ///< ∫|F_t| dt / ∫F_n dt, F_n the one the limit applies to
};

/// A sphere hits the plane z = 0 at `speed`, `angle` degrees from the normal, spinning-free;
/// `limit_normal(overlap, force)` gives the normal force the Coulomb limit applies to.
template <class Limit>
Rebound oblique_impact(const ContactModel& model, double angle, double dt, Limit limit_normal,
                       Lever lever = Lever::contact_point) {
    World w = make_world(model, 0.5 * radius, density);
    w.settings().lever = lever;
    w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, 1));
    w.settings().domain = Box{{-1, -1, -1}, {1, 1, 1}};
    const double th = angle * std::numbers::pi / 180.0;
    const double vn = speed * std::cos(th), vt = speed * std::sin(th);
    w.add_sphere({0, 0, radius + 0.5 * vn * dt}, radius, 0);
    w.particles().vel[0] = {vt, 0, -vn};
    use_fixed_step(w, dt);
    w.prepare();
    bool touched = false;
    double worst = -1e300, peak = 0.0, jt = 0.0, jn = 0.0;
    for (int k = 0; k < 10000000; ++k) {
        w.step();
        const Vec3 f = -w.wall("floor").force(); // on the sphere
        const double overlap = radius - w.particles().pos[0].z;
        if (overlap > 0.0) {
            touched = true;
            const double ft = std::hypot(f.x, f.y);
            peak = std::max(peak, f.z);
            worst = std::max(worst, ft - mu * limit_normal(overlap, f.z));
            jt += ft, jn += limit_normal(overlap, f.z);
        }
        if (touched && overlap < 0.0) break;
    }
    const auto& p = w.particles();
    return {p.vel[0].z / vn, p.vel[0].x / vt, p.angvel[0].y, worst / peak, jt / jn};
}

/// Two equal spheres meet head-on; returns the measured restitution.
double head_on_restitution(const ContactModel& model, double r, double rho, double v0, double dt) {
    World w = make_world(model, 0.5 * r, rho);
    use_fixed_step(w, dt);
    w.add_sphere({-r - 0.5 * v0 * dt, 0, 0}, r, 0);
    w.add_sphere({r + 0.5 * v0 * dt, 0, 0}, r, 0);
    w.particles().vel[0] = {v0, 0, 0};
    w.particles().vel[1] = {-v0, 0, 0};
    w.prepare();
    bool touched = false;
    for (int k = 0; k < 10000000; ++k) {
        w.step();
        if (w.contact_count() == 1) touched = true;
        if (touched && w.contact_count() == 0) break;
    }
    const auto& p = w.particles();
    return (p.vel[p.index_of(1)].x - p.vel[p.index_of(0)].x) / (2 * v0);
}

} // namespace

TEST(HertzRestitution, MeasuredImpactHasTheInputRestitution) {
    // The Tsuji dashpot's β is found from e by the scaled impact; the engine's impact must
    // rebound with e itself (to the time step's first-order error, 5,000 steps per contact).
    const double r = 0.005, rho = 2500.0, v0 = 0.1;
    for (double e : {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9}) {
        HertzParams h;
        h.youngs_modulus = 7e10, h.poisson = 0.25, h.restitution = e, h.friction = 0.5;
        const double m = sphere_mass(r, rho);
        // Two spheres: m* = m/2, R* = r/2, E* halved: the plane's formula with those.
        const double tc =
            hertz_contact_time({.youngs_modulus = 0.5 * h.youngs_modulus, .poisson = h.poisson},
                               0.5 * m, 0.5 * r, 2 * v0);
        const double got =
            head_on_restitution(ContactModel::hertz_mindlin(h), r, rho, v0, tc / 5000.0);
        EXPECT_NEAR(got, e, 1e-3) << "e = " << e;
    }
}

TEST(HertzRestitution, DampingRatioKeyGivesTheRawDashpot) {
    // β given directly is the dashpot of Tsuji's form; its restitution is what the scaled
    // impact predicts, and e → β → e round-trips.
    for (double e : {0.05, 0.3, 0.98})
        EXPECT_NEAR(hertz_restitution(hertz_damping_ratio(e)), e, 1e-6);
    HertzParams h;
    h.youngs_modulus = 7e10, h.poisson = 0.25, h.damping_ratio = 0.3, h.friction = 0.5;
    const double r = 0.005, rho = 2500.0, v0 = 0.1, m = sphere_mass(r, rho);
    const double tc =
        hertz_contact_time({.youngs_modulus = 3.5e10, .poisson = 0.25}, 0.5 * m, 0.5 * r, 2 * v0);
    EXPECT_NEAR(head_on_restitution(ContactModel::hertz_mindlin(h), r, rho, v0, tc / 5000.0),
                hertz_restitution(0.3), 1e-3);
    // Undamped, the scaled impact is elastic to its integration error.
    EXPECT_NEAR(hertz_restitution(0.0), 1.0, 1e-6);
}

TEST(HertzContact, DissimilarMaterialsCombineTheirModuli) {
    // A soft sphere on a stiff platen: E* = 1/((1 − ν1²)/E1 + (1 − ν2²)/E2) sets the contact
    // time t_c ∝ E*^{-2/5}; a wall without constants is rigid.
    HertzParams h;
    h.youngs_modulus = 1e9, h.poisson = 0.3, h.restitution = 1.0, h.friction = 0.0;
    auto contact_time = [&](const HertzParams& hp) {
        World w = make_world(ContactModel::hertz_mindlin(hp), 0.5 * radius, density);
        w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, 1));
        w.settings().domain = Box{{-1, -1, -1}, {1, 1, 1}};
        const double dt = 2e-9;
        w.add_sphere({0, 0, radius + 1e-9}, radius, 0);
        w.particles().vel[0] = {0, 0, -1.0};
        use_fixed_step(w, dt);
        w.prepare();
        int steps = 0;
        bool touched = false;
        for (int k = 0; k < 100000000; ++k) {
            w.step();
            const bool in = w.particles().pos[0].z < radius;
            if (in) ++steps, touched = true;
            if (touched && !in) break;
        }
        return steps * dt;
    };
    const double rigid = contact_time(h);
    HertzParams steel = h;
    steel.youngs_modulus_2 = 2e9, steel.poisson_2 = 0.3; // a platen twice as stiff
    const double elastic = contact_time(steel);
    // 1/E* grows from (1 − ν²)/E to 1.5 (1 − ν²)/E: t_c grows by 1.5^{2/5}.
    EXPECT_NEAR(elastic / rigid, std::pow(1.5, 0.4), 2e-3);
    const double m = sphere_mass(radius, density);
    EXPECT_NEAR(rigid / hertz_contact_time(h, m, radius, 1.0), 1.0, 2e-3);
}

TEST(SlidingContact, HertzObliqueImpactFollowsTheRigidBodyLimit) {
    // In the sliding regime (tan θ > (7/2)μ(1+e)) the tangential impulse is μ times the normal
    // one at every instant: e_t = 1 − μ(1+e)cot θ, ω' = (5/2)μ(1+e)v cos θ/R; no step exceeds
    // μF_n. With the lever R the spin is the rigid body's; the contact point's R − δ lowers it
    // by about δ_max/R.
    const double m = sphere_mass(radius, density);
    for (double e : {0.98, 0.5}) {
        const HertzParams h = alumina(e);
        const double dt = hertz_contact_time(h, m, radius, speed) / 4000.0;
        for (double angle : {45.0, 60.0, 85.0}) {
            const double th = angle * std::numbers::pi / 180.0;
            const Rebound got = oblique_impact(
                ContactModel::hertz_mindlin(h), angle, dt, [](double, double fn) { return fn; },
                Lever::radius);
            EXPECT_NEAR(got.normal_restitution, e, 1e-3) << "e " << e << ", " << angle << "°";
            EXPECT_LE(got.worst_excess, 1e-12) << "e " << e << ", " << angle << "°";
            const double en = got.normal_restitution;
            EXPECT_NEAR(got.tangential_ratio, 1.0 - mu * (1.0 + en) / std::tan(th), 1e-4)
                << "e " << e << ", " << angle << "°";
            const double spin = 2.5 * mu * (1.0 + en) * speed * std::cos(th) / radius;
            EXPECT_NEAR(got.spin / spin, 1.0, 1e-4) << "e " << e << ", " << angle << "°";
            const Rebound point = oblique_impact(ContactModel::hertz_mindlin(h), angle, dt,
                                                 [](double, double fn) { return fn; });
            EXPECT_NEAR(point.spin / spin, 1.0, 1e-2);
            EXPECT_LT(point.spin, got.spin);
        }
    }
}

TEST(SlidingContact, LinearDashpotModesKeepOrBreakCoulomb) {
    // Linear springs with both dashpots. Slip-cut (PFC dp_mode 2) and both (3): a sliding
    // contact's tangential force is exactly μ times the elastic normal force (PFC's limit), so
    // the tangential impulse is μ∫k_nδ; full (0) and no-tension (1) add the shear dashpot on top.
    const double m = sphere_mass(radius, density), kn = 1e6;
    const double tc = std::numbers::pi / std::sqrt(kn / m);
    auto model = [&](DashpotMode mode) {
        LinearParams lin = LinearParams::from_stiffness(kn, kn, mu);
        lin.damp_normal = 0.3, lin.damp_shear = 0.2, lin.dashpot_mode = mode;
        return ContactModel(lin);
    };
    auto elastic = [&](double overlap, double) { return kn * overlap; };
    const double angle = 60.0, th = angle * std::numbers::pi / 180.0;
    for (DashpotMode mode : {DashpotMode::slip_cut, DashpotMode::both}) {
        // rrlinear and the bond models once broken share the linear law: the same holds.
        const ContactModel rolling = ContactModel::rolling_linear(model(mode).linear, 0.1);
        const Rebound rr = oblique_impact(rolling, angle, tc / 4000.0, elastic);
        EXPECT_LE(rr.worst_excess, 1e-12);
        EXPECT_NEAR(rr.impulse_ratio / mu, 1.0, 1e-3);
        const Rebound got = oblique_impact(model(mode), angle, tc / 4000.0, elastic, Lever::radius);
        EXPECT_LE(got.worst_excess, 1e-12);
        EXPECT_NEAR(got.impulse_ratio / mu, 1.0, 1e-3);
        // The normal dashpot's impulse over a contact, c_n(δ_in − δ_out), vanishes when it may
        // pull (slip_cut): J_t = μJ_n and the rigid-body limit holds. The no-tension cut (both)
        // removes part of its pull, so J_n exceeds ∫k_nδ dt and J_t/J_n falls below μ.
        const double en = got.normal_restitution;
        const double ratio = (1.0 - got.tangential_ratio) * std::tan(th) / (1.0 + en);
        if (mode == DashpotMode::slip_cut) {
            EXPECT_NEAR(ratio / mu, 1.0, 1e-3);
        } else {
            EXPECT_LT(ratio, 0.99 * mu);
        }
    }
    for (DashpotMode mode : {DashpotMode::full, DashpotMode::no_tension}) {
        const Rebound got = oblique_impact(model(mode), angle, tc / 4000.0, elastic);
        EXPECT_GT(got.worst_excess, 0.05) << "the shear dashpot adds to μF_n, as in PFC";
    }
}

TEST(SlidingContact, SphereWithShearDashpotsStartsRollingAtFiveSevenths) {
    // A sphere launched sliding on a plane rolls at 5/7 v0 from t = 2v0/(7μg): Hertz with e = 0.5
    // and linear without and with a shear dashpot (slip-cut, the default) alike.
    const double r = 0.01, rho = 2650.0, mu_s = 0.3, g = 9.81, v0 = 1.0;
    LinearParams lin = LinearParams::from_stiffness(1e7, 1e7, mu_s);
    lin.damp_normal = 0.7, lin.damp_shear = 0.2;
    HertzParams h;
    h.youngs_modulus = 1e9, h.poisson = 0.25, h.restitution = 0.5, h.friction = mu_s;
    LinearParams plain = lin; // and without a shear dashpot
    plain.damp_shear = 0.0;
    for (const ContactModel& model :
         {ContactModel(plain), ContactModel(lin), ContactModel::hertz_mindlin(h)}) {
        World w = make_world(model, 0.2 * r, rho);
        w.settings().gravity = {0, 0, -g};
        w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, 1));
        w.settings().domain = Box{{-1, -1, -1}, {1, 1, 1}};
        // At the static overlap: mg = k_n δ, or mg = (4/3)E*√R δ^{3/2}.
        const double mg = sphere_mass(r, rho) * g;
        const double e_star = h.youngs_modulus / (1.0 - h.poisson * h.poisson);
        const double overlap = model.kind == ModelKind::hertz_mindlin
                                   ? std::pow(3.0 * mg / (4.0 * e_star * std::sqrt(r)), 2.0 / 3.0)
                                   : mg / lin.kn;
        w.add_sphere({0, 0, r - overlap}, r, 0);
        w.particles().vel[0] = {v0, 0, 0};
        use_fixed_step(w, 1e-6);
        w.prepare();
        const double t_roll = 2.0 * v0 / (7.0 * mu_s * g);
        double t_slip_end = -1.0;
        while (w.time() < 2.0 * t_roll) {
            w.step();
            const auto& p = w.particles();
            const double slip = p.vel[0].x - p.angvel[0].y * r;
            if (t_slip_end < 0.0 && slip < 1e-3 * v0) t_slip_end = w.time();
        }
        EXPECT_NEAR(t_slip_end / t_roll, 1.0, 0.01) << model.name();
        EXPECT_NEAR(w.particles().vel[0].x / (5.0 / 7.0 * v0), 1.0, 0.01) << model.name();
    }
}

TEST(RollingDamping, RockingSphereComesToRestAtThePredictedRate) {
    // A frictionless sphere resting on a plane (no shear force) turning about a horizontal axis
    // against the rolling spring: I θ'' = −k_r θ − c_r θ', I = (2/5)mR², k_r = k_s R²,
    // c_r = η_r 2√(I_r k_r), I_r = (7/5)mR² about the contact point (Ai et al. 2011). Successive
    // peaks of ω fall by exp(−ζω₀ΔT), ζ = c_r/(2√(I k_r)) = η_r√(7/2). Without the damper it
    // rocks forever.
    const double r = 0.005, rho = 2650.0, kn = 1e6, g = 9.81, spin0 = 5e-3;
    const double m = sphere_mass(r, rho), inertia = 0.4 * m * r * r;
    const double omega0 = std::sqrt(kn * r * r / inertia);
    struct Peaks {
        double first, last, elapsed;
        double dissipated, imbalance; ///< the energy budget's [J]
    };
    auto rock = [&](double eta) {
        ContactModel model =
            ContactModel::rolling_linear(LinearParams::from_stiffness(kn, kn, 0.0), 1.0);
        model.rolling.damping = eta;
        World w = make_world(model, 0.2 * r, rho);
        w.settings().gravity = {0, 0, -g};
        w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, 1));
        w.settings().domain = Box{{-1, -1, -1}, {1, 1, 1}};
        w.add_sphere({0, 0, r - m * g / kn}, r, 0); // at its static overlap
        w.particles().angvel[0] = {0, spin0, 0};
        use_fixed_step(w, 2 * std::numbers::pi / omega0 / 2000.0);
        w.prepare();
        w.start_energy_tracking();
        Peaks p{-1.0, 0.0, 0.0, 0.0, 0.0};
        double before = 0.0, now = w.particles().angvel[0].y, t_first = 0.0;
        for (int k = 0; k < 20 * 2000; ++k) {
            w.step();
            const double next = w.particles().angvel[0].y;
            if (now > before && now >= next && now > 0.0) { // a positive peak of ω
                if (p.first < 0.0) p.first = now, t_first = w.time();
                p.last = now, p.elapsed = w.time() - t_first;
            }
            before = now, now = next;
        }
        p.dissipated = w.energy().dissipated(), p.imbalance = w.energy().imbalance();
        return p;
    };
    const Peaks undamped = rock(0.0);
    EXPECT_NEAR(undamped.last / undamped.first, 1.0, 1e-4);
    EXPECT_GT(undamped.elapsed * omega0, 2 * std::numbers::pi * 17);
    const double eta = 0.01, zeta = eta * std::sqrt(3.5);
    const Peaks damped = rock(eta);
    EXPECT_NEAR(std::log(damped.last / damped.first) / (-zeta * omega0 * damped.elapsed), 1.0,
                1e-3);
    // The damper's work is booked as a dashpot's, its mean moment over each rotation. Tracking
    // starts with the damper already acting (as for a dashpot, the moment of the evaluation
    // before is taken as zero, and the initial kinetic energy, brought on step, holds half a
    // kick of it), so one step's work, c_r ω₀² Δt, is not booked: that is the whole imbalance.
    const double cr = eta * 2.0 * std::sqrt(1.4 * m * r * r * kn * r * r);
    const double first_step = cr * spin0 * spin0 * (2 * std::numbers::pi / omega0 / 2000);
    EXPECT_NEAR(damped.imbalance / first_step, 1.0, 1e-3);
    EXPECT_LT(first_step, 1e-2 * damped.dissipated);
}
