// docs/scenario-keys.md is the reference that `grainlab keys` prints from the keys'
// declarations: the file in the repository must match the code, key for key.
#include "grainlab/lab/registry.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <string>

TEST(KeyReference, DocsMatchTheDeclarations) {
    const std::string path = std::string(GRAINLAB_SOURCE_DIR) + "/docs/scenario-keys.md";
    std::ifstream f(path);
    ASSERT_TRUE(f) << path;
    const std::string file(std::istreambuf_iterator<char>(f), {});
    EXPECT_EQ(file, grainlab::lab::key_reference())
        << path << " is out of date: remake it with `build/release/grainlab keys > " << path << "`";
}
