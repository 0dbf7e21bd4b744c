#include "candidates.hpp"

#include "grainlab/base/atomic_file.hpp"
#include "grainlab/base/errors.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/lab/registry.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <toml++/toml.h>

extern char** environ;

namespace grainlab::app {

namespace fs = std::filesystem;
using calibrate::Evaluation;
using calibrate::Point;
using calibrate::Scenario;

namespace {
std::string last_line(const fs::path& file) {
    std::ifstream f(file);
    std::string line, last;
    while (std::getline(f, line))
        if (!line.empty()) last = line;
    return last;
}

bool any_preparation_key(const calibrate::Calibration& c) {
    return std::any_of(c.parameters.begin(), c.parameters.end(), [](const calibrate::Parameter& p) {
        return p.scenario == Scenario::preparation;
    });
}
} // namespace

Candidates::Candidates(const calibrate::Calibration& c, const fs::path& folder, int workers,
                       const std::atomic<bool>& stop, bool restart, bool quiet)
    : c_(c), folder_(folder), exe_(fs::read_symlink("/proc/self/exe")), workers_(workers),
      stop_(stop), quiet_(quiet), journal_(folder / "journal.jsonl", c.fingerprint, restart) {
    if (restart) {
        fs::remove_all(folder_ / "runs");
        fs::remove_all(folder_ / "specimens");
    }
    fs::create_directories(folder_ / "runs");
    // Folders of runs an interruption cut short are not in the journal: they are run again.
    for (const Evaluation& e : journal_.entries()) next_run_ = std::max(next_run_, e.run + 1);
    for (const auto& entry : fs::directory_iterator(folder_ / "runs")) {
        const std::string name = entry.path().stem().string();
        const bool journaled =
            std::any_of(journal_.entries().begin(), journal_.entries().end(),
                        [&](const Evaluation& e) { return fmt::format("{:04}", e.run) == name; });
        if (!journaled) fs::remove_all(entry.path());
    }
    const lab::RunScenario base = lab::read_run_scenario(c_.scenario, c_.set);
    base_specimen_ = base.specimen_folder;
    if (c_.preparation) {
        base_seed_ = io::read_prepare_scenario(*c_.preparation).prep.seed;
        // The candidates of their own specimen run a copy of the scenario that names a folder.
        auto table = toml::parse_file(c_.scenario);
        table.insert_or_assign("specimen", toml::table{{"folder", base_specimen_}});
        std::stringstream text;
        text << "# " << c_.scenario << " with a saved specimen (grainlab calibrate sets its "
             << "folder per candidate)\n"
             << table << "\n";
        own_scenario_ = folder_ / "scenario-own-specimen.toml";
        write_atomic(own_scenario_.string(), text.str());
    }
}

fs::path Candidates::run_folder(int run) const {
    return folder_ / "runs" / fmt::format("{:04}", run);
}

int Candidates::spawn(const std::vector<std::string>& args, const fs::path& console) {
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 1, console.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_adddup2(&files, 1, 2);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int failed = posix_spawn(&pid, exe_.c_str(), &files, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    if (failed != 0)
        throw std::runtime_error(
            fmt::format("cannot start {}: {}", exe_.string(), std::strerror(failed)));
    bool signalled = false;
    for (;;) {
        int status = 0;
        const pid_t done = waitpid(pid, &status, WNOHANG);
        if (done == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        // Ctrl-C reaches the whole process group; SIGTERM only this process: pass it on, so
        // that the run checkpoints and ends.
        if (stop_ && !signalled) kill(pid, SIGTERM), signalled = true;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
}

std::string Candidates::own_specimen(const Point& u, int specimen, int threads) {
    std::vector<std::string> set =
        calibrate::settings(c_.parameters, c_.ties, u, Scenario::preparation);
    set.push_back(
        fmt::format("specimen.seed={}", base_seed_ + static_cast<std::uint64_t>(specimen)));
    std::string joined;
    for (const std::string& s : set) joined += s + "\n";
    const fs::path out = folder_ / "specimens" / calibrate::fingerprint(joined);
    {
        std::unique_lock lock(m_);
        changed_.wait(lock, [&] {
            const auto it = specimens_.find(out.string());
            return it == specimens_.end() || it->second;
        });
        if (specimens_.count(out.string()) || fs::exists(out / "specimen.toml")) {
            specimens_[out.string()] = true;
            return out.string();
        }
        specimens_[out.string()] = false;
    }
    fs::create_directories(out.parent_path());
    std::vector<std::string> args{exe_.string(),   "prepare",
                                  *c_.preparation, "--overwrite",
                                  "--threads",     std::to_string(threads),
                                  "--set",         "specimen.output=" + out.string()};
    for (const std::string& s : set) args.insert(args.end(), {"--set", s});
    const int rc = spawn(args, out.string() + ".out");
    {
        std::lock_guard lock(m_);
        specimens_[out.string()] = true;
    }
    changed_.notify_all();
    if (stop_) throw Interrupted();
    if (rc != 0)
        fmt::print("  warning: the specimen {} could not be prepared: {}\n", out.string(),
                   last_line(out.string() + ".out"));
    return out.string();
}

Evaluation Candidates::run(const Point& u, int specimen, const std::string& role, int threads,
                           int number) {
    const fs::path out = run_folder(number);
    const bool own = specimen != 0 || any_preparation_key(c_);
    std::vector<std::string> args{exe_.string(),
                                  "run",
                                  own ? own_scenario_.string() : c_.scenario,
                                  "--out",
                                  out.string(),
                                  "--overwrite",
                                  "--no-report",
                                  "--quiet",
                                  "--threads",
                                  std::to_string(threads)};
    std::vector<std::string> set = c_.set;
    for (const std::string& s : calibrate::settings(c_.parameters, c_.ties, u, Scenario::run))
        set.push_back(s);
    const auto start = std::chrono::steady_clock::now();
    if (own) set.push_back("specimen.folder=" + own_specimen(u, specimen, threads));
    for (const std::string& s : set) args.insert(args.end(), {"--set", s});
    const int rc = spawn(args, out.string() + ".out");
    if (stop_) throw Interrupted();
    Evaluation e;
    e.u = u, e.specimen = specimen, e.role = role, e.run = number, e.ok = rc == 0;
    e.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (e.ok)
        for (const calibrate::Target& t : c_.targets)
            e.samples.push_back(calibrate::sample(t, out / c_.test_folders[t.test]));
    else
        fmt::print("  warning: run {:04} failed (exit code {}): {}\n", number, rc,
                   last_line(out.string() + ".out"));
    return e;
}

void Candidates::check_results(const Evaluation& e) {
    if (checked_ || !e.ok) return;
    checked_ = true;
    for (std::size_t j = 0; j < c_.targets.size(); ++j) {
        const calibrate::Target& t = c_.targets[j];
        if (t.is_curve() || std::isfinite(e.samples[j][0])) continue;
        const fs::path dir = run_folder(e.run) / c_.test_folders[t.test];
        std::string keys;
        for (const std::string& k : calibrate::summary_numbers(dir))
            keys += (keys.empty() ? "" : ", ") + k;
        throw SetupError(fmt::format("{}: target {}: result \"{}\" is not a number of the run's "
                                     "summary.json ({}); it has: {}",
                                     c_.file, j + 1, t.result, (dir / "summary.json").string(),
                                     keys));
    }
}

Evaluation Candidates::evaluate(const Point& u, int specimen, const std::string& role,
                                int threads) {
    std::unique_lock lock(m_);
    ++asked_;
    for (;;) {
        const auto& done = journal_.entries();
        const auto it = std::find_if(done.begin(), done.end(), [&](const Evaluation& e) {
            return calibrate::same_point(e, u, specimen);
        });
        if (it != done.end()) return *it;
        const bool running =
            std::find(running_.begin(), running_.end(), std::pair{u, specimen}) != running_.end();
        if (!running && busy_ < workers_) break;
        if (stop_) throw Interrupted();
        changed_.wait_for(lock, std::chrono::milliseconds(200));
    }
    running_.emplace_back(u, specimen);
    ++busy_;
    const int number = next_run_++;
    lock.unlock();
    Evaluation e;
    std::exception_ptr failure;
    try {
        e = run(u, specimen, role, threads, number);
        check_results(e);
    } catch (...) {
        failure = std::current_exception();
    }
    lock.lock();
    --busy_;
    running_.erase(std::find(running_.begin(), running_.end(), std::pair{u, specimen}));
    if (!failure) {
        journal_.append(e), ++ran_;
        if (!quiet_) {
            std::string values;
            for (std::size_t i = 0; i < u.size(); ++i)
                values += fmt::format(
                    "  {} {:.4g}{}{}", c_.parameters[i].key, c_.parameters[i].value(u[i]),
                    c_.parameters[i].unit.empty() ? "" : " ", c_.parameters[i].unit);
            const bool scored =
                std::all_of(c_.targets.begin(), c_.targets.end(),
                            [](const calibrate::Target& t) { return t.is_curve() || t.value; });
            fmt::print("  run {:04} ({}{}):{}  {}  ({:.1f} s)\n", number, role,
                       specimen ? ", repeated specimen" : "", values,
                       !e.ok    ? "failed"
                       : scored ? fmt::format("misfit {:.4g}", std::sqrt(objective(e)))
                                : "done",
                       e.wall_s);
            std::fflush(stdout);
        }
    }
    changed_.notify_all();
    if (failure) std::rethrow_exception(failure);
    return e;
}

std::vector<Evaluation> Candidates::evaluate_all(const std::vector<Request>& requests) {
    std::vector<Evaluation> out(requests.size());
    std::vector<std::exception_ptr> failures(requests.size());
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < requests.size(); ++i)
        threads.emplace_back([&, i] {
            try {
                out[i] =
                    evaluate(requests[i].u, requests[i].specimen, requests[i].role, c_.threads);
            } catch (...) {
                failures[i] = std::current_exception();
            }
        });
    for (std::thread& t : threads) t.join();
    for (const std::exception_ptr& f : failures)
        if (f) std::rethrow_exception(f);
    return out;
}

std::vector<double> Candidates::errors(const Evaluation& e) const {
    std::vector<double> out;
    for (std::size_t j = 0; j < c_.targets.size(); ++j)
        out.push_back(
            e.ok ? calibrate::error(c_.targets[j], e.samples[j], c_.targets[j].reference()) : 1.0);
    return out;
}

double Candidates::objective(const Evaluation& e) const {
    return calibrate::objective(c_.targets, errors(e));
}

} // namespace grainlab::app
