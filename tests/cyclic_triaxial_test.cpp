// The cyclic triaxial test on small specimens (~1 000 spheres): the platens' servo follows the
// semi-sine programme, an elastic assembly gives a closed loop and no permanent strain, the
// permanent strain of a dense drained specimen grows with the amplitude and ever more slowly,
// a loose undrained specimen liquefies sooner at a larger cyclic stress ratio, and a run
// resumed in the middle of a cycle, on another thread count, repeats the uninterrupted one bit
// for bit; under strain control an elastic assembly has one modulus at every amplitude and a
// frictional one a modulus that falls and a damping ratio that rises with it.
#include "grainlab/lab/cyclic_triaxial/summary.hpp"
#include "grainlab/prep/generator.hpp"
#include "helpers.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <memory>
#include <omp.h>
#include <sstream>

using namespace grainlab;
using namespace grainlab::lab;

namespace {
/// A φ50 × 100 mm specimen of 4–6 mm spheres at 100 kPa: dense (friction lowered while
/// compressing) or loose (compressed with friction 0.8).
prep::GeneratedSpecimen specimen(bool dense, double porosity = 0.0) {
    const prep::Gradation g({{4e-3, 6e-3, 1.0}}, prep::WithinRange::uniform_diameter);
    prep::PrepSpec s;
    s.method = prep::PrepMethod::servo;
    s.stress = 100e3;
    s.seed = 11;
    s.porosity = porosity > 0.0 ? porosity : dense ? 0.40 : 0.44;
    s.porosity_is_target = dense;
    s.friction = dense ? 0.3 : 0.8;
    return prep::generate(g, prep::Container::cylinder(0.05, 0.1), test::lab_sand(), s);
}

/// The dense specimen, made once: the tests load copies of it.
const prep::GeneratedSpecimen& dense() {
    static const prep::GeneratedSpecimen made = specimen(true);
    return made;
}

CyclicSpec semi_sine(double amplitude, int cycles) {
    CyclicSpec t;
    t.confining = 100e3;
    t.load.amplitude = amplitude;
    t.load.load_fraction = 0.5;
    t.cycles = cycles;
    t.steps_per_cycle = 4000;
    t.rows_per_cycle = 40;
    t.local_damping = 0.1;
    return t;
}

struct Outcome {
    std::vector<CycleRow> cycles;
    std::vector<CyclicRow> history;
    CyclicOutcome outcome;
};

Outcome cyclic(prep::GeneratedSpecimen sp, const CyclicSpec& t) {
    TestObserver<CyclicRow> obs;
    obs.message = [](const std::string& m) { std::puts(m.c_str()); };
    CyclicTriaxialTest test(sp.world, sp.container, t, obs);
    test.run();
    return {test.cycles(), test.history(), test.outcome()};
}
} // namespace

TEST(CyclicTriaxial, TheDeviatorFollowsTheSemiSineWithinItsTolerance) {
    // With the convergence check of the time scaling: a cycle of twice the steps first.
    CyclicSpec t = semi_sine(50e3, 3);
    t.convergence_cycles = 1;
    const Outcome r = cyclic(dense(), t);
    ASSERT_EQ(r.cycles.size(), 3u);
    for (const CycleRow& c : r.cycles) {
        std::printf("cycle %llu: q %.4g..%.4g kPa, tracking %.4f, eps_p %.5f, eps_r %.5f, D %.4f, "
                    "I %.2e\n",
                    static_cast<unsigned long long>(c.cycle), c.q_min / 1e3, c.q_max / 1e3,
                    c.tracking_error, c.permanent_strain, c.resilient_strain, c.damping_ratio,
                    c.inertial_number);
        EXPECT_LT(c.tracking_error, t.tracking_tolerance);
        EXPECT_NEAR(c.q_max, 50e3, 0.05 * 50e3);
        EXPECT_NEAR(c.q_min, 0.0, 0.05 * 50e3);
    }
    EXPECT_LE(r.outcome.worst_confining_error, t.confining_tolerance);
    // Quasi-static at 4 000 steps per cycle (I ≈ 1e-4): 8 000 give the same permanent strain.
    EXPECT_EQ(r.outcome.check_cycles, 1u);
    const CyclicSummary s = summarise(r.history, t, r.outcome);
    std::printf("convergence check: permanent strain %.4e, %.4e at twice the steps (%.2f %%)\n",
                r.outcome.test_strain, r.outcome.check_strain, 100 * s.check_strain_change);
    EXPECT_EQ(r.outcome.test_strain, r.cycles[0].permanent_strain);
    EXPECT_LT(s.check_strain_change, t.convergence_tolerance);
    EXPECT_TRUE(r.outcome.warnings.empty());
}

namespace {
/// The dense specimen with no slip (friction 1e3): every contact a pair of linear springs.
prep::GeneratedSpecimen elastic() {
    prep::GeneratedSpecimen sp = dense();
    sp.world.contact_models().assign("sand", "sand",
                                     engine::LinearParams::from_modulus(1e8, 1.5, 1e3));
    sp.world.contact_models_changed();
    return sp;
}

/// Two sine cycles of the axial strain, drained, about the consolidated state.
CyclicSpec strain_sine(double amplitude) {
    CyclicSpec t = semi_sine(0.0, 2);
    t.load.control = Control::strain;
    t.load.waveform = Waveform::sine;
    t.load.amplitude = amplitude;
    return t;
}
} // namespace

TEST(CyclicTriaxial, AnElasticAssemblyClosesItsLoopAndKeepsNoPermanentStrain) {
    // No slip, no damping, frictionless platens: the deviator's work over a cycle comes back
    // and the specimen returns to its start (O'Sullivan & Cui 2009: the loops of DEM specimens
    // come from sliding).
    CyclicSpec t = semi_sine(50e3, 2);
    t.load.load_fraction = 1.0;
    t.local_damping = 0.0;
    const Outcome r = cyclic(elastic(), t);
    ASSERT_EQ(r.cycles.size(), 2u);
    for (const CycleRow& c : r.cycles) {
        std::printf("cycle %llu: eps_p %.3e, eps_r %.3e, loop %.4g J/m3, D %.4f, tracking %.4f\n",
                    static_cast<unsigned long long>(c.cycle), c.permanent_strain,
                    c.resilient_strain, c.loop_area, c.damping_ratio, c.tracking_error);
        // Frictional spheres give D ≈ 0.01 in the same test (above); springs alone give 0 but
        // for the few contacts that open or close in the first loading.
        EXPECT_LT(c.damping_ratio, c.cycle == 1 ? 0.01 : 0.002);
        EXPECT_LT(std::fabs(c.permanent_strain), 0.02 * c.resilient_strain);
    }
}

TEST(CyclicTriaxial, StrainControlOfAnElasticAssemblyGivesOneModulusAtEveryAmplitude) {
    // Linear springs that never slip: the loop closes, as it does under stress control, and
    // the secant modulus is the same at 0.005 % and at 0.02 % but for the contacts that open
    // in the extension half of the larger cycle (a spring takes no tension): within 5 %, where
    // sliding spheres lose 16 % (below). The axial strain is the programme's to round-off.
    double modulus[2];
    for (int k = 0; k < 2; ++k) {
        CyclicSpec t = strain_sine(k == 0 ? 5e-5 : 2e-4);
        t.local_damping = 0.0;
        const Outcome r = cyclic(elastic(), t);
        ASSERT_EQ(r.cycles.size(), 2u);
        const CycleRow& c = r.cycles.back();
        std::printf("ε_cyc %.3g: E_sec %.5g MPa, D %.5f, tracking %.2e, ε_v %.3e\n",
                    t.load.amplitude, c.secant_modulus / 1e6, c.damping_ratio, c.tracking_error,
                    c.permanent_volumetric_strain);
        EXPECT_LT(c.tracking_error, 1e-9);
        EXPECT_NEAR(c.strain_max - c.strain_min, 2 * t.load.amplitude, 1e-3 * t.load.amplitude);
        EXPECT_LT(std::fabs(c.damping_ratio), 0.002);
        modulus[k] = c.secant_modulus;
    }
    EXPECT_NEAR(modulus[1], modulus[0], 0.05 * modulus[0]);
}

TEST(CyclicTriaxial, UnderStrainControlTheModulusFallsAndTheDampingRisesWithTheAmplitude) {
    // Frictional spheres: the larger the strain amplitude, the more contacts slide in each
    // cycle, so the secant modulus falls and the damping ratio rises (the modulus reduction
    // and damping curves of sands, Hardin & Drnevich 1972): from 0.005 % to 0.1 %, a tenth
    // lower at least and twice the damping.
    CycleRow last[2];
    for (int k = 0; k < 2; ++k) {
        const CyclicSpec t = strain_sine(k == 0 ? 5e-5 : 1e-3);
        const Outcome r = cyclic(dense(), t);
        ASSERT_EQ(r.cycles.size(), 2u);
        last[k] = r.cycles.back();
        std::printf("ε_cyc %.3g: E_sec %.5g MPa, D %.4f, ε_v %.3e\n", t.load.amplitude,
                    last[k].secant_modulus / 1e6, last[k].damping_ratio,
                    last[k].permanent_volumetric_strain);
    }
    EXPECT_LT(last[1].secant_modulus, 0.9 * last[0].secant_modulus);
    EXPECT_GT(last[1].damping_ratio, 2 * last[0].damping_ratio);
    // Drained cycles of a dense specimen at the larger amplitude: it contracts.
    EXPECT_GT(last[1].permanent_volumetric_strain, 0.0);
}

TEST(CyclicResistance, APowerLawThroughItsPointsIsRecovered) {
    // CSR = 0.3 N^−0.25 at N = 2, 8, 32: the fit gives a, b and r² = 1, and CSR at 15 cycles;
    // through two points it gives no r², and none at 15 cycles outside them; points of one N
    // give no curve.
    std::vector<double> csr, n;
    for (double x : {2.0, 8.0, 32.0}) n.push_back(x), csr.push_back(0.3 * std::pow(x, -0.25));
    const ResistanceCurve c = resistance_curve(csr, n);
    EXPECT_EQ(c.points, 3u);
    EXPECT_NEAR(c.a, 0.3, 1e-12);
    EXPECT_NEAR(c.b, 0.25, 1e-12);
    EXPECT_NEAR(c.r2, 1.0, 1e-12);
    EXPECT_NEAR(c.at_15(), 0.3 * std::pow(15.0, -0.25), 1e-12);
    const ResistanceCurve two = resistance_curve({csr[0], csr[2]}, {n[0], n[2]});
    EXPECT_NEAR(two.b, 0.25, 1e-12);
    EXPECT_TRUE(std::isnan(two.r2));
    EXPECT_TRUE(std::isnan(resistance_curve({csr[0], csr[1]}, {n[0], n[1]}).at_15())); // N 2–8
    EXPECT_EQ(resistance_curve({0.1, 0.2}, {5.0, 5.0}).points, 0u);
    EXPECT_EQ(resistance_curve({0.1}, {5.0}).a, 0.0);
}

TEST(CyclicSummary, AStressRatiosFrictionAngleIsMohrCoulombsInCompressionAndExtension) {
    // sin φ′ = 1/2 (φ′ = 30°): η = 6 sin φ′/(3 − sin φ′) = 1.2 in compression and
    // −6 sin φ′/(3 + sin φ′) = −6/7 in extension.
    EXPECT_NEAR(friction_deg_of_stress_ratio(1.2), 30.0, 1e-12);
    EXPECT_NEAR(friction_deg_of_stress_ratio(-6.0 / 7.0), 30.0, 1e-12);
    EXPECT_EQ(friction_deg_of_stress_ratio(0.0), 0.0);
}

TEST(CyclicTriaxial, DrainedPermanentStrainGrowsWithTheAmplitudeEverMoreSlowly) {
    std::vector<double> strains[2];
    for (int k = 0; k < 2; ++k) {
        CyclicSpec t = semi_sine(k == 0 ? 60e3 : 120e3, 4);
        t.steps_per_cycle = 3000;
        const Outcome r = cyclic(dense(), t);
        for (const CycleRow& c : r.cycles) strains[k].push_back(c.permanent_strain);
    }
    for (int k = 0; k < 2; ++k) {
        std::printf("permanent strain, σ0 = %d kPa:", k == 0 ? 60 : 120);
        for (double e : strains[k]) std::printf(" %.4e", e);
        std::printf("\n");
        ASSERT_EQ(strains[k].size(), 4u);
        EXPECT_GT(strains[k][0], 0.0);
        // Each cycle adds less than the one before it did, from the second on.
        for (std::size_t n = 2; n < strains[k].size(); ++n)
            EXPECT_LT(strains[k][n] - strains[k][n - 1], strains[k][n - 1] - strains[k][n - 2]);
    }
    for (std::size_t n = 0; n < strains[0].size(); ++n) EXPECT_GT(strains[1][n], 2 * strains[0][n]);
}

TEST(CyclicTriaxial, ALooseUndrainedSpecimenLiquefiesSoonerAtALargerStressRatio) {
    double n[2];
    for (int k = 0; k < 2; ++k) {
        CyclicSpec t;
        t.confining = 100e3;
        t.drainage = Drainage::undrained;
        t.load.waveform = Waveform::sine;
        t.load.amplitude = k == 0 ? 16e3 : 24e3; // CSR 0.08, 0.12
        t.cycles = 30;
        t.steps_per_cycle = 3000;
        t.local_damping = 0.1;
        // Tested at the friction it was made with: at 0.5 the loose structure built at 0.8
        // collapses within its first loading, whatever the stress ratio.
        auto sp = specimen(false);
        sp.world.contact_models().assign("sand", "sand",
                                         engine::LinearParams::from_modulus(1e8, 1.5, 0.8));
        sp.world.contact_models_changed();
        const Outcome r = cyclic(std::move(sp), t);
        for (const CycleRow& c : r.cycles)
            std::printf("cycle %llu: R_u %.3f (max %.3f), p' %.4g kPa, axial strain %.4f..%.4f\n",
                        static_cast<unsigned long long>(c.cycle), c.pore_pressure_ratio,
                        c.pore_pressure_ratio_max, c.p_eff / 1e3, c.strain_min, c.strain_max);
        EXPECT_EQ(r.outcome.liquefaction, Liquefaction::pore_pressure_ratio);
        EXPECT_GE(r.outcome.max_pore_pressure_ratio, t.liquefaction_ru);
        n[k] = r.outcome.liquefaction_cycle;
        // The steepest stress ratios of every row with p′ ≥ σ′3c/10, one in compression and
        // one in extension, of which no row kept is steeper.
        const CyclicOutcome& o = r.outcome;
        std::printf(
            "steepest stress ratios: q/p' %.3f (phi %.1f deg) in compression, %.3f (phi %.1f deg) "
            "in extension\n",
            o.stress_ratio_max, friction_deg_of_stress_ratio(o.stress_ratio_max),
            o.stress_ratio_min, friction_deg_of_stress_ratio(o.stress_ratio_min));
        EXPECT_GT(o.stress_ratio_max, 0.0);
        EXPECT_LT(o.stress_ratio_min, 0.0);
        for (const CyclicRow& h : r.history)
            if (h.stage == "shear" && h.p_eff >= 0.1 * t.confining) {
                EXPECT_LE(h.q / h.p_eff, o.stress_ratio_max);
                EXPECT_GE(h.q / h.p_eff, o.stress_ratio_min);
            }
    }
    std::printf("liquefaction after %.3f cycles at CSR 0.08, %.3f at CSR 0.12\n", n[0], n[1]);
    EXPECT_GT(n[0], 2 * n[1]);
}

namespace {
bool same_cycles(const std::vector<CycleRow>& a, const std::vector<CycleRow>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].cycle != b[i].cycle || a[i].permanent_strain != b[i].permanent_strain ||
            a[i].loop_area != b[i].loop_area || a[i].q_max != b[i].q_max ||
            a[i].tracking_error != b[i].tracking_error ||
            a[i].inertial_number != b[i].inertial_number)
            return false;
    return true;
}
bool same_rows(const std::vector<CyclicRow>& a, const std::vector<CyclicRow>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].step != b[i].step || a[i].cycle != b[i].cycle || a[i].q != b[i].q ||
            a[i].q_target != b[i].q_target || a[i].sigma3 != b[i].sigma3 ||
            a[i].excess_pore_pressure != b[i].excess_pore_pressure ||
            a[i].inertial_number != b[i].inertial_number)
            return false;
    return true;
}

/// A run of `t` on a fresh small specimen, interrupted as Ctrl-C does with a checkpoint
/// `after` steps into cyclic loading, then restored into another fresh specimen and run to its
/// end on `threads` threads.
struct Resumed {
    prep::GeneratedSpecimen specimen = test::small_cylinder_sand();
    std::unique_ptr<CyclicTriaxialTest> test;
    std::size_t cycles_when_stopped = 0;
};
std::unique_ptr<Resumed> interrupted_and_resumed(const CyclicSpec& t, std::uint64_t start,
                                                 std::uint64_t after, int threads) {
    std::stringstream world_state, test_state;
    std::atomic<bool> stop{false};
    auto first = test::small_cylinder_sand();
    TestObserver<CyclicRow> obs;
    obs.stop = &stop;
    obs.checkpoint_due = [&] {
        if (first.world.step_count() != start + after) return false;
        stop = true;
        return true;
    };
    CyclicTriaxialTest* running = nullptr;
    obs.checkpoint = [&] {
        first.world.save_state(world_state);
        running->save(test_state);
    };
    CyclicTriaxialTest b(first.world, first.container, t, obs);
    running = &b;
    EXPECT_THROW(b.run(), TestInterrupted);

    auto r = std::make_unique<Resumed>();
    r->cycles_when_stopped = b.cycles().size();
    r->specimen.world.load_state(world_state, "world");
    r->test = std::make_unique<CyclicTriaxialTest>(r->specimen.world, r->specimen.container, t);
    r->test->restore(test_state, "test");
    omp_set_num_threads(threads);
    r->test->run();
    omp_set_num_threads(1);
    EXPECT_TRUE(r->test->finished());
    return r;
}

/// The step at which cyclic loading began.
std::uint64_t loading_start(const CyclicTriaxialTest& test) {
    std::uint64_t start = 0;
    for (const CyclicRow& r : test.history())
        if (r.stage == "shear" && r.cycle == 0.0) start = r.step;
    return start;
}

/// Undrained sine cycles about a mean on the small specimen, consolidated from its 100 kPa.
CyclicSpec small_undrained_sine() {
    CyclicSpec t;
    t.confining = 150e3; // consolidation has work to do
    t.drainage = Drainage::undrained;
    t.load.waveform = Waveform::sine;
    t.load.amplitude = 30e3, t.load.mean = 10e3;
    t.cycles = 3, t.steps_per_cycle = 1000, t.rows_per_cycle = 10;
    return t;
}
} // namespace

TEST(CyclicTriaxial, ResumedInTheMiddleOfACycleOnTwoThreadsItRepeatsTheRunBitwise) {
    // Undrained, interrupted half-way through its second cycle, resumed on two threads (the
    // uninterrupted run is on one); history rows of the first cycle only and of the last
    // (full_cycles = 1), so the dropped rows of the cycle in between count.
    CyclicSpec t = small_undrained_sine();
    t.full_cycles = 1;
    auto whole = test::small_cylinder_sand();
    CyclicTriaxialTest a(whole.world, whole.container, t);
    a.run();
    ASSERT_EQ(a.cycles().size(), 3u);

    const auto r = interrupted_and_resumed(t, loading_start(a), 1500, 2);
    EXPECT_EQ(r->cycles_when_stopped, 1u); // stopped inside the second cycle
    const CyclicTriaxialTest& c = *r->test;
    EXPECT_TRUE(same_cycles(a.cycles(), c.cycles()));
    EXPECT_TRUE(same_rows(a.history(), c.history()));
    EXPECT_EQ(whole.world.state_hash(), r->specimen.world.state_hash());
    EXPECT_EQ(a.outcome().steps, c.outcome().steps);
    // The rows of the first and the last cycle are kept, the second's not.
    int kept[3] = {0, 0, 0};
    for (const CyclicRow& row : a.history())
        if (row.cycle > 0.0) ++kept[static_cast<int>(std::ceil(row.cycle)) - 1];
    EXPECT_EQ(kept[0], 10);
    EXPECT_EQ(kept[1], 0);
    EXPECT_EQ(kept[2], 10);
}

TEST(CyclicTriaxial, TheConvergenceCheckComesFirstResumesAndLeavesTheTestAsItWouldBe) {
    // The check's two cycles of 2 000 steps run first; interrupted inside them and resumed, the
    // test that follows is bit for bit the test run without a check.
    CyclicSpec t = small_undrained_sine();
    auto plain = test::small_cylinder_sand();
    CyclicTriaxialTest a(plain.world, plain.container, t);
    a.run();

    t.convergence_cycles = 2;
    const auto r = interrupted_and_resumed(t, loading_start(a), 1500, 1); // in the check
    const CyclicTriaxialTest& c = *r->test;
    EXPECT_EQ(c.outcome().check_cycles, 2u);
    EXPECT_NE(c.outcome().check_strain, 0.0);
    EXPECT_TRUE(same_cycles(a.cycles(), c.cycles()));
    EXPECT_TRUE(same_rows(a.history(), c.history()));
    EXPECT_EQ(plain.world.state_hash(), r->specimen.world.state_hash());
    EXPECT_EQ(a.outcome().steps, c.outcome().steps);
}

TEST(LoadProgramme, ATableOfTheSemiSineIsTheSemiSineAndItsStartIsReachedOverTheFirstCycle) {
    // 41 points of the haversine from 0 to σ0: linear between them, within σ0 (π/40)²/4 of it.
    LoadProgramme sine;
    sine.amplitude = 50e3;
    std::vector<std::vector<double>> rows;
    for (int k = 0; k <= 40; ++k) rows.push_back({0.05 * k, sine.target(k / 40.0, 1.0)});
    LoadProgramme table;
    table.set_table(rows);
    EXPECT_EQ(table.cyclic_amplitude(), sine.cyclic_amplitude());
    const double bound = 50e3 * std::pow(std::numbers::pi / 40, 2) / 4;
    for (int j = 0; j <= 1000; ++j)
        EXPECT_NEAR(table.target(j / 1000.0, 1.0), sine.target(j / 1000.0, 1.0), bound);
    // A table that starts at 20 kPa starts the first cycle at 0 and is itself from the second.
    for (auto& r : rows) r[1] += 20e3;
    table.set_table(rows);
    EXPECT_EQ(table.target(0.0, 0.0), 0.0);
    EXPECT_NEAR(table.target(0.5, 0.0), 50e3 + 10e3, 1e-9);
    EXPECT_NEAR(table.target(0.5, 1.0), 70e3, 1e-9);
    EXPECT_NEAR(table.target(1.0, 0.0), 20e3, 1e-9);
}

TEST(CyclicTriaxial, TheDeviatorFollowsAUsersTable) {
    // A two-level cycle given as a table (a loading to 40 kPa, a partial unloading to 20 kPa, a
    // reloading to 40 kPa and the unloading to 0, each a haversine of 11 points): the servo
    // tracks it within its tolerance.
    std::vector<std::vector<double>> rows;
    const double levels[] = {0.0, 40e3, 20e3, 40e3, 0.0};
    for (int leg = 0; leg < 4; ++leg)
        for (int k = leg == 0 ? 0 : 1; k <= 10; ++k) {
            const double f = 0.5 * (1 - std::cos(std::numbers::pi * k / 10));
            rows.push_back(
                {0.25 * leg + 0.025 * k, levels[leg] + f * (levels[leg + 1] - levels[leg])});
        }
    CyclicSpec t = semi_sine(0.0, 2);
    t.load.set_table(rows);
    const Outcome r = cyclic(dense(), t);
    ASSERT_EQ(r.cycles.size(), 2u);
    for (const CycleRow& c : r.cycles) {
        std::printf("cycle %llu: q %.4g..%.4g kPa, tracking %.4f\n",
                    static_cast<unsigned long long>(c.cycle), c.q_min / 1e3, c.q_max / 1e3,
                    c.tracking_error);
        EXPECT_LT(c.tracking_error, t.tracking_tolerance);
        EXPECT_NEAR(c.q_max, 40e3, 0.05 * 40e3);
    }
}

TEST(CyclicTriaxial, ACycleTooFastForQuasiStaticLoadingIsWarnedOf) {
    // 0.5 % of axial strain each way in 200 steps: an inertial number far above 1e-3.
    CyclicSpec t = strain_sine(5e-3);
    t.cycles = 1, t.steps_per_cycle = 200, t.rows_per_cycle = 10;
    auto sp = test::small_cylinder_sand();
    CyclicTriaxialTest test(sp.world, sp.container, t);
    test.run();
    ASSERT_EQ(test.cycles().size(), 1u);
    EXPECT_GT(test.cycles()[0].inertial_number, t.inertial_limit);
    bool warned = false;
    for (const std::string& w : test.outcome().warnings)
        warned = warned || w.find("cycle 1 has an inertial number") != std::string::npos;
    EXPECT_TRUE(warned);
}
