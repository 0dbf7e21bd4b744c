// Rigid clumps in the time step (docs/clumps.md): the pebbles' forces summed onto each
// body, translation by the same leapfrog as spheres, rotation by Fincham's leapfrog on the
// global angular momentum with the torque taken into the principal (body) frame, and the
// pebbles put back in place. Each clump is independent: the loop runs in parallel, and every
// sum runs over the members in their fixed order, so results do not depend on the thread count.

#include "grainlab/engine/world.hpp"

#include <algorithm>

namespace grainlab::engine {

namespace {
double sign(double x) {
    return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}
/// PFC local damping of each component of `f`, against the sign of `v` (relative to the mean
/// motion, docs/contact-models.md).
Vec3 damp(const Vec3& f, const Vec3& v, double alpha) {
    return {f.x - alpha * std::fabs(f.x) * sign(v.x), f.y - alpha * std::fabs(f.y) * sign(v.y),
            f.z - alpha * std::fabs(f.z) * sign(v.z)};
}
/// (R(q)ᵀ L) ⊘ I: the body-frame angular velocity of momentum L (inv: 1/I).
Vec3 body_angvel(const math::Rotation& R, const Vec3& L, const Vec3& inv) {
    const Vec3 lb = R.inverse(L);
    return {lb.x * inv.x, lb.y * inv.y, lb.z * inv.z};
}
Vec3 inverse(const Vec3& m) {
    return {1.0 / m.x, 1.0 / m.y, 1.0 / m.z};
}
} // namespace

std::pair<Vec3, Vec3> World::clump_load(std::size_t c) const {
    const Vec3 xc = c_.pos[c];
    Vec3 f = c_.mass[c] * settings_.gravity, t{};
    const bool loads = !p_.ext_force.empty();
    for (std::uint32_t k = c_.member_start[c]; k < c_.member_start[c + 1]; ++k) {
        const std::uint32_t i = c_.member[k];
        Vec3 fk = p_.force[i], tk = p_.torque[i];
        if (loads) fk += p_.ext_force[i], tk += p_.ext_torque[i];
        f += fk;
        t += tk + math::cross(p_.pos[i] - xc, fk);
    }
    return {f, t};
}

std::pair<Vec3, Vec3> World::clump_on_step_velocity(std::size_t c) const {
    const auto [f, t] = clump_load(c);
    const Vec3 L = c_.angmom[c] + (0.5 * stepper_.last_step()) * t;
    const math::Rotation R = math::rotation_of(c_.orientation[c]);
    return {c_.vel[c] + (0.5 * stepper_.last_step() * c_.inv_mass[c]) * f,
            R(body_angvel(R, L, inverse(c_.inertial_moments(c))))};
}

World::ClumpStep World::integrate_clumps(double dt) {
    const std::size_t nc = c_.size();
    const double alpha = settings_.local_damping;
    const Vec3 g = settings_.gravity;
    EnergyTally* __restrict tally = p_.energy.empty() ? nullptr : p_.energy.data();
    Vec3* __restrict rotation = p_.rotation.empty() ? nullptr : p_.rotation.data();
    double max_disp2 = 0.0, max_v2 = 0.0;
    std::uint32_t bad = 0xffffffffu;
    const Box dom = domain_;

#pragma omp parallel for schedule(static) if (p_.size() >= settings_.parallel_min_particles)       \
    reduction(max                                                                                  \
              : max_disp2, max_v2) reduction(min                                                   \
                                             : bad)
    for (std::size_t c = 0; c < nc; ++c) {
        auto [f, t] = clump_load(c);
        const Vec3 f_undamped = f, t_undamped = t;
        const Vec3 x_before = c_.pos[c], v_before = c_.vel[c], w_before = c_.angvel[c];
        const Vec3 inv_moments = inverse(c_.inertial_moments(c));
        Quat q = c_.orientation[c];
        const math::Rotation R = math::rotation_of(q);
        if (alpha > 0.0) {
            // Signs from on-step estimates, as for spheres (YADE damps an aspherical body's
            // torque in global components before the rotation step).
            f = damp(f, v_before - mean_motion_.at(x_before) + (0.5 * dt * c_.inv_mass[c]) * f,
                     alpha);
            const Vec3 w_est = R(body_angvel(R, c_.angmom[c] + (0.5 * dt) * t, inv_moments));
            t = damp(t, w_est, alpha);
        }
        // Translation: the leapfrog of spheres.
        c_.vel[c] += (dt * c_.inv_mass[c]) * f;
        c_.pos[c] += dt * c_.vel[c];
        // Rotation: Fincham's leapfrog (docs/clumps.md).
        Vec3& L = c_.angmom[c];
        const Vec3 w_n = body_angvel(R, L + (0.5 * dt) * t, inv_moments);
        const Quat q_half = math::normalized(math::advance(q, w_n, 0.5 * dt));
        L += dt * t;
        const Vec3 w_half = body_angvel(math::rotation_of(q_half), L, inv_moments);
        q = math::normalized(math::advance(q, w_half, dt));
        c_.orientation[c] = q;
        const math::Rotation R_new = math::rotation_of(q);
        c_.angvel[c] = R_new(w_half);
        if (tally) { // docs/contact-models.md, as for spheres; the clump's works go to its first
                     // pebble
            const Vec3 dx = (0.5 * dt) * (v_before + c_.vel[c]);
            const Vec3 dtheta = (0.5 * dt) * (w_before + c_.angvel[c]);
            EnergyTally& e = tally[c_.member[c_.member_start[c]]];
            e.body += math::dot(c_.mass[c] * g, dx);
            if (!p_.ext_force.empty())
                for (std::uint32_t k = c_.member_start[c]; k < c_.member_start[c + 1]; ++k) {
                    const std::uint32_t i = c_.member[k];
                    const Vec3 moment =
                        p_.ext_torque[i] + math::cross(p_.pos[i] - x_before, p_.ext_force[i]);
                    e.body += math::dot(p_.ext_force[i], dx) + math::dot(moment, dtheta);
                }
            e.damping -= math::dot(f - f_undamped, dx) + math::dot(t - t_undamped, dtheta);
        }
        const auto [disp2, v2] = place_pebbles(c, R_new);
        max_disp2 = std::max(max_disp2, disp2);
        max_v2 = std::max(max_v2, v2);
        const Vec3& x = c_.pos[c];
        // Written so that NaN fails every comparison and is caught too.
        if (!(x.x >= dom.lo.x && x.y >= dom.lo.y && x.z >= dom.lo.z && x.x <= dom.hi.x &&
              x.y <= dom.hi.y && x.z <= dom.hi.z && math::is_finite(c_.vel[c]) &&
              math::is_finite(c_.angvel[c])))
            bad = std::min(bad, static_cast<std::uint32_t>(c));
        if (rotation)
            for (std::uint32_t k = c_.member_start[c]; k < c_.member_start[c + 1]; ++k)
                rotation[c_.member[k]] += dt * c_.angvel[c];
    }
    return {max_disp2, max_v2, bad};
}

} // namespace grainlab::engine
