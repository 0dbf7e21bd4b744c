#pragma once
// The pieces of the lab driver (lab_run.hpp): the log, and the checkpoint file (the tests
// already done, the world, the running test).

#include "grainlab/base/atomic_file.hpp"
#include "grainlab/base/binary_io.hpp"
#include "grainlab/base/errors.hpp"
#include "grainlab/engine/world.hpp"
#include "grainlab/lab/observer.hpp"
#include "grainlab/lab/results.hpp"
#include "grainlab/math/hash.hpp"
#include "run.hpp"
#include "terminal.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace grainlab::app {

/// The log: every line to log.txt and to the terminal, there without the progress and set-up
/// lines (`detail`, `progress`) when `quiet` (--quiet); on a terminal each progress line
/// replaces the last (terminal.hpp).
class Log {
  public:
    Log(const std::filesystem::path& file, bool append, bool quiet)
        : f_(std::fopen(file.c_str(), append ? "a" : "w")), quiet_(quiet) {}
    ~Log() {
        if (f_) std::fclose(f_);
    }
    Log(const Log&) = delete;
    Log& operator=(const Log&) = delete;
    /// A result, a warning or where the files are.
    void line(const std::string& s) { write(s, true); }
    /// Set-up and milestones.
    void detail(const std::string& s) { write(s, !quiet_); }
    /// A progress line.
    void progress(const std::string& s) {
        if (!quiet_) Terminal::out().progress(s);
        write(s, false);
    }

  private:
    void write(const std::string& s, bool terminal) {
        if (terminal) Terminal::out().line(s);
        if (f_) fmt::print(f_, "{}\n", s), std::fflush(f_);
    }
    std::FILE* f_;
    bool quiet_;
};

/// The tests of a run already done, as a checkpoint holds them.
template <class Row, class Outcome>
struct Completed {
    std::vector<std::vector<Row>> history;
    std::vector<Outcome> outcome;
};

inline constexpr std::uint64_t checkpoint_magic = 0x33504b43524c47ull; // "GLRCKP3"

/// FNV-1a of a checkpoint's bytes: its last eight bytes, so that a corrupted file is refused
/// before any of it is read.
inline std::uint64_t checkpoint_checksum(std::string_view bytes) {
    math::Fnv1a h;
    h.add_bytes(bytes.data(), bytes.size());
    return h.value();
}

/// Writes dir/checkpoint/state.bin atomically: the tests done, the world, the running test,
/// and the checksum of all that.
template <class Row, class Outcome, class Test>
void write_checkpoint(const std::filesystem::path& dir, const Completed<Row, Outcome>& done,
                      const engine::World& world, const Test& test) {
    std::ostringstream os;
    BinaryWriter w(os);
    w.pod(checkpoint_magic);
    w.pod(static_cast<std::uint64_t>(done.history.size()));
    for (std::size_t i = 0; i < done.history.size(); ++i)
        lab::save_results(os, done.history[i], done.outcome[i]);
    test.save_layout(os);
    world.save_state(os);
    test.save(os);
    w.pod(checkpoint_checksum(os.view()));
    std::filesystem::create_directories(dir / "checkpoint");
    write_atomic((dir / "checkpoint" / "state.bin").string(), os.str());
}

/// Reads the checkpoint of `out` into `saved` (positioned at the world's state) and the tests
/// done into `done`; `tests` is the scenario's number of tests.
template <class Row, class Outcome>
void read_checkpoint(const std::filesystem::path& out, std::size_t tests, std::istringstream& saved,
                     Completed<Row, Outcome>& done) {
    const std::filesystem::path ckpt = out / "checkpoint" / "state.bin";
    std::ifstream f(ckpt, std::ios::binary);
    if (!f) throw SetupError(fmt::format("{}: no checkpoint to resume from", ckpt.string()));
    std::string bytes(std::istreambuf_iterator<char>(f), {});
    std::uint64_t stored = 0;
    if (bytes.size() >= 2 * sizeof stored)
        std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
    if (bytes.size() < 2 * sizeof stored ||
        stored != checkpoint_checksum({bytes.data(), bytes.size() - sizeof stored}))
        throw SetupError(fmt::format("{}: the checkpoint is corrupted (its checksum does not match "
                                     "its contents) or from an older grainlab; it cannot be "
                                     "resumed: run the scenario again",
                                     ckpt.string()));
    bytes.resize(bytes.size() - sizeof stored);
    saved.str(std::move(bytes));
    BinaryReader r(saved, ckpt.string());
    if (r.pod<std::uint64_t>() != checkpoint_magic) r.fail("not a run checkpoint");
    const auto n = r.pod<std::uint64_t>();
    if (n >= tests) r.fail("more tests done than the scenario has");
    done.history.resize(n), done.outcome.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        lab::load_results(saved, ckpt.string(), done.history[i], done.outcome[i]);
}

/// Wires a test's observer to its run (all but `row`): progress lines to the log with the
/// seconds since `t0`, the stop flag of Ctrl-C/SIGTERM, and a checkpoint of the run folder `out`
/// every o.checkpoint_minutes and before stopping. `running` is the test once it is built.
template <class Row, class Outcome, class Test>
void connect_observer(lab::TestObserver<Row>& obs, Log& log, const RunOptions& o,
                      const std::atomic<bool>& stop, const std::filesystem::path& out,
                      const Completed<Row, Outcome>& done, const engine::World& world,
                      const Test* const& running, std::chrono::steady_clock::time_point t0) {
    using Clock = std::chrono::steady_clock;
    const auto stamped = [t0](const std::string& m) {
        const double el = std::chrono::duration<double>(Clock::now() - t0).count();
        return fmt::format("  [{:6.0f} s] {}", el, m);
    };
    obs.message = [&log, stamped](const std::string& m) { log.detail(stamped(m)); };
    obs.progress = [&log, stamped](const std::string& m) { log.progress(stamped(m)); };
    obs.stop = &stop;
    auto last = std::make_shared<Clock::time_point>(Clock::now());
    const auto every = std::chrono::minutes(o.checkpoint_minutes);
    obs.checkpoint_due = [last, every] { return Clock::now() - *last > every; };
    obs.checkpoint = [last, out, &done, &world, &running] {
        write_checkpoint(out, done, world, *running);
        *last = Clock::now();
    };
}

/// Restores the test from the checkpoint stream when `restoring`, then runs it; returns true
/// when it was interrupted (its checkpoint is written).
template <class Test>
bool restore_and_run(Test& test, engine::World& world, std::istream& saved,
                     const std::string& checkpoint, bool restoring, Log& log) {
    if (restoring) {
        test.restore_layout(saved, checkpoint);
        world.load_state(saved, checkpoint);
        test.restore(saved, checkpoint);
        log.detail(fmt::format("  restored at step {} ({:.4g} s simulated)", world.step_count(),
                               world.time()));
    }
    try {
        test.run();
    } catch (const lab::TestInterrupted&) {
        return true;
    }
    return false;
}

} // namespace grainlab::app
