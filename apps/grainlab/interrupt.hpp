#pragma once
// Ctrl-C and SIGTERM set a flag that long computations poll between steps, so that they can
// stop cleanly and leave their results behind.
#include <atomic>

namespace grainlab::app {

/// Installs the handlers (once) and returns the flag they set.
const std::atomic<bool>& catch_interrupts();

} // namespace grainlab::app
