#include "grainlab/engine/world.hpp"

#include <gtest/gtest.h>
TEST(Smoke, Builds) {
    SUCCEED();
}
