#pragma once
// The settings of a World: gravity, damping, the Verlet skin, the time step and the lever arm and
// velocity the contact forces use (docs/architecture.md).

#include "grainlab/math/vec3.hpp"

#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace grainlab::engine {

using math::Vec3;

enum class TimestepMode {
    fixed,         ///< the given step; an error at set-up if above the critical estimate
    automatic,     ///< safety × critical estimate from masses and contact stiffnesses
    density_scaled ///< the given step; inertial masses enlarged where it would be unstable
};

struct TimestepSettings {
    TimestepMode mode = TimestepMode::automatic;
    double fixed = 0.0;       ///< [s] for fixed and density_scaled
    double safety = 0.8;      ///< safety factor on the critical step (YADE's default)
    double max_growth = 1.05; ///< largest step-to-step growth of an automatic step
    int interval = 10;        ///< steps between re-estimates (also after every rebuild)
    double kinematic = 0.1;   ///< a particle moves at most this fraction of the skin per step
    /// Automatic step: a contact with a dashpot lasts at least this many steps (its undamped
    /// duration π√(m_c/k_n)), so that the dashpot's restitution error, at most about 3/N², stays
    /// below 1e-3 (contact-models.md); 0: no such limit, as quasi-static tests need none.
    double steps_per_contact = 60.0;
};

struct Box {
    Vec3 lo, hi;
};

/// Which components World::fix_velocity and fix_spin hold.
struct Axes {
    bool x = true, y = true, z = true;
};

/// The lever arm of a contact force about a particle's centre. PFC's contact point: R − δ/2
/// between particles (the middle of the overlap), R − δ against a wall (its surface). Radius: R,
/// as rigid-body theories assume (contact-models.md).
enum class Lever { contact_point, radius };

/// The relative velocity the dashpots act with. On-step: the velocity at the force's instant,
/// v(t − Δt/2) + ½Δt a(t − Δt), and the dashpot weighted by the part of the step in contact at
/// first touch and separation: the restitution error is of second order in the step. Half-step:
/// v(t − Δt/2) for whole steps, as PFC and LIGGGHTS: first order (contact-models.md).
enum class DashpotVelocity { on_step, half_step };

/// The motion a boundary imposes on its specimen: homogeneous, v̄(x) = velocity + rate ⊙ (x −
/// origin) component by component (a deformation along the axes, as a triaxial cell's platens
/// and lateral walls give), or, below z = split, the rigid motion `below` (a shear box's lower
/// half, carried past the fixed upper half). Local damping acts on a particle's velocity relative
/// to it (docs/contact-models.md); none (the defaults) damps the velocity itself, as PFC.
struct MeanMotion {
    Vec3 origin{};   ///< [m]
    Vec3 velocity{}; ///< of the material at the origin [m/s]
    Vec3 rate{};     ///< ∂v̄x/∂x, ∂v̄y/∂y, ∂v̄z/∂z [1/s]
    double split = -std::numeric_limits<double>::infinity(); ///< z below which `below` holds [m]
    Vec3 below{};                                            ///< [m/s]
    Vec3 at(const Vec3& x) const {
        const Vec3 field{velocity.x + rate.x * (x.x - origin.x),
                         velocity.y + rate.y * (x.y - origin.y),
                         velocity.z + rate.z * (x.z - origin.z)};
        return x.z < split ? below : field;
    }
};

struct WorldSettings {
    Vec3 gravity{};
    Lever lever = Lever::contact_point;
    DashpotVelocity dashpot_velocity = DashpotVelocity::on_step;
    double local_damping = 0.0; ///< PFC local damping coefficient α, [0, 1)
    /// Local damping of particular materials' spheres instead of local_damping, entry m for
    /// material m (PFC's per-ball `damp`: a membrane damped harder than the soil it holds); a
    /// negative entry, or none, is local_damping. Clumps take local_damping.
    std::vector<double> material_local_damping;
    double skin = 0.0; ///< Verlet skin [m], > 0; half the smallest diameter is typical
    TimestepSettings timestep;
    /// A particle outside this box is a blow-up. Default: the bounding box of the particles at
    /// prepare(), grown by its own size on each side.
    std::optional<Box> domain;
    int reorder_interval = 20; ///< contact-list rebuilds between re-sorts for locality (0: never)
    /// Below this many particles the loops run on one thread: starting a parallel region costs
    /// more than it saves. Results do not depend on it (every sum has a fixed order).
    std::size_t parallel_min_particles = 2048;
};

} // namespace grainlab::engine
