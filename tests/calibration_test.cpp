// The calibration's parts against what they must give: the designs' geometry, Morris's effects
// of functions whose derivatives are known, BOBYQA on a bowl, the parabola of the uncertainty,
// curves sampled from a history file, the journal read back bit for bit, and a calibration file's
// errors named before any run. tests/calibration.sh runs whole calibrations.
#include "grainlab/base/errors.hpp"
#include "grainlab/calibrate/calibration_file.hpp"
#include "grainlab/calibrate/design.hpp"
#include "grainlab/calibrate/journal.hpp"
#include "grainlab/calibrate/optimiser.hpp"
#include "grainlab/calibrate/parameters.hpp"
#include "grainlab/calibrate/sensitivity.hpp"
#include "grainlab/calibrate/targets.hpp"
#include "grainlab/calibrate/uncertainty.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>
#include <set>

using namespace grainlab;
using namespace grainlab::calibrate;
namespace fs = std::filesystem;

namespace {
/// A folder of this test's own (ctest runs the tests of this file side by side).
fs::path folder() {
    const fs::path dir = fs::path(::testing::TempDir()) /
                         (std::string("grainlab-calibration-") +
                          ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
    return dir;
}

void write(const fs::path& path, const std::string& text) {
    std::ofstream(path) << text;
}

Target result_target(const char* key, std::optional<double> value) {
    Target t;
    t.name = t.result = key;
    t.value = value;
    return t;
}
} // namespace

TEST(CalibrationDesign, LatinHypercubeHoldsOnePointInEverySliceOfEveryDimension) {
    const std::size_t n = 12, k = 4;
    const std::vector<Point> p = latin_hypercube(n, k, 7);
    ASSERT_EQ(p.size(), n);
    for (std::size_t i = 0; i < k; ++i) {
        std::set<int> slices;
        for (const Point& x : p) {
            ASSERT_GE(x[i], 0.0);
            ASSERT_LT(x[i], 1.0);
            slices.insert(static_cast<int>(x[i] * n));
        }
        EXPECT_EQ(slices.size(), n) << "dimension " << i;
    }
    EXPECT_EQ(latin_hypercube(n, k, 7), p); // one seed, one design
    EXPECT_NE(latin_hypercube(n, k, 8), p);
}

TEST(CalibrationDesign, MorrisTrajectoriesMoveEachCoordinateOnceByDelta) {
    const std::size_t r = 6, k = 3;
    const MorrisDesign d = morris_design(r, k, 4, 3);
    EXPECT_DOUBLE_EQ(d.delta, 4.0 / 6.0); // levels/(2(levels − 1))
    ASSERT_EQ(d.points.size(), r * (k + 1));
    for (std::size_t t = 0; t < r; ++t) {
        std::set<std::size_t> moved;
        for (std::size_t s = 0; s < k; ++s) {
            const Point &a = d.points[t * (k + 1) + s], &b = d.points[t * (k + 1) + s + 1];
            const std::size_t i = d.changed[t * k + s];
            moved.insert(i);
            EXPECT_NEAR(std::abs(b[i] - a[i]), d.delta, 1e-15);
            for (std::size_t j = 0; j < k; ++j) {
                if (j != i) {
                    EXPECT_EQ(a[j], b[j]);
                }
                EXPECT_GE(b[j], 0.0);
                EXPECT_LE(b[j], 1.0 + 1e-15);
            }
        }
        EXPECT_EQ(moved.size(), k);
    }
}

TEST(CalibrationSensitivity, MorrisEffectsAreTheDerivativesOfKnownFunctions) {
    // f = 3 x0 + 0 x1 + x2² (a result whose value is 1: effects in units of f): μ*₀ = 3 with no
    // spread (linear), μ*₁ = 0, and for x2 the mean of |2 x2 + Δ| with a spread (non-linear).
    const std::size_t k = 3, r = 8;
    const MorrisDesign d = morris_design(r, k, 4, 11);
    const std::vector<Target> targets{result_target("f", 1.0)};
    std::vector<std::vector<std::vector<double>>> samples;
    for (const Point& x : d.points) samples.push_back({{3.0 * x[0] + x[2] * x[2]}});
    const auto e = morris_effects(d, k, targets, samples);
    EXPECT_NEAR(e[0][0].mu_star, 3.0, 1e-12);
    EXPECT_NEAR(e[0][0].sigma, 0.0, 1e-12);
    EXPECT_NEAR(e[0][1].mu_star, 0.0, 1e-15);
    double expected = 0.0;
    for (std::size_t t = 0; t < r; ++t)
        for (std::size_t s = 0; s < k; ++s)
            if (d.changed[t * k + s] == 2) {
                const double a = d.points[t * (k + 1) + s][2], b = d.points[t * (k + 1) + s + 1][2];
                expected += std::abs(a + b) / static_cast<double>(r); // (b² − a²)/(b − a)
            }
    EXPECT_NEAR(e[0][2].mu_star, expected, 1e-12);
    EXPECT_GT(e[0][2].sigma, 0.1);
}

TEST(CalibrationSearch, BobyqaFindsTheBottomOfABowlAndStopsAtTheFloor) {
    auto bowl = [](const Point& x) {
        return (x[0] - 0.3) * (x[0] - 0.3) + 4.0 * (x[1] - 0.7) * (x[1] - 0.7);
    };
    Search s;
    s.start = {0.8, 0.2};
    s.evaluations = 60;
    s.step_tolerance = 1e-6;
    const SearchResult r = minimise(bowl, s);
    EXPECT_NEAR(r.best[0], 0.3, 1e-3);
    EXPECT_NEAR(r.best[1], 0.7, 1e-3);
    EXPECT_LE(r.evaluations, 60);
    // With a floor it stops at the first point at or below it.
    s.floor = 0.05;
    const SearchResult f = minimise(bowl, s);
    EXPECT_LE(f.objective, 0.05);
    EXPECT_LT(f.evaluations, r.evaluations);
    EXPECT_EQ(f.stopped, "the misfit reached the noise floor");
    // An exception from the objective (an interrupt) ends the search and comes out of it.
    struct Stop {};
    int calls = 0;
    EXPECT_THROW(minimise(
                     [&](const Point& x) {
                         if (++calls == 3) throw Stop{};
                         return bowl(x);
                     },
                     s),
                 Stop);
}

TEST(CalibrationSearch, SeveralStartsFarApartReachTheDeeperOfTwoBasins) {
    // Two bowls: a shallow one around (0.2, 0.7) (bottom 0.05) and the deep one around
    // (0.8, 0.2) (bottom 0): a design whose best point lies in the shallow bowl sends one search
    // there; the second start, the best point at least 0.25 away, reaches the deep one.
    auto wells = [](const Point& x) {
        const double a = (x[0] - 0.2) * (x[0] - 0.2) + (x[1] - 0.7) * (x[1] - 0.7);
        const double b = (x[0] - 0.8) * (x[0] - 0.8) + (x[1] - 0.2) * (x[1] - 0.2);
        return std::min(0.05 + 4.0 * a, 4.0 * b);
    };
    const std::vector<Point> design{{0.25, 0.65}, {0.3, 0.6}, {0.5, 0.5}, {0.6, 0.3}, {0.9, 0.9}};
    std::vector<double> values;
    for (const Point& p : design) values.push_back(wells(p));
    values[2] = std::numeric_limits<double>::infinity(); // a failed run never starts a search
    // (0.3, 0.6) is the second best but within 0.25 of the first: (0.6, 0.3) is the next start.
    EXPECT_EQ(search_starts(design, values, 2, 0.25), (std::vector<std::size_t>{0, 3}));
    EXPECT_EQ(search_starts(design, values, 1, 0.25), (std::vector<std::size_t>{0}));
    EXPECT_EQ(search_starts(design, values, 9, 0.25), (std::vector<std::size_t>{0, 3, 4}));
    Search s;
    s.evaluations = 60;
    s.start = design[0];
    const SearchResult shallow = minimise(wells, s);
    s.start = design[3];
    const SearchResult deep = minimise(wells, s);
    EXPECT_NEAR(shallow.objective, 0.05, 1e-6);
    EXPECT_NEAR(deep.best[0], 0.8, 1e-3);
    EXPECT_NEAR(deep.best[1], 0.2, 1e-3);
    EXPECT_LT(deep.objective, 1e-6);
}

TEST(CalibrationUncertainty, TheParabolaThroughTheProbesGivesTheHalfWidth) {
    // J = 0.01 + 2 (δ − 0.01)²: curvature 4; J rises by 0.02 within ±√(2·0.02/4) = ±0.1 of the
    // lowest point, whatever the probes' offsets.
    auto j = [](double d) { return 0.01 + 2.0 * (d - 0.01) * (d - 0.01); };
    for (const auto& [a, b] : {std::pair{0.05, -0.05}, std::pair{0.05, 0.1}}) {
        const auto w = half_width(j(0.0), {a, j(a)}, {b, j(b)}, 0.02);
        ASSERT_TRUE(w);
        EXPECT_NEAR(*w, 0.1, 1e-12);
    }
    // Probes that do not rise above the noise do not identify; a hollow curvature does not
    // either; a sharp minimum does.
    EXPECT_FALSE(identifiable(j(0.0), {0.05, j(0.05)}, {-0.05, j(-0.05)}, 0.02));
    EXPECT_FALSE(half_width(1.0, {0.05, 0.9}, {-0.05, 0.95}, 0.01));
    EXPECT_TRUE(identifiable(0.0, {0.05, 0.5}, {-0.05, 0.5}, 0.01));
    EXPECT_EQ(probe_offsets(0.5, 0.05), (std::pair{0.05, -0.05}));
    EXPECT_EQ(probe_offsets(0.98, 0.05), (std::pair{-0.05, -0.1}));
    EXPECT_EQ(probe_offsets(0.01, 0.05), (std::pair{0.05, 0.1}));
}

TEST(CalibrationParameters, RangesMapTheUnitIntervalLinearlyOrByTheLogarithm) {
    Parameter e{"material.emod", "MPa", 20.0, 200.0, true, Scenario::run};
    EXPECT_DOUBLE_EQ(e.value(0.0), 20.0);
    EXPECT_NEAR(e.value(0.5), std::sqrt(20.0 * 200.0), 1e-12);
    EXPECT_NEAR(e.coordinate(e.value(0.3)), 0.3, 1e-14);
    Parameter f{"material.friction", "", 0.1, 0.8, false, Scenario::run};
    EXPECT_DOUBLE_EQ(f.value(0.5), 0.45);
    const std::vector<Tie> ties{{"material.ks", 0, 0.5}};
    EXPECT_EQ(
        settings({e, f}, ties, {0.0, 1.0}, Scenario::run),
        (std::vector<std::string>{"material.emod=20 MPa", "material.friction=0.80000000000000004",
                                  "material.ks=10 MPa"}));
    EXPECT_TRUE(settings({e, f}, ties, {0.0, 1.0}, Scenario::preparation).empty());
}

TEST(CalibrationTargets, CurvesAreSampledOnTheLastStageAndComparedByTheirRange) {
    const fs::path dir = folder();
    // Consolidation rows first (their strain 0), then the shearing: q = 1000 ε_a/0.01 Pa.
    write(dir / "history.csv", "stage,axial_strain [-],q [Pa]\n"
                               "consolidation,0,5\n"
                               "consolidation,0,6\n"
                               "shear,0,0\n"
                               "shear,0.01,1000\n"
                               "shear,0.02,2000\n"
                               "shear,0.0299999,2999.99\n");
    write(dir / "summary.json", "{\"test\": \"triaxial\", \"peak_q_Pa\": 2999.99}\n");
    write(dir / "lab.csv", "axial_strain [%],q [kPa]\n0.5,0.4\n1.5,1.6\n3,3\n4,4\n");
    Target t;
    t.curve = io::read_lab_curve((dir / "lab.csv").string(), {"axial_strain", "q"});
    t.name = "lab.csv";
    t.x_lo = 0.0, t.x_hi = 0.035; // the point at 4 % is left out
    const std::vector<double> m = sample(t, dir);
    ASSERT_EQ(m.size(), 3u);
    EXPECT_NEAR(m[0], 500.0, 1e-9);
    EXPECT_NEAR(m[1], 1500.0, 1e-9);
    EXPECT_NEAR(m[2], 3000.0, 1e-6); // beyond the last row by less than a row: extrapolated
    EXPECT_EQ(t.reference(), (std::vector<double>{400.0, 1600.0, 3000.0}));
    // Errors (−100, +100, 0) over the laboratory range 2600: RMS √(2/3)·100/2600.
    EXPECT_NEAR(error(t, m, t.reference()), std::sqrt(2.0 / 3.0) * 100.0 / 2600.0, 1e-9);
    // A point the run did not reach is an error of the whole range; one neither reached, none.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_NEAR(error(t, {400.0, 1600.0, nan}, t.reference()), std::sqrt(1.0 / 3.0), 1e-12);
    EXPECT_EQ(error(t, {400.0, 1600.0, nan}, {400.0, 1600.0, nan}), 0.0);
    t.x_hi = 0.05;
    EXPECT_TRUE(std::isnan(sample(t, dir)[3])); // 4 %: beyond the run by more than a row
    const Target peak = result_target("peak_q_Pa", 3000.0);
    EXPECT_EQ(sample(peak, dir), (std::vector<double>{2999.99}));
    EXPECT_NEAR(error(peak, {2999.99}, peak.reference()), 0.01 / 3000.0, 1e-15);
    EXPECT_TRUE(std::isnan(sample(result_target("E50_Pa", 1.0), dir)[0]));
    EXPECT_EQ(summary_numbers(dir), (std::vector<std::string>{"peak_q_Pa"}));
    // The objective weights the squared errors.
    Target a = peak, b = peak;
    a.weight = 1.0, b.weight = 3.0;
    EXPECT_NEAR(objective({a, b}, {0.2, 0.1}), (0.04 + 3.0 * 0.01) / 4.0, 1e-15);
}

TEST(CalibrationJournal, EntriesComeBackBitForBitAndATornLineIsIgnored) {
    const fs::path path = folder() / "journal.jsonl";
    fs::remove(path);
    Evaluation e;
    e.u = {0.1, 1.0 / 3.0, std::nextafter(0.5, 1.0)};
    e.specimen = 1, e.role = "design", e.run = 7, e.ok = true, e.wall_s = 2.5;
    e.samples = {{1.0 / 7.0, std::numeric_limits<double>::quiet_NaN()}, {123456.789}};
    {
        Journal j(path, "abc", false);
        j.append(e);
    }
    std::ofstream(path, std::ios::app) << "{\"run\": 8, \"u\": [0.2"; // killed mid-write
    const Journal j(path, "abc", false);
    ASSERT_EQ(j.entries().size(), 1u);
    EXPECT_EQ(j.torn(), 1u);
    const Evaluation& r = j.entries()[0];
    EXPECT_TRUE(same_point(r, e.u, 1));
    EXPECT_FALSE(same_point(r, e.u, 0));
    EXPECT_EQ(r.samples[0][0], e.samples[0][0]);
    EXPECT_TRUE(std::isnan(r.samples[0][1]));
    EXPECT_EQ(r.samples[1], e.samples[1]);
    EXPECT_EQ(r.run, 7);
    EXPECT_EQ(r.role, "design");
    try {
        Journal other(path, "def", false);
        ADD_FAILURE() << "a journal of another calibration was taken";
    } catch (const SetupError& err) {
        EXPECT_NE(std::string(err.what()).find("belongs to another calibration"), std::string::npos)
            << err.what();
    }
    EXPECT_TRUE(Journal(path, "def", true).entries().empty()); // --overwrite
    EXPECT_EQ(fingerprint("grainlab"), fingerprint("grainlab"));
    EXPECT_NE(fingerprint("grainlab"), fingerprint("grainlab "));
}

TEST(CalibrationFile, ErrorsNameTheFileTheKeyAndWhatIsAcceptedBeforeAnyRun) {
    const fs::path dir = folder();
    // A run scenario of a saved specimen: the reader needs one to exist.
    const std::string source = GRAINLAB_SOURCE_DIR;
    write(dir / "lab.csv", "axial_strain [%],q [kPa]\n1,50\n2,80\n");
    write(dir / "triaxial.toml", "[specimen]\nprepare = \"" + source +
                                     "/examples/calibration/sand-small.toml\"\n"
                                     "[test]\ntype = \"triaxial\"\nconfining = \"100 kPa\"\n");
    const std::string good = "[calibration]\nscenario = \"triaxial.toml\"\n"
                             "[[parameter]]\nkey = \"material.friction\"\nrange = [0.2, 0.8]\n"
                             "[[target]]\ncurve = \"lab.csv\"\n";
    auto error_of = [&](const std::string& text, bool sensitivity = false) {
        write(dir / "calibration.toml", text);
        try {
            read_calibration((dir / "calibration.toml").string(), sensitivity);
        } catch (const SetupError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    auto has = [](const std::string& msg, const char* part) {
        EXPECT_NE(msg.find(part), std::string::npos) << msg;
    };
    EXPECT_EQ(error_of(good), "(no error)");
    write(dir / "calibration.toml", good);
    const Calibration c = read_calibration((dir / "calibration.toml").string(), false);
    EXPECT_EQ(c.design, 4);       // 2k + 2
    EXPECT_EQ(c.fixed_runs(), 4); // the noise's two, two probes
    // 40 − 4 − 4 = 32 runs for the searches, 8 (6k + 2) at least for each: as many as workers.
    EXPECT_EQ(c.search_count(1), 1);
    EXPECT_EQ(c.search_count(3), 3);
    EXPECT_EQ(c.search_count(16), 4);
    EXPECT_EQ(c.noise, Calibration::Noise::specimen);
    EXPECT_EQ(c.targets[0].reference(), (std::vector<double>{50e3, 80e3}));
    auto with = [&](const std::string& from, const std::string& to) {
        std::string s = good;
        s.replace(s.find(from), from.size(), to);
        return s;
    };
    // The journal's fingerprint: a larger budget, a comment, more searches or another weight
    // continue it; another range or another part of a curve does not.
    auto fingerprint_of = [&](const std::string& text) {
        write(dir / "calibration.toml", text);
        return read_calibration((dir / "calibration.toml").string(), false).fingerprint;
    };
    EXPECT_EQ(fingerprint_of(good),
              fingerprint_of(with("scenario = \"triaxial.toml\"",
                                  "scenario = \"triaxial.toml\" # the lab's\nruns = 60\n"
                                  "searches = 2\nworkers = 3")));
    EXPECT_NE(fingerprint_of(good), fingerprint_of(with("[0.2, 0.8]", "[0.2, 0.7]")));
    EXPECT_EQ(fingerprint_of(good),
              fingerprint_of(with("curve = \"lab.csv\"", "curve = \"lab.csv\"\nweight = 2")));
    EXPECT_NE(
        fingerprint_of(good),
        fingerprint_of(with("curve = \"lab.csv\"", "curve = \"lab.csv\"\nx_range = [0, 0.015]")));
    has(error_of(with("triaxial.toml", "none.toml")), "calibration.scenario: no such file");
    has(error_of(with("range = [0.2, 0.8]", "range = [0.8, 0.2]")),
        "range: the low end must be below the high end");
    has(error_of(with("range = [0.2, 0.8]", "range = [0.2, 80]")),
        "at 80 (a key of the run scenario");
    has(error_of(with("range = [0.2, 0.8]", "range = [\"10 MPa\", \"1 GPa\"]")),
        "both ends in one unit");
    has(error_of(with("material.friction\"\nrange = [0.2, 0.8]",
                      "material.emod\"\nrange = [\"0 MPa\", \"10 MPa\"]\nscale = \"log\"")),
        "a logarithmic range must be above zero");
    has(error_of(with("material.friction", "material.frction")), "frction");
    has(error_of(with("curve = \"lab.csv\"", "curve = \"lab.csv\"\nresult = \"peak_q_Pa\"")),
        "give exactly one of curve");
    has(error_of(with("curve = \"lab.csv\"", "result = \"peak_q_Pa\"")),
        "value: required for a calibration");
    EXPECT_EQ(error_of(with("curve = \"lab.csv\"", "result = \"peak_q_Pa\""), true), "(no error)");
    has(error_of(with("curve = \"lab.csv\"", "curve = \"lab.csv\"\nx_range = [\"5 %\", \"6 %\"]")),
        "no point of lab.csv lies in it");
    has(error_of(with("curve = \"lab.csv\"", "curve = \"lab.csv\"\ntest = 2")),
        "test: = 2; accepted range: [1, 1]");
    has(error_of(with("scenario = \"triaxial.toml\"", "scenario = \"triaxial.toml\"\nruns = 5")),
        "give at least");
    has(error_of(with("[[target]]", "[[targets]]")), "targets");
    has(error_of(with("scenario = \"triaxial.toml\"", "scenario = \"triaxial.toml\"\nset = \"x\"")),
        "calibration.set: must be a list of overrides");
    has(error_of(with("scenario = \"triaxial.toml\"",
                      "scenario = \"triaxial.toml\"\nset = [\"test.confining=-5 kPa\"]")),
        "test.confining");
    has(error_of(with("key = \"material.friction\"\nrange = [0.2, 0.8]",
                      "key = \"material.ks\"\nfollows = \"material.kn\"")),
        "\"material.kn\" is not a varied parameter's key");
}
