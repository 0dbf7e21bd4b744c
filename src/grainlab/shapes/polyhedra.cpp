#include "grainlab/shapes/polyhedra.hpp"

#include "grainlab/base/errors.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace grainlab::shapes {

namespace {
constexpr double deg = std::numbers::pi / 180.0;

/// Adds the triangles of a face (a fan over its corners), each turned to face away from
/// `inside` (the shapes are convex or nearly so).
void face(TriangleMesh& m, std::initializer_list<std::uint32_t> corners, const Vec3& inside) {
    const std::vector<std::uint32_t> c(corners);
    for (std::size_t k = 1; k + 1 < c.size(); ++k) {
        std::array<std::uint32_t, 3> t{c[0], c[k], c[k + 1]};
        const Vec3 &a = m.vertex[t[0]], &b = m.vertex[t[1]], &d = m.vertex[t[2]];
        const Vec3 mid = (1.0 / 3.0) * (a + b + d);
        if (math::dot(math::cross(b - a, d - a), mid - inside) < 0.0) std::swap(t[1], t[2]);
        m.triangle.push_back(t);
    }
}
} // namespace

const char* to_string(PolyhedronKind k) {
    switch (k) {
    case PolyhedronKind::tetrahedron:
        return "tetrahedron";
    case PolyhedronKind::pentahedron:
        return "pentahedron";
    case PolyhedronKind::hexahedron:
        break;
    }
    return "hexahedron";
}

TriangleMesh make_polyhedron(const PolyhedronSpec& s) {
    if (!(s.t > 0.0 && s.W >= s.t && s.L >= s.W) || !std::isfinite(s.L))
        throw SetupError(fmt::format("polyhedron: axes L = {}, W = {}, t = {} m; accepted: L ≥ W ≥ "
                                     "t > 0",
                                     s.L, s.W, s.t));
    for (double a : {s.angle_abc, s.angle_abf, s.angle_adh})
        if (!(a > 45.0 && a <= 90.0))
            throw SetupError(
                fmt::format("polyhedron: corner angle {}°; accepted range: (45, 90]", a));
    // Corner A at the origin; the far edges lean in by t·cot(angle) (sides) and W·cot(ABC)
    // (base), which stays within the box for angles above 45° since L ≥ W ≥ t.
    const double lean_x = s.t / std::tan(s.angle_abf * deg),
                 lean_y = s.t / std::tan(s.angle_adh * deg);
    const double base =
        s.kind == PolyhedronKind::hexahedron ? s.W / std::tan(s.angle_abc * deg) : 0.0;
    TriangleMesh m;
    const Vec3 A{0, 0, 0}, B{s.L, 0, 0}, D{0, s.W, 0}, E{0, 0, s.t};
    const Vec3 F = B + Vec3{-lean_x, 0, s.t}, H = D + Vec3{0, -lean_y, s.t};
    switch (s.kind) {
    case PolyhedronKind::tetrahedron:
        m.vertex = {A, B, D, E};
        break;
    case PolyhedronKind::pentahedron:
        m.vertex = {A, B, D, E, F, H};
        break;
    case PolyhedronKind::hexahedron: {
        const Vec3 C{s.L - base, s.W, 0};
        // (G leans at most half-way to the x = 0 face, so it never meets H.)
        const Vec3 G = C + Vec3{-std::min(lean_x, 0.5 * C.x), -lean_y, s.t};
        m.vertex = {A, B, C, D, E, F, G, H};
        break;
    }
    }
    Vec3 inside{};
    for (const Vec3& v : m.vertex) inside += v;
    inside = (1.0 / static_cast<double>(m.vertex.size())) * inside;
    switch (s.kind) {
    case PolyhedronKind::tetrahedron: // A B D E
        face(m, {0, 1, 2}, inside), face(m, {0, 1, 3}, inside);
        face(m, {0, 2, 3}, inside), face(m, {1, 2, 3}, inside);
        break;
    case PolyhedronKind::pentahedron: // A B D E F H
        face(m, {0, 1, 2}, inside), face(m, {3, 4, 5}, inside);
        face(m, {0, 1, 4, 3}, inside), face(m, {1, 2, 5, 4}, inside), face(m, {2, 0, 3, 5}, inside);
        break;
    case PolyhedronKind::hexahedron: // A B C D E F G H
        face(m, {0, 1, 2, 3}, inside), face(m, {4, 5, 6, 7}, inside);
        face(m, {0, 1, 5, 4}, inside), face(m, {1, 2, 6, 5}, inside);
        face(m, {2, 3, 7, 6}, inside), face(m, {3, 0, 4, 7}, inside);
        break;
    }
    m.translate(-0.5 * (m.lower() + m.upper()));
    validate_solid(m, fmt::format("{} {}×{}×{} m", to_string(s.kind), s.L, s.W, s.t));
    return m;
}

double distance_for_angularity(double ac) {
    const double top = std::numbers::pi / 2 - 1.0;
    if (!(ac > 0.0 && ac < top))
        throw SetupError(
            fmt::format("angularity coefficient {}; accepted range: (0, {:.4f})", ac, top));
    double lo = 0.0, hi = std::numbers::pi; // excess(θ) rises with θ: bisection
    for (int k = 0; k < 100; ++k) {
        const double mid = 0.5 * (lo + hi);
        (mid / (2.0 * std::sin(0.5 * mid)) - 1.0 < ac ? lo : hi) = mid;
    }
    return 180.0 - 0.5 * (lo + hi) / deg;
}

double draw_lognormal(double m, double sd, math::Random& rng) {
    const double s2 = std::log(1.0 + sd * sd / (m * m));
    return std::exp(std::log(m) - 0.5 * s2 + std::sqrt(s2) * rng.normal());
}

void validate(const ShapeStatistics& s, const std::string& where) {
    auto need = [&](bool ok, const std::string& what) {
        if (!ok) throw SetupError(fmt::format("{}: {}", where, what));
    };
    need(s.t.mean > 0.0 && s.t.sd >= 0.0,
         fmt::format("t = {} ± {} m; accepted: mean > 0, sd ≥ 0", s.t.mean, s.t.sd));
    need(s.W.mean > 0.0 && s.W.sd >= 0.0,
         fmt::format("W = {} ± {} m; accepted: mean > 0, sd ≥ 0", s.W.mean, s.W.sd));
    need(s.aspect.mean >= 1.0 && s.aspect.sd >= 0.0,
         fmt::format("L/t = {} ± {}; accepted: mean ≥ 1, sd ≥ 0", s.aspect.mean, s.aspect.sd));
    need(s.angularity.mean > 0.0 && s.angularity.mean < 0.5 && s.angularity.sd >= 0.0,
         fmt::format("AC = {} ± {}; accepted: mean in (0, 0.5), sd ≥ 0", s.angularity.mean,
                     s.angularity.sd));
    need(s.hexahedra >= 0.0 && s.pentahedra >= 0.0 && s.tetrahedra >= 0.0 &&
             s.hexahedra + s.pentahedra + s.tetrahedra > 0.0,
         "the shares of hexahedra, pentahedra and tetrahedra must be ≥ 0 and not all 0");
    need(s.angle_min > 45.0 && s.angle_min <= 90.0,
         fmt::format("angle_min = {}°; accepted range: (45, 90]", s.angle_min));
}

GrainDraw draw_grain(const ShapeStatistics& s, math::Random& rng, const std::string& where) {
    validate(s, where);
    GrainDraw g;
    const double total = s.hexahedra + s.pentahedra + s.tetrahedra;
    const double u = rng.uniform() * total;
    g.shape.kind = u < s.hexahedra                  ? PolyhedronKind::hexahedron
                   : u < s.hexahedra + s.pentahedra ? PolyhedronKind::pentahedron
                                                    : PolyhedronKind::tetrahedron;
    // Redraws keep every grain physical (t > 0, L/t ≥ 1, AC in range); with Table 1's values
    // they are rare, so the drawn quantities keep their distributions.
    do g.shape.t = s.t.mean + s.t.sd * rng.normal();
    while (!(g.shape.t > 0.1 * s.t.mean));
    double aspect = 0.0;
    do aspect = draw_lognormal(s.aspect.mean, s.aspect.sd, rng);
    while (aspect < 1.0);
    g.shape.L = aspect * g.shape.t;
    int tries = 0;
    do g.shape.W = s.W.mean + s.W.sd * rng.normal();
    while (!(g.shape.W >= g.shape.t && g.shape.W <= g.shape.L) && ++tries < 100);
    if (tries == 100) g.shape.W = 0.5 * (g.shape.t + g.shape.L);
    do g.angularity = draw_lognormal(s.angularity.mean, s.angularity.sd, rng);
    while (!(g.angularity < 0.5));
    g.shape.angle_abc = rng.uniform(s.angle_min, 90.0);
    g.shape.angle_abf = rng.uniform(s.angle_min, 90.0);
    g.shape.angle_adh = rng.uniform(s.angle_min, 90.0);
    return g;
}

} // namespace grainlab::shapes
