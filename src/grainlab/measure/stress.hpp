#pragma once
// Average stress and fabric of an assembly (Love–Weber; physics reference in
// docs/contact-models.md, "Stress and fabric"). The stress sums every contact's force on each
// body times its branch from the body's centre (a clump's centroid) to the contact point,
//   σ_ij = −(1/V) Σ_bodies Σ_contacts f_i (x_c − x_b)_j,
// compression positive; a particle pair gives f ⊗ (x_b2 − x_b1), a wall contact the particle's
// side only. In static equilibrium without body forces it equals the walls' traction average
// (1/V) Σ −f_wall ⊗ x_c exactly, so a specimen's tensor and its wall stresses must agree.

#include "grainlab/engine/world.hpp"
#include "grainlab/measure/volumes.hpp"

#include <array>

namespace grainlab::measure {

/// A symmetric 3×3 tensor, row-major.
struct Tensor3 {
    std::array<std::array<double, 3>, 3> m{};
    double operator()(int i, int j) const { return m[i][j]; }
    double trace() const { return m[0][0] + m[1][1] + m[2][2]; }
    /// q = √(3/2 s:s), s the deviator.
    double von_mises() const;
};

/// The specimen's stress: every contact (pairs and walls) over the volume `volume` [m³].
Tensor3 average_stress(const engine::World& world, double volume);
/// The stress in a measurement region: the contacts whose contact point lies in it, over its
/// volume (PFC's measurement sphere counts contacts the same way).
Tensor3 average_stress(const engine::World& world, const Region& region);

/// Fabric φ_ij = (1/N_c) Σ_c n_i n_j of the particle pairs that carry a compressive normal
/// force (tr φ = 1); in a region, those whose contact point lies in it. Identity/3 if none.
Tensor3 fabric(const engine::World& world);
Tensor3 fabric(const engine::World& world, const Region& region);

/// The anisotropy of a fabric about the vertical axis, a = (15/2)(φ_zz − 1/3): the a of the
/// axisymmetric density of normals E(θ) = [1 + a (3 cos²θ − 1)/2]/4π (θ from the axis), whose
/// fabric tensor has φ_zz = 1/3 + 2a/15 (derived in docs/contact-models.md); 0 for an isotropic
/// fabric, 5 for normals all along the axis, −5/2 for normals all across it.
inline double fabric_anisotropy(const Tensor3& phi) {
    return 7.5 * (phi(2, 2) - 1.0 / 3.0);
}

} // namespace grainlab::measure
