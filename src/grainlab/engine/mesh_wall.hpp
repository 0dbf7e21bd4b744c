#pragma once
// A wall made of triangular facets (docs/direct-shear.md): an STL surface or a mesh built in code,
// moving rigidly by translation. Every facet is active on both sides, as PFC's facets.
//
// Contacts. A particle may touch a mesh at several places (inside a box corner, in a groove),
// so each facet near it is a candidate contact; a candidate acts only where its closest point
// is a local minimum of the distance to the whole mesh:
//   face   — the centre projects inside the facet: always;
//   edge   — the closest point lies on an edge: only if the facet across that edge has its
//            closest point on the same edge too (a convex edge) and this facet is the edge's
//            owner (the smaller index); a coplanar or concave neighbour has a closer point of
//            its own;
//   vertex — only if every facet around the vertex has its closest point there, on the
//            vertex's owner (the smallest index around it).
// Distance to a point restricted to one triangle is convex, so these are exactly the mesh's
// local minima: no contact is counted twice, a ball rolling across an edge between coplanar
// facets feels one continuous face contact, and one in a corner feels every face it touches.
// When a contact moves from one facet to the next the engine hands its history over (shear
// force, rolling moment), rotated into the new contact plane (World, world_forces.cpp).
//
// Broad phase: a uniform grid over the mesh's bounding box lists the facets overlapping each
// cell, so finding the facets near a particle costs the facets near it, not the whole mesh.

#include "grainlab/engine/wall_hit.hpp"
#include "grainlab/math/vec3.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace grainlab::engine {

using math::Vec3;

/// The immutable geometry of a facet mesh, in the frame it was built in.
class FacetMesh {
  public:
    static constexpr std::uint32_t no_facet = std::numeric_limits<std::uint32_t>::max();

    /// Throws SetupError naming `what` for no facets, an index out of range, a degenerate
    /// facet (zero area) or an edge shared by more than two facets.
    FacetMesh(std::vector<Vec3> vertex, std::vector<std::array<std::uint32_t, 3>> facet,
              const std::string& what);

    std::size_t size() const { return facet_.size(); }
    const std::vector<Vec3>& vertices() const { return vertex_; }
    const std::vector<std::array<std::uint32_t, 3>>& facets() const { return facet_; }
    const Vec3& normal(std::uint32_t f) const { return normal_[f]; } ///< right-hand rule, unit
    double area() const { return area_; }                            ///< one side [m²]
    Vec3 lower() const { return lower_; }
    Vec3 upper() const { return upper_; }

    /// The contact of facet f with a sphere centred at x (mesh frame), or a hit at infinite
    /// distance where f's closest point is not a local minimum of the mesh's distance.
    WallHit hit(std::uint32_t f, const Vec3& x) const;
    /// Whether x is at least `reach` from facet f's plane, and so from the facet: a cheap
    /// test before hit() for a candidate that cannot be touching.
    bool beyond(std::uint32_t f, const Vec3& x, double reach) const {
        return std::abs(math::dot(x - vertex_[facet_[f][0]], normal_[f])) >= reach;
    }

    /// Appends to `out` the facets within `reach` of x (mesh frame), each once, ascending, as
    /// the facets were placed at the last index_facets().
    void facets_near(const Vec3& x, double reach, std::vector<std::uint32_t>& out) const;

    /// For a deforming surface (a membrane): moves the vertices (the same count, the same
    /// facets) and updates normals, area and bounds; facets_near keeps the last index.
    void move_to(const std::vector<Vec3>& vertices);
    /// Indexes the facets where they are now for facets_near (allocates only to grow).
    void index_facets();

  private:
    /// Facets across each edge and around each vertex; throws for an edge of three facets.
    void connect(const std::string& what);
    /// Normals, area and bounds from the vertices.
    void place();

    std::vector<Vec3> vertex_;
    std::vector<std::array<std::uint32_t, 3>> facet_;
    std::vector<Vec3> normal_;
    /// Per facet and edge (ab, bc, ca): the facet across it, or no_facet on a boundary.
    std::vector<std::array<std::uint32_t, 3>> across_;
    std::vector<std::uint32_t> around_start_, around_; ///< facets around each vertex (CSR)
    double area_ = 0.0;
    Vec3 lower_{}, upper_{};
    // broad phase
    Vec3 grid_lower_{}, grid_upper_{};
    std::array<int, 3> cells_{};
    double cell_ = 0.0;
    std::vector<std::uint32_t> cell_start_, cell_facet_, fill_;
    int cell_index(double x, int axis) const;
};

/// A facet mesh placed in the world: its geometry (shared, never copied per step) and its
/// displacement since it was built.
struct MeshWall {
    std::shared_ptr<const FacetMesh> mesh;
    Vec3 offset{};
    /// The contact of facet f (hit at infinite distance where it does not count).
    WallHit hit(const Vec3& x, std::uint32_t f) const;
};

/// A flat rectangle of two facets: corner, then the two edge vectors from it.
FacetMesh rectangle_mesh(const Vec3& corner, const Vec3& edge_u, const Vec3& edge_v,
                         const std::string& what);

} // namespace grainlab::engine
