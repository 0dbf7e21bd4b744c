#include "interrupt.hpp"

#include <csignal>

namespace grainlab::app {

namespace {
std::atomic<bool> stop_requested{false};
extern "C" void on_interrupt(int) {
    stop_requested = true;
}
} // namespace

const std::atomic<bool>& catch_interrupts() {
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGTERM, on_interrupt);
    return stop_requested;
}

} // namespace grainlab::app
