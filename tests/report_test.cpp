// report.html from a run folder (docs/output.md): what it embeds, and its errors. The page
// itself is checked in headless Chromium by the report_page test.

#include "grainlab/base/errors.hpp"
#include "grainlab/report/report.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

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
    EXPECT_NE(data.find("\"snapshot\": null"), std::string::npos); // none written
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
