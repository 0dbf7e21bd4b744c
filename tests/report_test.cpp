// report.html from a run folder (docs/output.md): what it embeds, its errors, and the rose of
// contact normals it draws. The page itself is checked in headless Chromium by the report_page
// test.

#include "grainlab/base/errors.hpp"
#include "grainlab/report/report.hpp"
#include "grainlab/report/rose.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>
#include <unistd.h>
#include <vector>

using namespace grainlab;
namespace fs = std::filesystem;

namespace {

fs::path run_folder(const char* name) {
    const fs::path d =
        fs::temp_directory_path() / fmt::format("grainlab-report-{}-{}", name, ::getpid());
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

void write(const fs::path& p, const std::string& text) {
    std::ofstream(p) << text;
}

/// A two-row history with the columns the page reads, units in the header as history.csv has.
const char* history = "stage,time [s],axial_strain [-],q [Pa]\n"
                      "consolidation,0.1,0,0\n"
                      "shear,0.2,0.001,nan\n";

std::string data_block(const std::string& html) {
    const std::string open = "<script id=\"grainlab-data\" type=\"application/json\">";
    const auto a = html.find(open), b = html.find("</script>", a);
    EXPECT_NE(a, std::string::npos);
    return html.substr(a + open.size(), b - a - open.size());
}

} // namespace

TEST(Report, EmbedsTheRunsDataWithUnitsStrippedAndNoScriptBreak) {
    const fs::path d = run_folder("one");
    write(d / "history.csv", history);
    write(d / "summary.json", "{\"test\": \"triaxial\", \"peak_q_Pa\": 123}\n");
    write(d / "scenario.toml", "# a comment with </script> in it\n[test]\n");
    const std::string html = report::report_html(d);
    const std::string data = data_block(html);
    EXPECT_NE(data.find("\"axial_strain\": [0,0.001]"), std::string::npos) << data;
    EXPECT_NE(data.find("\"q\": [0,null]"), std::string::npos) << data; // JSON has no NaN
    EXPECT_NE(data.find("\"stage\": [\"consolidation\",\"shear\"]"), std::string::npos);
    EXPECT_NE(data.find("\"peak_q_Pa\": 123"), std::string::npos);
    EXPECT_NE(data.find("\"snapshots\": []"), std::string::npos); // none written
    EXPECT_NE(data.find("\\u003c/script> in it"), std::string::npos);
    EXPECT_EQ(data.find("</"), std::string::npos);
    EXPECT_NE(html.find(report::page_script()), std::string::npos);
    EXPECT_GT(report::page_script().size(), 100000u); // chart.js and three.js are bundled in
    fs::remove_all(d);
}

TEST(Report, SeveralPressuresAreOrderedByTheirValue) {
    const fs::path d = run_folder("several");
    for (const char* p : {"1000kPa", "50kPa", "200kPa"}) {
        fs::create_directories(d / p);
        write(d / p / "history.csv", history);
        write(d / p / "summary.json", "{}");
    }
    write(d / "summary.json", "{\"mohr_coulomb_peak\": {}}");
    const std::string data = data_block(report::report_html(d));
    const auto a = data.find("\"name\": \"50kPa\""), b = data.find("\"name\": \"200kPa\""),
               c = data.find("\"name\": \"1000kPa\"");
    ASSERT_NE(c, std::string::npos);
    EXPECT_LT(a, b);
    EXPECT_LT(b, c);
    fs::remove_all(d);
}

TEST(Report, ErrorsNameTheFolderAndTheFile) {
    const fs::path d = run_folder("bad");
    try {
        report::report_html(d);
        ADD_FAILURE() << "no error";
    } catch (const grainlab::SetupError& e) {
        EXPECT_NE(std::string(e.what()).find(d.string() + ": not a run folder (no history.csv"),
                  std::string::npos)
            << e.what();
    }
    write(d / "history.csv", "time,q\n1,2\n");
    write(d / "summary.json", "{}");
    try {
        report::report_html(d);
        ADD_FAILURE() << "no error";
    } catch (const grainlab::SetupError& e) {
        EXPECT_NE(std::string(e.what()).find(
                      "history.csv: not a lab test's history (its first column is not stage)"),
                  std::string::npos)
            << e.what();
    }
    fs::remove_all(d);
}

TEST(NormalRose, NormalsSpreadEvenlyGiveOneInEveryBand) {
    // A Fibonacci lattice of 20 000 points on the sphere: every 5° band within the lattice's
    // own unevenness (3 %) of 1.
    const int n = 20000;
    std::vector<float> normals, force(n, 1.0f);
    const double turn = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - z * z);
        normals.insert(normals.end(),
                       {static_cast<float>(r * std::cos(turn * i)),
                        static_cast<float>(r * std::sin(turn * i)), static_cast<float>(z)});
    }
    for (const double band : report::normal_rose(normals, force)) EXPECT_NEAR(band, 1.0, 0.05);
}

TEST(NormalRose, EachNormalWeighsItsInPlaneSquareInItsBandAndOpposites) {
    // (1, 0, 0): 90° from the vertical, weight 1; (0, 0.8, −0.6): 180°, folded onto 0°, weight
    // 0.36; (−sin 47.5°, 0, cos 47.5°) and its opposite: 132.5° (band 26), weight 1 each; a
    // contact in tension counts for nothing.
    const float s = static_cast<float>(std::sin(47.5 * std::numbers::pi / 180));
    const float c = static_cast<float>(std::cos(47.5 * std::numbers::pi / 180));
    const std::vector<float> normals{1, 0, 0, 0, 0.8f, -0.6f, -s, 0, c, s, 0, -c, 0, 0, 1};
    const std::vector<float> force{1, 2, 3, 4, -5};
    const auto rose = report::normal_rose(normals, force);
    const double total = 1.0 + 0.36 + 2.0;
    EXPECT_NEAR(rose[18], 36 * 1.0 / total, 1e-5);
    EXPECT_NEAR(rose[0], 36 * 0.36 / total, 1e-5);
    EXPECT_NEAR(rose[26], 36 * 2.0 / total, 1e-5);
    double rest = 0.0;
    for (std::size_t k = 0; k < rose.size(); ++k)
        if (k != 0 && k != 18 && k != 26) rest += rose[k];
    EXPECT_EQ(rest, 0.0);
    // No contact in compression: an even rose.
    for (const double band : report::normal_rose(normals, {-1, -1, -1, -1, -1}))
        EXPECT_EQ(band, 1.0);
}
