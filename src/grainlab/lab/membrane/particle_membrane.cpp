#include "grainlab/lab/membrane/particle_membrane.hpp"

#include "grainlab/base/errors.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>

namespace grainlab::lab {

using engine::Vec3;

double MembraneLattice::half_turn_chord() const {
    return 2.0 * axis_radius * std::sin(0.5 * std::numbers::pi / static_cast<double>(per_ring));
}

double MembraneLattice::diagonal() const {
    // A diagonal neighbour is half a ring spacing round and a pitch up.
    return std::hypot(half_turn_chord(), pitch);
}

double MembraneLattice::largest_gap() const {
    return std::max(spacing, diagonal()) - 2.0 * sphere_radius;
}

double MembraneLattice::hole_radius() const {
    // The triangle of a ring edge and two diagonals: circumradius abc / (4 area).
    const double a = spacing, d = diagonal();
    const double area = 0.5 * a * std::sqrt(d * d - 0.25 * a * a);
    return a * d * d / (4.0 * area) - sphere_radius;
}

namespace {
/// sin(π/n) and the pitch per unit axis radius of a ring of n touching spheres whose diagonal
/// neighbours touch too: 2 √(sin²(π/n) − sin²(π/2n)).
double ring_sine(std::size_t n) {
    return std::sin(std::numbers::pi / static_cast<double>(n));
}
double unit_pitch(std::size_t n) {
    const double s = ring_sine(n), h = std::sin(0.5 * std::numbers::pi / static_cast<double>(n));
    return 2.0 * std::sqrt(s * s - h * h);
}

void check_radius(double r, double axis_radius, const char* key) {
    if (!(r > 0.0) || !(axis_radius > 2.0 * r))
        throw SetupError(fmt::format("{} = {:.4g} mm: the membrane spheres must be positive and "
                                     "smaller than half the radius of the cylinder their centres "
                                     "lie on ({:.4g} mm)",
                                     key, 1e3 * r, 0.5e3 * axis_radius));
}

/// As many spheres of radius r as fit round the cylinder of `axis_radius`; at least 12.
std::size_t ring_count(double r, double axis_radius, const char* key) {
    const auto n =
        static_cast<std::size_t>(std::floor(std::numbers::pi / std::asin(r / axis_radius)));
    if (n < 12)
        throw SetupError(fmt::format("{} = {:.4g} mm: a ring of the membrane around the specimen "
                                     "(centres {:.4g} mm from the axis) holds only {} spheres, "
                                     "too few to close it as a smooth surface (at least 12: a "
                                     "radius below {:.4g} mm)",
                                     key, 1e3 * r, 1e3 * axis_radius, n,
                                     1e3 * axis_radius * std::sin(std::numbers::pi / 12)));
    return n;
}

[[noreturn]] void too_low(double r, double height, const char* key) {
    throw SetupError(fmt::format("{} = {:.4g} mm: the membrane's height ({:.4g} mm between "
                                 "its end rings' centres) holds fewer than two rings",
                                 key, 1e3 * r, 1e3 * height));
}
} // namespace

MembraneLattice ring_lattice(std::size_t n, double axis_radius, double bottom, std::size_t rings) {
    MembraneLattice l;
    l.per_ring = n;
    l.rings = rings;
    l.axis_radius = axis_radius;
    l.spacing = 2.0 * axis_radius * ring_sine(n);
    l.sphere_radius = 0.5 * l.spacing;
    l.pitch = axis_radius * unit_pitch(n);
    const double dtheta = 2.0 * std::numbers::pi / static_cast<double>(n);
    for (std::size_t j = 0; j < l.rings; ++j)
        for (std::size_t i = 0; i < n; ++i) {
            const double theta = (static_cast<double>(i) + (j % 2 ? 0.5 : 0.0)) * dtheta;
            l.centre.push_back({axis_radius * std::cos(theta), axis_radius * std::sin(theta),
                                bottom + static_cast<double>(j) * l.pitch});
        }
    // Between ring j (L) and j + 1 (U): U[i + s] lies between L[i] and L[i + 1], s = j mod 2.
    for (std::size_t j = 0; j + 1 < l.rings; ++j) {
        const std::size_t s = j % 2;
        const auto at = [&](std::size_t ring, std::size_t i) {
            return static_cast<std::uint32_t>(ring * n + i % n);
        };
        for (std::size_t i = 0; i < n; ++i) {
            l.triangles.push_back({at(j, i), at(j, i + 1), at(j + 1, i + s)});
            l.triangles.push_back({at(j, i + 1), at(j + 1, i + 1 + s), at(j + 1, i + s)});
        }
    }
    return l;
}

MembraneLattice cylinder_lattice(double axis_radius, double bottom, double top,
                                 double sphere_radius, const char* key) {
    check_radius(sphere_radius, axis_radius, key);
    // The spheres grow to touch along the ring (a contact bond across a gap would pull its
    // pair together at once), and the rings are as far apart as makes the diagonal
    // neighbours touch too: every bond starts at its rest length.
    const std::size_t n = ring_count(sphere_radius, axis_radius, key);
    const double height = top - bottom, pitch = axis_radius * unit_pitch(n);
    if (!(height >= pitch)) too_low(sphere_radius, height, key);
    const auto rings = static_cast<std::size_t>(std::floor(height / pitch * (1 + 1e-12))) + 1;
    return ring_lattice(n, axis_radius, bottom, rings);
}

MembraneLattice fitted_lattice(double soil_radius, double bottom, double top, double sphere_radius,
                               const char* key) {
    check_radius(sphere_radius, soil_radius + sphere_radius, key);
    // For n spheres a ring, r = R sin(π/n) and the inner surface R − r touches the soil for
    // R = R_s / (1 − sin(π/n)); the pitch is then R p(n), and as many rings fit as leave the
    // height H ≥ 2r + (m − 1) p. Of the ring sizes whose r is within 10 % of the one asked
    // for, the one that leaves the least height over wins; that remainder is split between the
    // two ends.
    const std::size_t n0 = ring_count(sphere_radius, soil_radius + sphere_radius, key);
    const double height = top - bottom;
    MembraneLattice best;
    double best_left = std::numeric_limits<double>::infinity();
    for (std::size_t n = std::max<std::size_t>(12, n0 * 4 / 5); n <= n0 * 5 / 4 + 1; ++n) {
        const double s = ring_sine(n), axis = soil_radius / (1.0 - s);
        const double r = axis * s, pitch = axis * unit_pitch(n);
        if (std::fabs(r / sphere_radius - 1.0) > 0.1 || height - 2.0 * r < pitch) continue;
        const double steps = std::floor((height - 2.0 * r) / pitch * (1 + 1e-12));
        const double left = std::max(0.0, height - 2.0 * r - steps * pitch);
        if (left >= best_left) continue;
        best_left = left;
        best = ring_lattice(n, axis, bottom + r + 0.5 * left, static_cast<std::size_t>(steps) + 1);
    }
    if (best.centre.empty()) too_low(sphere_radius, height - 2.0 * sphere_radius, key);
    return best;
}

void check_membrane_holds(const MembraneLattice& lattice, double smallest_radius, const char* key) {
    const double hole = lattice.hole_radius();
    if (smallest_radius > hole) return;
    throw SetupError(fmt::format(
        "{} = {:.4g} mm: soil particles of radius {:.4g} mm could pass between the membrane's "
        "spheres (a lattice hole lets spheres up to {:.4g} mm through); the membrane spheres "
        "must be at most {:.4g} times the smallest soil particle's radius",
        key, 1e3 * lattice.sphere_radius, 1e3 * smallest_radius, 1e3 * hole,
        lattice.sphere_radius / hole));
}

MembraneElasticity lattice_elasticity(double kn, double ks) {
    // Uniform strain ε: each bond of direction n stretches by l n·ε·n and shears by l (εn)⊥;
    // over a node's three bond directions and its area √3/2 l², the energy density is that
    // of λ = √3/4 (kn − ks), μ = √3/4 (kn + ks) (docs/particle-membrane.md).
    return {2.0 * std::sqrt(3.0) * kn * (kn + ks) / (3.0 * kn + ks), (kn - ks) / (3.0 * kn + ks)};
}

double bond_normal_stiffness(double young_thickness, double shear_ratio) {
    return young_thickness / lattice_elasticity(1.0, shear_ratio).young_thickness;
}

ParticleMembrane::ParticleMembrane(engine::World& world, const MembraneLattice& lattice,
                                   engine::MaterialIndex material,
                                   const std::vector<engine::ParticleId>& ids)
    : lattice_(lattice), load_(lattice.centre.size()) {
    if (!ids.empty() && ids.size() != lattice.centre.size())
        throw SetupError(fmt::format("a saved particle membrane has {} sphere IDs for its {} "
                                     "lattice sites",
                                     ids.size(), lattice.centre.size()));
    for (std::size_t k = 0; k < lattice.centre.size(); ++k) {
        const Vec3& c = lattice.centre[k];
        id_.push_back(ids.empty() ? world.add_sphere(c, lattice.sphere_radius, material)
                                  : world.add_sphere(ids[k], c, lattice.sphere_radius, material));
    }
    at_.assign(id_.size(), 0);
}

std::size_t ParticleMembrane::index(const engine::World& world, std::size_t k) {
    const engine::ParticleStore& p = world.particles();
    std::uint32_t& at = at_[k];
    if (at >= p.size() || p.id[at] != id_[k])
        at = static_cast<std::uint32_t>(p.index_of(id_[k])); // reordered since
    return at;
}

void ParticleMembrane::apply_pressure(engine::World& world, double p) {
    for (std::size_t k = 0; k < id_.size(); ++k) index(world, k); // at_ up to date
    std::fill(load_.begin(), load_.end(), Vec3{});
    const engine::ParticleStore& ps = world.particles();
    for (const auto& [a, b, c] : lattice_.triangles) {
        const Vec3 xa = ps.pos[at_[a]], xb = ps.pos[at_[b]], xc = ps.pos[at_[c]];
        // A n / 3 of the triangle where it is now: the load follows the membrane.
        const Vec3 share = math::cross(xb - xa, xc - xa) * (-p / 6.0);
        load_[a] += share, load_[b] += share, load_[c] += share;
    }
    engine::ParticleStore& out = world.particles();
    for (std::size_t k = 0; k < id_.size(); ++k) out.set_external_load(at_[k], load_[k], Vec3{});
}

namespace {
/// x moved towards the z axis by d.
Vec3 inward(const Vec3& x, double d) {
    const double rho = std::hypot(x.x, x.y);
    const double f = (rho - d) / rho;
    return {x.x * f, x.y * f, x.z};
}
} // namespace

double ParticleMembrane::ring_area(const engine::World& world, std::size_t j) {
    const engine::ParticleStore& p = world.particles();
    const std::size_t n = lattice_.per_ring;
    double twice = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 a = inward(p.pos[index(world, j * n + i)], lattice_.sphere_radius);
        const Vec3 b = inward(p.pos[index(world, j * n + (i + 1) % n)], lattice_.sphere_radius);
        twice += a.x * b.y - a.y * b.x;
    }
    return 0.5 * twice;
}

double ParticleMembrane::enclosed_volume(const engine::World& world, double bottom, double top) {
    for (std::size_t k = 0; k < id_.size(); ++k) index(world, k); // at_ up to date
    const engine::ParticleStore& p = world.particles();
    const double r = lattice_.sphere_radius;
    const auto x = [&](std::uint32_t k) { return inward(p.pos[at_[k]], r); };
    // Divergence theorem: V = Σ x_a · (x_b × x_c) / 6 over the outward-facing triangles, the
    // caps as fans about their ring's centroid (the top facing up, the bottom down).
    double six = 0.0;
    for (const auto& [a, b, c] : lattice_.triangles)
        six += math::dot(x(a), math::cross(x(b), x(c)));
    const std::size_t n = lattice_.per_ring, last = lattice_.rings - 1;
    const auto cap = [&](std::size_t j) {
        Vec3 centroid{};
        for (std::size_t i = 0; i < n; ++i) centroid += x(static_cast<std::uint32_t>(j * n + i));
        centroid = centroid * (1.0 / static_cast<double>(n));
        double sum = 0.0;
        for (std::size_t i = 0; i < n; ++i)
            sum += math::dot(centroid,
                             math::cross(x(static_cast<std::uint32_t>(j * n + i)),
                                         x(static_cast<std::uint32_t>(j * n + (i + 1) % n))));
        return sum;
    };
    six += cap(last) - cap(0);
    double z_bottom = 0.0, z_top = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        z_bottom += p.pos[at_[i]].z, z_top += p.pos[at_[last * n + i]].z;
    z_bottom /= static_cast<double>(n), z_top /= static_cast<double>(n);
    return six / 6.0 + ring_area(world, 0) * (z_bottom - bottom) +
           ring_area(world, last) * (top - z_top);
}

} // namespace grainlab::lab
