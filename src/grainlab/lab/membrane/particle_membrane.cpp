#include "grainlab/lab/membrane/particle_membrane.hpp"

#include "grainlab/base/errors.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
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

MembraneLattice cylinder_lattice(double axis_radius, double bottom, double top,
                                 double sphere_radius, const char* key) {
    const double r = sphere_radius;
    if (!(r > 0.0) || !(axis_radius > 2.0 * r))
        throw SetupError(fmt::format("{} = {:.4g} mm: the membrane spheres must be positive and "
                                     "smaller than half the radius of the cylinder their centres "
                                     "lie on ({:.4g} mm)",
                                     key, 1e3 * r, 0.5e3 * axis_radius));
    // As many as fit: the chord 2R sin(π/n) between neighbours at least 2r.
    const auto n =
        static_cast<std::size_t>(std::floor(std::numbers::pi / std::asin(r / axis_radius)));
    if (n < 12)
        throw SetupError(fmt::format("{} = {:.4g} mm: a ring of the membrane around the specimen "
                                     "(centres {:.4g} mm from the axis) holds only {} spheres, "
                                     "too few to close it as a smooth surface (at least 12: a "
                                     "radius below {:.4g} mm)",
                                     key, 1e3 * r, 1e3 * axis_radius, n,
                                     1e3 * axis_radius * std::sin(std::numbers::pi / 12)));
    // The spheres grow to touch along the ring (a contact bond across a gap would pull its
    // pair together at once), and the rings are as far apart as makes the diagonal
    // neighbours touch too: every bond starts at its rest length.
    MembraneLattice l;
    l.per_ring = n;
    l.axis_radius = axis_radius;
    l.spacing = 2.0 * axis_radius * std::sin(std::numbers::pi / static_cast<double>(n));
    l.sphere_radius = 0.5 * l.spacing;
    l.pitch = std::sqrt(l.spacing * l.spacing - l.half_turn_chord() * l.half_turn_chord());
    const double height = top - bottom;
    if (!(height >= l.pitch))
        throw SetupError(fmt::format("{} = {:.4g} mm: the membrane's height ({:.4g} mm between "
                                     "its end rings' centres) holds fewer than two rings",
                                     key, 1e3 * r, 1e3 * height));
    l.rings = static_cast<std::size_t>(std::floor(height / l.pitch * (1 + 1e-12))) + 1;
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
                                   engine::MaterialIndex material)
    : lattice_(lattice), load_(lattice.centre.size()) {
    for (const Vec3& c : lattice.centre)
        id_.push_back(world.add_sphere(c, lattice.sphere_radius, material));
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

} // namespace grainlab::lab
