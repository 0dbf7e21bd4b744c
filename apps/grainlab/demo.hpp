#pragma once
// `grainlab demo`: spheres settle into a cylinder under gravity; prints a summary.

#include <cstddef>

namespace grainlab::app {

struct DemoOptions {
    std::size_t particles = 3000;
    double settle_time = 1.0; ///< simulated seconds
    int threads = 1;
    unsigned seed = 1;
};

int run_demo(const DemoOptions& options);

} // namespace grainlab::app
