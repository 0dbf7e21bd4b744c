#pragma once
// A membrane of constant-strain triangles in plane stress (docs/membrane.md): nodes with lumped
// masses, moved by the particles' explicit scheme; elastic forces from a co-rotational strain
// that leaves any rigid motion, however large, without stress; a follower pressure on the
// current facets; light viscous damping.
//
// Each triangle keeps its reference shape in a 2D frame of its own. The current edges over the
// reference ones give the in-plane deformation gradient F (3×2), whose polar decomposition
// F = R U (R: 3×2 with orthonormal columns, U: 2×2 symmetric positive) gives the rotation-free
// Biot strain ε = U − I and the plane-stress σ = D ε. For an isotropic D, σ commutes with U, so
// the nodal forces −A₀ t (R σ) ∇N are exactly the gradient of the strain energy A₀ t ½ σ:ε: the
// membrane is hyperelastic, and undamped it conserves energy.
//
// With `bending`, each node also carries a rotation, and each triangle the bending stiffness of
// a Discrete Kirchhoff Triangle (dkt.hpp), built once on its reference shape. The element's
// frame is the one of its polar decomposition, through its three nodes, so the deflections in it
// are zero and the bending strain is the nodes' rotations relative to that frame (a shell of
// the kind of PFC's `dkt-cst`; the rotations about the normal carry no stiffness).

#include "grainlab/math/quat.hpp"
#include "grainlab/math/vec3.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace grainlab::engine {

using math::Vec3;
class World;

struct MembraneMaterial {
    double young = 0.0;     ///< E [Pa]
    double poisson = 0.0;   ///< ν, in [0, 0.5)
    double thickness = 0.0; ///< t [m]
    double density = 0.0;   ///< ρ [kg/m³]
    /// ζ: viscous damping as a fraction of critical for a node on its own elements, in [0, 1).
    double damping = 0.0;
    /// Bending stiffness D = E t³ / (12 (1 − ν²)) with rotations at the nodes; false: a pure
    /// membrane, which carries no compression (it wrinkles) and no bending.
    bool bending = false;
};

/// The Biot strain and stress of one element in its current plane: components along two unit
/// directions a, b of that plane (a·ε·b), for the caller's choice of directions (hoop, axial).
struct MembraneElementState {
    double strain_aa = 0.0, strain_bb = 0.0, strain_ab = 0.0;
    double stress_aa = 0.0, stress_bb = 0.0, stress_ab = 0.0; ///< [Pa]
    double area_ratio = 1.0;                                  ///< current area over reference
};

/// Works done on a membrane's nodes since Membrane::reset_work, and what its dampers took [J]:
/// with the changes of its strain and kinetic energies, its own energy balance.
struct MembraneWork {
    double pressure = 0.0; ///< by the pressure
    double gravity = 0.0;  ///< by gravity on the real masses
    double contacts = 0.0; ///< by the particles, through add_contact
    double ties = 0.0;     ///< by what gives the fixed components their velocities
    double rescaled = 0.0; ///< kinetic energy that scale_inertia added (raised masses)
    double damping = 0.0;  ///< taken by the dampers
};

/// An element's Biot strain and stress as 3×3 tensors of the world frame (row-major), lying
/// in its current plane: Σ T_ij r_i ⊗ r_j over the columns r_i of its rotation.
struct MembraneElementTensors {
    std::array<double, 9> strain{}, stress{}; ///< [-], [Pa]
};

class Membrane {
  public:
    using Triangle = std::array<std::uint32_t, 3>;
    /// Bits of `fixed`: a fixed component of a node keeps the velocity it is given; a fixed
    /// rotation keeps its angular velocity (zero unless set), fix_all clamps the node.
    static constexpr std::uint8_t fix_x = 1, fix_y = 2, fix_z = 4, fix_rotation = 8, fix_all = 15;

    /// The nodes in their reference (stress-free) places. Throws SetupError naming `name` for
    /// a material value out of range, a node index out of range or a degenerate triangle.
    Membrane(std::string name, std::vector<Vec3> nodes, std::vector<Triangle> triangles,
             const MembraneMaterial& material);

    /// Makes `nodes` (one per node) the stress-free shape and puts the nodes there, at rest:
    /// masses, element frames and stiffness follow (SetupError for a degenerate triangle).
    void set_reference(const std::vector<Vec3>& nodes);
    const std::vector<Vec3>& reference() const { return reference_; }

    // --- per-node arrays, all of node_count() ---
    std::vector<Vec3> pos;           ///< [m]
    std::vector<Vec3> vel;           ///< at the half step [m/s]
    std::vector<Vec3> force;         ///< of the current evaluation [N]
    std::vector<std::uint8_t> fixed; ///< fix_* bits
    std::vector<double> contact_k;   ///< Σ contact stiffness at the node [N/m], for the step
    // Rotations, used with material().bending only (identity and zero otherwise).
    std::vector<math::Quat> orientation; ///< since the reference shape
    std::vector<Vec3> angular_velocity;  ///< at the half step [rad/s]
    std::vector<Vec3> torque;            ///< of the current evaluation [N m]

    const std::string& name() const { return name_; }
    const MembraneMaterial& material() const { return material_; }
    std::size_t node_count() const { return pos.size(); }
    std::size_t element_count() const { return triangles_.size(); }
    const std::vector<Triangle>& triangles() const { return triangles_; }
    double mass(std::size_t node) const { return mass_[node]; } ///< real, lumped [kg]
    /// The mass the node moves with: its real mass, or more after scale_inertia [kg].
    double inertia(std::size_t node) const { return inertia_[node]; }
    /// The rotary inertia the node turns with, about any axis [kg m²].
    double rotary_inertia(std::size_t node) const { return rotary_[node] * inertia_[node]; }
    double total_mass() const;

    /// Zeroes `force`, `torque` and `contact_k`.
    void clear_forces();
    /// Adds the elastic forces. Throws SimulationError naming the element, its nodes, `step`
    /// and the likely cause where an element has collapsed or stretched beyond reason.
    void add_elastic_forces(std::uint64_t step);
    /// Adds a pressure p [Pa] on the facets' front side (where the right-hand rule's normals
    /// point), pushing them back, on each facet's current area and normal: a closed surface
    /// oriented outward is compressed by p > 0.
    void add_pressure(double p);
    /// Adds the weight m g of every node.
    void add_gravity(const Vec3& g);
    /// Adds a particle contact's force f [N] and stiffness k [N/m] to a node.
    void add_contact(std::size_t node, const Vec3& f, double k) {
        force[node] += f;
        contact_force_[node] += f;
        contact_k[node] += k;
    }
    /// Gives a node's fixed components the velocity v, counting the kinetic energy this adds
    /// as the ties' work.
    void give_velocity(std::size_t node, const Vec3& v);

    /// Advances the nodes over dt: damped leapfrog on the free components, the fixed ones at
    /// their given velocity. Returns the largest node displacement since mark_places [m].
    double advance(double dt);
    /// Keeps the nodes' places now (at a contact-list rebuild) for advance's displacement.
    void mark_places() { pos_at_mark_ = pos; }
    /// Raises each node's inertial mass (never below its real mass) so that its step with its
    /// present contact stiffness is at least √2 dt: a sleeve whose light nodes would otherwise
    /// set the step of a quasi-static test (density scaling of the membrane alone). Gravity
    /// keeps the real masses.
    void scale_inertia(double dt);

    /// Σ A₀ t ½ σ:ε, and the bending energy ½ θᵀ K θ with `bending` [J].
    double strain_energy() const;
    /// Σ ½ m v² (and ½ I ω²) of the half-step velocities, inertial masses [J].
    double kinetic_energy() const;
    /// The works and damping since construction or reset_work.
    const MembraneWork& work() const { return work_; }
    void reset_work() { work_ = {}; }
    /// Critical step of the elastic membrane alone: 2/ω_max with ω_max bounded by a block
    /// row-sum norm of M⁻¹K (exact for a chain of springs) [s].
    double critical_step() const;
    /// The critical step with each node's contact stiffness added (Σ contact_k).
    double critical_step_with_contacts() const;

    /// Facet normal by the right-hand rule (unit) and area [m²] of element e now.
    Vec3 normal(std::size_t e) const;
    double area(std::size_t e) const;
    double reference_area(std::size_t e) const { return area0_[e]; }
    /// Element e's strain and stress along the unit directions a and b (projected onto its
    /// current plane).
    MembraneElementState state(std::size_t e, const Vec3& a, const Vec3& b) const;
    MembraneElementTensors tensors(std::size_t e) const;
    /// (1/6) Σ x₁·(x₂ × x₃) over the facets: the volume the membrane encloses with the origin,
    /// its part of a closed surface's volume by the divergence theorem [m³].
    double volume_term() const;

  private:
    /// The polar decomposition of element e's deformation gradient and its Biot stress.
    struct Deformation {
        Vec3 r1, r2;          ///< columns of R
        double e11, e22, e12; ///< ε = U − I
        double s11, s22, s12; ///< σ = D ε [Pa]
        double area_ratio;    ///< J = det U
    };
    Deformation deform(std::size_t e) const;
    /// The rotations (θx, θy) of element e's corners relative to its current frame (d's), about
    /// its r1 and r2, and the corners' directors.
    struct Bending {
        std::array<double, 6> theta;
        std::array<Vec3, 3> director;
    };
    Bending bending_rotations(std::size_t e, const Deformation& d) const;
    /// Adds element e's bending forces and torques.
    void add_bending(std::size_t e, const Deformation& d);
    /// The DKT stiffness of every element, the rotary inertias, and their share of elastic_k_.
    void set_bending();
    void check_element(std::size_t e, double area_ratio, std::uint64_t step) const;
    /// The rotations' part of advance.
    void advance_rotations(double dt);
    /// The dampers' coefficients from the inertial masses.
    void update_damping();

    std::string name_;
    MembraneMaterial material_;
    std::vector<Triangle> triangles_;
    std::vector<Vec3> reference_;   ///< the stress-free node positions
    std::vector<Vec3> pos_at_mark_; ///< the node positions at the last mark_places
    /// Per element: the inverse of the reference edge matrix [X₂ − X₁, X₃ − X₁] (row-major).
    std::vector<std::array<double, 4>> dm_inv_;
    std::vector<double> area0_;
    std::vector<double> mass_;      ///< lumped ρ t ΣA₀/3 [kg]
    std::vector<double> inertia_;   ///< the masses the nodes move with [kg]
    std::vector<double> elastic_k_; ///< Σ_j ‖K_ij‖ over the node's elements [N/m]
    std::vector<double> damping_c_; ///< viscous coefficient [N s/m]
    /// With bending: per element, the DKT stiffness of the six rotations (θx, θy corner by
    /// corner; the deflections, zero in the element's frame, follow from its tilt), and its
    /// reference normal.
    std::vector<std::array<double, 36>> bending_k_;
    std::vector<Vec3> normal0_;
    /// The rotary inertia over the mass [m²]: the plate's t²/12, or more so that the rotations
    /// never set the step (rotary inertia scaling).
    std::vector<double> rotary_;
    // The loads of the current evaluation by kind, for their works in advance.
    std::vector<Vec3> pressure_force_, contact_force_;
    Vec3 gravity_;
    MembraneWork work_;

    friend class World; // its checkpoints hold the state
};

} // namespace grainlab::engine
