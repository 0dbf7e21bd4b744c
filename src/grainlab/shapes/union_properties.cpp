#include "grainlab/shapes/union_properties.hpp"

#include "grainlab/base/errors.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <fmt/format.h>
#include <numbers>

namespace grainlab::shapes {

namespace {
struct Moments {
    double v = 0.0;
    Vec3 first;                // ∫ x dV
    std::array<double, 9> s{}; // ∫ x xᵀ dV
    void add_cube(const Vec3& c, double a) {
        const double vol = a * a * a, self = vol * a * a / 12.0; // ∫ (x − c)_i² dV of a cube
        v += vol;
        first += vol * c;
        const double x[3] = {c.x, c.y, c.z};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) s[3 * i + j] += vol * x[i] * x[j] + (i == j ? self : 0.0);
    }
};

struct Cell {
    Vec3 centre;
    double half;
    int level;
    std::vector<std::uint32_t> spheres; // those reaching into the cell
};

void check(const std::vector<Vec3>& centre, const std::vector<double>& radius) {
    if (centre.empty() || centre.size() != radius.size())
        throw SetupError("a clump needs at least one pebble, with one radius per centre");
    for (std::size_t k = 0; k < radius.size(); ++k)
        if (!(radius[k] > 0.0) || !std::isfinite(radius[k]) || !math::is_finite(centre[k]))
            throw SetupError(
                fmt::format("clump pebble {}: radius {} m, or its centre, is not finite and > 0",
                            k + 1, radius[k]));
}
} // namespace

UnionProperties union_properties(const std::vector<Vec3>& centre, const std::vector<double>& radius,
                                 int resolution) {
    check(centre, radius);
    Vec3 lo = centre[0], hi = centre[0];
    for (std::size_t k = 0; k < centre.size(); ++k) {
        const Vec3 r{radius[k], radius[k], radius[k]};
        const Vec3 a = centre[k] - r, b = centre[k] + r;
        lo = {std::min(lo.x, a.x), std::min(lo.y, a.y), std::min(lo.z, a.z)};
        hi = {std::max(hi.x, b.x), std::max(hi.y, b.y), std::max(hi.z, b.z)};
    }
    const double edge = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    int levels = 0;
    while ((1 << levels) < resolution) ++levels;

    Moments m;
    std::vector<Cell> stack;
    Cell root{0.5 * (lo + hi), 0.5 * edge, 0, {}};
    for (std::uint32_t k = 0; k < centre.size(); ++k) root.spheres.push_back(k);
    stack.push_back(std::move(root));
    while (!stack.empty()) {
        Cell cell = std::move(stack.back());
        stack.pop_back();
        const double h = cell.half;
        bool inside = false;
        std::vector<std::uint32_t> near;
        for (std::uint32_t k : cell.spheres) {
            const Vec3 d = centre[k] - cell.centre;
            const Vec3 far{std::fabs(d.x) + h, std::fabs(d.y) + h, std::fabs(d.z) + h};
            const double r2 = radius[k] * radius[k];
            if (math::norm2(far) <= r2) { // the farthest corner is inside: all is
                inside = true;
                break;
            }
            const Vec3 gap{std::max(0.0, std::fabs(d.x) - h), std::max(0.0, std::fabs(d.y) - h),
                           std::max(0.0, std::fabs(d.z) - h)};
            if (math::norm2(gap) < r2) near.push_back(k);
        }
        if (inside) {
            m.add_cube(cell.centre, 2.0 * h);
            continue;
        }
        if (near.empty()) continue;
        if (cell.level == levels) { // finest level: the centre decides
            for (std::uint32_t k : near)
                if (math::norm2(centre[k] - cell.centre) <= radius[k] * radius[k]) {
                    m.add_cube(cell.centre, 2.0 * h);
                    break;
                }
            continue;
        }
        const double q = 0.5 * h;
        for (int c = 0; c < 8; ++c)
            stack.push_back({cell.centre + Vec3{c & 1 ? q : -q, c & 2 ? q : -q, c & 4 ? q : -q}, q,
                             cell.level + 1, near});
    }

    UnionProperties out;
    out.volume = m.v;
    out.centroid = (1.0 / m.v) * m.first;
    const double xc[3] = {out.centroid.x, out.centroid.y, out.centroid.z};
    std::array<double, 9> s = m.s; // about the centroid
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) s[3 * i + j] -= m.v * xc[i] * xc[j];
    const double trace = s[0] + s[4] + s[8];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) out.inertia[3 * i + j] = (i == j ? trace : 0.0) - s[3 * i + j];
    return out;
}

namespace {
/// Centred on the centroid and turned into the principal frame.
PlacedClump principal(const UnionProperties& u, const std::vector<Vec3>& centre,
                      const std::vector<double>& radius) {
    Eigen::Matrix3d inertia;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) inertia(i, j) = u.inertia[3 * i + j];
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
    Eigen::Matrix3d axes = eig.eigenvectors(); // columns: principal axes, moments ascending
    if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2); // a proper rotation
    ClumpGeometry g;
    g.volume = u.volume;
    g.inertia_per_density = {eig.eigenvalues()(0), eig.eigenvalues()(1), eig.eigenvalues()(2)};
    for (std::size_t k = 0; k < centre.size(); ++k) {
        const Vec3 d = centre[k] - u.centroid;
        const Eigen::Vector3d b = axes.transpose() * Eigen::Vector3d(d.x, d.y, d.z);
        g.centre.push_back({b(0), b(1), b(2)});
        g.radius.push_back(radius[k]);
    }
    auto column = [&](int c) { return Vec3{axes(0, c), axes(1, c), axes(2, c)}; };
    return {g, u.centroid, math::from_columns(column(0), column(1), column(2))};
}
} // namespace

ClumpGeometry clump_geometry(const std::vector<Vec3>& centre, const std::vector<double>& radius,
                             int resolution) {
    return principal(union_properties(centre, radius, resolution), centre, radius).geometry;
}

PlacedClump disjoint_clump(const std::vector<Vec3>& centre, const std::vector<double>& radius) {
    check(centre, radius);
    for (std::size_t a = 0; a < centre.size(); ++a)
        for (std::size_t b = a + 1; b < centre.size(); ++b)
            if (math::norm(centre[a] - centre[b]) < radius[a] + radius[b])
                throw SetupError(fmt::format(
                    "pebbles {} and {} overlap: use clump_geometry (the union)", a + 1, b + 1));
    UnionProperties u;
    Vec3 first{};
    std::vector<double> v(centre.size());
    for (std::size_t k = 0; k < centre.size(); ++k) {
        v[k] = 4.0 / 3.0 * std::numbers::pi * radius[k] * radius[k] * radius[k];
        u.volume += v[k];
        first += v[k] * centre[k];
    }
    u.centroid = (1.0 / u.volume) * first;
    for (std::size_t k = 0; k < centre.size(); ++k) {
        const Vec3 d = centre[k] - u.centroid;
        const double x[3] = {d.x, d.y, d.z}, own = 0.4 * v[k] * radius[k] * radius[k];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                u.inertia[3 * i + j] +=
                    (i == j ? own + v[k] * math::norm2(d) : 0.0) - v[k] * x[i] * x[j];
    }
    return principal(u, centre, radius);
}

} // namespace grainlab::shapes
