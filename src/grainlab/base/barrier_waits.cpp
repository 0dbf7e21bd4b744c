#include "grainlab/base/barrier_waits.hpp"

#include <cstdlib>
#include <fmt/format.h>
#include <unistd.h>

namespace grainlab {

namespace {
constexpr const char* spin_variable = "GOMP_SPINCOUNT";
constexpr const char* short_spin = "300";

bool chosen() {
    return std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv(spin_variable) != nullptr;
}
} // namespace

void prefer_short_barrier_spins() {
    if (!chosen()) setenv(spin_variable, short_spin, 0);
}

void restart_with_short_barrier_spins(char** argv, int threads) {
    if (threads <= 1 || chosen()) return; // one thread never waits at a barrier
    if (setenv(spin_variable, short_spin, 0) != 0) return;
    // The variable now set tells the restarted program not to restart again.
    execv("/proc/self/exe", argv);
}

std::string barrier_waits() {
    std::string waits;
    for (const char* name : {"OMP_WAIT_POLICY", spin_variable})
        if (const char* value = std::getenv(name))
            waits += fmt::format("{}{}={}", waits.empty() ? "" : " ", name, value);
    return waits.empty() ? "default" : waits;
}

} // namespace grainlab
