#include "grainlab/engine/walls.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/math/triangle.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <numbers>

namespace grainlab::engine {

static_assert(std::is_same_v<std::variant_alternative_t<4, WallShape>, MeshWall> &&
              std::is_same_v<std::variant_alternative_t<5, WallShape>, MembraneWall>);

MembraneWall::MembraneWall(Membrane m)
    : membrane(std::move(m)),
      surface(membrane.pos, membrane.triangles(), fmt::format("membrane '{}'", membrane.name())) {}

Vec3 MembraneWall::velocity_at(std::uint32_t f, const Vec3& point) const {
    const auto& tri = membrane.triangles()[f];
    const auto w =
        math::barycentric(point, membrane.pos[tri[0]], membrane.pos[tri[1]], membrane.pos[tri[2]]);
    return w[0] * membrane.vel[tri[0]] + w[1] * membrane.vel[tri[1]] + w[2] * membrane.vel[tri[2]];
}

void MembraneWall::tie(std::uint32_t node, WallHandle wall) {
    if (node >= membrane.node_count())
        throw SetupError(fmt::format("membrane '{}': no node {} to tie (it has {})",
                                     membrane.name(), node, membrane.node_count()));
    membrane.fixed[node] = Membrane::fix_all;
    ties.push_back({node, wall});
}

namespace {
WallHit hit_from_point(const Vec3& x, const Vec3& cp, const Vec3& face_normal) {
    const Vec3 d = x - cp;
    const double dist = math::norm(d);
    if (dist > 0.0) return {dist, d * (1.0 / dist), cp};
    return {0.0, face_normal, cp}; // centre exactly on the surface
}
} // namespace

WallHit PlaneWall::hit(const Vec3& x) const {
    const double s = math::dot(x - point, normal);
    return {s, normal, x - s * normal};
}

WallHit DiscWall::hit(const Vec3& x) const {
    const Vec3 v = x - centre;
    const double s = math::dot(v, normal);
    Vec3 u = v - s * normal;
    const double ru = math::norm(u);
    if (ru > radius) u *= radius / ru;
    return hit_from_point(x, centre + u, s >= 0.0 ? normal : -normal);
}

WallHit RectangleWall::hit(const Vec3& x) const {
    const Vec3 v = x - centre;
    const double a = std::clamp(math::dot(v, axis_u), -half_u, half_u);
    const double b = std::clamp(math::dot(v, axis_v), -half_v, half_v);
    const Vec3 n = math::cross(axis_u, axis_v);
    return hit_from_point(x, centre + a * axis_u + b * axis_v, math::dot(v, n) >= 0.0 ? n : -n);
}

WallHit CylinderWall::hit(const Vec3& x) const {
    const Vec3 v = x - base;
    const double h = math::dot(v, axis);
    const Vec3 r = v - h * axis;
    const double rho = math::norm(r);
    if (h < 0.0 || h > height || rho == 0.0) // no contact outside the height or on the axis
        return {std::numeric_limits<double>::infinity(), axis, x};
    const Vec3 er = r * (1.0 / rho);
    return {radius - rho, -er, base + h * axis + radius * er};
}

namespace {
void require_unit(const std::string& wall, const char* key, const Vec3& v) {
    if (!math::is_finite(v) || std::fabs(math::norm2(v) - 1.0) > 1e-9)
        throw SetupError(fmt::format("wall '{}': {} = ({}, {}, {}) must be a unit vector", wall,
                                     key, v.x, v.y, v.z));
}
void require_positive(const std::string& wall, const char* key, double v) {
    if (!(v > 0.0))
        throw SetupError(fmt::format("wall '{}': {} = {}; accepted range: > 0 m", wall, key, v));
}
} // namespace

void Wall::validate() const {
    if (!math::is_finite(velocity_) || !std::isfinite(radial_velocity_))
        throw SetupError(fmt::format("wall '{}': velocity is not finite", name_));
    std::visit(
        [&](const auto& s) {
            using S = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<S, PlaneWall>) {
                require_unit(name_, "normal", s.normal);
            } else if constexpr (std::is_same_v<S, DiscWall>) {
                require_unit(name_, "normal", s.normal);
                require_positive(name_, "radius", s.radius);
            } else if constexpr (std::is_same_v<S, RectangleWall>) {
                require_unit(name_, "axis_u", s.axis_u);
                require_unit(name_, "axis_v", s.axis_v);
                if (std::fabs(math::dot(s.axis_u, s.axis_v)) > 1e-9)
                    throw SetupError(
                        fmt::format("wall '{}': axis_u and axis_v must be orthogonal", name_));
                require_positive(name_, "half_u", s.half_u);
                require_positive(name_, "half_v", s.half_v);
            } else if constexpr (std::is_same_v<S, MeshWall>) {
                if (!s.mesh) throw SetupError(fmt::format("wall '{}': the mesh is missing", name_));
                if (!math::is_finite(s.offset))
                    throw SetupError(fmt::format("wall '{}': the offset is not finite", name_));
            } else if constexpr (std::is_same_v<S, MembraneWall>) {
                if (velocity_ != Vec3{})
                    throw SetupError(fmt::format(
                        "wall '{}': a membrane moves by its nodes, not by a wall velocity", name_));
                if (!std::isfinite(s.pressure))
                    throw SetupError(fmt::format("wall '{}': the pressure is not finite", name_));
            } else {
                require_unit(name_, "axis", s.axis);
                require_positive(name_, "radius", s.radius);
                require_positive(name_, "height", s.height);
            }
        },
        shape_);
}

void Wall::set_radial_velocity(double vr) {
    if (!std::holds_alternative<CylinderWall>(shape_))
        throw SetupError(fmt::format("wall '{}': a radial velocity needs a cylinder", name_));
    radial_velocity_ = vr;
}

double Wall::area() const {
    if (const auto* d = std::get_if<DiscWall>(&shape_))
        return std::numbers::pi * d->radius * d->radius;
    if (const auto* r = std::get_if<RectangleWall>(&shape_)) return 4.0 * r->half_u * r->half_v;
    if (const auto* c = std::get_if<CylinderWall>(&shape_))
        if (std::isfinite(c->height)) return 2.0 * std::numbers::pi * c->radius * c->height;
    if (std::isnan(reference_area_)) {
        if (const auto* m = std::get_if<MeshWall>(&shape_)) return m->mesh->area();
        if (const auto* m = std::get_if<MembraneWall>(&shape_)) return m->surface.area();
    }
    return reference_area_;
}

const FacetMesh* Wall::facets(Vec3& offset) const {
    if (const auto* m = std::get_if<MeshWall>(&shape_)) {
        offset = m->offset;
        return m->mesh.get();
    }
    if (const auto* m = std::get_if<MembraneWall>(&shape_)) {
        offset = {};
        return m->engaged ? &m->surface : nullptr;
    }
    return nullptr;
}

Vec3 Wall::reference_point() const {
    return std::visit(
        [](const auto& s) -> Vec3 {
            using S = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<S, PlaneWall>)
                return s.point;
            else if constexpr (std::is_same_v<S, CylinderWall>)
                return s.base;
            else if constexpr (std::is_same_v<S, MeshWall>)
                return 0.5 * (s.mesh->lower() + s.mesh->upper()) + s.offset;
            else if constexpr (std::is_same_v<S, MembraneWall>)
                return 0.5 * (s.surface.lower() + s.surface.upper());
            else
                return s.centre;
        },
        shape_);
}

void Wall::advance(double dt) {
    std::visit(
        [&](auto& s) {
            using S = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<S, PlaneWall>)
                s.point += dt * velocity_;
            else if constexpr (std::is_same_v<S, MeshWall>)
                s.offset += dt * velocity_;
            else if constexpr (std::is_same_v<S, MembraneWall>) {
                if (!s.engaged) return;
                // The nodes' largest displacement since the build (not a sum over steps:
                // they vibrate about their places).
                travel_since_build_ = s.membrane.advance(dt);
                s.surface.move_to(s.membrane.pos);
            } else if constexpr (std::is_same_v<S, CylinderWall>) {
                s.base += dt * velocity_;
                s.radius += dt * radial_velocity_;
            } else
                s.centre += dt * velocity_;
        },
        shape_);
    travel_since_build_ += dt * (math::norm(velocity_) + std::fabs(radial_velocity_));
}

void Wall::translate(const Vec3& d) {
    std::visit(
        [&](auto& s) {
            using S = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<S, PlaneWall>)
                s.point += d;
            else if constexpr (std::is_same_v<S, MeshWall>)
                s.offset += d;
            else if constexpr (std::is_same_v<S, MembraneWall>)
                throw SetupError(fmt::format("wall '{}' is a membrane: it cannot be translated "
                                             "as a whole",
                                             name_));
            else if constexpr (std::is_same_v<S, CylinderWall>)
                s.base += d;
            else
                s.centre += d;
        },
        shape_);
}

} // namespace grainlab::engine
