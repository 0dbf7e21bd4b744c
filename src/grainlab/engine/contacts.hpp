#pragma once
// Contact lists with their history, in rows (compressed sparse rows) by owning particle.
//
// Particle pairs: every pair whose surfaces lie within the Verlet skin, stored once, in the row
// of the particle that owns it (HierarchicalGrid decides), sorted by the other particle's index.
// The per-pair history (the shear spring force) lives beside it and is carried to the new list
// at every rebuild by looking each pair up in the old rows (either orientation), so it survives
// rebuilds and re-sorting of the particle arrays. The transposed rows (`in_*`) list, for each
// particle, the pairs in which it is the second piece: forces are summed along them in a fixed
// order, which makes results independent of the number of threads.
//
// Models with more history add per-pair arrays of the same length, empty while no model needs
// them: the rolling moment, the index of the pair's bond (bonds.hpp), and, while energy is
// tracked, its energy history.

#include "grainlab/math/vec3.hpp"

#include <cstdint>
#include <vector>

namespace grainlab::engine {

using math::Vec3;

/// A contact's energy history while energy is tracked (energy.hpp): the dashpot and elastic
/// forces of the last evaluation (on piece 2) and the elastic work the contact holds.
struct ContactWork {
    Vec3 dashpot{};
    Vec3 elastic{};
    double stored = 0.0; ///< [J]
    Vec3 roll_damper{};  ///< the rolling damper's moment on piece 2 (rrlinear) [N m]
};
/// Nothing carried: all its works zero.
inline bool idle(const ContactWork& w) {
    return w.dashpot == Vec3{} && w.elastic == Vec3{} && w.stored == 0.0 && w.roll_damper == Vec3{};
}
inline ContactWork reversed(const ContactWork& w) {
    return {-w.dashpot, -w.elastic, w.stored, -w.roll_damper};
}

/// What a pair exerts on its second piece; read together when the piece sums its forces.
struct PairLoad {
    Vec3 force;  ///< [N]
    Vec3 moment; ///< [N m]
};

struct PairContacts {
    std::vector<std::uint32_t> row_start; ///< size N+1
    std::vector<std::uint32_t> other;     ///< piece 2 of each pair (piece 1 is the row's particle)
    std::vector<Vec3> shear;              ///< history: shear spring force on piece 2 [N]
    /// 1 if touching at the last evaluation (outputs valid); 2 if parted with an on-step
    /// dashpot's separation force (World::compute_forces); else 0
    std::vector<std::uint8_t> touching;
    std::vector<Vec3> roll;              ///< history: rolling moment on piece 2 [N m] (rrlinear)
    std::vector<std::uint32_t> bond;     ///< index into the World's bonds, or no_bond
    std::vector<ContactWork> work;       ///< energy history (energy tracking only)
    std::vector<std::uint32_t> in_start; ///< size N+1
    std::vector<std::uint32_t> in_owner; ///< piece 1 of each pair whose piece 2 is the row's
    std::vector<std::uint32_t> in_slot;  ///< per pair: its position in the transposed rows
    /// Output, in transposed order (slot in_slot[p]): the load of pair p on its piece 2, zero if
    /// the pair does not touch. Written scattered by the pair loop, summed sequentially per piece.
    std::vector<PairLoad> on_other;

    std::size_t size() const { return other.size(); }
};

/// Particle–wall contacts within the skin, in rows by particle, sorted by wall index and then
/// facet (a mesh wall has one candidate contact per facet near the particle).
struct WallContacts {
    std::vector<std::uint32_t> row_start; ///< size N+1
    std::vector<std::uint16_t> wall;
    std::vector<std::uint32_t> facet; ///< of a mesh wall; 0 for the other shapes
    std::vector<Vec3> shear;          ///< history: shear spring force on the particle [N]
    std::vector<Vec3> normal;         ///< history: contact normal of the last evaluation (0: none)
    std::vector<Vec3> roll;           ///< history: rolling moment on the particle (rrlinear)
    std::vector<ContactWork> work;    ///< energy history, the particle as piece 2 (tracking only)
    std::vector<std::uint32_t> bond;  ///< index into the World's bonds, or no_bond (once any)
    std::vector<Vec3> force_on_wall;  ///< output [N]
    std::vector<Vec3> moment_on_wall; ///< output: about the world's origin [N·m]
    std::vector<double> normal_force; ///< output: compressive normal force [N]
    std::vector<double> stiffness;    ///< output: normal stiffness kn while touching, else 0 [N/m]
    std::vector<Vec3> point;          ///< output: contact point while force acts [m]

    std::size_t size() const { return wall.size(); }
};

/// Index of `key` among keys[lo, hi) (sorted), or `hi` if absent.
template <class K>
std::uint32_t find_sorted(const std::vector<K>& keys, std::uint32_t lo, std::uint32_t hi, K key) {
    std::uint32_t a = lo, b = hi;
    while (a < b) {
        const std::uint32_t m = a + (b - a) / 2;
        if (keys[m] < key)
            a = m + 1;
        else
            b = m;
    }
    return (a < hi && keys[a] == key) ? a : hi;
}

} // namespace grainlab::engine
