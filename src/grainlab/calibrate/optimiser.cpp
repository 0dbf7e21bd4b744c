#include "grainlab/calibrate/optimiser.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <nlopt.hpp>
#include <numeric>

namespace grainlab::calibrate {

namespace {
struct Call {
    const std::function<double(const Point&)>* f;
    std::exception_ptr failure;
    SearchResult* result;
};

double call(const std::vector<double>& x, std::vector<double>&, void* data) {
    auto* c = static_cast<Call*>(data);
    try {
        const double v = (*c->f)(x);
        ++c->result->evaluations;
        if (c->result->evaluations == 1 || v < c->result->objective)
            c->result->objective = v, c->result->best = x;
        return v;
    } catch (...) {
        c->failure = std::current_exception();
        throw nlopt::forced_stop();
    }
}

const char* reason(nlopt::result r) {
    switch (r) {
    case nlopt::STOPVAL_REACHED:
        return "the misfit reached the noise floor";
    case nlopt::XTOL_REACHED:
        return "the step became smaller than the tolerance";
    case nlopt::MAXEVAL_REACHED:
        return "the budget of runs was spent";
    case nlopt::ROUNDOFF_LIMITED:
        return "round-off limited the search";
    default:
        return "the optimiser stopped";
    }
}
} // namespace

std::vector<std::size_t> search_starts(const std::vector<Point>& points,
                                       const std::vector<double>& objective, std::size_t count,
                                       double separation) {
    std::vector<std::size_t> order(points.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return objective[a] < objective[b]; });
    const auto distance = [&](std::size_t a, std::size_t b) {
        double d = 0.0;
        for (std::size_t i = 0; i < points[a].size(); ++i)
            d = std::max(d, std::abs(points[a][i] - points[b][i]));
        return d;
    };
    std::vector<std::size_t> starts;
    for (const std::size_t i : order) {
        if (starts.size() == count || !std::isfinite(objective[i])) break;
        if (std::all_of(starts.begin(), starts.end(),
                        [&](std::size_t s) { return distance(i, s) >= separation; }))
            starts.push_back(i);
    }
    return starts;
}

SearchResult minimise(const std::function<double(const Point&)>& f, const Search& s) {
    const std::size_t k = s.start.size();
    SearchResult result;
    result.best = s.start;
    result.objective = std::numeric_limits<double>::infinity();
    if (s.evaluations <= 0) {
        result.stopped = "no runs were left for the search";
        return result;
    }
    nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(k));
    opt.set_lower_bounds(std::vector<double>(k, 0.0));
    opt.set_upper_bounds(std::vector<double>(k, 1.0));
    opt.set_initial_step(s.initial_step);
    opt.set_maxeval(s.evaluations);
    opt.set_stopval(s.floor);
    opt.set_xtol_abs(s.step_tolerance);
    Call c{&f, nullptr, &result};
    opt.set_min_objective(call, &c);
    std::vector<double> x = s.start;
    double value = 0.0;
    nlopt::result r = nlopt::FAILURE;
    try {
        r = opt.optimize(x, value);
    } catch (const std::exception&) {
        if (c.failure) std::rethrow_exception(c.failure);
        result.stopped = "the optimiser stopped";
        return result;
    }
    if (c.failure) std::rethrow_exception(c.failure);
    result.stopped = reason(r);
    return result;
}

} // namespace grainlab::calibrate
