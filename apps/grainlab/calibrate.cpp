#include "calibrate.hpp"

#include "calibration_report.hpp"
#include "candidates.hpp"
#include "grainlab/base/atomic_file.hpp"
#include "grainlab/base/folder_lock.hpp"
#include "grainlab/calibrate/optimiser.hpp"
#include "grainlab/calibrate/sensitivity.hpp"
#include "grainlab/calibrate/uncertainty.hpp"
#include "grainlab/report/report.hpp"
#include "interrupt.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <nlohmann/json.hpp>
#include <thread>

namespace grainlab::app {

namespace fs = std::filesystem;
using calibrate::Calibration;
using calibrate::Evaluation;
using calibrate::Point;
using nlohmann::json;

namespace {
/// The probes' step, in units of each range.
constexpr double probe_step = 0.05;
/// The parameter change, in units of each range, whose run measures one packing's chaos.
constexpr double perturbation = 1e-6;
/// The search's first trust-region radius, in units of each range.
constexpr double first_step = 0.1;
/// The least distance between two searches' starts, in units of each range (max-norm): their
/// first trust regions do not overlap.
constexpr double start_separation = 0.25;

json number_or_null(double v) {
    return std::isfinite(v) ? json(v) : json(nullptr);
}

std::string value_text(const calibrate::Parameter& p, double v) {
    return fmt::format("{:.4g}{}{}", v, p.unit.empty() ? "" : " ", p.unit);
}

/// The best successful evaluation on the calibration's specimen among `done` (this calibration's
/// own, in the order it asked for them: not the journal's, which may hold a sensitivity study's
/// runs too and, continued, holds runs of later phases, so that a calibration continued takes
/// the path of one never stopped).
const Evaluation* best_of(const Candidates& runs, const std::vector<Evaluation>& done) {
    const Evaluation* best = nullptr;
    for (const Evaluation& e : done)
        if (e.ok && e.specimen == 0 && (!best || runs.objective(e) < runs.objective(*best)))
            best = &e;
    return best;
}

int sensitivity(const Calibration& c, Candidates& runs, const fs::path& out,
                std::chrono::steady_clock::time_point start) {
    const std::size_t k = c.parameters.size();
    const calibrate::MorrisDesign d = calibrate::morris_design(c.trajectories, k, c.levels, c.seed);
    fmt::print("  Morris screening: {} trajectories of {} runs on a grid of {} levels (Δ = "
               "{:.3g} of each range)\n",
               c.trajectories, k + 1, c.levels, d.delta);
    std::vector<Candidates::Request> requests;
    for (const Point& p : d.points) requests.push_back({p, 0, "morris"});
    const std::vector<Evaluation> ev = runs.evaluate_all(requests);
    std::vector<std::vector<std::vector<double>>> samples;
    for (const Evaluation& e : ev) {
        if (e.ok) {
            samples.push_back(e.samples);
            continue;
        }
        std::vector<std::vector<double>> missing;
        for (const calibrate::Target& t : c.targets)
            missing.emplace_back(t.is_curve() ? t.reference().size() : 1,
                                 std::numeric_limits<double>::quiet_NaN());
        samples.push_back(missing);
    }
    const auto effects = calibrate::morris_effects(d, k, c.targets, samples);
    json targets = json::array();
    fmt::print("\nsensitivity (μ*: mean |elementary effect| in the target's normalised units per "
               "range; ± its standard error; σ: spread, non-linearity or interaction)\n");
    for (std::size_t t = 0; t < c.targets.size(); ++t) {
        std::vector<std::size_t> order(k);
        for (std::size_t i = 0; i < k; ++i) order[i] = i;
        std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
            return effects[t][a].mu_star > effects[t][b].mu_star;
        });
        fmt::print("  {}\n", c.targets[t].name);
        json ranked = json::array();
        for (std::size_t rank = 0; rank < k; ++rank) {
            const std::size_t i = order[rank];
            const calibrate::Effect& e = effects[t][i];
            fmt::print("    {}. {:<28} μ* {:8.4f} ± {:.4f}   σ {:8.4f}\n", rank + 1,
                       c.parameters[i].key, e.mu_star, e.mu_star_error, e.sigma);
            ranked.push_back({{"key", c.parameters[i].key},
                              {"rank", rank + 1},
                              {"mu_star", number_or_null(e.mu_star)},
                              {"mu_star_error", number_or_null(e.mu_star_error)},
                              {"sigma", number_or_null(e.sigma)}});
        }
        targets.push_back({{"target", c.targets[t].name}, {"parameters", ranked}});
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const json summary{{"calibration", c.file},
                       {"method", "Morris elementary effects"},
                       {"trajectories", c.trajectories},
                       {"levels", c.levels},
                       {"delta", d.delta},
                       {"runs_used", ev.size()},
                       {"runs_run_now", runs.ran()},
                       {"wall_time_s", wall},
                       {"targets", targets}};
    write_atomic((out / "sensitivity.json").string(), summary.dump(2) + "\n");
    write_calibration_report(c, runs, out, summary, nullptr);
    fmt::print("\nresults in {} and report.html ({} runs, {:.0f} s)\n",
               (out / "sensitivity.json").string(), ev.size(), wall);
    return 0;
}

int calibration(const Calibration& c, Candidates& runs, const fs::path& out,
                std::chrono::steady_clock::time_point start) {
    const std::size_t k = c.parameters.size();
    // 1. The design, and the noise: its centre on the calibration's specimen and on another.
    std::vector<Candidates::Request> requests;
    for (const Point& p : calibrate::latin_hypercube(c.design, k, c.seed))
        requests.push_back({p, 0, "design"});
    using Noise = Calibration::Noise;
    const Point centre(k, 0.5);
    if (c.noise != Noise::none) {
        requests.push_back({centre, 0, "noise"});
        if (c.noise == Noise::specimen)
            requests.push_back({centre, 1, "noise"});
        else
            requests.push_back({Point(k, 0.5 + perturbation), 0, "noise"});
    }
    fmt::print("  design: {} points (Latin hypercube){}\n", c.design,
               c.noise == Noise::specimen ? ", the centre on two specimens (packing seeds) for "
                                            "the noise"
               : c.noise == Noise::perturbation
                   ? ", the centre and the centre moved by 1e-6 for the noise (one packing's chaos)"
                   : "");
    std::vector<Evaluation> done = runs.evaluate_all(requests);
    const std::vector<Evaluation> first = done;
    std::vector<double> noise(c.targets.size(), 0.0);
    double floor = 0.0;
    if (c.noise != Noise::none) {
        const Evaluation &a = first[first.size() - 2], &b = first.back();
        for (std::size_t j = 0; j < c.targets.size(); ++j)
            noise[j] = a.ok && b.ok ? calibrate::error(c.targets[j], b.samples[j], a.samples[j])
                                    : std::numeric_limits<double>::quiet_NaN();
        floor = calibrate::objective(c.targets, noise);
        if (!std::isfinite(floor)) floor = 0.0;
        fmt::print("  noise between the two runs at the centre: misfit {:.4g}\n", std::sqrt(floor));
    }
    // 2. The searches: BOBYQA from the design's best points far apart, side by side, each with
    // a fixed share of the threads and of the budget, so that each takes the same path however
    // the others' runs are timed.
    std::vector<Point> points;
    std::vector<double> values;
    for (const Evaluation& e : first)
        if (e.specimen == 0)
            points.push_back(e.u), values.push_back(e.ok ? runs.objective(e)
                                                         : std::numeric_limits<double>::infinity());
    const std::vector<std::size_t> starts = calibrate::search_starts(
        points, values, static_cast<std::size_t>(c.search_count(runs.workers())), start_separation);
    if (starts.empty())
        throw std::runtime_error(fmt::format("{}: every run of the design failed (their "
                                             "console: {}/runs/*.out)",
                                             c.file, out.string()));
    const int n = static_cast<int>(starts.size());
    const int threads = std::max(1, c.threads * runs.workers() / n);
    std::string from;
    for (const std::size_t i : starts)
        from += fmt::format("{}{:.4g}", from.empty() ? "" : ", ", std::sqrt(values[i]));
    fmt::print("  {}: BOBYQA from the design's best{} (misfit {}), at most {} runs each on {} "
               "thread{}{}\n",
               n == 1 ? "search" : fmt::format("{} searches side by side", n),
               n == 1 ? ""
                      : fmt::format(" points at least {} of each range apart", start_separation),
               from, c.search_runs() / n, threads, threads == 1 ? "" : "s",
               floor > 0.0 ? fmt::format(", down to the noise floor {:.4g}", std::sqrt(floor))
                           : std::string());
    std::vector<std::vector<Evaluation>> searched(starts.size());
    std::vector<calibrate::SearchResult> found(starts.size());
    std::vector<std::exception_ptr> failures(starts.size());
    std::vector<std::thread> searches;
    for (std::size_t i = 0; i < starts.size(); ++i)
        searches.emplace_back([&, i] {
            calibrate::Search s;
            s.start = points[starts[i]];
            s.initial_step = first_step;
            s.evaluations = c.search_runs() / n;
            s.floor = floor;
            try {
                found[i] = calibrate::minimise(
                    [&](const Point& u) {
                        Point x = u;
                        for (double& v : x) v = std::clamp(v, 0.0, 1.0);
                        searched[i].push_back(runs.evaluate(x, 0, "search", threads));
                        return runs.objective(searched[i].back());
                    },
                    s);
            } catch (...) {
                failures[i] = std::current_exception();
            }
        });
    for (std::thread& t : searches) t.join();
    for (const std::exception_ptr& f : failures)
        if (f) std::rethrow_exception(f);
    std::string stopped;
    for (std::size_t i = 0; i < starts.size(); ++i) {
        done.insert(done.end(), searched[i].begin(), searched[i].end());
        stopped += fmt::format("{}{}after {} runs, {}", stopped.empty() ? "" : "; ",
                               n == 1 ? "" : fmt::format("search {} ", i + 1), found[i].evaluations,
                               found[i].stopped);
        fmt::print("  {} ended after {} runs (best misfit {:.4g}): {}\n",
                   n == 1 ? "search" : fmt::format("search {}", i + 1), found[i].evaluations,
                   std::sqrt(found[i].objective), found[i].stopped);
    }
    // 3. Probes along each parameter around the best point found.
    const Evaluation* best = best_of(runs, done);
    const Point u0 = best->u;
    const double j0 = runs.objective(*best);
    requests.clear();
    for (std::size_t i = 0; i < k; ++i) {
        const auto [a, b] = calibrate::probe_offsets(u0[i], probe_step);
        for (const double d : {a, b}) {
            Point p = u0;
            p[i] = std::clamp(u0[i] + d, 0.0, 1.0);
            requests.push_back({p, 0, "probe"});
        }
    }
    const std::vector<Evaluation> probes = runs.evaluate_all(requests);
    done.insert(done.end(), probes.begin(), probes.end());
    best = best_of(runs, done); // a probe may be better still
    const double rise = floor > 0.0 ? floor : j0;
    const double best_j = runs.objective(*best);
    // 4. The results.
    json parameters = json::array();
    fmt::print("\ncalibration: the best of {} runs, {} (misfit {:.4g}{})\n", runs.asked(),
               (fs::path("runs") / fmt::format("{:04}", best->run)).string(), std::sqrt(best_j),
               floor > 0.0 ? fmt::format("; noise floor {:.4g}", std::sqrt(floor))
                           : "; noise not measured (calibration.noise = \"none\")");
    for (std::size_t i = 0; i < k; ++i) {
        const calibrate::Parameter& p = c.parameters[i];
        const Evaluation &a = probes[2 * i], &b = probes[2 * i + 1];
        // The half-width fixed by the targets; infinite where they do not fix the parameter.
        const calibrate::Probe pa{a.u[i] - u0[i], runs.objective(a)},
            pb{b.u[i] - u0[i], runs.objective(b)};
        const bool probed = a.ok && b.ok;
        const double width =
            probed ? calibrate::half_width(j0, pa, pb, rise).value_or(HUGE_VAL) : HUGE_VAL;
        const bool identifiable = probed && calibrate::identifiable(j0, pa, pb, rise);
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const Evaluation& e : done)
            if (e.ok && e.specimen == 0 && runs.objective(e) <= best_j + rise)
                lo = std::min(lo, p.value(e.u[i])), hi = std::max(hi, p.value(e.u[i]));
        const double v = p.value(best->u[i]);
        json entry{{"key", p.key},
                   {"unit", p.unit},
                   {"best", v},
                   {"identifiable", identifiable},
                   {"equally_good_low", lo},
                   {"equally_good_high", hi}};
        if (std::isfinite(width)) {
            entry["uncertainty_low"] = p.value(std::clamp(best->u[i] - width, 0.0, 1.0));
            entry["uncertainty_high"] = p.value(std::clamp(best->u[i] + width, 0.0, 1.0));
        }
        parameters.push_back(entry);
        fmt::print("  {:<28} {:>14}   {}\n", p.key, value_text(p, v),
                   identifiable
                       ? fmt::format("within {} – {}", value_text(p, entry["uncertainty_low"]),
                                     value_text(p, entry["uncertainty_high"]))
                       : "not identifiable: moving it changes the fit by no more than the "
                         "noise, or it trades off against another");
    }
    json targets = json::array();
    const std::vector<double> errors = runs.errors(*best);
    for (std::size_t j = 0; j < c.targets.size(); ++j)
        targets.push_back({{"name", c.targets[j].name},
                           {"weight", c.targets[j].weight},
                           {"error", errors[j]},
                           {"noise", number_or_null(c.noise != Noise::none ? noise[j] : NAN)}});
    const fs::path best_run = runs.run_folder(best->run);
    std::vector<io::LabCurve> curves;
    for (const calibrate::Target& t : c.targets)
        if (t.is_curve()) curves.push_back(*t.curve);
    report::write_report(best_run, io::lab_curves_json(curves));
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const json summary{
        {"calibration", c.file},
        {"method", n == 1 ? "Latin hypercube, then NLopt BOBYQA"
                          : "Latin hypercube, then NLopt BOBYQA from several starts"},
        {"best_run", fs::relative(best_run, out).string()},
        {"misfit", std::sqrt(best_j)},
        {"objective", best_j},
        {"noise_floor_misfit", c.noise != Noise::none ? json(std::sqrt(floor)) : json(nullptr)},
        {"noise", c.noise == Noise::specimen       ? "another specimen"
                  : c.noise == Noise::perturbation ? "a perturbation of 1e-6"
                                                   : "none"},
        {"parameters", parameters},
        {"targets", targets},
        {"searches", n},
        {"search_stopped", stopped},
        {"budget", c.runs},
        {"runs_used", runs.asked()},
        {"runs_run_now", runs.ran()},
        {"wall_time_s", wall}};
    write_atomic((out / "summary.json").string(), summary.dump(2) + "\n");
    write_calibration_report(c, runs, out, summary, best);
    fmt::print("\nresults in {} (summary.json, report.html; the best run's report: "
               "{}/report.html); {} runs, {:.0f} s\n",
               out.string(), best_run.string(), runs.asked(), wall);
    return 0;
}
} // namespace

int run_calibration(const CalibrateOptions& o) {
    const auto start = std::chrono::steady_clock::now();
    Calibration c = calibrate::read_calibration(o.file, o.sensitivity);
    if (!o.out.empty()) c.output = o.out;
    if (o.threads > 0) c.threads = o.threads;
    if (o.workers > 0) c.workers = o.workers;
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int workers = c.workers > 0 ? c.workers : std::max(1, cores / c.threads);
    const fs::path out(c.output);
    fs::create_directories(out);
    const FolderLock lock(out);
    const std::atomic<bool>& stop = catch_interrupts();
    Candidates runs(c, out, workers, stop, o.overwrite, o.quiet);
    fmt::print("grainlab calibrate {}: {} parameters, {} targets, {} workers × {} threads, "
               "folder {}\n",
               o.file, c.parameters.size(), c.targets.size(), workers, c.threads, out.string());
    if (!runs.journal().entries().empty())
        fmt::print("  continuing: {} runs are in the journal and are not run again\n",
                   runs.journal().entries().size());
    try {
        return o.sensitivity ? sensitivity(c, runs, out, start) : calibration(c, runs, out, start);
    } catch (const Interrupted&) {
        fmt::print("\ninterrupted: {} runs are in {}; the same command continues from there\n",
                   runs.journal().entries().size(), (out / "journal.jsonl").string());
        return 130;
    }
}

} // namespace grainlab::app
