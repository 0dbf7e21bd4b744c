// The laboratory summary on synthetic curves whose answers are known in closed form, and the
// spacing of the progress lines.
#include "grainlab/lab/plausibility.hpp"
#include "grainlab/lab/progress.hpp"
#include "grainlab/lab/triaxial/summary.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace grainlab::lab;

namespace {
constexpr double deg = std::numbers::pi / 180.0;

/// q = E ε up to the peak at 2 %, then constant; σ3 = 100 kPa; ε_v = 0.5 ε_a − 10 ε_a²
/// (contraction, then dilation: dε_v/dε_a = 0.5 − 20 ε_a).
std::vector<HistoryRow> curve(double modulus) {
    std::vector<HistoryRow> h;
    for (int k = 0; k <= 100; ++k) {
        HistoryRow r;
        r.stage = "shear";
        r.axial_strain = 0.001 * k;
        r.q = modulus * std::fmin(r.axial_strain, 0.02);
        r.sigma3 = 100e3;
        r.sigma1 = r.sigma3 + r.q;
        r.volumetric_strain = 0.5 * r.axial_strain - 10 * r.axial_strain * r.axial_strain;
        h.push_back(r);
    }
    return h;
}
} // namespace

TEST(Summary, PeakModuliFrictionAndDilatancyOfAKnownCurve) {
    const auto h = curve(10e6); // peak q = 200 kPa at 2 %
    const TriaxialSummary s = summarise(h, TriaxialSpec{}, TriaxialOutcome{});
    EXPECT_NEAR(s.peak_q, 200e3, 1e-6);
    EXPECT_NEAR(s.strain_at_peak, 0.02, 1e-12);
    EXPECT_NEAR(s.residual_q, 200e3, 1e-6);
    EXPECT_NEAR(s.e50, 10e6, 1.0);             // linear branch: E50 = E
    EXPECT_NEAR(s.initial_modulus, 10e6, 1.0); // and so is the tangent
    EXPECT_NEAR(s.friction_peak_deg, std::asin(200.0 / 400.0) / deg, 1e-9); // 30°
    // At ε_a = 0.1 − 0.01 (the last full window) dε_v/dε_a = 0.5 − 20·0.09 = −1.3.
    const double slope = -1.3;
    EXPECT_NEAR(s.max_dilatancy_deg, std::asin(-slope / (2 - slope)) / deg, 1e-6);
}

TEST(Summary, AResidualNeedsTheTestToGoOnPastItsPeak) {
    // Peak at 2 %: to 3 % the test has no residual (1 % past the peak, the window is 2 %); to
    // 4 % it has one. A test that hardens to 15 % has one at its end (ASTM D7181).
    auto h = curve(10e6);
    const auto to = [&](double end) {
        std::vector<HistoryRow> cut;
        for (const HistoryRow& r : h)
            if (r.axial_strain <= end + 1e-12) cut.push_back(r);
        return summarise(cut, TriaxialSpec{}, TriaxialOutcome{});
    };
    EXPECT_TRUE(std::isnan(to(0.03).residual_q));
    EXPECT_TRUE(std::isnan(to(0.03).friction_residual_deg));
    EXPECT_NEAR(to(0.04).residual_q, 200e3, 1e-6);
    std::vector<HistoryRow> hardening;
    for (int k = 0; k <= 150; ++k) {
        HistoryRow r = h[0];
        r.axial_strain = 0.001 * k;
        r.q = 1e6 * r.axial_strain; // its largest q at its end
        r.sigma1 = r.sigma3 + r.q;
        hardening.push_back(r);
    }
    EXPECT_NEAR(summarise(hardening, TriaxialSpec{}, TriaxialOutcome{}).residual_q, 140e3, 1e3);
}

TEST(Summary, MohrCoulombFitRecoversFrictionAndCohesion) {
    // Peak states on the envelope φ′ = 35°, c′ = 20 kPa: σ1 = σ3 tan²(45 + φ/2) + 2c tan(45 + φ/2)
    const double phi = 35 * deg, c = 20e3, kp = std::tan(std::numbers::pi / 4 + phi / 2);
    std::vector<TriaxialSummary> tests;
    for (double s3 : {100e3, 200e3, 300e3}) {
        TriaxialSummary t;
        t.sigma3_peak = s3;
        t.sigma1_peak = s3 * kp * kp + 2 * c * kp;
        tests.push_back(t);
    }
    const MohrCoulomb mc = fit_mohr_coulomb(tests);
    EXPECT_NEAR(mc.friction_deg, 35.0, 1e-9);
    EXPECT_NEAR(mc.cohesion, 20e3, 1e-6);
    EXPECT_NEAR(mc.r2, 1.0, 1e-12);
}

TEST(Plausibility, APeakFrictionAngleNoSoilShowsIsWarnedOf) {
    // Sands and gravels peak between about 30° and 55° (Bolton 1986); outside [15°, 60°] a
    // result says more of the micro-parameters than of a soil.
    EXPECT_FALSE(grainlab::lab::implausible_peak_friction(35.0));
    EXPECT_FALSE(grainlab::lab::implausible_peak_friction(55.0));
    const auto high = grainlab::lab::implausible_peak_friction(72.8);
    ASSERT_TRUE(high);
    EXPECT_NE(high->find("72.8°"), std::string::npos);
    EXPECT_TRUE(grainlab::lab::implausible_peak_friction(10.0));
}

TEST(Progress, LinesComeEveryTwoSecondsAtFirstThenEveryThirtiethOfTheRun) {
    EXPECT_EQ(progress_interval_ms(10'000, 2000), 2000);       // 10 s in
    EXPECT_EQ(progress_interval_ms(3'600'000, 2000), 120'000); // an hour in: every 2 minutes
    EXPECT_EQ(progress_interval_ms(60'000, 10'000), 10'000);   // a floor of its own
}

TEST(Plausibility, AStressBelowAKilopascalIsWarnedOf) {
    // confining = 100 is 100 Pa: a unit forgotten, most likely.
    const auto w = implausible_stress("test.confining", 100.0);
    ASSERT_TRUE(w);
    EXPECT_NE(w->find("test.confining = 100 Pa is below 1 kPa"), std::string::npos) << *w;
    EXPECT_FALSE(implausible_stress("test.confining", 100e3));
}
