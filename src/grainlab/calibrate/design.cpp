#include "grainlab/calibrate/design.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

namespace grainlab::calibrate {

namespace {
/// Uniform in [0, 1) from the generator's top 53 bits.
double uniform(std::mt19937_64& g) {
    return static_cast<double>(g() >> 11) * 0x1.0p-53;
}

/// Fisher–Yates with the generator's own integers (std::shuffle's order is not standard).
template <class T>
void shuffle(std::vector<T>& v, std::mt19937_64& g) {
    for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[g() % i]);
}

double closest_pair(const std::vector<Point>& p) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < p.size(); ++a)
        for (std::size_t b = a + 1; b < p.size(); ++b) {
            double d = 0.0;
            for (std::size_t i = 0; i < p[a].size(); ++i)
                d += (p[a][i] - p[b][i]) * (p[a][i] - p[b][i]);
            best = std::min(best, d);
        }
    return best;
}
} // namespace

std::vector<Point> latin_hypercube(std::size_t n, std::size_t k, std::uint64_t seed, int tries) {
    std::mt19937_64 g(seed);
    std::vector<Point> best;
    double best_distance = -1.0;
    for (int t = 0; t < tries; ++t) {
        std::vector<Point> p(n, Point(k));
        std::vector<std::size_t> slice(n);
        for (std::size_t i = 0; i < k; ++i) {
            std::iota(slice.begin(), slice.end(), std::size_t{0});
            shuffle(slice, g);
            for (std::size_t j = 0; j < n; ++j)
                p[j][i] = (static_cast<double>(slice[j]) + uniform(g)) / static_cast<double>(n);
        }
        const double d = closest_pair(p);
        if (d > best_distance) best_distance = d, best = std::move(p);
    }
    return best;
}

MorrisDesign morris_design(std::size_t r, std::size_t k, int levels, std::uint64_t seed) {
    if (levels < 2 || levels % 2 != 0)
        throw std::invalid_argument("Morris levels must be even and at least 2");
    std::mt19937_64 g(seed);
    MorrisDesign d;
    d.delta = levels / (2.0 * (levels - 1));
    const auto step = static_cast<double>(levels - 1);
    for (std::size_t t = 0; t < r; ++t) {
        Point x(k), direction(k);
        for (std::size_t i = 0; i < k; ++i) {
            const auto level = static_cast<int>(g() % static_cast<std::uint64_t>(levels));
            x[i] = level / step;
            // From the lower half up by Δ, from the upper half down: every level equally often.
            direction[i] = level < levels / 2 ? d.delta : -d.delta;
        }
        std::vector<std::size_t> order(k);
        std::iota(order.begin(), order.end(), std::size_t{0});
        shuffle(order, g);
        d.points.push_back(x);
        for (const std::size_t i : order) {
            x[i] += direction[i];
            d.points.push_back(x);
            d.changed.push_back(i);
        }
    }
    return d;
}

} // namespace grainlab::calibrate
