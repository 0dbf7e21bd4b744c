#pragma once
// The rose of contact normals the report draws (docs/output.md): how the normals of the
// contacts in compression spread over the directions of the x–z plane, the vertical plane
// through the specimen's axis and the shear box's shearing direction.

#include <array>
#include <vector>

namespace grainlab::report {

/// Bands of 5° of a direction in the x–z plane from the vertical (z towards x), over 180°: a
/// normal and its opposite are one direction.
inline constexpr int rose_bands = 36;

/// The rose of the contacts whose `normal_force` is compressive (> 0), `normals` their unit
/// normals (x, y, z each): each adds the square of its normal's in-plane part, n_x² + n_z², to
/// the band of its in-plane direction, and the bands are divided by their mean. Normals spread
/// evenly over the sphere give 1 in every band (their in-plane directions are then uniform);
/// with no such contact every band is 1.
std::array<double, rose_bands> normal_rose(const std::vector<float>& normals,
                                           const std::vector<float>& normal_force);

} // namespace grainlab::report
