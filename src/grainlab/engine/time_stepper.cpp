// Critical time step from masses and contact stiffnesses (docs/contact-models.md) and density
// scaling (docs/triaxial.md): per body, the diagonal of the translational and rotational contact
// stiffness,
//   K_jj = Σ_c [(kn − ks) n_j² + ks],   K^rot_jj = Σ_c ks R² (1 − n_j²),
// with the dashpots' diagonals C alike raising each K to its effective value (damped() below);
// Δt_cr = √2 · min √(m/K) over bodies and degrees of freedom (YADE GlobalStiffnessTimeStepper).
// Hertz contacts count with their tangent stiffness; an intact parallel bond adds k̄nĀ, k̄sĀ and its
// bending and twisting stiffnesses k̄nĪ, k̄sJ̄; a rolling-resistance contact adds k_r = k_s R̄².

#include "grainlab/engine/time_stepper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace grainlab::engine {

namespace {
struct Stiffness {
    Vec3 trans{}, rot{};                             ///< the springs' diagonals
    Vec3 trans_damp{}, rot_damp{};                   ///< the dashpots' diagonals, alike
    double kn_sum = 0.0, ks_sum = 0.0, moment = 0.0; ///< Σ kn, Σ ks, Σ k_rot (for clumps)
    double cn_sum = 0.0, cs_sum = 0.0;               ///< Σ cn, Σ cs (for clumps)
    /// A contact of normal n with springs kn, ks and dashpots cn, cs at lever arm r, plus
    /// `k_rot` of moment springs.
    void add(const Vec3& n, double kn, double ks, double cn, double cs, double r, double k_rot) {
        kn_sum += kn, ks_sum += ks, cn_sum += cn, cs_sum += cs;
        moment += k_rot;
        const Vec3 n2{n.x * n.x, n.y * n.y, n.z * n.z};
        auto diagonal = [&](double normal, double shear) {
            return Vec3{(normal - shear) * n2.x + shear, (normal - shear) * n2.y + shear,
                        (normal - shear) * n2.z + shear};
        };
        trans += diagonal(kn, ks);
        trans_damp += diagonal(cn, cs);
        const double kr = ks * r * r, cr = cs * r * r;
        rot +=
            Vec3{kr * (1.0 - n2.x) + k_rot, kr * (1.0 - n2.y) + k_rot, kr * (1.0 - n2.z) + k_rot};
        rot_damp += Vec3{cr * (1.0 - n2.x), cr * (1.0 - n2.y), cr * (1.0 - n2.z)};
    }
};
/// Overlap at which a Hertz contact of radii r1, r2 (r2 = 0: wall) is judged without contact.
double reference_overlap(double r1, double r2) {
    return hertz_reference_overlap * (r2 > 0.0 ? r1 * r2 / (r1 + r2) : r1);
}
/// Rolling stiffness k_r = k_s R̄² of a rrlinear contact (docs/contact-models.md), else 0.
double rolling_stiffness(const ContactModel& m, double ks, double r1, double r2) {
    if (m.kind != ModelKind::rolling_linear) return 0.0;
    const double rbar = r2 > 0.0 ? r1 * r2 / (r1 + r2) : r1;
    return ks * rbar * rbar;
}
/// The `gain` g of effective_stiffness and damped() for the dashpots' velocity: the on-step
/// estimate v⁺ + ½(v⁺ − v⁻) doubles the velocity of the mode that alternates every step.
double dashpot_gain(const Scene& scene) {
    return scene.settings.dashpot_velocity == DashpotVelocity::on_step ? 2.0 : 1.0;
}
double max3(const Vec3& v) {
    return std::max({v.x, v.y, v.z});
}
/// A body's stiffness K along one degree of freedom raised to the value that sets its stability
/// limit with the dashpots C acting on it (inertia m): the alternating mode is stable while
/// 2m/Δt² ≥ K + 2gC/Δt (the row sums of the coupled springs and dashpots, each counted twice for
/// the neighbours' rows), i.e. Δt ≤ √(2m/K)(√(1+γ²) − γ) with γ = gC/√(2mK): K/(√(1+γ²) − γ)².
/// (Per contact, as PFC does, C would count √n times too little for n contacts.)
double damped(double k, double c, double m, double gain) {
    if (c <= 0.0 || k <= 0.0) return k;
    const double gamma = gain * c / std::sqrt(2.0 * m * k);
    const double s = std::sqrt(1.0 + gamma * gamma) - gamma;
    return k / (s * s);
}
Vec3 damped(const Vec3& k, const Vec3& c, double m, double gain) {
    return {damped(k.x, c.x, m, gain), damped(k.y, c.y, m, gain), damped(k.z, c.z, m, gain)};
}
/// The stiffness of body b's contacts, particle pairs and walls, at the lever arm of its radius;
/// lowers `period2` to m_c/k_n of its shortest dashpot contact.
Stiffness contact_stiffness(const Scene& scene, const PairContacts& pc, const WallContacts& wc,
                            const std::vector<Bond>& bonds, std::size_t b, double& period2) {
    const ParticleStore& particles = scene.particles;
    Stiffness k;
    const Vec3 xb = particles.pos[b];
    const double rb = particles.radius[b];
    auto pair = [&](std::uint32_t i, std::uint32_t j, std::uint32_t p) {
        const Vec3 d = particles.pos[j] - particles.pos[i];
        const double ri = particles.radius[i], rj = particles.radius[j];
        const double rsum = ri + rj;
        const double dist2 = math::norm2(d);
        const std::uint32_t bi = pc.bond.empty() ? no_bond : pc.bond[p];
        if (dist2 >= rsum * rsum && bi == no_bond) return;
        const double mc = 1.0 / (particles.inv_mass[i] + particles.inv_mass[j]);
        const ContactModel& m = scene.table.model(particles.material[i], particles.material[j]);
        const LinearConstants c =
            resolve(m, ri, rj, particles.inv_mass[i], particles.inv_mass[j],
                    std::max(rsum - std::sqrt(dist2), reference_overlap(ri, rj)));
        if (c.cn > 0.0 || c.cs > 0.0)
            period2 = std::min(period2, mc / tangent_normal_stiffness(m, c));
        double kn = tangent_normal_stiffness(m, c), ks = c.ks;
        double k_rot = rolling_stiffness(m, c.ks, ri, rj);
        if (bi != no_bond && bonds[bi].parallel) {
            const Bond& bd = bonds[bi];
            kn += bd.kn * bd.area, ks += bd.ks * bd.area;
            k_rot += std::max(bd.kn * bd.inertia, 2.0 * bd.ks * bd.inertia);
        }
        k.add(d * (1.0 / std::sqrt(dist2)), kn, ks, c.cn, c.cs, rb, k_rot);
    };
    for (std::uint32_t p = pc.row_start[b]; p < pc.row_start[b + 1]; ++p)
        pair(static_cast<std::uint32_t>(b), pc.other[p], p);
    for (std::uint32_t q = pc.in_start[b]; q < pc.in_start[b + 1]; ++q) {
        const std::uint32_t i = pc.in_owner[q];
        const std::uint32_t p = pc.bond.empty()
                                    ? 0
                                    : find_sorted(pc.other, pc.row_start[i], pc.row_start[i + 1],
                                                  static_cast<std::uint32_t>(b));
        pair(i, static_cast<std::uint32_t>(b), p);
    }
    for (std::uint32_t q = wc.row_start[b]; q < wc.row_start[b + 1]; ++q) {
        const Wall& w = scene.walls[wc.wall[q]];
        const WallHit hit = w.hit(xb, wc.facet[q]);
        const Bond* bond = wc.bond.empty() || wc.bond[q] == no_bond ? nullptr : &bonds[wc.bond[q]];
        if (hit.distance >= rb && !bond) continue;
        const double mc = 1.0 / particles.inv_mass[b];
        const ContactModel& m = scene.table.model(particles.material[b], w.material());
        const LinearConstants c = resolve(m, rb, 0.0, particles.inv_mass[b], 0.0,
                                          std::max(rb - hit.distance, reference_overlap(rb, 0.0)));
        if (c.cn > 0.0 || c.cs > 0.0)
            period2 = std::min(period2, mc / tangent_normal_stiffness(m, c));
        double kn = tangent_normal_stiffness(m, c), ks = c.ks;
        double k_rot = rolling_stiffness(m, c.ks, rb, 0.0);
        if (bond && bond->parallel) {
            kn += bond->kn * bond->area, ks += bond->ks * bond->area;
            k_rot += std::max(bond->kn * bond->inertia, 2.0 * bond->ks * bond->inertia);
        }
        k.add(hit.normal, kn, ks, c.cn, c.cs, rb, k_rot);
    }
    return k;
}
} // namespace

void TimeStepper::estimate_free_flight(const Scene& scene) {
    const ParticleStore& particles = scene.particles;
    const double gain = dashpot_gain(scene);
    double dt2 = std::numeric_limits<double>::infinity();
    dashpot_period2_free_ = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const MaterialIndex mi = particles.material[i];
        const double r = particles.radius[i], m = 1.0 / particles.inv_mass[i],
                     inertia = 1.0 / particles.inv_inertia[i];
        // A pebble turns its clump about the centroid: the lever is up to the clump's reach
        // (its inv_inertia is the clump's smallest principal moment).
        const double arm = particles.is_pebble(i) ? scene.clumps.lever[particles.body[i]] : r;
        auto consider = [&](MaterialIndex other, double r2) {
            if (!scene.table.has(mi, other)) return;
            const ContactModel& prm = scene.table.model(mi, other);
            const double mc = r2 > 0.0 ? 0.5 * m : m;
            const LinearConstants c = resolve(prm, r, r2, 1.0 / mc, 0.0, reference_overlap(r, r2));
            const double kn = effective_stiffness(tangent_normal_stiffness(prm, c), c.cn, mc, gain);
            const double ks = effective_stiffness(c.ks, c.cs, mc, gain);
            dt2 = std::min(dt2, m / kn);
            if (c.cn > 0.0 || c.cs > 0.0)
                dashpot_period2_free_ =
                    std::min(dashpot_period2_free_, mc / tangent_normal_stiffness(prm, c));
            const double k_rot = ks * arm * arm + rolling_stiffness(prm, c.ks, r, r2);
            if (k_rot > 0.0) dt2 = std::min(dt2, inertia / k_rot);
        };
        consider(mi, r);
        for (const Wall& w : scene.walls) consider(w.material(), 0.0);
    }
    dt_free_ = std::sqrt(2.0 * dt2);
}

void TimeStepper::update(const Scene& scene, const PairContacts& pairs,
                         const WallContacts& wall_contacts, const std::vector<Bond>& bonds,
                         bool first) {
    ParticleStore& particles = scene.particles;
    const std::size_t n = particles.size();
    const auto& ts = scene.settings.timestep;
    const bool scale = ts.mode == TimestepMode::density_scaled;
    const double target = ts.fixed;
    // Δt²/(2 safety²) of the density-scaled step: inertial mass = stiffness × this.
    const double f = ts.fixed * ts.fixed / (2.0 * ts.safety * ts.safety);
    double dt2_min = std::numeric_limits<double>::infinity();
    double period2_min = dashpot_period2_free_; // m_c/k_n of the shortest dashpot contact
    const bool clumps = scene.clumps.size() != 0;
    if (clumps) pebble_k_.resize(n);
    const double gain = dashpot_gain(scene);

#pragma omp parallel for schedule(static) if (n >= scene.settings.parallel_min_particles)          \
    reduction(min                                                                                  \
              : dt2_min, period2_min)
    for (std::size_t b = 0; b < n; ++b) {
        const Stiffness k = contact_stiffness(scene, pairs, wall_contacts, bonds, b, period2_min);
        const double rb = particles.radius[b];
        if (clumps && particles.is_pebble(b)) { // summed on its clump below
            pebble_k_[b] = {k.trans,  k.trans_damp, k.kn_sum, k.ks_sum,
                            k.moment, k.cn_sum,     k.cs_sum};
            continue;
        }
        double kt = max3(damped(k.trans, k.trans_damp, 1.0 / particles.inv_mass[b], gain));
        double kr = max3(damped(k.rot, k.rot_damp, 1.0 / particles.inv_inertia[b], gain));
        if (scale) {
            // At least one contact's worth of stiffness: a particle without contacts now may
            // meet one before the next estimate, and its inertial mass must already hold it.
            const MaterialIndex mi = particles.material[b];
            if (scene.table.has(mi, mi)) {
                const ContactModel& m = scene.table.model(mi, mi);
                const LinearConstants c = resolve(m, rb, rb, particles.inv_mass[b],
                                                  particles.inv_mass[b], reference_overlap(rb, rb));
                kt = std::max(kt, tangent_normal_stiffness(m, c));
                kr = std::max(kr, c.ks * rb * rb + rolling_stiffness(m, c.ks, rb, rb));
            }
            // Inertial mass just large enough for the target step (never below the real mass).
            particles.inv_mass[b] = 1.0 / std::max(particles.mass[b], kt * f);
            particles.inv_inertia[b] = 1.0 / std::max(particles.real_inertia(b), kr * f);
        }
        if (kt > 0.0) dt2_min = std::min(dt2_min, 1.0 / (particles.inv_mass[b] * kt));
        if (kr > 0.0) dt2_min = std::min(dt2_min, 1.0 / (particles.inv_inertia[b] * kr));
    }
    if (clumps) dt2_min = std::min(dt2_min, clump_timestep(scene, scale, f));
    dt_critical_ = std::min(std::sqrt(2.0 * dt2_min), dt_free_);
    const double particles_critical = dt_critical_;
    for (Wall& w : scene.walls)
        if (MembraneWall* m = w.membrane(); m && m->engaged) {
            if (m->scaled_inertia) m->membrane.scale_inertia(particles_critical);
            dt_critical_ = std::min(dt_critical_, m->membrane.critical_step_with_contacts());
        }

    switch (ts.mode) {
    case TimestepMode::fixed:
    case TimestepMode::density_scaled:
        dt_ = target;
        break;
    case TimestepMode::automatic: {
        double dt = ts.safety * dt_critical_;
        // The shortest dashpot contact, π√(m_c/k_n), resolved in steps_per_contact steps.
        if (ts.steps_per_contact > 0.0 && std::isfinite(period2_min))
            dt = std::min(dt, std::numbers::pi * std::sqrt(period2_min) / ts.steps_per_contact);
        if (max_speed_ > 0.0) dt = std::min(dt, ts.kinematic * scene.settings.skin / max_speed_);
        if (!first) dt = std::min(dt, dt_ * ts.max_growth);
        dt_ = dt;
        break;
    }
    }
}

double TimeStepper::clump_timestep(const Scene& scene, bool scale, double f) {
    const ParticleStore& particles = scene.particles;
    const double gain = dashpot_gain(scene);
    ClumpStore& clumps = scene.clumps;
    // A clump's translational stiffness is the sum of its pebbles' (docs/clumps.md). About
    // its principal axis j, a pebble at distance ρ from the axis turns the clump through its
    // contacts' normal springs at lever ≤ ρ and their shear springs at lever ≤ ρ + r:
    // K_j = Σ_k [Σkn ρ² + Σks (ρ + r)²] + the moment springs (for a sphere, ρ = 0: ks r²).
    double dt2_min = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < clumps.size(); ++c) {
        Vec3 trans{}, trans_damp{}, kr{}, cr{};
        double r_max = 0.0;
        MaterialIndex mat = 0;
        for (std::uint32_t k = clumps.member_start[c]; k < clumps.member_start[c + 1]; ++k) {
            const std::uint32_t i = clumps.member[k];
            const PebbleStiffness& s = pebble_k_[i];
            trans += s.trans, trans_damp += s.trans_damp;
            const Vec3 p = clumps.offset[k];
            const double r = particles.radius[i];
            const Vec3 rho{std::sqrt(p.y * p.y + p.z * p.z), std::sqrt(p.z * p.z + p.x * p.x),
                           std::sqrt(p.x * p.x + p.y * p.y)};
            auto about = [&](double d) {
                return s.kn_sum * d * d + s.ks_sum * (d + r) * (d + r) + s.moment;
            };
            kr += Vec3{about(rho.x), about(rho.y), about(rho.z)};
            auto about_damp = [&](double d) {
                return s.cn_sum * d * d + s.cs_sum * (d + r) * (d + r);
            };
            cr += Vec3{about_damp(rho.x), about_damp(rho.y), about_damp(rho.z)};
            r_max = std::max(r_max, r);
            mat = particles.material[i];
        }
        double kt = max3(damped(trans, trans_damp, 1.0 / clumps.inv_mass[c], gain));
        const Vec3 now = clumps.inertial_moments(c);
        kr = {damped(kr.x, cr.x, now.x, gain), damped(kr.y, cr.y, now.y, gain),
              damped(kr.z, cr.z, now.z, gain)};
        const Vec3 real = clumps.inertia[c];
        if (scale) {
            double k1 = 0.0; // one contact's worth, as for spheres
            if (scene.table.has(mat, mat)) {
                const ContactModel& m = scene.table.model(mat, mat);
                const LinearConstants lc =
                    resolve(m, r_max, r_max, clumps.inv_mass[c], clumps.inv_mass[c],
                            reference_overlap(r_max, r_max));
                k1 = tangent_normal_stiffness(m, lc);
                kt = std::max(kt, k1);
            }
            const double one = k1 * clumps.lever[c] * clumps.lever[c];
            clumps.inv_mass[c] = 1.0 / std::max(clumps.mass[c], kt * f);
            // One factor for the three moments keeps the body's shape of inertia.
            const double s =
                std::max({1.0, std::max(kr.x, one) * f / real.x, std::max(kr.y, one) * f / real.y,
                          std::max(kr.z, one) * f / real.z});
            clumps.angmom[c] = (s / clumps.inertia_scale[c]) * clumps.angmom[c]; // ω is kept
            clumps.inertia_scale[c] = s;
            clumps.give_pebbles_masses(c, scene.particles);
        }
        const Vec3 moments = clumps.inertial_moments(c);
        if (kt > 0.0) dt2_min = std::min(dt2_min, 1.0 / (clumps.inv_mass[c] * kt));
        if (kr.x > 0.0) dt2_min = std::min(dt2_min, moments.x / kr.x);
        if (kr.y > 0.0) dt2_min = std::min(dt2_min, moments.y / kr.y);
        if (kr.z > 0.0) dt2_min = std::min(dt2_min, moments.z / kr.z);
    }
    return dt2_min;
}

} // namespace grainlab::engine
