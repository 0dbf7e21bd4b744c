// docs/scenario-keys.md and docs/history-columns.md are the references that `grainlab keys` and
// `grainlab columns` print from the declarations: the files in the repository must match the
// code, key for key and column for column.
#include "grainlab/lab/registry.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <string>

namespace {
void expect_file_is(const char* doc, const std::string& text, const char* command) {
    const std::string path = std::string(GRAINLAB_SOURCE_DIR) + "/docs/" + doc;
    std::ifstream f(path);
    ASSERT_TRUE(f) << path;
    const std::string file(std::istreambuf_iterator<char>(f), {});
    EXPECT_EQ(file, text) << "docs/" << doc << " is out of date: remake it with "
                          << "`build/release/grainlab " << command << " > docs/" << doc << "`";
}
} // namespace

TEST(KeyReference, ScenarioKeysMatchTheDeclarations) {
    expect_file_is("scenario-keys.md", grainlab::lab::key_reference(), "keys");
}

TEST(KeyReference, HistoryColumnsMatchTheDeclarations) {
    expect_file_is("history-columns.md", grainlab::lab::column_reference(), "columns");
}
