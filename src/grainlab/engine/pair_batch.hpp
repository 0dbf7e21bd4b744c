#pragma once
// A batch of touching particle pairs in structure-of-arrays form: the pair loop gathers each
// touching pair's geometry, velocities, shear spring and resolved constants here, evaluates the
// whole batch in one SIMD loop, then scatters the results in batch order (which is pair order,
// so every sum keeps its fixed order and the bits do not depend on the batching).

#include <cstddef>
#include <cstdint>

namespace grainlab::engine {

struct PairBatch {
    static constexpr std::size_t capacity = 128;
    std::size_t count = 0;
    double lever_overlap = 0.5; ///< the lever arm is R − lever_overlap·δ (WorldSettings::lever)

    // which pair
    std::uint32_t pair[capacity], owner[capacity];
    // inputs
    alignas(64) double dx[capacity], dy[capacity], dz[capacity], dist2[capacity];
    alignas(64) double ri[capacity], rj[capacity];
    alignas(64) double vx[capacity], vy[capacity], vz[capacity]; ///< vj − vi
    alignas(64) double wix[capacity], wiy[capacity], wiz[capacity];
    alignas(64) double wjx[capacity], wjy[capacity], wjz[capacity];
    alignas(64) double kn[capacity], ks[capacity], cn[capacity], cs[capacity];
    alignas(64) double friction[capacity], no_tension[capacity], limit_total[capacity];
    alignas(64) double bonded[capacity], shear_capped[capacity];
    // shear spring: input, then output
    alignas(64) double fsx[capacity], fsy[capacity], fsz[capacity];
    // outputs: force on piece 2, moment on piece 1, moment on piece 2
    alignas(64) double fx[capacity], fy[capacity], fz[capacity];
    alignas(64) double m1x[capacity], m1y[capacity], m1z[capacity];
    alignas(64) double m2x[capacity], m2y[capacity], m2z[capacity];
    // with energy tracking: the dashpot and elastic forces (in: last evaluation's, out: this
    // one's), the stored elastic work (in/out) and what the lane dissipated (energy.hpp)
    alignas(64) double dfx[capacity], dfy[capacity], dfz[capacity];
    alignas(64) double elx[capacity], ely[capacity], elz[capacity], stored[capacity];
    alignas(64) double e_slip[capacity], e_dashpot[capacity], e_rolling[capacity];
    alignas(64) double e_broken[capacity];

    // With rolling models or bonds: the rolling spring (in, then out), μ_r and c_r (0 for lanes
    // without one), and a contact bond's strengths (infinite for lanes without one); `broke`
    // marks a contact bond that failed in this evaluation.
    alignas(64) double mrx[capacity], mry[capacity], mrz[capacity], roll_mu[capacity];
    alignas(64) double roll_damper[capacity]; ///< c_r of the rolling damper (0: none)
    /// with energy tracking: the damper's moment (in: last evaluation's, out: this one's)
    alignas(64) double rdx[capacity], rdy[capacity], rdz[capacity];
    alignas(64) double bond_tensile[capacity], bond_shear[capacity], broke[capacity];
    alignas(64) double parallel[capacity]; ///< 1: an intact parallel bond

    // With parallel bonds (docs/contact-models.md): the bond's state (in, then out), stiffnesses
    // k̄nĀ, k̄sĀ, k̄nĪ, k̄sJ̄, geometry and strengths; neutral values for lanes without one.
    // `pb_failed`: 0 holds, 1 failed in tension, 2 in shear.
    std::size_t parallel_count = 0;
    std::uint32_t bond_index[capacity];
    alignas(64) double pb_fn[capacity], pb_fsx[capacity], pb_fsy[capacity], pb_fsz[capacity];
    alignas(64) double pb_mx[capacity], pb_my[capacity], pb_mz[capacity];
    alignas(64) double pb_kn_a[capacity], pb_ks_a[capacity], pb_kn_i[capacity], pb_ks_j[capacity];
    alignas(64) double pb_area[capacity], pb_radius[capacity], pb_inertia[capacity];
    alignas(64) double pb_tensile[capacity], pb_cohesion[capacity], pb_tan_phi[capacity];
    alignas(64) double pb_beta[capacity], pb_failed[capacity];

    // With on-step dashpots (DashpotVelocity::on_step): vj − vi, ωi and ωj estimated at the
    // step (last, so that the other lanes keep their places in memory without them).
    alignas(64) double svx[capacity], svy[capacity], svz[capacity];
    alignas(64) double swix[capacity], swiy[capacity], swiz[capacity];
    alignas(64) double swjx[capacity], swjy[capacity], swjz[capacity];

    // Lanes with a parallel bond or a broken contact bond: finished after the SIMD loop.
    std::size_t specials = 0;
    std::uint16_t special[capacity];
};

} // namespace grainlab::engine
