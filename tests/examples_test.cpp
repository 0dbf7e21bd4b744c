// Every scenario in examples/ and bench/ is read and checked as the commands would (so that an
// example never rots): preparation scenarios through their plan, run scenarios through the reader,
// calibration files through theirs (which tries every parameter's range on its scenario).
#include "grainlab/base/errors.hpp"
#include "grainlab/calibrate/calibration_file.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/lab/registry.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <vector>

using namespace grainlab;
namespace fs = std::filesystem;

TEST(Examples, EveryScenarioIsValid) {
    int prepare = 0, run = 0, calibration = 0;
    std::vector<fs::path> files;
    for (const char* dir : {"examples", "bench"})
        for (const auto& e : fs::recursive_directory_iterator(fs::path(GRAINLAB_SOURCE_DIR) / dir))
            if (e.path().extension() == ".toml") files.push_back(e.path());
    for (const auto& path : files) {
        std::ifstream f(path);
        std::stringstream text;
        text << f.rdbuf();
        SCOPED_TRACE(path.string());
        if (text.str().find("[calibration]") != std::string::npos) {
            const bool sensitivity = text.str().find("[sensitivity]") != std::string::npos;
            EXPECT_NO_THROW(calibrate::read_calibration(path.string(), sensitivity));
            ++calibration;
        } else if (text.str().find("[preparation]") != std::string::npos) {
            EXPECT_NO_THROW(io::plan_prepare(io::read_prepare_scenario(path.string())));
            ++prepare;
        } else {
            EXPECT_NO_THROW(lab::read_run_scenario(path.string(), {}));
            ++run;
        }
    }
    EXPECT_GE(prepare, 5);
    EXPECT_GE(run, 5);
    EXPECT_GE(calibration, 3);
}
