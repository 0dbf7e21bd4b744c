#pragma once
// Rigid walls: kinematic bodies whose velocity is prescribed (by the user or, later, a servo)
// and which are never accelerated by forces (docs/direct-shear.md). Each reports, after every force
// evaluation, the total force the particles exert on it and the average normal stress.

#include "grainlab/engine/materials.hpp"
#include "grainlab/engine/membrane/membrane.hpp"
#include "grainlab/engine/mesh_wall.hpp"
#include "grainlab/engine/wall_hit.hpp"
#include "grainlab/math/vec3.hpp"

#include <cstdint>
#include <limits>
#include <string>
#include <variant>

namespace grainlab::engine {

using math::Vec3;

/// Infinite plane, active on the side its normal points to (a centre behind it is an overlap
/// larger than the radius, caught as a blow-up).
struct PlaneWall {
    Vec3 point;
    Vec3 normal; ///< unit, pointing into the domain
    WallHit hit(const Vec3& x) const;
};

/// Flat disc (both faces and its rim are active).
struct DiscWall {
    Vec3 centre;
    Vec3 normal; ///< unit
    double radius;
    WallHit hit(const Vec3& x) const;
};

/// Flat rectangle with edges along two orthogonal unit axes (both faces and edges active).
struct RectangleWall {
    Vec3 centre;
    Vec3 axis_u, axis_v; ///< unit, orthogonal
    double half_u, half_v;
    WallHit hit(const Vec3& x) const;
};

/// The inside of a cylinder; contacts exist only between the end planes of its height.
struct CylinderWall {
    Vec3 base;     ///< a point on the axis, the bottom of the height
    Vec3 axis;     ///< unit
    double radius; ///< current radius; changes with the radial velocity
    double height = std::numeric_limits<double>::infinity();
    WallHit hit(const Vec3& x) const;
};

/// A wall of a world by its index, resolved once from its name (World::wall_handle), for the
/// code that reads or moves a wall every step.
struct WallHandle {
    std::size_t index = 0;
};

/// A membrane node that moves with another wall (a sleeve's end ring on its platen).
struct MembraneTie {
    std::uint32_t node;
    WallHandle wall;
};

/// A deforming membrane (membrane/membrane.hpp) as a wall: its facets follow its nodes, which
/// the World moves with the particles, loading them with the particles' contact reactions
/// (barycentric shares of each contact point), the pressure, gravity and their elastic forces.
struct MembraneWall {
    explicit MembraneWall(Membrane m);
    Membrane membrane;
    FacetMesh surface;             ///< the nodes' facets where they are now
    std::vector<MembraneTie> ties; ///< nodes held at their wall's velocity
    double pressure = 0.0;         ///< on the facets' front side [Pa] (Membrane::add_pressure)
    /// False while parked: not yet placed on its specimen, it touches nothing, carries nothing
    /// and does not move (a sleeve waiting for the end of consolidation).
    bool engaged = true;
    /// Quasi-static tests: the nodes' inertial masses raised at every time-step estimate so
    /// that they never set the step (Membrane::scale_inertia).
    bool scaled_inertia = false;
    WallHit hit(const Vec3& x, std::uint32_t f) const { return surface.hit(f, x); }
    /// The velocity of facet f's surface at `point`, interpolated from its nodes' velocities.
    Vec3 velocity_at(std::uint32_t f, const Vec3& point) const;
    /// Holds `node` at the velocity of `wall` (SetupError for a node out of range).
    void tie(std::uint32_t node, WallHandle wall);
};

/// A facet mesh (mesh_wall.hpp) and a membrane: the shapes a particle can touch at several
/// places, so their contacts are per facet.
using WallShape =
    std::variant<PlaneWall, DiscWall, RectangleWall, CylinderWall, MeshWall, MembraneWall>;

class Wall {
  public:
    Wall(std::string name, WallShape shape, MaterialIndex material)
        : name_(std::move(name)), shape_(shape), material_(material) {}

    const std::string& name() const { return name_; }
    const WallShape& shape() const { return shape_; }
    MaterialIndex material() const { return material_; }

    const Vec3& velocity() const { return velocity_; }
    void set_velocity(const Vec3& v) { velocity_ = v; }
    /// Rate of change of the radius (cylinder only; others throw SetupError).
    double radial_velocity() const { return radial_velocity_; }
    void set_radial_velocity(double vr);

    /// Area over which the normal stress is averaged. Discs, rectangles and cylinders of finite
    /// height know theirs, a mesh takes its facets' (one side) unless one is set; a plane needs
    /// one set (else its stress is NaN).
    double area() const;
    void set_reference_area(double a) { reference_area_ = a; }
    /// Moves the wall rigidly by d (with the particles it holds: World::translate); a membrane
    /// throws SetupError.
    void translate(const Vec3& d);

    /// Throws SetupError naming the wall and the offending dimension or direction.
    void validate() const;

    /// A facet mesh or a membrane: contacts per facet.
    bool is_mesh() const { return shape_.index() >= mesh_index; }
    /// The facets of a mesh or an engaged membrane and the displacement they are seen with
    /// (null for the other shapes).
    const FacetMesh* facets(Vec3& offset) const;
    /// The membrane of a membrane wall, else null.
    MembraneWall* membrane() { return std::get_if<MembraneWall>(&shape_); }
    const MembraneWall* membrane() const { return std::get_if<MembraneWall>(&shape_); }
    /// The contact with a sphere centred at x; `facet` names the facet of a mesh (a contact
    /// that does not count is at infinite distance) and is ignored by the other shapes.
    WallHit hit(const Vec3& x, std::uint32_t facet = 0) const {
        if (const auto* m = std::get_if<MeshWall>(&shape_)) return m->hit(x, facet);
        if (const auto* m = std::get_if<MembraneWall>(&shape_)) return m->hit(x, facet);
        return std::visit(
            [&](const auto& s) {
                using S = std::decay_t<decltype(s)>;
                if constexpr (std::is_same_v<S, MeshWall> || std::is_same_v<S, MembraneWall>)
                    return WallHit{}; // handled above
                else
                    return s.hit(x);
            },
            shape_);
    }
    /// hit() where x may touch facet `facet` of a mesh (within `reach` of its plane);
    /// otherwise a hit at infinite distance, at x, found without the facet's closest point.
    WallHit hit_within(const Vec3& x, std::uint32_t facet, double reach) const {
        Vec3 offset;
        const FacetMesh* mesh = facets(offset);
        if (mesh && mesh->beyond(facet, x - offset, reach))
            return {std::numeric_limits<double>::infinity(), mesh->normal(facet), x};
        return hit(x, facet);
    }
    /// The point the wall's moment is taken about: a plane's point, the centre of a disc or a
    /// rectangle, a cylinder's base, the centre of a mesh's bounding box; it moves with the wall.
    Vec3 reference_point() const;
    /// Velocity of the wall's surface at a contact `hit` on `facet` (the normal wall→ball).
    Vec3 surface_velocity(const WallHit& hit, std::uint32_t facet) const {
        if (const auto* m = std::get_if<MembraneWall>(&shape_))
            return m->velocity_at(facet, hit.point);
        // A growing cylinder moves its surface outward, i.e. against the inward normal.
        return velocity_ - radial_velocity_ * hit.normal;
    }

    /// Moves the wall over dt with its velocities; a membrane's nodes over dt with theirs.
    void advance(double dt);

    // --- outputs of the last force evaluation ---
    const Vec3& force() const { return force_; } ///< exerted by the particles [N]
    /// Moment of the particles' forces about reference_point() [N·m].
    const Vec3& moment() const { return moment_; }
    double normal_force() const { return normal_force_; } ///< Σ compressive normal forces [N]
    double normal_stress() const { return normal_force_ / area(); } ///< [Pa]
    int contact_count() const { return contacts_; }
    /// Σ normal stiffness of the touching contacts [N/m]: the K^c of a servo's gain
    /// (docs/triaxial.md).
    double stiffness() const { return stiffness_; }

  private:
    static constexpr std::size_t mesh_index = 4; ///< of MeshWall in WallShape; MembraneWall after
    friend class World;
    friend class ContactNetwork; // sums the walls' loads
    std::string name_;
    WallShape shape_;
    MaterialIndex material_;
    Vec3 velocity_{};
    double radial_velocity_ = 0.0;
    double reference_area_ = std::numeric_limits<double>::quiet_NaN();
    double travel_since_build_ = 0.0; ///< bound on surface motion since the contact list build
    Vec3 force_{}, moment_{};
    double normal_force_ = 0.0;
    double stiffness_ = 0.0;
    int contacts_ = 0;
};

} // namespace grainlab::engine
