#pragma once
// How a lab test talks to the run around it: progress lines, recorded rows, a flag that stops
// the test between steps, and checkpoints.

#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>

namespace grainlab::lab {

/// Thrown when TestObserver::stop became true (after a checkpoint; the history is kept).
struct TestInterrupted : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Between two steps, `checkpoint_due` is asked and, when it says yes (and before stopping),
/// `checkpoint` is called; it may save the world and the test (its save()).
template <class Row>
struct TestObserver {
    std::function<void(const std::string&)> message;
    /// A line the next progress line replaces on a terminal; `message` when not set.
    std::function<void(const std::string&)> progress;
    std::function<void(const Row&)> row;
    const std::atomic<bool>* stop = nullptr;
    std::function<bool()> checkpoint_due;
    std::function<void()> checkpoint;

    /// Called by a test between two steps: checkpoints when due or before stopping, then
    /// throws TestInterrupted if asked to stop.
    void between_steps() const {
        const bool stopping = stop && stop->load(std::memory_order_relaxed);
        if ((stopping || (checkpoint_due && checkpoint_due())) && checkpoint) checkpoint();
        if (stopping) throw TestInterrupted("test interrupted");
    }
};

} // namespace grainlab::lab
