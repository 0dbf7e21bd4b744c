// The membrane's elements, loads and integration (membrane.hpp; docs/membrane.md).

#include "grainlab/engine/membrane/membrane.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/engine/membrane/dkt.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace grainlab::engine {

namespace {
/// Area ratios beyond which an element is taken as collapsed or torn rather than deformed.
constexpr double collapsed_ratio = 0.05, torn_ratio = 20.0;

/// Spectral norm of the 2×2 matrix [[a, b], [c, d]].
double norm2x2(double a, double b, double c, double d) {
    return 0.5 * (std::hypot(a + d, c - b) + std::hypot(a - d, b + c));
}

void check_material(const std::string& name, const MembraneMaterial& m) {
    auto refuse = [&](const char* key, double v, const char* range) {
        throw SetupError(fmt::format("membrane '{}': {} = {} is outside {}", name, key, v, range));
    };
    if (!(m.young > 0.0) || !std::isfinite(m.young)) refuse("young", m.young, "(0, ∞) Pa");
    if (!(m.poisson >= 0.0 && m.poisson < 0.5)) refuse("poisson", m.poisson, "[0, 0.5)");
    if (!(m.thickness > 0.0) || !std::isfinite(m.thickness))
        refuse("thickness", m.thickness, "(0, ∞) m");
    if (!(m.density > 0.0) || !std::isfinite(m.density))
        refuse("density", m.density, "(0, ∞) kg/m³");
    if (!(m.damping >= 0.0 && m.damping < 1.0)) refuse("damping", m.damping, "[0, 1)");
}
} // namespace

Membrane::Membrane(std::string name, std::vector<Vec3> nodes, std::vector<Triangle> triangles,
                   const MembraneMaterial& material)
    : pos(std::move(nodes)), name_(std::move(name)), material_(material),
      triangles_(std::move(triangles)) {
    check_material(name_, material_);
    if (triangles_.empty()) throw SetupError(fmt::format("membrane '{}' has no elements", name_));
    for (const Triangle& tri : triangles_)
        for (std::uint32_t v : tri)
            if (v >= pos.size())
                throw SetupError(fmt::format("membrane '{}': an element names node {} of {}", name_,
                                             v, pos.size()));
    const std::vector<Vec3> placed = pos;
    set_reference(placed);
}

void Membrane::set_reference(const std::vector<Vec3>& nodes) {
    const std::size_t n = nodes.size();
    if (!reference_.empty() && n != reference_.size())
        throw SetupError(fmt::format("membrane '{}': {} reference places for {} nodes", name_, n,
                                     reference_.size()));
    reference_ = pos = pos_at_mark_ = nodes;
    vel.assign(n, {});
    force.assign(n, {});
    pressure_force_.assign(n, {});
    contact_force_.assign(n, {});
    fixed.resize(n, 0);
    contact_k.assign(n, 0.0);
    mass_.assign(n, 0.0);
    elastic_k_.assign(n, 0.0);
    dm_inv_.clear();
    area0_.clear();
    const double E = material_.young, nu = material_.poisson, t = material_.thickness;
    const double k = E / (1.0 - nu * nu), c = 0.5 * (1.0 - nu);
    for (std::size_t e = 0; e < triangles_.size(); ++e) {
        const Triangle& tri = triangles_[e];
        const Vec3 d2 = pos[tri[1]] - pos[tri[0]], d3 = pos[tri[2]] - pos[tri[0]];
        const double twice_area = math::norm(math::cross(d2, d3));
        const double l2 = math::norm(d2);
        if (!(twice_area > 1e-12 * (math::norm2(d2) + math::norm2(d3))))
            throw SetupError(fmt::format(
                "membrane '{}': element {} (nodes {}, {}, {}) is degenerate (zero area)", name_, e,
                tri[0], tri[1], tri[2]));
        // Reference frame: X₁ at the origin, X₂ on the first axis, X₃ above it.
        const Vec3 e1 = d2 * (1.0 / l2);
        const double x3 = math::dot(d3, e1), y3 = twice_area / l2;
        // Dm = [[l2, x3], [0, y3]], so Dm⁻¹ = [[1/l2, −x3/(l2 y3)], [0, 1/y3]].
        dm_inv_.push_back({1.0 / l2, -x3 / (l2 * y3), 0.0, 1.0 / y3});
        const double a0 = 0.5 * twice_area;
        area0_.push_back(a0);
        const std::array<double, 4>& m = dm_inv_.back();
        const double ga[3] = {-(m[0] + m[2]), m[0], m[2]}; // ∂N_i/∂X
        const double gb[3] = {-(m[1] + m[3]), m[1], m[3]}; // ∂N_i/∂Y
        const double s = t * a0 * k;
        for (int i = 0; i < 3; ++i) {
            mass_[tri[i]] += material_.density * t * a0 / 3.0;
            double row = 0.0;
            for (int j = 0; j < 3; ++j)
                row += s * norm2x2(ga[i] * ga[j] + c * gb[i] * gb[j],
                                   nu * ga[i] * gb[j] + c * gb[i] * ga[j],
                                   nu * gb[i] * ga[j] + c * ga[i] * gb[j],
                                   gb[i] * gb[j] + c * ga[i] * ga[j]);
            elastic_k_[tri[i]] += row;
        }
    }
    for (std::size_t i = 0; i < n; ++i)
        if (mass_[i] == 0.0)
            throw SetupError(fmt::format("membrane '{}': node {} belongs to no element", name_, i));
    orientation.assign(n, {});
    angular_velocity.assign(n, {});
    torque.assign(n, {});
    rotary_.assign(n, t * t / 12.0);
    if (material_.bending) set_bending();
    inertia_ = mass_;
    update_damping();
}

void Membrane::set_bending() {
    const double E = material_.young, nu = material_.poisson, t = material_.thickness;
    const double rigidity = E * t * t * t / (12.0 * (1.0 - nu * nu));
    const std::size_t n = pos.size();
    bending_k_.clear();
    normal0_.clear();
    // For an element of height h a rotation's stiffness goes as D and a deflection's as D/h², so
    // their frequencies go as √(D/I) and √(D/(m h²)): rotary inertias of m h² keep the two alike
    // (the plate's own m t²/12 is far smaller).
    std::vector<double> h2(n, std::numeric_limits<double>::infinity());
    std::vector<std::array<double, 81>> full;
    for (const Triangle& tri : triangles_) {
        const Vec3 d2 = pos[tri[1]] - pos[tri[0]], d3 = pos[tri[2]] - pos[tri[0]];
        const Vec3 normal = math::cross(d2, d3);
        const double twice_area = math::norm(normal), l2 = math::norm(d2);
        const Vec3 e1 = d2 * (1.0 / l2);
        normal0_.push_back(normal * (1.0 / twice_area));
        full.push_back(dkt_stiffness(l2, math::dot(d3, e1), twice_area / l2, rigidity, nu));
        std::array<double, 36>& k = bending_k_.emplace_back();
        for (int r = 0; r < 6; ++r)
            for (int c = 0; c < 6; ++c)
                k[6 * r + c] = full.back()[9 * (3 * (r / 2) + 1 + r % 2) + 3 * (c / 2) + 1 + c % 2];
        const double longest =
            std::max({l2, math::norm(d3), math::norm(pos[tri[2]] - pos[tri[1]])});
        for (std::uint32_t v : tri) h2[v] = std::min(h2[v], std::pow(twice_area / longest, 2));
    }
    for (std::size_t i = 0; i < n; ++i) rotary_[i] = std::max(rotary_[i], h2[i]);
    // Gershgorin rows of M⁻¹K over translations and rotations (masses of one node's size), in
    // N/m: the deflection's with the element's normal, the larger rotation's.
    std::vector<double> kt(n, 0.0), kr(n, 0.0);
    for (std::size_t e = 0; e < triangles_.size(); ++e) {
        const Triangle& tri = triangles_[e];
        const std::array<double, 81>& k = full[e];
        for (int a = 0; a < 3; ++a) {
            const double ra = std::sqrt(rotary_[tri[a]]);
            double row_w = 0.0, row_x = 0.0, row_y = 0.0;
            for (int b = 0; b < 3; ++b) {
                const double rb = std::sqrt(rotary_[tri[b]]);
                auto sum = [&](int r) {
                    return std::fabs(k[9 * r + 3 * b]) +
                           (std::fabs(k[9 * r + 3 * b + 1]) + std::fabs(k[9 * r + 3 * b + 2])) / rb;
                };
                row_w += sum(3 * a);
                row_x += sum(3 * a + 1) / ra;
                row_y += sum(3 * a + 2) / ra;
            }
            kt[tri[a]] += row_w;
            kr[tri[a]] += std::max(row_x, row_y);
        }
    }
    for (std::size_t i = 0; i < n; ++i) elastic_k_[i] = std::max(elastic_k_[i] + kt[i], kr[i]);
}

void Membrane::update_damping() {
    damping_c_.resize(inertia_.size());
    // The node's own stiffness is half the row sum (exactly so for a chain of springs).
    for (std::size_t i = 0; i < inertia_.size(); ++i)
        damping_c_[i] = 2.0 * material_.damping * std::sqrt(inertia_[i] * 0.5 * elastic_k_[i]);
}

void Membrane::scale_inertia(double dt) {
    // 2√(m/(k_el + 2k_c)) ≥ √2 dt: stable at dt with room for contacts that double k_c before
    // the next estimate.
    for (std::size_t i = 0; i < inertia_.size(); ++i) {
        const double m = std::max(mass_[i], 0.5 * dt * dt * (elastic_k_[i] + 2.0 * contact_k[i]));
        work_.rescaled += 0.5 * (m - inertia_[i]) *
                          (math::norm2(vel[i]) + rotary_[i] * math::norm2(angular_velocity[i]));
        inertia_[i] = m;
    }
    update_damping();
}

double Membrane::total_mass() const {
    double m = 0.0;
    for (double mi : mass_) m += mi;
    return m;
}

void Membrane::clear_forces() {
    std::fill(force.begin(), force.end(), Vec3{});
    std::fill(pressure_force_.begin(), pressure_force_.end(), Vec3{});
    std::fill(contact_force_.begin(), contact_force_.end(), Vec3{});
    std::fill(torque.begin(), torque.end(), Vec3{});
    std::fill(contact_k.begin(), contact_k.end(), 0.0);
    gravity_ = {};
}

Membrane::Deformation Membrane::deform(std::size_t e) const {
    const Triangle& tri = triangles_[e];
    const std::array<double, 4>& m = dm_inv_[e];
    const Vec3 d2 = pos[tri[1]] - pos[tri[0]], d3 = pos[tri[2]] - pos[tri[0]];
    // F = [d2, d3] Dm⁻¹, column by column.
    const Vec3 f1 = m[0] * d2 + m[2] * d3, f2 = m[1] * d2 + m[3] * d3;
    const double c11 = math::dot(f1, f1), c12 = math::dot(f1, f2), c22 = math::dot(f2, f2);
    // U = √C = (C + J I)/√(tr C + 2J) with J = √det C, the area ratio.
    const double J = math::norm(math::cross(f1, f2));
    const double tau = std::sqrt(c11 + c22 + 2.0 * J);
    const double u11 = (c11 + J) / tau, u12 = c12 / tau, u22 = (c22 + J) / tau;
    Deformation d;
    d.area_ratio = J;
    // R = F U⁻¹, U⁻¹ = [[u22, −u12], [−u12, u11]] / J.
    d.r1 = (u22 / J) * f1 - (u12 / J) * f2;
    d.r2 = (u11 / J) * f2 - (u12 / J) * f1;
    d.e11 = u11 - 1.0, d.e22 = u22 - 1.0, d.e12 = u12;
    const double nu = material_.poisson, k = material_.young / (1.0 - nu * nu);
    d.s11 = k * (d.e11 + nu * d.e22);
    d.s22 = k * (d.e22 + nu * d.e11);
    d.s12 = k * (1.0 - nu) * d.e12;
    return d;
}

void Membrane::check_element(std::size_t e, double area_ratio, std::uint64_t step) const {
    if (area_ratio > collapsed_ratio && area_ratio < torn_ratio) return;
    const Triangle& tri = triangles_[e];
    throw SimulationError(fmt::format(
        "membrane '{}': element {} (nodes {}, {}, {}) has {} to {:.3g} of its area at step {}; "
        "likely causes: a time step too large for the membrane, a pressure far beyond its "
        "stiffness, or particles pushing through it (mesh coarser than the grains)",
        name_, e, tri[0], tri[1], tri[2], area_ratio < 1.0 ? "collapsed" : "stretched", area_ratio,
        step));
}

void Membrane::add_elastic_forces(std::uint64_t step) {
    const double t = material_.thickness;
    for (std::size_t e = 0; e < triangles_.size(); ++e) {
        const Deformation d = deform(e);
        if (!(d.area_ratio > collapsed_ratio && d.area_ratio < torn_ratio))
            check_element(e, d.area_ratio, step);
        // First Piola stress P = R σ, columns; f_i = −A₀ t P ∇N_i.
        const Vec3 p1 = d.s11 * d.r1 + d.s12 * d.r2, p2 = d.s12 * d.r1 + d.s22 * d.r2;
        const std::array<double, 4>& m = dm_inv_[e];
        const double w = area0_[e] * t;
        const Vec3 f2 = -w * (m[0] * p1 + m[1] * p2), f3 = -w * (m[2] * p1 + m[3] * p2);
        const Triangle& tri = triangles_[e];
        force[tri[0]] -= f2 + f3;
        force[tri[1]] += f2;
        force[tri[2]] += f3;
        if (material_.bending) add_bending(e, d);
    }
}

Membrane::Bending Membrane::bending_rotations(std::size_t e, const Deformation& d) const {
    // Each corner's director, the reference normal turned with its node, tilts from the
    // element's normal n by θx about r1 (towards −r2) and θy about r2 (towards r1). Measured so,
    // the node's free turn about its own normal (which nothing holds) does not count.
    const Triangle& tri = triangles_[e];
    Bending b;
    for (int a = 0; a < 3; ++a) {
        const Vec3 director = math::rotate(orientation[tri[a]], normal0_[e]);
        b.theta[2 * a] = -math::dot(director, d.r2);
        b.theta[2 * a + 1] = math::dot(director, d.r1);
        b.director[a] = director;
    }
    return b;
}

void Membrane::add_bending(std::size_t e, const Deformation& d) {
    // E = ½ θᵀ K θ with θ = (−d·r2, d·r1) at each corner; the forces are its gradient. A turn
    // δφ of a node moves its director by δφ × d; moving the nodes tilts the facet's normal n by
    // δn and turns r1, r2 about it by δα, so that δθx = (d·n)(r2·δn) + θy δα and
    // δθy = −(d·n)(r1·δn) − θx δα, with r·δn = r·(e_a × δx_a)/|c| for node a (e_a its opposite
    // edge, c the facet's area vector) and α = ½(∂u₂/∂X − ∂u₁/∂Y) to first order.
    const Bending b = bending_rotations(e, d);
    const std::array<double, 36>& k = bending_k_[e];
    const Triangle& tri = triangles_[e];
    const Vec3 n = math::cross(d.r1, d.r2);
    double g[6]; // ∂E/∂θ
    for (int r = 0; r < 6; ++r) {
        g[r] = 0.0;
        for (int c = 0; c < 6; ++c) g[r] += k[6 * r + c] * b.theta[c];
    }
    double gx = 0.0, gy = 0.0, turn = 0.0;
    for (int a = 0; a < 3; ++a) {
        const Vec3& dir = b.director[a];
        torque[tri[a]] += g[2 * a] * math::cross(dir, d.r2) - g[2 * a + 1] * math::cross(dir, d.r1);
        const double dn = math::dot(dir, n);
        gx += g[2 * a] * dn, gy += g[2 * a + 1] * dn;
        turn += g[2 * a] * b.theta[2 * a + 1] - g[2 * a + 1] * b.theta[2 * a];
    }
    const double twice_area =
        math::norm(math::cross(pos[tri[1]] - pos[tri[0]], pos[tri[2]] - pos[tri[0]]));
    const std::array<double, 4>& m = dm_inv_[e];
    const double ga[3] = {-(m[0] + m[2]), m[0], m[2]}, gb[3] = {-(m[1] + m[3]), m[1], m[3]};
    for (int a = 0; a < 3; ++a) {
        const Vec3 edge = pos[tri[(a + 2) % 3]] - pos[tri[(a + 1) % 3]];
        const Vec3 tilt = (gx / twice_area) * math::cross(d.r2, edge) -
                          (gy / twice_area) * math::cross(d.r1, edge);
        force[tri[a]] -= tilt + (0.5 * turn) * (ga[a] * d.r2 - gb[a] * d.r1);
    }
}

void Membrane::add_pressure(double p) {
    for (const Triangle& tri : triangles_) {
        // (x₂ − x₁) × (x₃ − x₁) is twice the area along the normal: a third of −p A n each.
        const Vec3 twice = math::cross(pos[tri[1]] - pos[tri[0]], pos[tri[2]] - pos[tri[0]]);
        const Vec3 f = (-p / 6.0) * twice;
        for (std::uint32_t v : tri) force[v] += f, pressure_force_[v] += f;
    }
}

void Membrane::add_gravity(const Vec3& g) {
    gravity_ += g;
    for (std::size_t i = 0; i < pos.size(); ++i) force[i] += mass_[i] * g;
}

void Membrane::give_velocity(std::size_t node, const Vec3& v) {
    const std::uint8_t fx = fixed[node];
    const Vec3 old = vel[node];
    const Vec3 given{fx & fix_x ? v.x : old.x, fx & fix_y ? v.y : old.y, fx & fix_z ? v.z : old.z};
    work_.ties += 0.5 * inertia_[node] * (math::norm2(given) - math::norm2(old));
    vel[node] = given;
}

double Membrane::advance(double dt) {
    double largest2 = 0.0;
    for (std::size_t i = 0; i < pos.size(); ++i) {
        const double h = 0.5 * damping_c_[i] * dt / inertia_[i];
        const Vec3 a = force[i] * (dt / inertia_[i]);
        const Vec3 old = vel[i];
        Vec3 v = old;
        const std::uint8_t fx = fixed[i];
        if (!(fx & fix_x)) v.x = ((1.0 - h) * v.x + a.x) / (1.0 + h);
        if (!(fx & fix_y)) v.y = ((1.0 - h) * v.y + a.y) / (1.0 + h);
        if (!(fx & fix_z)) v.z = ((1.0 - h) * v.z + a.z) / (1.0 + h);
        // Each load's work over the step, F·½(v⁻ + v⁺)Δt. A fixed component keeps its velocity
        // against the force on it, so what fixes it works −F·v Δt; with the dampers' share this
        // balances the change of ½mv² exactly.
        const Vec3 mid = 0.5 * dt * (old + v);
        const Vec3 on_fixed{fx & fix_x ? force[i].x : 0.0, fx & fix_y ? force[i].y : 0.0,
                            fx & fix_z ? force[i].z : 0.0};
        work_.pressure += math::dot(pressure_force_[i], mid);
        work_.contacts += math::dot(contact_force_[i], mid);
        work_.gravity += mass_[i] * math::dot(gravity_, mid);
        work_.ties -= math::dot(on_fixed, mid);
        if (damping_c_[i] > 0.0) {
            const Vec3 free{fx & fix_x ? 0.0 : mid.x, fx & fix_y ? 0.0 : mid.y,
                            fx & fix_z ? 0.0 : mid.z};
            work_.damping += damping_c_[i] * math::norm2(free) / dt;
        }
        vel[i] = v;
        pos[i] += dt * v;
        largest2 = std::max(largest2, math::norm2(pos[i] - pos_at_mark_[i]));
    }
    if (material_.bending) advance_rotations(dt);
    return std::sqrt(largest2);
}

void Membrane::advance_rotations(double dt) {
    for (std::size_t i = 0; i < pos.size(); ++i) {
        if (fixed[i] & fix_rotation) continue; // held at its angular velocity: no work
        // The rotations' damping and inertia are the translations' times rotary_ (the same h).
        const double h = 0.5 * damping_c_[i] * dt / inertia_[i];
        const Vec3 old = angular_velocity[i];
        const Vec3 w = ((1.0 - h) * old + torque[i] * (dt / rotary_inertia(i))) * (1.0 / (1.0 + h));
        if (damping_c_[i] > 0.0)
            work_.damping += rotary_[i] * damping_c_[i] * math::norm2(0.5 * dt * (old + w)) / dt;
        angular_velocity[i] = w;
        orientation[i] = math::normalized(
            math::advance(orientation[i], math::rotate_inverse(orientation[i], w), dt));
    }
}

double Membrane::strain_energy() const {
    double w = 0.0, bent = 0.0;
    for (std::size_t e = 0; e < triangles_.size(); ++e) {
        const Deformation d = deform(e);
        w += area0_[e] * 0.5 * (d.s11 * d.e11 + d.s22 * d.e22 + 2.0 * d.s12 * d.e12);
        if (!material_.bending) continue;
        const std::array<double, 6> theta = bending_rotations(e, d).theta;
        const std::array<double, 36>& k = bending_k_[e];
        for (int r = 0; r < 6; ++r)
            for (int c = 0; c < 6; ++c) bent += 0.5 * theta[r] * k[6 * r + c] * theta[c];
    }
    return w * material_.thickness + bent;
}

double Membrane::kinetic_energy() const {
    double k = 0.0;
    for (std::size_t i = 0; i < pos.size(); ++i)
        k += 0.5 * inertia_[i] *
             (math::norm2(vel[i]) + rotary_[i] * math::norm2(angular_velocity[i]));
    return k;
}

double Membrane::critical_step() const {
    double dt = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < pos.size(); ++i)
        dt = std::min(dt, 2.0 * std::sqrt(inertia_[i] / elastic_k_[i]));
    return dt;
}

double Membrane::critical_step_with_contacts() const {
    // A contact spring adds k to the node's diagonal and k to its coupling with the particle.
    double dt = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < pos.size(); ++i)
        dt = std::min(dt, 2.0 * std::sqrt(inertia_[i] / (elastic_k_[i] + 2.0 * contact_k[i])));
    return dt;
}

Vec3 Membrane::normal(std::size_t e) const {
    const Triangle& tri = triangles_[e];
    const Vec3 n = math::cross(pos[tri[1]] - pos[tri[0]], pos[tri[2]] - pos[tri[0]]);
    return n * (1.0 / math::norm(n));
}

double Membrane::area(std::size_t e) const {
    const Triangle& tri = triangles_[e];
    return 0.5 * math::norm(math::cross(pos[tri[1]] - pos[tri[0]], pos[tri[2]] - pos[tri[0]]));
}

MembraneElementState Membrane::state(std::size_t e, const Vec3& a, const Vec3& b) const {
    const Deformation d = deform(e);
    // The tensors act in the reference frame; R carries them to the current plane, so a
    // current direction a has reference components (r1·a, r2·a).
    const double a1 = math::dot(d.r1, a), a2 = math::dot(d.r2, a);
    const double b1 = math::dot(d.r1, b), b2 = math::dot(d.r2, b);
    auto along = [](double t11, double t22, double t12, double x1, double x2, double y1,
                    double y2) { return x1 * (t11 * y1 + t12 * y2) + x2 * (t12 * y1 + t22 * y2); };
    MembraneElementState s;
    s.strain_aa = along(d.e11, d.e22, d.e12, a1, a2, a1, a2);
    s.strain_bb = along(d.e11, d.e22, d.e12, b1, b2, b1, b2);
    s.strain_ab = along(d.e11, d.e22, d.e12, a1, a2, b1, b2);
    s.stress_aa = along(d.s11, d.s22, d.s12, a1, a2, a1, a2);
    s.stress_bb = along(d.s11, d.s22, d.s12, b1, b2, b1, b2);
    s.stress_ab = along(d.s11, d.s22, d.s12, a1, a2, b1, b2);
    s.area_ratio = d.area_ratio;
    return s;
}

MembraneElementTensors Membrane::tensors(std::size_t e) const {
    const Deformation d = deform(e);
    const double r[2][3] = {{d.r1.x, d.r1.y, d.r1.z}, {d.r2.x, d.r2.y, d.r2.z}};
    const double strain[2][2] = {{d.e11, d.e12}, {d.e12, d.e22}};
    const double stress[2][2] = {{d.s11, d.s12}, {d.s12, d.s22}};
    MembraneElementTensors t;
    for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) { // the upper triangle, mirrored: exactly symmetric
            for (int i = 0; i < 2; ++i)
                for (int j = 0; j < 2; ++j) {
                    t.strain[3 * a + b] += strain[i][j] * r[i][a] * r[j][b];
                    t.stress[3 * a + b] += stress[i][j] * r[i][a] * r[j][b];
                }
            t.strain[3 * b + a] = t.strain[3 * a + b];
            t.stress[3 * b + a] = t.stress[3 * a + b];
        }
    return t;
}

double Membrane::volume_term() const {
    double v = 0.0;
    for (const Triangle& tri : triangles_)
        v += math::dot(pos[tri[0]], math::cross(pos[tri[1]], pos[tri[2]]));
    return v / 6.0;
}

} // namespace grainlab::engine
