#pragma once
// Wall-clock helpers of the tests' progress lines.

#include <chrono>
#include <cstdint>
#include <fmt/format.h>
#include <string>

namespace grainlab::lab {

/// Monotonic wall time [ms].
inline std::int64_t now_ms() {
    return std::chrono::duration_cast<std::chrono::milliseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

/// True (and `last` reset to now) once `interval_ms` have passed since `last`.
inline bool tick(std::int64_t& last, std::int64_t interval_ms = 2000) {
    const std::int64_t t = now_ms();
    if (t - last < interval_ms) return false;
    last = t;
    return true;
}

/// The interval between progress lines `elapsed_ms` into a run: `at_least_ms`, or a thirtieth
/// of the time so far once that is longer (a line every 2 minutes an hour in), so that the log
/// of a long run stays a few hundred lines.
inline std::int64_t progress_interval_ms(std::int64_t elapsed_ms, std::int64_t at_least_ms) {
    return elapsed_ms / 30 > at_least_ms ? elapsed_ms / 30 : at_least_ms;
}

/// "42 s" below two minutes, else "17 min".
inline std::string duration_text(double seconds) {
    return seconds < 120 ? fmt::format("{:.0f} s", seconds)
                         : fmt::format("{:.0f} min", seconds / 60);
}

/// The time left of a run of steps, from the wall time and the steps since it was started in
/// this process. By steps, not strain or displacement: over the platens' acceleration ramp those
/// grow as the square of the steps, and an estimate from them would be many times too long.
class StepClock {
  public:
    /// Starts the clock at step `step`, unless it runs already.
    void start(std::uint64_t step) {
        if (start_ms_ < 0) start_ms_ = now_ms(), start_step_ = step;
    }
    /// ", about … left" at step `step` of `total`; nothing before 100 steps or after the last.
    std::string left(std::uint64_t step, double total) const {
        const double done = static_cast<double>(step - start_step_);
        const double to_go = total - static_cast<double>(step);
        if (start_ms_ < 0 || !(done >= 100) || !(to_go > 0)) return {};
        const double seconds = 1e-3 * static_cast<double>(now_ms() - start_ms_) * to_go / done;
        return fmt::format(", about {} left", duration_text(seconds));
    }

  private:
    std::int64_t start_ms_ = -1;
    std::uint64_t start_step_ = 0;
};

} // namespace grainlab::lab
