// Contact forces: particle pairs (in parallel by row), their sum per particle in a fixed order,
// particle–wall contacts, wall totals. Formulas: docs/contact-models.md (the linear model, the
// contact point, relative motion, rotation of the shear spring into the current contact plane).

#include "grainlab/engine/contact_laws.hpp"
#include "grainlab/engine/contact_network.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <numbers>
#include <omp.h>
#include <utility>

namespace grainlab::engine {

namespace {
/// Geometry and relative motion of batch lane k (docs/contact-models.md).
struct LaneGeometry {
    Vec3 n;              ///< unit normal from piece 1 to piece 2
    double inv_dist;     ///< 1/|d|
    double overlap;      ///< δ (negative: a gap, for a bonded pair)
    double arm_i, arm_j; ///< distances from the centres to the contact point
    Vec3 dv, wi, wj;     ///< vj − vi, ωi, ωj
    Vec3 vrel;           ///< velocity of the contact point on 2 relative to 1
    Vec3 vrel_step;      ///< the same from the on-step lanes (OnStep only)
};
template <bool OnStep = false>
inline LaneGeometry lane_geometry(const PairBatch* __restrict bp, std::size_t k) {
    LaneGeometry g;
    const Vec3 d{bp->dx[k], bp->dy[k], bp->dz[k]};
    const double dist = std::sqrt(bp->dist2[k]);
    g.inv_dist = 1.0 / dist;
    g.n = d * g.inv_dist;
    g.overlap = bp->ri[k] + bp->rj[k] - dist;
    g.dv = {bp->vx[k], bp->vy[k], bp->vz[k]};
    g.wi = {bp->wix[k], bp->wiy[k], bp->wiz[k]};
    g.wj = {bp->wjx[k], bp->wjy[k], bp->wjz[k]};
    // Contact point in the middle of the overlap: arms (ri − δ/2)n from i, −(rj − δ/2)n from
    // j, so ω_j × arm_j − ω_i × arm_i = ((ri − δ/2)ω_i + (rj − δ/2)ω_j) × (−n); with
    // Lever::radius the arms are ri and rj (bp->lever_overlap 0 instead of ½).
    g.arm_i = bp->ri[k] - bp->lever_overlap * g.overlap;
    g.arm_j = bp->rj[k] - bp->lever_overlap * g.overlap;
    g.vrel = g.dv - math::cross(g.arm_i * g.wi + g.arm_j * g.wj, g.n);
    if constexpr (OnStep) {
        const Vec3 dv{bp->svx[k], bp->svy[k], bp->svz[k]};
        const Vec3 wi{bp->swix[k], bp->swiy[k], bp->swiz[k]};
        const Vec3 wj{bp->swjx[k], bp->swjy[k], bp->swjz[k]};
        g.vrel_step = dv - math::cross(g.arm_i * wi + g.arm_j * wj, g.n);
    }
    return g;
}

/// The normal stiffness resolve() gives a particle pair of radii ri, rj (> 0) by the
/// deformability method with E* = emod, by the same operations, for the batch loop.
inline double deformability_kn(double emod, double ri, double rj) {
    const double r = rj < ri ? rj : ri;
    return std::numbers::pi * r * r * emod / (ri + rj);
}
} // namespace

template <bool Energy, bool Rolling, bool Bonds, bool OnStep, bool Plain>
void ContactNetwork::evaluate_batch(const ForcePass& pass, PairBatch& b,
                                    std::vector<Crack>& cracks) {
    ParticleStore& particles = pass.scene->particles;
    BondSet& bond_set = *pass.bond_set;
    const double dt = pass.dt;
    PairBatch* __restrict bp = &b;
    const std::size_t count = b.count;
    // Plain: the constants every pair shares, as scalars the loop keeps in registers.
    const LinearParams* uniform = Plain ? &pass.uniform->linear : nullptr;
    const LinearConstants shared =
        Plain ? resolve(*uniform, 1.0, 1.0, 1.0, 1.0) : LinearConstants{};
    const double kn0 = shared.kn, ks0 = shared.ks, cn0 = shared.cn, cs0 = shared.cs;
    const double friction0 = shared.friction, no_tension0 = shared.no_tension;
    const double limit_total0 = shared.limit_total, shear_capped0 = shared.shear_capped;
    // emod 0: the stiffnesses are given (kn0, ks0); otherwise they follow from the radii.
    const bool deformability = Plain && uniform->stiffness == StiffnessMethod::deformability;
    const double emod = deformability ? uniform->emod : 0.0;
    const double kratio = deformability ? uniform->kratio : 1.0;
#pragma GCC ivdep // lanes are independent: lets the loop vectorise
    for (std::size_t k = 0; k < count; ++k) {
        const LaneGeometry g = lane_geometry<OnStep>(bp, k);
        const Vec3 &nrm = g.n, &wi = g.wi, &wj = g.wj, &vrel = g.vrel;
        const double overlap = g.overlap, arm_i = g.arm_i, arm_j = g.arm_j;
        // The branch vector d turned by n × Δd/|d| over the step, Δd = (vj − vi)Δt (a zero
        // spring stays zero).
        const Vec3 tilt = (dt * g.inv_dist) * math::cross(nrm, g.dv);
        const double twist = 0.5 * dt * math::dot(wi + wj, nrm);
        Vec3 fs = follow_contact_plane({bp->fsx[k], bp->fsy[k], bp->fsz[k]}, tilt, nrm, twist);
        const double kn_d = Plain ? deformability_kn(emod, bp->ri[k], bp->rj[k]) : 0.0;
        const LinearConstants c =
            Plain ? LinearConstants{emod > 0.0 ? kn_d : kn0,
                                    emod > 0.0 ? kn_d / kratio : ks0,
                                    cn0,
                                    cs0,
                                    friction0,
                                    no_tension0,
                                    limit_total0,
                                    0.0,
                                    shear_capped0}
                  : LinearConstants{bp->kn[k],          bp->ks[k],       bp->cn[k],
                                    bp->cs[k],          bp->friction[k], bp->no_tension[k],
                                    bp->limit_total[k], bp->bonded[k],   bp->shear_capped[k]};
        ContactDissipation diss;
        if constexpr (Energy) {
            diss.dashpot_force = {bp->dfx[k], bp->dfy[k], bp->dfz[k]};
            diss.elastic_force = {bp->elx[k], bp->ely[k], bp->elz[k]};
            diss.stored = bp->stored[k];
        }
        const LinearForce lf =
            linear_force<Energy, OnStep>(c, {nrm, overlap, vrel, dt, g.vrel_step}, fs, &diss);
        if constexpr (Energy) {
            bp->dfx[k] = diss.dashpot_force.x, bp->dfy[k] = diss.dashpot_force.y;
            bp->dfz[k] = diss.dashpot_force.z;
            bp->elx[k] = diss.elastic_force.x, bp->ely[k] = diss.elastic_force.y;
            bp->elz[k] = diss.elastic_force.z, bp->stored[k] = diss.stored;
            bp->e_slip[k] = diss.slip, bp->e_dashpot[k] = diss.dashpot;
        }
        const Vec3 n_x_f = math::cross(nrm, lf.force);
        Vec3 m1 = -arm_i * n_x_f, m2 = -arm_j * n_x_f;
        const double fn_elastic = c.kn * overlap;
        if constexpr (Rolling) {
            // docs/contact-models.md, branch-free: R̄ = R1R2/(R1 + R2), k_r = k_s R̄², |M_r| ≤ μ_r R̄
            // F_n; lanes without rolling resistance have μ_r = 0 and k_r = 0: their moment stays 0.
            const double mu_r = bp->roll_mu[k];
            const double rbar = bp->ri[k] * bp->rj[k] / (bp->ri[k] + bp->rj[k]);
            const double kr = mu_r > 0.0 ? c.ks * rbar * rbar : 0.0;
            Vec3 mr = follow_contact_plane({bp->mrx[k], bp->mry[k], bp->mrz[k]}, tilt, nrm, twist);
            const Vec3 spin = wj - wi;
            const Vec3 rate = spin - math::dot(spin, nrm) * nrm;
            // (a select, not std::fmax: fmax keeps its NaN rules in a libm call, unvectorised)
            const double limit = mu_r * rbar * (fn_elastic > 0.0 ? fn_elastic : 0.0);
            double slipped;
            Vec3 damper;
            const Vec3 moment = rolling_resistance(mr, kr, limit, dt * rate, bp->roll_damper[k],
                                                   rate, slipped, damper);
            if constexpr (Energy) { // the damper's mean moment over the rotation, as a dashpot
                const Vec3 before{bp->rdx[k], bp->rdy[k], bp->rdz[k]};
                bp->e_rolling[k] = slipped - 0.5 * dt * math::dot(before + damper, rate);
                bp->rdx[k] = damper.x, bp->rdy[k] = damper.y, bp->rdz[k] = damper.z;
            }
            bp->mrx[k] = mr.x, bp->mry[k] = mr.y, bp->mrz[k] = mr.z;
            m1 -= moment, m2 += moment;
        }
        if constexpr (Bonds) // docs/contact-models.md; lanes without a contact bond have infinite
                             // strengths
            bp->broke[k] =
                contact_bond_check(bp->bond_tensile[k], bp->bond_shear[k], fn_elastic, fs);
        bp->fsx[k] = fs.x, bp->fsy[k] = fs.y, bp->fsz[k] = fs.z;
        bp->fx[k] = lf.force.x, bp->fy[k] = lf.force.y, bp->fz[k] = lf.force.z;
        bp->m1x[k] = m1.x, bp->m1y[k] = m1.y, bp->m1z[k] = m1.z;
        bp->m2x[k] = m2.x, bp->m2y[k] = m2.y, bp->m2z[k] = m2.z;
    }
    if constexpr (Bonds) {
        const bool parallel = b.parallel_count != 0;
        if (parallel) evaluate_parallel_bonds<Energy>(b, dt); // sets e_broken of every lane
        b.specials = 0;
        for (std::size_t k = 0; k < count; ++k) { // in lane order: cracks in pair order
            if constexpr (Energy)
                if (!parallel) b.e_broken[k] = 0.0;
            if (b.broke[k] != 0.0 || b.pb_failed[k] != 0.0)
                b.special[b.specials++] = static_cast<std::uint16_t>(k);
        }
        if (b.specials != 0) evaluate_bonds<Energy>(pass, b, cracks);
    }
    // Scatter in batch order = pair order.
    Vec3* __restrict force = particles.force.data();
    Vec3* __restrict torque = particles.torque.data();
    PairContacts& pc = pairs_;
    for (std::size_t k = 0; k < count; ++k) {
        const std::uint32_t p = b.pair[k], i = b.owner[k];
        const Vec3 f{b.fx[k], b.fy[k], b.fz[k]};
        pc.shear[p] = {b.fsx[k], b.fsy[k], b.fsz[k]};
        force[i] -= f;
        torque[i] += Vec3{b.m1x[k], b.m1y[k], b.m1z[k]};
        pc.on_other[pc.in_slot[p]] = {f, {b.m2x[k], b.m2y[k], b.m2z[k]}};
        if constexpr (Rolling) pc.roll[p] = {b.mrx[k], b.mry[k], b.mrz[k]};
        if constexpr (Bonds)
            if (b.parallel[k] != 0.0) {
                Bond& bond = bond_set[b.bond_index[k]];
                bond.force_n = b.pb_fn[k];
                bond.force_s = {b.pb_fsx[k], b.pb_fsy[k], b.pb_fsz[k]};
                bond.moment = {b.pb_mx[k], b.pb_my[k], b.pb_mz[k]};
            }
        if constexpr (Energy) {
            pc.work[p] = {{b.dfx[k], b.dfy[k], b.dfz[k]},
                          {b.elx[k], b.ely[k], b.elz[k]},
                          b.stored[k],
                          Rolling ? Vec3{b.rdx[k], b.rdy[k], b.rdz[k]} : Vec3{}};
            EnergyTally& t = particles.energy[i];
            t.slip += b.e_slip[k], t.dashpot += b.e_dashpot[k];
            if constexpr (Rolling) t.rolling_slip += b.e_rolling[k];
            if constexpr (Bonds) t.broken += b.e_broken[k];
        }
    }
    b.count = 0;
    if constexpr (Bonds) b.parallel_count = 0;
}

template <bool Energy>
void ContactNetwork::evaluate_parallel_bonds(PairBatch& b, double dt) {
    // docs/contact-models.md for every lane, branch-free: lanes without a parallel bond carry zero
    // stiffness, unit geometry and infinite strengths, and add nothing.
    PairBatch* __restrict bp = &b;
    const std::size_t count = b.count;
#pragma GCC ivdep
    for (std::size_t k = 0; k < count; ++k) {
        const LaneGeometry g = lane_geometry(bp, k);
        const Vec3& n = g.n;
        const double arm_i = g.arm_i, arm_j = g.arm_j;
        const Vec3 tilt = (dt * g.inv_dist) * math::cross(n, g.dv);
        const double twist = 0.5 * dt * math::dot(g.wi + g.wj, n);
        const Vec3 du = dt * g.vrel;
        const Vec3 dtheta = dt * (g.wj - g.wi);
        // The stored force and moment carried into the current frame, as the shear spring.
        double fn = bp->pb_fn[k];
        Vec3 fs =
            follow_contact_plane({bp->pb_fsx[k], bp->pb_fsy[k], bp->pb_fsz[k]}, tilt, n, twist);
        Vec3 mom = math::rotate_by({bp->pb_mx[k], bp->pb_my[k], bp->pb_mz[k]}, tilt + twist * n);
        const ParallelBondProps props{bp->pb_kn_a[k],     bp->pb_ks_a[k],   bp->pb_kn_i[k],
                                      bp->pb_ks_j[k],     bp->pb_area[k],   bp->pb_inertia[k],
                                      bp->pb_radius[k],   bp->pb_beta[k],   bp->pb_tensile[k],
                                      bp->pb_cohesion[k], bp->pb_tan_phi[k]};
        // What a failure releases: the energy the bond held.
        const double held = Energy ? parallel_bond_energy(fn, fs, mom, props, n) : 0.0;
        const double failed = parallel_bond_update(fn, fs, mom, props, n, du, dtheta);
        const double keep = failed == bond_holds ? 1.0 : 0.0;
        bp->pb_failed[k] = failed;
        if constexpr (Energy) bp->e_broken[k] = keep == 0.0 ? held : 0.0;
        // docs/contact-models.md: a failed bond loses its force, moment and stiffness.
        const Vec3 moment = keep * mom;
        const Vec3 fb = keep * (fn * n + fs);
        bp->pb_fn[k] = keep * fn;
        bp->pb_fsx[k] = keep * fs.x, bp->pb_fsy[k] = keep * fs.y, bp->pb_fsz[k] = keep * fs.z;
        bp->pb_mx[k] = moment.x, bp->pb_my[k] = moment.y, bp->pb_mz[k] = moment.z;
        const Vec3 n_x_f = math::cross(n, fb);
        bp->fx[k] += fb.x, bp->fy[k] += fb.y, bp->fz[k] += fb.z;
        const Vec3 m1 = arm_i * n_x_f + moment, m2 = moment - arm_j * n_x_f;
        bp->m1x[k] -= m1.x, bp->m1y[k] -= m1.y, bp->m1z[k] -= m1.z;
        bp->m2x[k] += m2.x, bp->m2y[k] += m2.y, bp->m2z[k] += m2.z;
    }
}

template <bool Energy>
void ContactNetwork::evaluate_bonds(const ForcePass& pass, PairBatch& b,
                                    std::vector<Crack>& cracks) {
    ParticleStore& particles = pass.scene->particles;
    BondSet& bond_set = *pass.bond_set;
    const double dt = pass.dt;
    // The lanes listed: bonds that failed in this evaluation.
    const PairBatch* __restrict bp = &b;
    const std::size_t listed = b.specials;
    b.specials = 0;
    for (std::size_t s = 0; s < listed; ++s) {
        const std::size_t k = b.special[s];
        const std::uint32_t p = b.pair[k];
        const LaneGeometry g = lane_geometry(bp, k);
        const std::uint32_t bi = pairs_.bond.empty() ? no_bond : pairs_.bond[p];
        if (bi != no_bond) {
            Bond& bond = bond_set[bi];
            // The failure code of the batch loop: a contact bond's in `broke`, a parallel
            // bond's in `pb_failed` (which already removed its force).
            const double check = bond.parallel ? b.pb_failed[k] : b.broke[k];
            if (!bond.parallel &&
                check == bond_fails_in_tension) { // docs/contact-models.md: both forces vanish
                if constexpr (Energy) { // the springs' work without this evaluation's force
                    const Vec3 elastic{b.elx[k], b.ely[k], b.elz[k]};
                    b.e_broken[k] += b.stored[k] + 0.5 * dt * math::dot(elastic, g.vrel);
                    b.stored[k] = b.elx[k] = b.ely[k] = b.elz[k] = 0.0;
                }
                b.fsx[k] = b.fsy[k] = b.fsz[k] = 0.0;
                b.fx[k] = b.fy[k] = b.fz[k] = 0.0;
                b.m1x[k] = b.m1y[k] = b.m1z[k] = 0.0;
                b.m2x[k] = b.m2y[k] = b.m2z[k] = 0.0;
            }
            if (check != bond_holds) {
                const bool tensile = check == bond_fails_in_tension;
                bond.state = tensile ? BondState::failed_tension : BondState::failed_shear;
                pairs_.bond[p] = no_bond;
                const Vec3 x1 = particles.pos[b.owner[k]];
                cracks.push_back({pass.time, pass.step, x1 + g.arm_i * g.n, g.n, tensile,
                                  bond.parallel, bond.id1, bond.id2, -1, bond.radius});
            }
        }
    }
}

void ContactNetwork::gather_step_velocities(const ForcePass& pass, PairBatch& b) const {
    ParticleStore& particles = pass.scene->particles;
    const Vec3* __restrict v = particles.vel_step.data();
    const Vec3* __restrict w = particles.angvel_step.data();
    for (std::size_t k = 0; k < b.count; ++k) {
        const std::uint32_t i = b.owner[k], j = pairs_.other[b.pair[k]];
        const Vec3 dv = v[j] - v[i];
        b.svx[k] = dv.x, b.svy[k] = dv.y, b.svz[k] = dv.z;
        b.swix[k] = w[i].x, b.swiy[k] = w[i].y, b.swiz[k] = w[i].z;
        b.swjx[k] = w[j].x, b.swjy[k] = w[j].y, b.swjz[k] = w[j].z;
    }
}

Vec3 ContactNetwork::end_pair_contact(const ForcePass& pass, std::uint32_t p, std::size_t i,
                                      std::size_t j) {
    ParticleStore& particles = pass.scene->particles;
    const double dt = pass.dt;
    // Just separated (touching 1): the springs are gone, and an on-step normal dashpot adds
    // what it did before the separation (touching 2 for one evaluation more, which books that
    // force's work).
    PairContacts& pc = pairs_;
    const Vec3 pull = pass.on_step && pc.touching[p] == 1 ? separation_pull(pass, i, j) : Vec3{};
    pc.shear[p] = {};
    if (!pc.roll.empty()) pc.roll[p] = {};
    if (!particles.energy.empty()) { // the last forces over this step's separation; what the
                                     // springs still hold is lost with the contact
        const ContactWork& cw = pc.work[p];
        EnergyTally& t = particles.energy[i];
        const Vec3 du = dt * (particles.vel[j] - particles.vel[i]);
        t.dashpot -= 0.5 * math::dot(cw.dashpot + pull, du);
        t.broken += cw.stored - 0.5 * math::dot(cw.elastic, du);
        t.rolling_slip -=
            0.5 * dt * math::dot(cw.roll_damper, particles.angvel[j] - particles.angvel[i]);
        pc.work[p] = {};
        pc.work[p].dashpot = pull;
    }
    pc.touching[p] = pull != Vec3{} ? 2 : 0;
    return pull;
}

Vec3 ContactNetwork::separation_pull(const ForcePass& pass, std::size_t i, std::size_t j) const {
    ParticleStore& particles = pass.scene->particles;
    const ContactModelTable& table = pass.scene->table;
    const double dt = pass.dt;
    const Vec3 d = particles.pos[j] - particles.pos[i];
    const double dist = math::norm(d);
    const Vec3 n = d * (1.0 / dist);
    return separation_pull_along(table.model(particles.material[i], particles.material[j]),
                                 particles.radius[i], particles.radius[j], particles.inv_mass[i],
                                 particles.inv_mass[j],
                                 dist - particles.radius[i] - particles.radius[j],
                                 math::dot(particles.vel[j] - particles.vel[i], n), n, dt);
}

void ContactNetwork::balance_rows(std::size_t n, int threads) {
    // Work of a particle's rows: its near pairs as piece 1 and as piece 2, its wall contacts,
    // and a fixed share for the particle itself.
    std::vector<std::size_t> work(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
        work[i + 1] = work[i] + 4 + (near_.row_start[i + 1] - near_.row_start[i]) +
                      (near_.in_start[i + 1] - near_.in_start[i]) +
                      2 * (wall_contacts_.row_start[i + 1] - wall_contacts_.row_start[i]);
    row_split_.assign(static_cast<std::size_t>(threads) + 1, n);
    row_split_[0] = 0;
    for (int t = 1; t < threads; ++t) {
        const std::size_t target =
            work[n] * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads);
        row_split_[static_cast<std::size_t>(t)] = static_cast<std::size_t>(
            std::lower_bound(work.begin(), work.end(), target) - work.begin());
    }
}

ContactNetwork::Overlaps ContactNetwork::compute_forces(const Scene& s, BondSet& bonds,
                                                        const ForceInputs& in) {
    ParticleStore& particles = s.particles;
    const std::size_t n = particles.size();
    const bool bonded = !pairs_.bond.empty();
    ForcePass pass;
    pass.scene = &s;
    pass.bond_set = &bonds;
    pass.dt = in.dt, pass.time = in.time, pass.step = in.step;
    // With one particle material (the common case) the model is fixed: skip the per-pair look-up.
    pass.uniform =
        in.single_material ? &s.table.model(particles.material[0], particles.material[0]) : nullptr;
    // The common case: one linear model, no bonds; nothing but the linear law per pair.
    pass.plain = pass.uniform && pass.uniform->kind == ModelKind::linear && !bonded;
    pass.rolling = !pairs_.roll.empty();
    pass.bonds = bonded;
    pass.wall_bonds = !wall_contacts_.bond.empty();
    pass.meshes =
        std::any_of(s.walls.begin(), s.walls.end(), [](const Wall& w) { return w.is_mesh(); });
    pass.on_step = in.on_step;
    pass.tally = particles.energy.empty() ? nullptr : particles.energy.data();
    pass.wall_lever = s.settings.lever == Lever::contact_point ? 1.0 : 0.0;
    // One instantiation per combination: each loop carries only what the world needs.
    static constexpr auto kernels = []<std::size_t... K>(std::index_sequence<K...>) {
        return std::array<ForcePass::Kernel, sizeof...(K)>{
            &ContactNetwork::evaluate_batch<(K & 1) != 0, (K & 2) != 0, (K & 4) != 0, (K & 8) != 0,
                                            false>...};
    }
    (std::make_index_sequence<16>{});
    static constexpr std::array<ForcePass::Kernel, 4> plain_kernels{
        &ContactNetwork::evaluate_batch<false, false, false, false, true>,
        &ContactNetwork::evaluate_batch<true, false, false, false, true>,
        &ContactNetwork::evaluate_batch<false, false, false, true, true>,
        &ContactNetwork::evaluate_batch<true, false, false, true, true>};
    pass.plain_lanes = pass.plain && !pass.rolling && pass.uniform->linear.damp_normal == 0.0 &&
                       pass.uniform->linear.damp_shear == 0.0;
    pass.kernel = pass.plain_lanes ? plain_kernels[(pass.tally ? 1 : 0) | (pass.on_step ? 2 : 0)]
                                   : kernels[(pass.tally ? 1 : 0) | (pass.rolling ? 2 : 0) |
                                             (bonded ? 4 : 0) | (pass.on_step ? 8 : 0)];
    if (pass.on_step && particles.vel_step.size() != n)
        particles.vel_step = particles.vel, particles.angvel_step = particles.angvel;

    if (near_pairs_stale(s, in.growth)) build_near_pairs(s, in.growth);
    const int threads = n >= s.settings.parallel_min_particles ? omp_get_max_threads() : 1;
    if (row_split_.size() != static_cast<std::size_t>(threads) + 1) balance_rows(n, threads);
    batches_.resize(static_cast<std::size_t>(threads));
    bonds.size_threads(static_cast<std::size_t>(threads));
    thread_wall_hits_.resize(static_cast<std::size_t>(threads));
    std::uint32_t bad_pair = no_row, bad_wall = no_row;
    std::size_t active = 0, active_w = 0;

#pragma omp parallel num_threads(threads) reduction(min : bad_pair, bad_wall) \
    reduction(+ : active, active_w)
    {
        // Each thread takes the rows of its share of the work (balance_rows); a thread count
        // other than the one asked for falls back to thread 0 taking every row.
        const auto t = static_cast<std::size_t>(omp_get_thread_num());
        const bool as_planned = omp_get_num_threads() == threads;
        const std::size_t first = as_planned ? row_split_[t] : (t == 0 ? 0 : n);
        const std::size_t last = as_planned ? row_split_[t + 1] : n;
        const PassCount pairs = pair_rows(pass, first, last, batches_[t], bonds.pair_cracks(t));
#pragma omp barrier
        const PassCount walls =
            particle_rows(pass, first, last, thread_wall_hits_[t], bonds.wall_cracks(t));
        active += pairs.active, active_w += walls.active;
        bad_pair = std::min(bad_pair, pairs.bad), bad_wall = std::min(bad_wall, walls.bad);
    }
    active_pairs_ = active;
    active_walls_ = active_w;
    bonds.collect_cracks();
    sum_wall_loads(s.walls);
    return {bad_pair, bad_wall};
}

LinearConstants ContactNetwork::model_lanes(const ForcePass& pass, PairBatch& batch, std::size_t k,
                                            std::uint32_t p, std::uint32_t bond,
                                            const ContactModel& model, const PairPieces& q,
                                            Vec3& fs) {
    BondSet& bond_set = *pass.bond_set;
    constexpr double infinity = std::numeric_limits<double>::infinity();
    LinearConstants c = model.kind == ModelKind::hertz_mindlin
                            ? resolve_hertz(model.hertz, q.ri, q.rj, q.inv_mi, q.inv_mj,
                                            q.rsum - std::sqrt(q.dist2))
                            : resolve(model.linear, q.ri, q.rj, q.inv_mi, q.inv_mj);
    if (pass.rolling) {
        const Vec3 mr = pairs_.roll[p];
        batch.mrx[k] = mr.x, batch.mry[k] = mr.y, batch.mrz[k] = mr.z;
        const bool rr = model.kind == ModelKind::rolling_linear;
        batch.roll_mu[k] = rr ? model.rolling.friction : 0.0;
        const double rbar = q.ri * q.rj / (q.ri + q.rj);
        batch.roll_damper[k] = rr ? rolling_damper(model.rolling.damping, c.ks * rbar * rbar, q.ri,
                                                   q.inv_mi, q.rj, q.inv_mj)
                                  : 0.0;
    }
    if (pass.bonds) {
        batch.bond_tensile[k] = batch.bond_shear[k] = infinity;
        batch.parallel[k] = batch.pb_failed[k] = 0.0;
    }
    if (bond_set.any_parallel()) { // neutral: no stiffness, unit geometry, no failure
        batch.pb_fn[k] = batch.pb_fsx[k] = batch.pb_fsy[k] = batch.pb_fsz[k] = 0.0;
        batch.pb_mx[k] = batch.pb_my[k] = batch.pb_mz[k] = 0.0;
        batch.pb_kn_a[k] = batch.pb_ks_a[k] = batch.pb_kn_i[k] = 0.0;
        batch.pb_ks_j[k] = batch.pb_radius[k] = batch.pb_beta[k] = 0.0;
        batch.pb_area[k] = batch.pb_inertia[k] = 1.0;
        batch.pb_tensile[k] = batch.pb_cohesion[k] = infinity;
        batch.pb_tan_phi[k] = 0.0;
    }
    if (bond == no_bond) return c;
    const Bond& bd = bond_set[bond];
    if (!bd.parallel) { // docs/contact-models.md: tension carried, no slip
        c.bonded = 1.0;
        c.no_tension = 0.0;
        batch.bond_tensile[k] = bd.tensile_force;
        batch.bond_shear[k] = bd.shear_force;
        return c;
    }
    batch.parallel[k] = 1.0;
    ++batch.parallel_count;
    batch.bond_index[k] = bond;
    batch.pb_fn[k] = bd.force_n;
    batch.pb_fsx[k] = bd.force_s.x, batch.pb_fsy[k] = bd.force_s.y;
    batch.pb_fsz[k] = bd.force_s.z;
    batch.pb_mx[k] = bd.moment.x, batch.pb_my[k] = bd.moment.y;
    batch.pb_mz[k] = bd.moment.z;
    batch.pb_kn_a[k] = bd.kn * bd.area, batch.pb_ks_a[k] = bd.ks * bd.area;
    batch.pb_kn_i[k] = bd.kn * bd.inertia;
    batch.pb_ks_j[k] = 2.0 * bd.ks * bd.inertia;
    batch.pb_area[k] = bd.area, batch.pb_inertia[k] = bd.inertia;
    batch.pb_radius[k] = bd.radius, batch.pb_beta[k] = bd.moment_factor;
    batch.pb_tensile[k] = bd.tensile, batch.pb_cohesion[k] = bd.cohesion;
    batch.pb_tan_phi[k] = bd.tan_friction;
    if (q.apart) { // docs/contact-models.md: the linear part of a parallel bond needs contact
        c.kn = c.ks = c.cn = c.cs = 0.0;
        c.bonded = 1.0; // no first-touch fraction of a negative overlap
        fs = {};
    }
    return c;
}

ContactNetwork::PassCount ContactNetwork::pair_rows(const ForcePass& pass, std::size_t first,
                                                    std::size_t last, PairBatch& batch,
                                                    std::vector<Crack>& cracks) {
    ParticleStore& particles = pass.scene->particles;
    const ContactModelTable& table = pass.scene->table;
    const WorldSettings& settings = pass.scene->settings;
    const Vec3* __restrict pos = particles.pos.data();
    const Vec3* __restrict vel = particles.vel.data();
    const Vec3* __restrict angvel = particles.angvel.data();
    const double* __restrict radius = particles.radius.data();
    const double* __restrict inv_mass = particles.inv_mass.data();
    const MaterialIndex* __restrict mat = particles.material.data();
    Vec3* __restrict force = particles.force.data();
    Vec3* __restrict torque = particles.torque.data();
    PairContacts& pc = pairs_;
    const std::uint32_t* __restrict near_start = near_.row_start.data();
    const std::uint32_t* __restrict near_pair = near_.pair.data();
    const std::uint32_t near_end = near_start[std::max(first, last)]; // this thread's rows
    constexpr std::uint32_t prefetch_distance = 16;                   // pairs ahead
    const std::uint32_t* __restrict other = pc.other.data();
    Vec3* __restrict shear = pc.shear.data();
    PairLoad* __restrict out = pc.on_other.data();
    const std::uint32_t* __restrict slot = pc.in_slot.data();
    std::uint8_t* __restrict touching = pc.touching.data();
    EnergyTally* __restrict tally = pass.tally;
    const bool bonds = pass.bonds, on_step = pass.on_step;
    auto flush = [&] {
        if (on_step) gather_step_velocities(pass, batch);
        (this->*pass.kernel)(pass, batch, cracks);
    };
    batch.count = 0;
    batch.lever_overlap = settings.lever == Lever::contact_point ? 0.5 : 0.0;
    PassCount count;
    // Touching pairs are gathered into the batch, evaluated in SIMD lanes and scattered:
    // piece 1's share to the row's particle, piece 2's to its slot in the transposed rows.
    for (std::size_t i = first; i < last; ++i) {
        const Vec3 xi = pos[i], vi = vel[i], wi = angvel[i];
        const double ri = radius[i], inv_mi = inv_mass[i];
        const MaterialIndex mi = mat[i];
        force[i] = {};
        torque[i] = {};
        for (std::uint32_t q = near_start[i]; q < near_start[i + 1]; ++q) {
            { // the pair-indexed arrays are read sparsely (near pairs only): fetch ahead
                const std::uint32_t ahead =
                    near_pair[std::min(q + prefetch_distance, near_end - 1)];
                __builtin_prefetch(&shear[ahead]);
                __builtin_prefetch(&other[ahead]);
            }
            const std::uint32_t p = near_pair[q], j = other[p];
            const Vec3 d = pos[j] - xi;
            const double rj = radius[j];
            const double rsum = ri + rj;
            const double dist2 = math::norm2(d);
            const std::uint32_t bond = bonds ? pc.bond[p] : no_bond;
            const bool apart = dist2 >= rsum * rsum;
            if (apart && bond == no_bond) { // a bonded pair acts whatever its gap
                if (touching[p]) {
                    const Vec3 pull = end_pair_contact(pass, p, i, j);
                    out[slot[p]] = {pull, {}};
                    force[i] -= pull;
                }
                continue;
            }
            ++count.active;
            touching[p] = 1;
            // Overlap above half the smaller radius: |d| < rsum − rmin/2.
            const double limit = rsum - 0.5 * (ri < rj ? ri : rj);
            if (dist2 < limit * limit)
                count.bad = std::min(count.bad, static_cast<std::uint32_t>(i));
            Vec3 fs = shear[p];
            const std::size_t k = batch.count++;
            if (!pass.plain_lanes) {
                const LinearConstants c =
                    pass.plain ? resolve(pass.uniform->linear, ri, rj, inv_mi, inv_mass[j])
                               : model_lanes(pass, batch, k, p, bond,
                                             pass.uniform ? *pass.uniform : table.model(mi, mat[j]),
                                             {ri, rj, inv_mi, inv_mass[j], rsum, dist2, apart}, fs);
                batch.kn[k] = c.kn, batch.ks[k] = c.ks, batch.cn[k] = c.cn, batch.cs[k] = c.cs;
                batch.friction[k] = c.friction, batch.no_tension[k] = c.no_tension;
                batch.limit_total[k] = c.limit_total, batch.bonded[k] = c.bonded;
                batch.shear_capped[k] = c.shear_capped;
            }
            const Vec3 dv = vel[j] - vi, wj = angvel[j];
            batch.pair[k] = p, batch.owner[k] = static_cast<std::uint32_t>(i);
            batch.dx[k] = d.x, batch.dy[k] = d.y, batch.dz[k] = d.z, batch.dist2[k] = dist2;
            batch.ri[k] = ri, batch.rj[k] = rj;
            batch.vx[k] = dv.x, batch.vy[k] = dv.y, batch.vz[k] = dv.z;
            batch.wix[k] = wi.x, batch.wiy[k] = wi.y, batch.wiz[k] = wi.z;
            batch.wjx[k] = wj.x, batch.wjy[k] = wj.y, batch.wjz[k] = wj.z;
            batch.fsx[k] = fs.x, batch.fsy[k] = fs.y, batch.fsz[k] = fs.z;
            if (tally) {
                const ContactWork& cw = pc.work[p];
                batch.dfx[k] = cw.dashpot.x, batch.dfy[k] = cw.dashpot.y;
                batch.dfz[k] = cw.dashpot.z;
                batch.elx[k] = cw.elastic.x, batch.ely[k] = cw.elastic.y;
                batch.elz[k] = cw.elastic.z, batch.stored[k] = cw.stored;
                batch.rdx[k] = cw.roll_damper.x, batch.rdy[k] = cw.roll_damper.y;
                batch.rdz[k] = cw.roll_damper.z;
            }
            if (batch.count == PairBatch::capacity) flush();
        }
    }
    flush();
    return count;
}

} // namespace grainlab::engine
