#pragma once
// Bonds between particle pairs (docs/contact-models.md) and the cracks their failures leave.
//
// A bond is installed on a touching (or nearly touching) pair whose model is a bond model; its
// strengths and stiffnesses are resolved then and kept with it. The pair list refers to it by
// index (PairContacts::bond) and never drops a bonded pair at a rebuild, however far apart its
// pieces are. A failed bond stays in the list with its failure mode; its pair reverts to the
// linear law.

#include "grainlab/engine/contact_laws.hpp"
#include "grainlab/engine/particles.hpp"
#include "grainlab/math/vec3.hpp"

#include <cstdint>
#include <limits>
#include <vector>

namespace grainlab::engine {

using math::Vec3;

/// PFC's pb_state / cb_state codes.
enum class BondState : std::uint8_t { never = 0, failed_tension = 1, failed_shear = 2, intact = 3 };

inline constexpr std::uint32_t no_bond = std::numeric_limits<std::uint32_t>::max();

struct Bond {
    ParticleId id1 = 0, id2 = 0; ///< pieces 1 and 2 of the pair (its orientation)
    std::int32_t wall = -1;      ///< ≥ 0: bonded to this wall (piece 1), id1 the particle
    BondState state = BondState::intact;
    bool parallel = false; ///< parallel bond (else contact bond)

    // Contact bond: strengths as forces.
    double tensile_force = 0.0, shear_force = 0.0; ///< T_F, S_F [N]

    // Parallel bond: geometry, stiffness and strength (docs/contact-models.md) ...
    double radius = 0.0;        ///< R̄ (contact bond: r_min, the crack size) [m]
    double area = 0.0;          ///< Ā = πR̄² [m²]
    double inertia = 0.0;       ///< Ī = πR̄⁴/4 [m⁴]; J̄ = 2Ī
    double kn = 0.0, ks = 0.0;  ///< k̄n, k̄s per area [Pa/m]
    double tensile = 0.0;       ///< σ̄c [Pa]
    double cohesion = 0.0;      ///< c̄ [Pa]
    double tan_friction = 0.0;  ///< tan φ̄
    double moment_factor = 1.0; ///< β̄
    // ... and state: F̄ = F̄n n + F̄s on piece 2, M̄ on piece 2 (twist along n plus bending).
    double force_n = 0.0; ///< F̄n, compression positive [N]
    Vec3 force_s{};       ///< F̄s [N]
    Vec3 moment{};        ///< M̄ [N m]

    ParallelBondProps props() const {
        return {kn * area, ks * area,     kn * inertia, 2.0 * ks * inertia, area,        inertia,
                radius,    moment_factor, tensile,      cohesion,           tan_friction};
    }
    /// Strain energy of an intact parallel bond (docs/contact-models.md), `n` the current contact
    /// normal.
    double strain_energy(const Vec3& n) const {
        if (!parallel || state != BondState::intact) return 0.0;
        return parallel_bond_energy(force_n, force_s, moment, props(), n);
    }
};

/// One bond failure (docs/contact-models.md, Potyondy & Cundall 2004): a crack on the contact
/// plane.
struct Crack {
    double time = 0.0;
    std::uint64_t step = 0;
    Vec3 position{}; ///< the contact point
    Vec3 normal{};   ///< the contact normal (crack plane normal)
    bool tensile = false;
    bool parallel = false;
    ParticleId id1 = 0, id2 = 0;
    std::int32_t wall = -1; ///< ≥ 0: a particle–wall bond, id1 the particle
    double size = 0.0;      ///< bond radius (contact bond: smaller piece radius) [m]
};

} // namespace grainlab::engine
