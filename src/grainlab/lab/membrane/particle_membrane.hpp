#pragma once
// A membrane of bonded equal spheres on the lateral surface of a cylindrical specimen
// (docs/particle-membrane.md), as PFC users build one: the sphere centres lie on a cylinder
// about the z axis in rings, the spheres of a ring touching along it and every other ring
// turned by half a spacing, so that each sphere has six neighbours at the corners of (nearly)
// equilateral triangles. Lattice neighbours are bonded by contact bonds (force, no moment). The
// cell pressure reaches the membrane as a follower load: each lattice triangle gives −p A/3
// along its current outward normal to each of its three corners.

#include "grainlab/engine/world.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace grainlab::lab {

/// The lattice of a cylindrical membrane, ring by ring from the bottom.
struct MembraneLattice {
    std::size_t per_ring = 0, rings = 0;
    double axis_radius = 0.0;   ///< of the centres' cylinder [m]
    double sphere_radius = 0.0; ///< [m]
    double spacing = 0.0;       ///< between the centres of ring neighbours (a chord) [m]
    double pitch = 0.0;         ///< between rings along the axis [m]
    std::vector<engine::Vec3> centre;
    /// Corners by lattice index, counter-clockwise seen from outside (outward normals).
    std::vector<std::array<std::uint32_t, 3>> triangles;

    /// The chord of half a ring spacing's turn, 2R sin(π/2n) [m].
    double half_turn_chord() const;
    /// The distance between the centres of diagonal neighbours (in adjacent rings) [m].
    double diagonal() const;
    /// The largest gap between two neighbours' surfaces, ring or diagonal (0 up to round-off:
    /// cylinder_lattice makes them touch) [m].
    double largest_gap() const;
    /// The radius of the largest sphere that passes through a triangle between three membrane
    /// spheres: the triangle's circumradius less the sphere radius [m].
    double hole_radius() const;
};

/// The lattice of spheres of about `sphere_radius` whose centres lie on the cylinder of
/// `axis_radius`, the first ring's at z = `bottom`, the last one's the highest at most `top`:
/// as many spheres per ring as fit, their radius then rounded up so that they touch along the
/// ring, and the rings as far apart as makes each sphere touch the two below and the two above
/// it (every neighbour at 2r: the bonds start at rest). Throws SetupError, naming `key` (the
/// radius key), when a ring cannot close around the cylinder (fewer than 12 spheres) or the
/// height holds fewer than two rings.
MembraneLattice cylinder_lattice(double axis_radius, double bottom, double top,
                                 double sphere_radius, const char* key);

/// The lattice of `rings` rings of n touching spheres on the cylinder of `axis_radius`, the
/// first ring's centres at z = `bottom`, the rings as far apart as makes diagonal neighbours
/// touch.
MembraneLattice ring_lattice(std::size_t n, double axis_radius, double bottom, std::size_t rings);

/// The lattice of spheres of about `sphere_radius` (within 10 %) round a specimen of radius
/// `soil_radius` between two platens at z = `bottom` and `top`: the spheres' inner surface
/// touches the specimen, every neighbour touches, and the ring size is chosen so that the rings
/// fill the height as nearly as they can (the little left over split between the ends: each end
/// ring's centre a radius and a little more from its platen). Throws SetupError, naming `key`,
/// as cylinder_lattice.
MembraneLattice fitted_lattice(double soil_radius, double bottom, double top, double sphere_radius,
                               const char* key);

/// Throws SetupError, naming `key`, when a soil particle of `smallest_radius` could pass
/// between the membrane spheres (through a lattice hole).
void check_membrane_holds(const MembraneLattice& lattice, double smallest_radius, const char* key);

/// The in-plane elasticity of a triangular lattice of bonds with normal stiffness kn and shear
/// stiffness ks [N/m] under a uniform strain: the 2D Young's modulus E·t [N/m] and Poisson's
/// ratio (docs/particle-membrane.md derives both from the bonds' strain energy).
struct MembraneElasticity {
    double young_thickness = 0.0; ///< E·t [N/m]
    double poisson = 0.0;
};
MembraneElasticity lattice_elasticity(double kn, double ks);

/// The bond normal stiffness that gives a membrane of `young_thickness` E·t [N/m] with bond
/// shear stiffness `shear_ratio`·kn (the inverse of lattice_elasticity).
double bond_normal_stiffness(double young_thickness, double shear_ratio);

/// The membrane's spheres in a World, and the follower load of the cell pressure on them.
class ParticleMembrane {
  public:
    /// Adds the lattice's spheres to `world` as `material`, with the next free IDs or, to
    /// rebuild a saved membrane, with `ids`.
    ParticleMembrane(engine::World& world, const MembraneLattice& lattice,
                     engine::MaterialIndex material,
                     const std::vector<engine::ParticleId>& ids = {});

    /// Sets each membrane sphere's external force to its share of the pressure difference `p`
    /// (outside less inside, Pa; a cell pressure is positive and pushes inward) over the
    /// lattice triangles where the spheres are now. Call before every step (or every few).
    void apply_pressure(engine::World& world, double p);

    const MembraneLattice& lattice() const { return lattice_; }
    const std::vector<engine::ParticleId>& ids() const { return id_; }
    /// The array index of lattice sphere k now (the World reorders its particles).
    std::size_t index(const engine::World& world, std::size_t k);

    /// The volume inside the spheres' inner surface between the platens at z = `bottom` and
    /// `top`: the closed surface of the lattice triangles and the end rings' caps, every centre
    /// moved inward (towards the axis) by the sphere radius, and the bands of the inner
    /// surface's end rings out to the platens (the end rings' centres lie a radius from them).
    double enclosed_volume(const engine::World& world, double bottom, double top);
    /// The area inside the inner surface of ring j (its centres moved inward by the radius).
    double ring_area(const engine::World& world, std::size_t j);

  private:
    MembraneLattice lattice_;
    std::vector<engine::ParticleId> id_;
    std::vector<std::uint32_t> at_;  ///< last known array index of each sphere
    std::vector<engine::Vec3> load_; ///< per sphere, rebuilt by apply_pressure
};

} // namespace grainlab::lab
