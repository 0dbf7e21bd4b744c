// Every scenario error names the file, the key and the accepted range, before any work; so do
// the errors of a laboratory curve (grainlab report --lab) and of a packing file.
#include "grainlab/base/csv_cells.hpp"
#include "grainlab/base/errors.hpp"
#include "grainlab/io/lab_curve.hpp"
#include "grainlab/io/packing.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/io/toml_reader.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using namespace grainlab;

namespace {
const char* base = R"(
[container]
shape = "cylinder"
diameter = "100 mm"
height = "200 mm"
[gradation]
ranges = [["20 mm", "10 mm", 50], ["10 mm", "5 mm", 50]]
[preparation]
porosity = 0.4
)";

std::string write(const std::string& text) {
    // One file per test: ctest runs the tests of this file side by side.
    const std::string path = ::testing::TempDir() + "grainlab-scenario-" +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name() +
                             ".toml";
    std::ofstream(path) << text;
    return path;
}

/// The message of the SetupError thrown by reading the scenario.
std::string error_of(const std::string& text) {
    try {
        io::plan_prepare(io::read_prepare_scenario(write(text)));
    } catch (const grainlab::SetupError& e) {
        return e.what();
    }
    return "(no error)";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
    s.replace(s.find(from), from.size(), to);
    return s;
}
} // namespace

TEST(Scenario, ValidFileIsReadWithUnits) {
    const auto s = io::read_prepare_scenario(write(base));
    EXPECT_DOUBLE_EQ(s.container.diameter, 0.1);
    EXPECT_EQ(s.gradation.ranges().size(), 2u);
    EXPECT_DOUBLE_EQ(s.gradation.d_max(), 0.02);
    EXPECT_DOUBLE_EQ(s.prep.porosity, 0.4);
}

TEST(Scenario, PercentagesMustSumTo100) {
    const auto m = error_of(replace(base, "50]]", "45]]"));
    EXPECT_NE(m.find("gradation.ranges"), std::string::npos) << m;
    EXPECT_NE(m.find("sum to 95.00"), std::string::npos) << m;
    EXPECT_NE(m.find("100 ± 0.5"), std::string::npos) << m;
}

TEST(Scenario, OverlappingAndInvertedRangesAreErrors) {
    auto m = error_of(replace(base, "[\"10 mm\", \"5 mm\", 50]", "[\"15 mm\", \"5 mm\", 50]"));
    EXPECT_NE(m.find("overlap"), std::string::npos) << m;
    m = error_of(replace(base, "[\"10 mm\", \"5 mm\", 50]", "[\"5 mm\", \"10 mm\", 50]"));
    EXPECT_NE(m.find("gradation.ranges[1]"), std::string::npos) << m;
    EXPECT_NE(m.find("[coarse, fine, mass %]"), std::string::npos) << m;
}

TEST(Scenario, BadValuesNameKeyAndRange) {
    auto m = error_of(replace(base, "porosity = 0.4", "porosity = 1.4"));
    EXPECT_NE(m.find("preparation.porosity"), std::string::npos) << m;
    EXPECT_NE(m.find("accepted range: (0, 1)"), std::string::npos) << m;
    m = error_of(replace(base, "\"100 mm\"", "\"100 kPa\""));
    EXPECT_NE(m.find("container.diameter"), std::string::npos) << m;
    EXPECT_NE(m.find("accepted: m, cm, mm"), std::string::npos) << m;
    m = error_of(replace(base, "porosity = 0.4", "porosty = 0.4"));
    EXPECT_NE(m.find("did you mean 'porosity'"), std::string::npos) << m;
    m = error_of(replace(base, "height = \"200 mm\"", "height = \"200 mm"));
    EXPECT_NE(m.find("BadValuesNameKeyAndRange.toml:"), std::string::npos) << m; // line:column
}

TEST(Scenario, UnreachablePorosityIsAnErrorWithTheRangeAndReason) {
    const auto m = error_of(replace(base, "porosity = 0.4", "porosity = 0.12"));
    EXPECT_NE(m.find("preparation.porosity = 0.12"), std::string::npos) << m;
    EXPECT_NE(m.find("reachable range about ["), std::string::npos) << m;
    EXPECT_NE(m.find("2-D"), std::string::npos) << m;
}

TEST(Scenario, ParticleLargerThanContainerAndMemoryBudget) {
    auto m = error_of(replace(base, "diameter = \"100 mm\"", "diameter = \"15 mm\""));
    EXPECT_NE(m.find("does not fit the container"), std::string::npos) << m;
    m = error_of(std::string("[specimen]\nmemory_budget = \"2 MiB\"\n") + base);
    EXPECT_NE(m.find("specimen.memory_budget"), std::string::npos) << m;
    EXPECT_NE(m.find("particles"), std::string::npos) << m;
}

TEST(Scenario, NestingDeeperThanAnyScenarioNeedsIsRefusedBeforeParsing) {
    // Deep enough to overflow the parser's stack if it were parsed.
    std::string header = "[a";
    for (int k = 0; k < 50000; ++k) header += ".a";
    std::string e = error_of(std::string(base) + header + "]\n");
    EXPECT_NE(e.find(":10: nested more than 64 levels deep"), std::string::npos) << e;
    e = error_of(std::string(base) + "x = " + std::string(50000, '[') + std::string(50000, ']'));
    EXPECT_NE(e.find(":10: nested more than 64 levels deep"), std::string::npos) << e;
    // Strings, comments and decimal points do not count.
    e = error_of(std::string(base) + "# " + std::string(100, '[') + "\n[specimen]\noutput = \"" +
                 std::string(100, '.') + "\"\n");
    EXPECT_EQ(e.find("nested"), std::string::npos) << e;
}

TEST(Scenario, AFolderOrAMissingFileIsRefusedNamingIt) {
    const std::string dir = ::testing::TempDir() + "grainlab-scenario-folder.toml";
    std::filesystem::create_directories(dir);
    try {
        io::read_prepare_scenario(dir);
        ADD_FAILURE() << "a folder was read as a scenario";
    } catch (const grainlab::SetupError& e) {
        EXPECT_NE(std::string(e.what()).find(
                      dir + ": a folder, not a regular file (a TOML file is expected)"),
                  std::string::npos)
            << e.what();
    }
    std::filesystem::remove_all(dir);
}

TEST(Scenario, ClumpKeysAreCheckedLikeEveryOther) {
    const std::string clumps =
        std::string(base) + "[clumps]\nfrom = \"10 mm\"\n[[clumps.template]]\n";
    const std::string axes = "axes = [\"30 mm\", \"20 mm\", \"12 mm\"]\n";
    std::string e = error_of(clumps + "polyhedron = \"hexahedron\"\n" + axes + "fracton = 1\n");
    EXPECT_NE(e.find("clumps.template[0].fracton"), std::string::npos) << e;
    EXPECT_NE(e.find("did you mean 'fraction'"), std::string::npos) << e;
    e = error_of(clumps + "polyhedron = \"hexahedron\"\n");
    EXPECT_NE(e.find("clumps.template[0].axes: is required"), std::string::npos) << e;
    e = error_of(clumps + "stl = \"stone.stl\"\n" + axes);
    EXPECT_NE(e.find("clumps.template[0].axes: is used with a polyhedron only"), std::string::npos)
        << e;
    e = error_of(clumps + axes);
    EXPECT_NE(e.find("clumps.template[0].stl: give either stl"), std::string::npos) << e;
}

TEST(Quantity, TextSplitsIntoANumberAndATrimmedUnit) {
    const io::QuantityText q = io::split_quantity(" +20 MPa ");
    EXPECT_EQ(q.error, std::errc{});
    EXPECT_EQ(q.value, 20.0);
    EXPECT_EQ(q.unit, "MPa");
    EXPECT_EQ(io::split_quantity("0.3").unit, "");
    EXPECT_EQ(io::split_quantity("MPa").error, std::errc::invalid_argument);
    EXPECT_EQ(io::split_quantity("inf kPa").error, std::errc::invalid_argument);
    EXPECT_EQ(io::split_quantity("1e999 kPa").error, std::errc::result_out_of_range);
}

TEST(CsvCells, SplitAtCommasTrimmedWithTheHeadersNamesAndUnits) {
    EXPECT_EQ(csv_cells(" a , b,c\r"), (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_EQ(csv_cells("a,"), (std::vector<std::string>{"a", ""}));
    EXPECT_EQ(column_name("q [kPa]"), "q");
    EXPECT_EQ(column_unit("q [kPa]"), "kPa");
    EXPECT_EQ(column_name("porosity"), "porosity");
    EXPECT_EQ(column_unit("porosity"), "");
}

TEST(LabCurve, IsReadInSIUnitsAndItsErrorsNameTheFileTheLineAndWhatIsAccepted) {
    // A laboratory curve for grainlab report --lab: history columns with their units.
    const std::vector<std::string> known{"axial_strain", "q", "volumetric_strain"};
    const std::string path = write("axial_strain [%], q [kPa],volumetric_strain\n"
                                   "0,0,0\n"
                                   "1.5, 120.5,-0.002\n\n");
    const io::LabCurve c = io::read_lab_curve(path, known);
    ASSERT_EQ(c.columns, known);
    EXPECT_EQ(c.values[0], (std::vector<double>{0.0, 0.015}));
    EXPECT_EQ(c.values[1], (std::vector<double>{0.0, 120.5e3}));
    EXPECT_EQ(c.values[2], (std::vector<double>{0.0, -0.002}));
    const std::string json = io::lab_curves_json({c});
    EXPECT_NE(json.find("\"q\": [0,120500]"), std::string::npos) << json;
    auto error_of = [&](const std::string& text) {
        try {
            io::read_lab_curve(write(text), known);
        } catch (const SetupError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    auto has = [](const std::string& msg, const char* part) {
        EXPECT_NE(msg.find(part), std::string::npos) << msg;
    };
    has(error_of("axial_strain [%],deviator [kPa]\n0,0\n"),
        "line 1: \"deviator\" is not a history");
    has(error_of("axial_strain [%],q [psi]\n0,0\n"), "unit \"psi\" is not known");
    has(error_of("axial_strain [%],q [kPa]\n0,0\n1\n"), "line 3: 1 cells, the header names 2");
    has(error_of("axial_strain [%],q [kPa]\n0,zero\n"), "line 2: \"zero\" is not a number");
    has(error_of("axial_strain [%],q [kPa]\n"), "no rows of numbers");
}

// A packing written (the benchmark's, grainlab-bench --make-packing) reads back as it was: 13
// significant digits, its box, plain or gzip-compressed; a malformed line names file and line.
TEST(PackingFile, WrittenAndReadBackWithItsBox) {
    io::Packing p;
    p.spheres = {{{0.1, 0.2, 0.3}, 2e-3}, {{1.0 / 3.0, 2.0 / 7.0, 0.123456789012345}, 2.5e-3}};
    p.box = std::pair{math::Vec3{0, 0, 0}, math::Vec3{0.252, 0.252, 0.19355}};
    for (const char* name : {"packing.xyzr", "packing.xyzr.gz"}) {
        const std::string path = ::testing::TempDir() + "grainlab-" + name;
        io::write_packing(path, p, "made by a test");
        const io::Packing back = io::read_packing(path);
        ASSERT_EQ(back.spheres.size(), 2u) << name;
        for (std::size_t k = 0; k < 2; ++k) {
            EXPECT_NEAR(back.spheres[k].radius, p.spheres[k].radius, 1e-12 * p.spheres[k].radius);
            EXPECT_NEAR(back.spheres[k].centre.x, p.spheres[k].centre.x, 1e-12);
            EXPECT_NEAR(back.spheres[k].centre.z, p.spheres[k].centre.z, 1e-12);
        }
        ASSERT_TRUE(back.box.has_value()) << name;
        EXPECT_NEAR(back.box->second.z, 0.19355, 1e-12);
    }
    const std::string bad = write("# x y z r (m)\n0 0 0 0.001\n0 0 one 0.001\n");
    try {
        io::read_packing(bad);
        FAIL() << "a malformed line was read";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(bad + ":3: expected four numbers"), std::string::npos)
            << e.what();
    }
}
