#pragma once
// Rigid clumps (multi-sphere bodies, docs/clumps.md) in structure-of-arrays storage.
//
// A clump's pebbles are ordinary entries of the ParticleStore: they take part in contact
// detection and force evaluation like spheres (ParticleStore::body says which clump holds
// them, and pebbles of one clump never form a pair). After the forces, each clump sums its
// pebbles' forces and moments, moves as one rigid body, and puts its pebbles back at
// x_k = x_c + R(q) p_k with v_k = v_c + ω × (x_k − x_c), ω_k = ω.
//
// The mass and inertia are those of the *union* of the pebbles (shapes/union_properties.hpp),
// given in the principal frame (shapes::ClumpGeometry), so the inertia tensor is diagonal in
// the body frame.

#include "grainlab/engine/particles.hpp"
#include "grainlab/math/quat.hpp"
#include "grainlab/math/vec3.hpp"
#include "grainlab/shapes/clump_geometry.hpp"

#include <cstdint>
#include <vector>

namespace grainlab::engine {

using math::Quat;
using math::Vec3;
using shapes::ClumpGeometry;

class ClumpStore {
  public:
    // --- per-clump arrays, all of size() ---
    /// Stable number (order of creation); the arrays' order changes when they are re-sorted.
    std::vector<std::uint32_t> id;
    std::vector<Vec3> pos;    ///< centroid [m]
    std::vector<Vec3> vel;    ///< at the half step [m/s]
    std::vector<Vec3> angmom; ///< global angular momentum (inertial) at the half step [kg m²/s]
    std::vector<Vec3> angvel; ///< global angular velocity at the half step [rad/s]
    std::vector<Quat> orientation;         ///< body → global
    std::vector<double> mass;              ///< real mass, ρ V_union [kg]
    std::vector<double> inv_mass;          ///< 1 / inertial mass (density scaling may enlarge it)
    std::vector<Vec3> inertia;             ///< real principal moments [kg m²]
    std::vector<double> inertia_scale;     ///< inertial / real moments (density scaling), ≥ 1
    std::vector<double> volume;            ///< union volume [m³]
    std::vector<Vec3> inertia_per_density; ///< principal moments / ρ [m⁵]
    std::vector<double> density;           ///< [kg/m³]; mass = ρ V, inertia = ρ × the above
    std::vector<double> lever;             ///< largest |p_k| + r_k: the farthest contact point [m]
    std::vector<std::uint32_t> member_start; ///< CSR rows of size() + 1 into the member arrays

    // --- per-member arrays ---
    std::vector<std::uint32_t> member; ///< array index of the pebble (updated on re-sorts)
    std::vector<Vec3> offset;          ///< pebble centre in the body frame [m]

    std::size_t size() const { return pos.size(); }

    /// Appends a clump at rest (q a unit quaternion); `first_pebble` is the array index of its
    /// first pebble, the others following it.
    std::uint32_t add(const ClumpGeometry& g, const Vec3& x, const Quat& q, double density,
                      std::uint32_t first_pebble);
    /// Re-points the member indices after the particle arrays were re-sorted (`inv[old] =
    /// new`), then re-sorts the clumps by their first pebble, so that the clump loop walks the
    /// particle arrays in memory order; `body` (ParticleStore::body) is renumbered to match.
    void remap(const std::vector<std::uint32_t>& inv, std::vector<std::uint32_t>& body);
    /// Scales every clump's size by `factor` about its centroid (offsets, volume, mass
    /// ∝ s³, inertia ∝ s⁵), keeping velocities and angular velocities.
    void scale(double factor);
    /// Inertial principal moments of clump c.
    Vec3 inertial_moments(std::size_t c) const { return inertia_scale[c] * inertia[c]; }
    /// Gives clump c's pebbles its real and inertial mass and the inverse of its smallest
    /// inertial moment (contact damping and the time step read them from the pebbles).
    void give_pebbles_masses(std::size_t c, ParticleStore& p) const;
};

} // namespace grainlab::engine
