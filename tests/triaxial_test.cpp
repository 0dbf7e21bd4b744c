// The triaxial test on small specimens (~1 000 spheres): the confining stress is held, dense is
// stronger than loose, dense dilates, loose undrained builds pore pressure, and the friction
// angles of frictional spheres fall in published ranges.
#include "grainlab/base/errors.hpp"
#include "grainlab/lab/triaxial/summary.hpp"
#include "grainlab/prep/generator.hpp"
#include "helpers.hpp"
#include "triaxial_helpers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>
#include <sstream>

using namespace grainlab;
using namespace grainlab::lab;

namespace {
prep::GeneratedSpecimen specimen(bool dense) {
    return test::lab_cylinder_sand(dense);
}

struct Result {
    double peak_q = 0, max_contraction = 0, end_ev = 0, end_du = 0;
    TriaxialSummary summary;
    TriaxialOutcome outcome;
    HistoryRow last;
    std::vector<HistoryRow> history;
};

/// A triaxial test of the specimen; `model`, if given, replaces the linear contacts between the
/// spheres after preparation, and bonds every touching pair if it is a bond model.
Result triaxial(bool dense, Drainage drainage, double final_strain,
                const engine::ContactModel* model = nullptr, double strain_rate = 0.5) {
    auto sp = specimen(dense);
    if (model) {
        sp.world.contact_models().assign("sand", "sand", *model);
        sp.world.contact_models_changed();
        if (model->is_bond()) std::printf("%zu bonds\n", sp.world.install_bonds("", "", 0.0));
    }
    TriaxialSpec t;
    t.confining = 100e3;
    t.drainage = drainage;
    t.strain_rate = strain_rate; // 0.5 /s: inertial number ~6e-4 (quasi-static below 1e-3)
    t.final_strain = final_strain;
    t.record_strain = 0.0025;
    // Three measurement spheres on the axis: the centre and a quarter height above and below.
    t.measure_spheres = {{{0, 0, -0.025}, 0.012}, {{0, 0, 0}, 0.012}, {{0, 0, 0.025}, 0.012}};
    TestObserver<HistoryRow> obs;
    obs.message = [](const std::string& m) { std::puts(m.c_str()); };
    TriaxialTest test(sp.world, sp.container, t, obs);
    test.run();
    Result r;
    r.outcome = test.outcome();
    r.summary = summarise(test.history(), t, test.outcome());
    for (const auto& h : test.history()) {
        if (h.stage != "shear") continue;
        r.peak_q = std::max(r.peak_q, h.q);
        r.max_contraction = std::max(r.max_contraction, h.volumetric_strain);
        r.end_ev = h.volumetric_strain;
        r.end_du = h.excess_pore_pressure;
    }
    r.last = test.history().back();
    r.history = test.history();
    const engine::EnergyBudget& e = r.last.energy;
    std::printf("energy [J]: boundary %.4g = kinetic %.3g + strain %.4g + bond %.4g + slip %.4g "
                "+ dashpot %.3g + damping %.4g + broken %.3g − initial %.4g; imbalance %.2e of "
                "the work\n",
                e.boundary, e.kinetic, e.strain, e.bond_strain, e.slip, e.dashpot, e.damping,
                e.broken, e.initial, e.imbalance() / e.work_in());
    std::printf("%s %s: n %.4f, peak q %.1f kPa (φ %.1f°), residual φ %.1f°, max contraction "
                "%.4f, final ε_v %.4f, final Δu %.1f kPa, σ3 error %.3f %%, I max %.1e\n",
                dense ? "dense" : "loose", to_string(drainage), r.outcome.porosity_consolidated,
                r.peak_q / 1e3, r.summary.friction_peak_deg, r.summary.friction_residual_deg,
                r.max_contraction, r.end_ev, r.end_du / 1e3, 100 * r.outcome.worst_confining_error,
                r.outcome.max_inertial_number);
    return r;
}
} // namespace

// Published ranges for assemblies of frictional spheres (μ = 0.5, no rolling resistance):
// critical-state friction angles of about 18–25° and peak angles of dense packings of about
// 25–40° (Thornton 2000, Géotechnique 50(1):43–53; Huang, Hanley, O'Sullivan & Kwok 2014,
// Int. J. Numer. Anal. Meth. Geomech. 38(12):1276–1297).

TEST(Triaxial, FastShearingLoadsThePlatensAsTheContactsDo) {
    // Shearing ten times faster than quasi-static, the platens still carry the stress the
    // contacts inside hold (Love–Weber) to within the specimen's inertia: local damping acts on
    // the velocities relative to the cell's imposed deformation. Damping the absolute velocities
    // braked that deformation itself, a drag whose share of the platens' stress grows with the
    // strain rate (docs/contact-models.md).
    const Result d = triaxial(true, Drainage::drained, 0.03, nullptr, 5.0);
    double worst = 0.0;
    for (const HistoryRow& h : d.history)
        if (h.stage == "shear" && h.axial_strain > 0.005)
            worst = std::max(worst, std::fabs(h.sigma1_contacts / h.sigma1 - 1.0));
    std::printf("σ1 of the contacts against the platens' from 0.5 %% on: worst %.4f\n", worst);
    EXPECT_LT(worst, 0.04); // 0.027; 0.076 with the absolute velocities damped
}

TEST(Triaxial, DenseDrainedHoldsConfiningContractsThenDilates) {
    const Result d = triaxial(true, Drainage::drained, 0.12);
    EXPECT_TRUE(d.outcome.consolidated);
    EXPECT_LE(d.outcome.worst_confining_error, 0.01); // 001's criterion
    EXPECT_GT(d.max_contraction, 1e-4);               // contracts first
    EXPECT_LT(d.end_ev, -0.02);                       // then dilates
    EXPECT_GT(d.summary.max_dilatancy_deg, 5.0);
    EXPECT_GT(d.summary.friction_peak_deg, 25.0);
    EXPECT_LT(d.summary.friction_peak_deg, 40.0);
    EXPECT_LT(d.outcome.max_inertial_number, 1e-3);
    // The specimen's Love–Weber stress from its contacts equals the walls' in equilibrium (the
    // end of consolidation), and stays close while shearing quasi-statically.
    const HistoryRow* consolidated = nullptr;
    double worst = 0.0;
    for (const HistoryRow& h : d.history) {
        if (h.stage == "consolidation") consolidated = &h;
        if (h.stage != "shear") continue;
        worst = std::max({worst, std::fabs(h.sigma1_contacts / h.sigma1 - 1.0),
                          std::fabs(h.sigma3_contacts / h.sigma3 - 1.0)});
    }
    ASSERT_NE(consolidated, nullptr);
    std::printf("contacts against walls: consolidated σ1 %.4f, σ3 %.4f; shearing worst %.4f\n",
                consolidated->sigma1_contacts / consolidated->sigma1,
                consolidated->sigma3_contacts / consolidated->sigma3, worst);
    EXPECT_NEAR(consolidated->sigma1_contacts / consolidated->sigma1, 1.0, 0.01);
    EXPECT_NEAR(consolidated->sigma3_contacts / consolidated->sigma3, 1.0, 0.01);
    EXPECT_LT(worst, 0.02);
    // The measurement spheres (about 40 grains each) against the specimen at the end of
    // consolidation, on average: the interior is denser and better connected than the whole,
    // whose porosity and Z include the looser layer along the walls (the wall effect), and its
    // contacts carry the walls' stress to within the scatter of so few grains.
    ASSERT_EQ(consolidated->spheres.size(), 3u);
    double n = 0.0, z = 0.0, s1 = 0.0, s3 = 0.0;
    for (const SphereMeasure& m : consolidated->spheres)
        n += m.porosity / 3, z += m.coordination / 3, s1 += m.sigma_axial / 3,
            s3 += m.sigma_radial / 3;
    std::printf("spheres: n %.4f (specimen %.4f), Z %.2f (%.2f), σ_a %.1f kPa (%.1f), σ_r %.1f "
                "kPa (%.1f)\n",
                n, consolidated->porosity, z, consolidated->coordination, s1 / 1e3,
                consolidated->sigma1 / 1e3, s3 / 1e3, consolidated->sigma3 / 1e3);
    EXPECT_LT(n, consolidated->porosity);
    EXPECT_GT(n, consolidated->porosity - 0.06);
    EXPECT_GT(z, consolidated->coordination);
    EXPECT_LT(z, 1.25 * consolidated->coordination);
    EXPECT_NEAR(s1 / consolidated->sigma1, 1.0, 0.15);
    EXPECT_NEAR(s3 / consolidated->sigma3, 1.0, 0.15);
    // The contact fabric: isotropic consolidation leaves the normals spread evenly (a near 0),
    // and compression gathers them about the axis. The stress–force–fabric relation,
    // σ_ij/p ≈ δ_ij + (2/5)(a_c + a_n + a_t)_ij (Ouadfel & Rothenburg 2001), is about the axis
    // q/p′ ≈ (3/5)(a_c + a_n + a_t): with the contact (a_c), normal-force and shear-force
    // anisotropies each positive in compression, a_c is at most (5/3) q/p′ at the peak.
    const HistoryRow& peak =
        *std::max_element(d.history.begin(), d.history.end(),
                          [](const HistoryRow& a, const HistoryRow& b) { return a.q < b.q; });
    std::printf("fabric anisotropy: %.3f consolidated, %.3f at the peak (q/p' %.3f)\n",
                consolidated->fabric_anisotropy, peak.fabric_anisotropy, peak.q / peak.p_eff);
    EXPECT_LT(std::fabs(consolidated->fabric_anisotropy), 0.15);
    EXPECT_GT(peak.fabric_anisotropy, consolidated->fabric_anisotropy + 0.2);
    EXPECT_LT(peak.fabric_anisotropy, 5.0 / 3.0 * peak.q / peak.p_eff);
    // docs/contact-models.md: the walls' work is held or dissipated, to within 1 %.
    const engine::EnergyBudget& e = d.last.energy;
    EXPECT_GT(e.slip, 0.3 * e.work_in()); // friction takes a large share of a dense shear
    EXPECT_LT(std::fabs(e.imbalance()), 0.01 * e.work_in());
}

TEST(Triaxial, ContactBondsAddStrengthAndBreakInTensionAndShear) {
    // 001's contact bond: normal and shear strengths as stresses on π r_min².
    engine::LinearParams lin = test::lab_sand().particle_contact;
    const auto cb = engine::ContactModel::linear_contact_bond(
        lin, {150e3, 500e3, engine::ContactBondParams::Unit::stress});
    const Result bonded = triaxial(true, Drainage::drained, 0.06, &cb);
    const Result plain = triaxial(true, Drainage::drained, 0.06);
    EXPECT_GT(bonded.peak_q, 1.1 * plain.peak_q);
    EXPECT_GT(bonded.last.cracks, 100u);
    EXPECT_GT(bonded.last.cracks_tensile, 0u);
    EXPECT_GT(bonded.last.cracks_shear, 0u);
    EXPECT_EQ(bonded.last.cracks, bonded.last.cracks_tensile + bonded.last.cracks_shear);
    const engine::EnergyBudget& e = bonded.last.energy;
    EXPECT_GT(e.broken, 0.0);
    EXPECT_LT(std::fabs(e.imbalance()), 0.01 * e.work_in());
}

TEST(Triaxial, DenseIsStrongerThanLoose) {
    const Result d = triaxial(true, Drainage::drained, 0.06);
    const Result l = triaxial(false, Drainage::drained, 0.06);
    EXPECT_GT(l.outcome.porosity_consolidated, d.outcome.porosity_consolidated + 0.03);
    EXPECT_GT(d.peak_q, 1.2 * l.peak_q);
}

TEST(Triaxial, LooseDrainedContractsToACriticalStateAngleInThePublishedRange) {
    const Result l = triaxial(false, Drainage::drained, 0.15);
    EXPECT_LE(l.outcome.worst_confining_error, 0.01);
    EXPECT_GT(l.end_ev, 0.01); // contracts
    EXPECT_GT(l.summary.friction_residual_deg, 18.0);
    EXPECT_LT(l.summary.friction_residual_deg, 25.0);
}

TEST(Triaxial, LooseUndrainedBuildsPositiveExcessPorePressureAtConstantVolume) {
    const Result l = triaxial(false, Drainage::undrained, 0.08);
    EXPECT_NEAR(l.end_ev, 0.0, 1e-6); // the constant-volume method holds the volume
    EXPECT_GT(l.end_du, 20e3);
    EXPECT_GT(l.summary.max_excess_pore_pressure, 20e3);
}

using test::same_rows;

TEST(Triaxial, ResumeFromACheckpointReproducesAnUninterruptedRunBitwise) {
    // A small specimen, interrupted mid-shear as Ctrl-C does, restored into a fresh world.
    TriaxialSpec t;
    t.confining = 150e3; // consolidation has work to do
    t.strain_rate = 0.5, t.final_strain = 0.03, t.record_strain = 0.0025;
    test::expect_resume_bitwise(
        t, [](const HistoryRow& r) { return r.stage == "shear" && r.axial_strain > 0.01; });
}

TEST(Triaxial, BoxCellWithFourServoLateralWallsHoldsConfiningStress) {
    // The arrangement of YADE's TriaxialStressController: six rigid walls, the four lateral
    // ones each on its own servo.
    auto sp = test::servo_box_sand({0.04, 0.04, 0.08}, 5);
    TriaxialSpec t;
    t.confining = 200e3;
    t.strain_rate = 0.5, t.final_strain = 0.04, t.record_strain = 0.0025;
    TriaxialTest test(sp.world, sp.container, t);
    test.run();
    EXPECT_TRUE(test.outcome().consolidated);
    EXPECT_LE(test.outcome().worst_confining_error, 0.01);
    const TriaxialSummary sum = summarise(test.history(), t, test.outcome());
    std::printf("box: peak q %.1f kPa, φ %.1f°\n", sum.peak_q / 1e3, sum.friction_peak_deg);
    EXPECT_GT(sum.friction_peak_deg, 15.0); // frictional spheres: a real peak, not noise
    EXPECT_NEAR(sum.sigma3_peak, 200e3, 0.01 * 200e3);
}

TEST(Triaxial, MeasurementSphereOutsideTheSpecimenIsRefused) {
    auto sp = specimen(true);
    TriaxialSpec t;
    t.measure_spheres = {{{0, 0, 0.045}, 0.01}}; // reaches 55 mm above the centre of 100 mm
    try {
        TriaxialTest test(sp.world, sp.container, t);
        FAIL() << "accepted";
    } catch (const grainlab::SetupError& e) {
        EXPECT_NE(std::string(e.what()).find("test.measure_spheres[0]"), std::string::npos)
            << e.what();
    }
}

// Normal dashpots of critical-damping ratio 0.5 between the grains: the automatic time step keeps
// them stable, so the consolidation comes to equilibrium (an unbalanced-force ratio below 1e-3)
// within a few thousand steps. With the stability limit taken per contact (as PFC's effective
// stiffness does), the dashpots of a grain's several contacts together outran the step from a
// ratio of about 0.3: the grains kept rattling (the ratio stayed near 2) for the 500 000 steps
// allowed.
TEST(Triaxial, StrongDashpotsLetTheConsolidationComeToRest) {
    auto sp = test::small_cylinder_sand();
    engine::LinearParams p = engine::LinearParams::from_modulus(1e8, 1.5, 0.5);
    p.damp_normal = 0.5;
    sp.world.contact_models().assign("sand", "sand", p);
    sp.world.contact_models_changed();
    TriaxialSpec t;
    t.confining = 100e3;
    t.strain_rate = 0.5;
    t.final_strain = 0.002;
    t.record_strain = 0.001;
    TestObserver<HistoryRow> obs;
    TriaxialTest test(sp.world, sp.container, t, obs);
    test.run();
    const HistoryRow* last = nullptr;
    for (const HistoryRow& h : test.history())
        if (h.stage == "consolidation") last = &h;
    ASSERT_NE(last, nullptr);
    EXPECT_LT(last->unbalanced_force_ratio, 1e-3);
    EXPECT_LT(last->step - test.history().front().step, 20000u);
}
