#pragma once
// The World: particles, walls, materials and contacts, and one time step (docs/architecture.md).
//
// Typical use:
//   World w(settings);
//   auto sand = w.contact_models().add_material("sand", 2650);
//   w.contact_models().assign("sand", "sand", LinearParams::from_stiffness(1e5, 6.7e4, 0.5));
//   w.add_sphere({0, 0, 0.01}, 0.002, sand);
//   w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, steel));
//   w.prepare();            // validates everything, builds contacts, first forces, time step
//   w.run(1000);
//
// One step (leapfrog form of velocity Verlet, docs/architecture.md):
//   1. velocities and positions from the forces of the last evaluation, gravity, applied loads
//      and local damping;  2. walls advance with their velocities;  3. the contact list is rebuilt
//   if some particle moved more than half the skin (or a wall plus a particle used up the skin);
//   4. contact forces (particle pairs in parallel by row, then summed per particle in a fixed
//   order, then particle–wall contacts);  5. the time step is re-estimated on its schedule.

#include "grainlab/engine/bond_set.hpp"
#include "grainlab/engine/clumps.hpp"
#include "grainlab/engine/contact_network.hpp"
#include "grainlab/engine/contacts.hpp"
#include "grainlab/engine/hierarchical_grid.hpp"
#include "grainlab/engine/materials.hpp"
#include "grainlab/engine/pair_batch.hpp"
#include "grainlab/engine/particles.hpp"
#include "grainlab/engine/scene.hpp"
#include "grainlab/engine/time_stepper.hpp"
#include "grainlab/engine/walls.hpp"
#include "grainlab/engine/world_settings.hpp"

#include <cstdint>
#include <istream>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace grainlab {
class BinaryReader;
}

namespace grainlab::engine {

/// A particle pair as outputs and users see it: touching, or held by an intact bond.
struct ContactReport {
    std::uint32_t i = 0, j = 0; ///< array indices of pieces 1 and 2
    Vec3 force{}; ///< everything the pair exerts on piece 2 (springs, dashpots, bond) [N]
    BondState bond = BondState::never; ///< the pair's bond, if it ever had one
    Vec3 normal{};                     ///< unit, from piece 1 to piece 2
    double overlap = 0; ///< δ = R1 + R2 − |x2 − x1| (negative: a bonded gap) [m]
    Vec3 point{};       ///< the middle of the overlap, x1 + (R1 − δ/2) n [m]
    double normal_force() const { return math::dot(force, normal); }     ///< compression > 0 [N]
    Vec3 shear_force() const { return force - normal_force() * normal; } ///< on piece 2 [N]
};

/// A particle–wall contact: touching, or held by an intact bond.
struct WallContactReport {
    std::uint32_t particle = 0; ///< array index
    std::uint16_t wall = 0;     ///< index in World::walls()
    Vec3 force{};               ///< everything the wall exerts on the particle [N]
    BondState bond = BondState::never;
    Vec3 normal{};      ///< unit, from the wall to the particle
    double overlap = 0; ///< δ = R − distance (negative: a bonded gap) [m]
    Vec3 point{};       ///< on the wall's surface [m]
    double normal_force() const { return math::dot(force, normal); }     ///< compression > 0 [N]
    Vec3 shear_force() const { return force - normal_force() * normal; } ///< on the particle [N]
};

struct KineticEnergy {
    double translational = 0.0, rotational = 0.0; ///< [J]
    double total() const { return translational + rotational; }
};

class World {
  public:
    explicit World(WorldSettings settings = {});

    WorldSettings& settings() { return settings_; }
    const WorldSettings& settings() const { return settings_; }
    ContactModelTable& contact_models() { return table_; }
    const ContactModelTable& contact_models() const { return table_; }

    /// Adds a sphere at rest with the next free ID (or the one given); returns its ID.
    ParticleId add_sphere(const Vec3& pos, double radius, MaterialIndex material);
    ParticleId add_sphere(ParticleId id, const Vec3& pos, double radius, MaterialIndex material);
    /// Adds a rigid clump at rest (docs/clumps.md): its pebbles become particles with the next
    /// free IDs, placed at `centroid` + R(q) g.centre[k]; its mass and inertia are ρ times the
    /// geometry's union volume and moments. Returns the clump's index. A pebble's material is
    /// the clump's.
    std::uint32_t add_clump(const ClumpGeometry& g, const Vec3& centroid, const Quat& q,
                            MaterialIndex material);
    /// The same with the pebbles' IDs given (one per pebble, all unused): a saved specimen.
    std::uint32_t add_clump(const ClumpGeometry& g, const Vec3& centroid, const Quat& q,
                            MaterialIndex material, const std::vector<ParticleId>& ids);
    std::size_t add_wall(Wall wall);

    /// Moves every particle, clump and wall rigidly by d: the same state elsewhere (the contacts
    /// and their histories are kept). A membrane wall cannot be moved so (SetupError).
    void translate(const Vec3& d);
    /// PFC's `ball fix`: holds the chosen components of a sphere's velocity at those of `v`
    /// (set now); the forces on them are taken by the fixation, whose work is booked as body
    /// work. A pebble moves with its clump and cannot be fixed (SetupError).
    void fix_velocity(ParticleId id, const Vec3& v, Axes axes = {});
    /// The same for the angular velocity.
    void fix_spin(ParticleId id, const Vec3& w, Axes axes = {});
    /// Releases every fixed component of a sphere.
    void free_motion(ParticleId id);
    /// Sets a sphere's velocity and spin at the current time t. The arrays hold them at the
    /// half step t − Δt/2 (leapfrog), which is what writing particles().vel sets; this converts
    /// with the last force evaluation, v(t − Δt/2) = v(t) − ½Δt(F/m + g), so that a free flight
    /// follows x(t) + v t + ½ g t² exactly. Prepares the world first if needed.
    void set_velocity_on_step(ParticleId id, const Vec3& v, const Vec3& w = {});

    /// The imposed motion that local damping is relative to (world_settings.hpp): set each
    /// step by a boundary that deforms its specimen (a triaxial cell while shearing), none
    /// otherwise; kept in checkpoints.
    void set_mean_motion(const MeanMotion& m) { mean_motion_ = m; }
    const MeanMotion& mean_motion() const { return mean_motion_; }

    ParticleStore& particles() { return p_; }
    const ParticleStore& particles() const { return p_; }
    ClumpStore& clumps() { return c_; }
    const ClumpStore& clumps() const { return c_; }
    /// Bodies: free spheres and clumps.
    std::size_t body_count() const { return p_.size() - c_.member.size() + c_.size(); }
    std::vector<Wall>& walls() { return walls_; }
    const std::vector<Wall>& walls() const { return walls_; }
    /// The wall of that name; throws SetupError naming it when there is none.
    WallHandle wall_handle(const std::string& name) const;
    Wall& wall(WallHandle h) { return walls_[h.index]; }
    const Wall& wall(WallHandle h) const { return walls_[h.index]; }
    /// By name, for set-up code (a search: resolve a handle once for every step).
    Wall& wall(const std::string& name) { return wall(wall_handle(name)); }
    const Wall& wall(const std::string& name) const { return wall(wall_handle(name)); }

    /// Validates the whole set-up (throws SetupError), builds the contact list, evaluates the
    /// first forces and the time step. Call again after adding particles or walls.
    void prepare();
    /// Multiplies every radius by `factor` (> 0) and sets masses and moments of inertia from the
    /// materials' densities again (any density scaling is redone at the next time-step
    /// estimate). Used by radius-expansion generation; the growth counts against the skin.
    void scale_radii(double factor);
    /// Call after changing the contact-model table of a prepared world (stiffer models need a
    /// shorter step at once): estimates the time step again.
    void contact_models_changed();
    /// Multiplies every stored shear spring force (particle pairs and walls) by `factor`: with
    /// the shear stiffness scaled by the same factor, the state of the same shear displacements
    /// (preparation restoring stiffer contacts; the Coulomb ratio is kept).
    void scale_shear_history(double factor);
    void step();
    void run(std::uint64_t steps);

    /// Bonds every pair of particles of materials `a` and `b` (either order; an empty name
    /// matches every material) whose model is a bond model and whose surfaces are at most `gap`
    /// apart (gap ≤ the skin; 0 bonds touching pairs only), as PFC's `contact method bond gap`.
    /// A parallel bond starts free of force, a contact bond with its linear force (k_n times the
    /// overlap: a tension across a gap; docs/contact-models.md). Returns how many were made. Call
    /// on a prepared world, at the end of preparation.
    std::size_t install_bonds(const std::string& a, const std::string& b, double gap);
    /// Every bond installed, intact or failed, in the order of installation.
    const std::vector<Bond>& bonds() const { return bonds_.list(); }
    std::size_t intact_bond_count() const { return bonds_.intact_count(); }
    /// Every bond failure so far, in the order they happened.
    const std::vector<Crack>& cracks() const { return bonds_.cracks(); }

    /// Starts the energy accounting (energy.hpp, docs/contact-models.md) from the current state, or
    /// restarts it. It costs a little per contact and per particle, so it is off by default.
    void start_energy_tracking();
    bool energy_tracked() const { return !p_.energy.empty(); }
    /// The energy budget since tracking started (all zero if it never did).
    EnergyBudget energy() const;

    /// Starts accumulating every particle's rotation ∫ω dt from zero (ParticleStore::rotation).
    void start_rotation_tracking() { p_.rotation.assign(p_.size(), Vec3{}); }

    double time() const { return time_; }
    double timestep() const { return stepper_.step(); }
    std::uint64_t step_count() const { return step_; }
    /// Critical step of the last estimate, without the safety factor [s].
    double critical_timestep() const { return stepper_.critical(); }

    std::size_t contact_count() const { return contacts_.active_pairs(); } ///< touching pairs
    /// Touching particle–wall contacts.
    std::size_t wall_contact_count() const { return contacts_.active_walls(); }
    std::size_t candidate_pair_count() const { return contacts_.pairs().size(); }
    std::uint64_t rebuild_count() const { return rebuilds_; }
    /// Pairs the force pass reads: those near touching when last drawn (contact_network.hpp).
    std::size_t near_pair_count() const { return contacts_.near_pairs(); }
    /// How often the near pairs were drawn from the Verlet list (at every rebuild and between).
    std::size_t near_pair_draws() const { return contacts_.near_builds(); }
    const HierarchicalGrid& grid() const { return contacts_.grid(); }

    /// Rebuilds the contact list now (tests use it to prove that history survives); `reorder`
    /// re-sorts the particle arrays for locality first.
    void rebuild_contacts(bool reorder);

    // --- diagnostics (serial sums in ID-independent array order; not on the hot path) ---
    /// Kinetic energy (real masses, on-step velocities) of translation and of rotation.
    KineticEnergy kinetic_energy_parts() const;
    double kinetic_energy() const { return kinetic_energy_parts().total(); }
    /// Elastic energy in the contact springs, ½(Fn²/kn + |Fs|²/ks), particle pairs and walls.
    double strain_energy() const;
    /// −Σ m g·x.
    double gravitational_energy() const;
    /// Unbalanced-force ratio: mean |resultant force| / mean |contact force| (PFC's ratio); a
    /// fixed velocity component's force is the fixation's, not unbalanced.
    double unbalanced_force_ratio() const;
    /// Shear spring force stored for the pair of IDs (a→b orientation); zero if not touching.
    Vec3 shear_force(ParticleId a, ParticleId b) const;
    /// Total contact force on particle `id` from the last force evaluation.
    Vec3 contact_force(ParticleId id) const { return p_.force[p_.index_of(id)]; }
    /// The force on particle i (array index) from the touching particles of material `from` at
    /// the last force evaluation, and how many touch it: what a boundary of particles (a
    /// membrane) measures of the soil. Allocates nothing, so it may run every step.
    struct ContactSum {
        Vec3 force{};
        std::uint32_t contacts = 0;
    };
    ContactSum contacts_from(std::size_t i, MaterialIndex from) const;

    /// Array indices (i, j) of the touching particle pairs of the last force evaluation.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> touching_pairs() const;

    /// Every touching or bonded particle pair of the last force evaluation, in row order.
    std::vector<ContactReport> contact_reports() const;
    /// Every touching or bonded particle–wall contact of the last force evaluation, by particle.
    std::vector<WallContactReport> wall_contact_reports() const;

    /// Hash of positions and velocities in ID order: equal for equal states, bit for bit.
    std::uint64_t state_hash() const;

    /// Writes the whole dynamic state (particles in their array order, walls, contact lists
    /// with their history, time, step and counters) so that load_state continues bit for bit.
    void save_state(std::ostream& os) const;
    /// Restores a state written by save_state into a world built the same way (same
    /// particles, walls and contact models; prepare() need not have been called). Throws
    /// SetupError naming `what` if the state does not fit this world.
    void load_state(std::istream& is, const std::string& what);

  private:
    void validate() const;
    /// Throws SetupError unless every pair of materials that can meet (the particles' among
    /// themselves and with each wall's) has a contact model.
    void require_models() const;
    void integrate(double dt);
    void rebuild(bool reorder);
    bool reorder_due() const;
    /// fix_velocity (first_bit 0) and fix_spin (3).
    void fix_motion(ParticleId id, int first_bit, const Vec3& value, Axes axes);
    /// The contact forces of one step (ContactNetwork::compute_forces); a pair or wall contact
    /// overlapping too deep is reported (SetupError).
    void compute_forces(double dt_increment);
    /// Every membrane's nodal loads of this force evaluation: elastic forces, pressure,
    /// gravity and the particles' contact reactions (with their stiffness, for the step).
    void load_membranes(std::uint64_t step);
    /// Gives each tied membrane node its wall's velocity for the coming step.
    void hold_membrane_ties();
    /// Velocity and angular velocity of particle i at the step (not the half step).
    std::pair<Vec3, Vec3> on_step_velocity(std::size_t i) const;
    /// Resultant force and moment (about the centroid) on clump c: its pebbles' contact forces,
    /// applied loads and gravity.
    std::pair<Vec3, Vec3> clump_load(std::size_t c) const;
    /// Velocity and angular velocity of clump c at the step.
    std::pair<Vec3, Vec3> clump_on_step_velocity(std::size_t c) const;
    /// Moves the clumps (docs/clumps.md) and puts their pebbles in place; returns the largest
    /// squared pebble displacement since the last build and squared speed, and the first clump
    /// whose centroid left the domain or whose motion is not finite (or none).
    struct ClumpStep {
        double max_disp2 = 0.0, max_v2 = 0.0;
        std::uint32_t bad = 0xffffffffu;
    };
    ClumpStep integrate_clumps(double dt);
    /// Places clump c's pebbles from its centroid, orientation and velocities.
    void place_pebbles(std::size_t c);
    /// The same with R = R(q) of the clump; returns the largest squared displacement of a
    /// pebble since the last build and its largest squared speed.
    std::pair<double, double> place_pebbles(std::size_t c, const math::Rotation& R);
    /// Energy held now: kinetic (inertial masses), contact, bond and rolling strain.
    void held_energy(EnergyBudget& e) const;
    /// Calls f(work history, spring force on piece 2, ½F²/k strain energy) for every contact
    /// whose linear springs act.
    template <class F>
    void for_each_spring(F&& f) const;
    template <class F>
    void for_each_spring(F&& f);
    /// With step_dashpots_: keeps the half-step velocities before the kick (`before_kick`), or
    /// turns them into the on-step estimate v⁺ + ½(v⁺ − v⁻) of the coming force evaluation.
    void estimate_step_velocities(bool before_kick);
    void update_timestep(bool first) {
        stepper_.update(scene(), contacts_.pairs(), contacts_.wall_contacts(), bonds_.list(),
                        first);
    }
    Scene scene() { return {settings_, table_, p_, c_, walls_}; }
    template <class IO, class W>
    static void wall_fields(IO& io, W& wall); ///< checkpoint fields (world_state.cpp)
    template <class IO, class Self>
    static void lists_and_counters(IO& io, Self& w); ///< checkpoint fields (world_state.cpp)
    /// After load_state has read a state of `n` particles: every size and index the step
    /// follows is within its array, else `r` fails naming it (world_state_check.cpp).
    void check_state(const BinaryReader& r, std::size_t n) const;
    [[noreturn]] void report_overlap(std::uint32_t row, bool wall) const;
    [[noreturn]] void report_bad_particle(std::uint32_t i) const;

    WorldSettings settings_;
    ContactModelTable table_;
    ParticleStore p_;
    ClumpStore c_;
    std::vector<Wall> walls_;
    ContactNetwork contacts_;
    BondSet bonds_;

    Box domain_{};
    bool prepared_ = false;
    bool single_material_ = false; ///< all particles share one material (set by prepare)
    bool rolling_models_ = false;  ///< some model has a rolling moment (set by prepare)
    bool membranes_ = false;       ///< some wall is a membrane (set by prepare)
    /// Dashpots act with on-step velocities (DashpotVelocity::on_step and some model has one;
    /// set by prepare and contact_models_changed).
    bool step_dashpots_ = false;
    bool needs_rebuild_ = false;
    TimeStepper stepper_;
    double time_ = 0.0;
    double energy_initial_ = 0.0;     ///< energy held when tracking started
    double growth_since_build_ = 0.0; ///< largest radius increase since the contact-list build
    MeanMotion mean_motion_;
    std::uint64_t step_ = 0, rebuilds_ = 0, next_id_ = 0;
};

} // namespace grainlab::engine
