#pragma once
// A World's contacts: detection and forces (docs/contact-models.md).
//
// Detection keeps the Verlet lists of particle pairs and particle–wall contacts (contacts.hpp)
// and rebuilds them from a grid when the skin is used up, carrying every contact's history.
// Forces are evaluated over the lists in passes: each thread's rows of particle pairs, gathered
// into batches of SIMD lanes (contact_forces.cpp); after a barrier, each particle's sum of the
// pairs where it is piece 2, in a fixed order, and its wall contacts (contact_wall_forces.cpp);
// then the walls' totals. Every sum has a fixed order: the results do not depend on the number
// of threads.
//
// The pair pass reads a shorter list than the Verlet list: the near pairs, those that were
// within a fraction of the skin of touching (or touching, or bonded) when it was last drawn
// from the Verlet list. A pair left out cannot touch before some particle has moved half that
// margin, and then the near list is drawn again; a pair left out would have done nothing, so
// the results are the same bits as a pass over the whole list.

#include "grainlab/engine/bond_set.hpp"
#include "grainlab/engine/contacts.hpp"
#include "grainlab/engine/hierarchical_grid.hpp"
#include "grainlab/engine/pair_batch.hpp"
#include "grainlab/engine/scene.hpp"
#include "grainlab/engine/wall_hit.hpp"

#include <cstdint>
#include <limits>
#include <vector>

namespace grainlab::engine {

class ContactNetwork {
  public:
    static constexpr std::uint32_t no_row = std::numeric_limits<std::uint32_t>::max();

    /// Swaps the lists out as the old ones and builds new ones from a grid of the particles,
    /// with each contact's history carried over; `reorder` re-sorts the particle (and clump)
    /// arrays for locality first. `rolling`: some model has a rolling moment, whose history the
    /// pairs keep. Throws SetupError if particles were added after bonds were installed.
    void rebuild(const Scene& s, const BondSet& bonds, bool reorder, bool rolling);

    /// What a force evaluation needs beyond the scene.
    struct ForceInputs {
        double dt = 0.0;             ///< the increment (0: the state is taken as given) [s]
        double time = 0.0;           ///< the time the forces act at (the cracks' date) [s]
        std::uint64_t step = 0;      ///< the step they belong to
        bool single_material = true; ///< every particle is of one material
        bool on_step = false;        ///< dashpots act with on-step velocities
        double growth = 0.0;         ///< the largest radius increase since the last rebuild [m]
    };
    /// The first row of each list overlapping too deep (no_row: none).
    struct Overlaps {
        std::uint32_t pair = no_row, wall = no_row;
    };
    /// The contact forces of one step on the particles and walls; new cracks go to `bonds`.
    Overlaps compute_forces(const Scene& s, BondSet& bonds, const ForceInputs& in);
    /// The lists changed beyond a rebuild (bonds installed, a state loaded): the next force
    /// evaluation draws the near pairs and shares the rows among the threads afresh.
    void rebalance() { row_split_.clear(), near_.valid = false; }

    PairContacts& pairs() { return pairs_; }
    const PairContacts& pairs() const { return pairs_; }
    WallContacts& wall_contacts() { return wall_contacts_; }
    const WallContacts& wall_contacts() const { return wall_contacts_; }
    const HierarchicalGrid& grid() const { return grid_; }
    std::size_t near_pairs() const { return near_.pair.size(); } ///< pairs the pass reads
    std::size_t near_builds() const { return near_builds_; }     ///< near lists drawn so far
    std::size_t active_pairs() const { return active_pairs_; }   ///< touching particle pairs
    std::size_t active_walls() const { return active_walls_; }   ///< touching particle–wall

  private:
    void reorder_particles(const Scene& s);
    void build_pairs(const Scene& s, const BondSet& bonds, bool rolling);
    void build_wall_contacts(const Scene& s);
    /// Shares the rows among `threads` threads by their work (row_split_).
    void balance_rows(std::size_t n, int threads);
    /// Whether a particle moved, or the radii grew, by half the near margin since the near
    /// pairs were drawn (`growth`: since the last rebuild).
    bool near_pairs_stale(const Scene& s, double growth) const;
    /// Draws the near pairs from the Verlet list.
    void build_near_pairs(const Scene& s, double growth);

    /// What one force evaluation reads, resolved once per step for its passes.
    struct ForcePass {
        using Kernel = void (ContactNetwork::*)(const ForcePass&, PairBatch&, std::vector<Crack>&);
        const Scene* scene = nullptr;
        BondSet* bond_set = nullptr;
        double dt = 0.0, time = 0.0;
        std::uint64_t step = 0;
        const ContactModel* uniform = nullptr; ///< the one particle–particle model, if one
        bool plain = false; ///< `uniform` is linear and nothing is bonded: the linear law only
        /// `plain`, without rolling lanes or critical-damping ratios: every constant but kn, ks
        /// is the same for each pair, and those follow from the radii in the batch loop
        /// (evaluate_batch<…, Plain>), so the pair loop gathers none of them.
        bool plain_lanes = false;
        bool rolling = false, bonds = false, wall_bonds = false, meshes = false, on_step = false;
        EnergyTally* tally = nullptr; ///< energy tracking
        Kernel kernel = nullptr;      ///< evaluate_batch for these flags
        double wall_lever = 0.0;      ///< 1: the wall force acts at the contact point
    };
    /// What one thread's pass counts: touching contacts, the first row overlapping too deep.
    struct PassCount {
        std::size_t active = 0;
        std::uint32_t bad = no_row;
    };
    /// A touching pair's pieces, as model_lanes needs them.
    struct PairPieces {
        double ri, rj, inv_mi, inv_mj, rsum, dist2;
        bool apart;
    };
    PassCount pair_rows(const ForcePass& pass, std::size_t first, std::size_t last,
                        PairBatch& batch, std::vector<Crack>& cracks);
    /// Batch lane k's model (linear constants, rolling and bond lanes) when it is not the plain
    /// linear law; `fs` is cleared for a parallel bond apart.
    [[gnu::always_inline]] inline LinearConstants
    model_lanes(const ForcePass& pass, PairBatch& batch, std::size_t k, std::uint32_t p,
                std::uint32_t bond, const ContactModel& model, const PairPieces& q, Vec3& fs);
    PassCount particle_rows(const ForcePass& pass, std::size_t first, std::size_t last,
                            std::vector<WallHit>& hits, std::vector<Crack>& cracks);
    /// Mesh candidates of particle j's row (slots k0…k1, hits their contacts): one contact
    /// per place (a candidate meeting another at the same point is dropped), and a contact that
    /// moved onto a neighbouring facet takes over the history it left (docs/direct-shear.md).
    void settle_mesh_contacts(const ForcePass& pass, std::uint32_t k0, std::uint32_t k1,
                              WallHit* hits, double radius);
    /// Wall contact k of particle j has parted: clears it; returns an on-step dashpot's pull.
    Vec3 end_wall_contact(const ForcePass& pass, std::size_t j, std::uint32_t k,
                          const WallHit& hit);
    /// Wall contact k of particle j touches (or is bonded): adds its load to f and t.
    void wall_contact(const ForcePass& pass, std::size_t j, std::uint32_t k, const WallHit& hit,
                      double overlap, Vec3& f, Vec3& t, std::vector<Crack>& cracks);
    /// The bond of wall contact k (docs/contact-models.md); returns the stiffness it adds.
    double wall_bond(const ForcePass& pass, std::size_t j, std::uint32_t k, Bond& bond,
                     const WallHit& hit, const LinearConstants& c, double overlap, const Vec3& vrel,
                     Vec3& fs, LinearForce& lf, ContactDissipation& diss, Vec3& t,
                     std::vector<Crack>& cracks);
    /// The rolling-resistance moment of wall contact k (docs/contact-models.md).
    Vec3 wall_rolling_moment(const ForcePass& pass, std::size_t j, std::uint32_t k,
                             const ContactModel& model, const LinearConstants& c, double overlap,
                             const Vec3& nrm);
    /// Each wall's force, moment, normal force, stiffness and contacts, in contact order.
    void sum_wall_loads(std::vector<Wall>& walls) const;
    /// Fills the batch's on-step lanes from ParticleStore::vel_step and angvel_step (a pass
    /// of its own, out of line: the pair loop stays as it is without on-step dashpots).
    [[gnu::noinline]] void gather_step_velocities(const ForcePass& pass, PairBatch& batch) const;
    /// Pair p of rows i, j has parted (or, touching 2, its separation pull has acted): resets
    /// its springs, books the last forces' work; returns the pull on j. Out of line: the pair
    /// loop meets it once per contact.
    [[gnu::noinline]] Vec3 end_pair_contact(const ForcePass& pass, std::uint32_t p, std::size_t i,
                                            std::size_t j);
    /// The on-step normal dashpot's force on j as the pair i, j parts (separation_dashpot).
    Vec3 separation_pull(const ForcePass& pass, std::size_t i, std::size_t j) const;
    /// The same for particle j parting from wall w at `hit`.
    [[gnu::noinline]] Vec3 wall_separation_pull(const ForcePass& pass, std::size_t j, const Wall& w,
                                                const WallHit& hit, std::uint32_t facet) const;
    /// One batch of touching pairs; the flags say whether the world tracks energy, has
    /// rolling-resistance models, has bonds, has on-step dashpots, and whether the constants
    /// come from ForcePass::plain_lanes instead of the batch's lanes (a function per
    /// combination, chosen per batch).
    template <bool Energy, bool Rolling, bool Bonds, bool OnStep, bool Plain>
    void evaluate_batch(const ForcePass& pass, PairBatch& batch, std::vector<Crack>& cracks);
    template <bool Energy>
    void evaluate_parallel_bonds(PairBatch& batch, double dt_increment);
    template <bool Energy>
    void evaluate_bonds(const ForcePass& pass, PairBatch& batch, std::vector<Crack>& cracks);

    HierarchicalGrid grid_;
    PairContacts pairs_, old_pairs_;
    WallContacts wall_contacts_, old_wall_contacts_;
    std::vector<std::vector<std::uint32_t>> thread_rows_; ///< per-thread build buffers
    std::vector<std::uint32_t> row_len_;
    std::vector<PairBatch> batches_;                     ///< one per thread
    std::vector<std::vector<WallHit>> thread_wall_hits_; ///< one row's wall contacts, per thread
    std::vector<std::size_t> row_split_; ///< first row of each thread's share; reset by rebuilds
    /// The near margin as a fraction of the skin. On the dense benchmark packing (skin 2 mm,
    /// radii 2–3 mm) a twentieth keeps 228,000 of the 465,000 listed pairs for 179,000 contacts
    /// and is drawn again about once in a thousand steps; a tenth keeps 248,000, a fiftieth
    /// 211,000 drawn every 250 steps (docs/performance.md).
    static constexpr double near_margin_fraction = 0.05;
    /// The pairs of the Verlet list the pair pass reads, in rows as the list (header comment).
    struct NearPairs {
        std::vector<std::uint32_t> row_start; ///< size N+1
        std::vector<std::uint32_t> pair;      ///< index into pairs_, in row order
        /// The transposed rows of the near pairs: the slots of PairContacts::on_other that the
        /// sum of particle j reads (the others hold zeros), in slot order.
        std::vector<std::uint32_t> in_start, in_slot;
        std::vector<Vec3> pos_at_build; ///< the particles' centres when drawn
        double margin = 0.0;            ///< surface gap within which a pair is near [m]
        double growth_at_build = 0.0;   ///< ForceInputs::growth when drawn
        bool valid = false;
    } near_;
    std::size_t near_builds_ = 0;
    std::size_t active_pairs_ = 0, active_walls_ = 0;

    friend class World; // its checkpoints hold the lists
};

} // namespace grainlab::engine
