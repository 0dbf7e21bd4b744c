#include "grainlab/shapes/sphere_fill.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/math/random.hpp"
#include "grainlab/shapes/union_properties.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <numbers>
#include <numeric>

namespace grainlab::shapes {

void validate(const FillSettings& s, const std::string& where) {
    auto bad = [&](const char* key, double v, const char* range) {
        return SetupError(fmt::format("{}: {} = {}; accepted range: {}", where, key, v, range));
    };
    if (!(s.distance >= 0.0 && s.distance < 180.0))
        throw bad("distance", s.distance, "[0, 180) degrees");
    if (!(s.ratio > 0.0 && s.ratio <= 1.0)) throw bad("ratio", s.ratio, "(0, 1]");
    if (s.max_pebbles < 1) throw bad("max_pebbles", s.max_pebbles, ">= 1");
    if (s.resolution < 8 || s.resolution > 200) throw bad("resolution", s.resolution, "8 to 200");
}

FilledShape fill_with_spheres(const TriangleMesh& solid, const FillSettings& s, bool fidelity) {
    validate(s, "sphere filling");
    const Vec3 lo = solid.lower(), hi = solid.upper(), ext = hi - lo;
    const double h = std::max({ext.x, ext.y, ext.z}) / s.resolution;
    struct Candidate {
        Vec3 x;
        double r;
    };
    std::vector<Candidate> cand;
    const int nx = std::max(1, static_cast<int>(ext.x / h)),
              ny = std::max(1, static_cast<int>(ext.y / h)),
              nz = std::max(1, static_cast<int>(ext.z / h));
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= nx; ++i) {
                const Vec3 x = lo + Vec3{ext.x * i / nx, ext.y * j / ny, ext.z * k / nz};
                const double d = solid.signed_distance(x);
                if (d < 0.0) cand.push_back({x, -d});
            }
    if (cand.empty()) throw SetupError("sphere filling: no grid node lies inside the surface");
    // Largest first; ties in grid order, so the result is reproducible.
    std::vector<std::size_t> order(cand.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](auto a, auto b) { return cand[a].r > cand[b].r; });
    const double r_min = s.ratio * cand[order.front()].r;
    const double cos_min = std::cos((180.0 - s.distance) * std::numbers::pi / 180.0);
    FilledShape out;
    for (std::size_t idx : order) {
        if (static_cast<int>(out.centre.size()) >= s.max_pebbles) break;
        const Candidate& c = cand[idx];
        if (c.r < r_min) break;
        bool ok = true;
        for (std::size_t k = 0; k < out.centre.size() && ok; ++k) {
            const double rk = out.radius[k], d = math::norm(c.x - out.centre[k]);
            if (d + c.r <= rk) ok = false; // inside a pebble: adds nothing
            // d² = r² + rk² − 2 r rk cos θ at the crossing circle: θ ≥ θ_min.
            else if (d < c.r + rk && d * d < c.r * c.r + rk * rk - 2.0 * c.r * rk * cos_min)
                ok = false;
        }
        if (!ok) continue;
        out.centre.push_back(c.x);
        out.radius.push_back(c.r);
    }
    if (fidelity) out.fidelity = measure_fidelity(solid, out.centre, out.radius);
    return out;
}

Fidelity measure_fidelity(const TriangleMesh& solid, const std::vector<Vec3>& centre,
                          const std::vector<double>& radius, int samples) {
    Fidelity f;
    f.pebbles = centre.size();
    const double v = solid.volume();
    f.equivalent_diameter = std::cbrt(6.0 * v / std::numbers::pi);
    f.volume_ratio = union_properties(centre, radius, 256).volume / v;
    // Surface samples by area (fixed seed: the same report for the same pebbles).
    std::vector<double> cum;
    double total = 0.0;
    for (const auto& t : solid.triangle) {
        const Vec3 &a = solid.vertex[t[0]], &b = solid.vertex[t[1]], &c = solid.vertex[t[2]];
        total += 0.5 * math::norm(math::cross(b - a, c - a));
        cum.push_back(total);
    }
    math::Random rng(12345);
    double sum = 0.0;
    for (int n = 0; n < samples; ++n) {
        const auto k = static_cast<std::size_t>(
            std::lower_bound(cum.begin(), cum.end(), rng.uniform() * total) - cum.begin());
        const auto& t = solid.triangle[std::min(k, solid.triangle.size() - 1)];
        double u = rng.uniform(), w = rng.uniform();
        if (u + w > 1.0) u = 1.0 - u, w = 1.0 - w;
        const Vec3 p = solid.vertex[t[0]] + u * (solid.vertex[t[1]] - solid.vertex[t[0]]) +
                       w * (solid.vertex[t[2]] - solid.vertex[t[0]]);
        double d = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < centre.size(); ++j)
            d = std::min(d, std::fabs(math::norm(p - centre[j]) - radius[j]));
        sum += d;
        f.max_distance = std::max(f.max_distance, d);
    }
    f.mean_distance = sum / samples;
    return f;
}

} // namespace grainlab::shapes
