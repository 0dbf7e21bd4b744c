#pragma once
// The shear box of the direct shear test (seed 003's medium shear box, its Figure 3): a box of
// L × B × H in two halves, each five facet walls (a floor or the loading platen, four sides) of
// two facets each, and two baffles of length b at the shear plane:
//   lower box  "lower-bottom", "lower-x-", "lower-x+", "lower-y-", "lower-y+" and
//              "baffle-x-" (outside x−, under the upper box's opening) move at the shear speed;
//   upper box  "top" (the platen), "upper-x-", "upper-x+", "upper-y-", "upper-y+" and
//              "baffle-x+" (outside x+, over the lower box's opening) stay.
// A gap g opens between the halves' side walls at mid-height.

#include "grainlab/engine/world.hpp"

#include <array>

namespace grainlab::lab {

/// The shear box around a specimen standing on z = bottom.
struct ShearBox {
    double length = 0.2, width = 0.2, height = 0.2; ///< L (along the shear), B, H [m]
    double bottom = 0.0;                            ///< z of the lower box's floor [m]
    double centre_x = 0.0, centre_y = 0.0;          ///< of its plan [m]
    double gap = 0.0;                               ///< between the halves' side walls [m]
    double baffle = 0.06;                           ///< length of each baffle [m]
    double shear_plane() const { return bottom + 0.5 * height; }
    /// The box that fits the particles of `world` in plan (a servo-compressed specimen's side
    /// walls need not have moved symmetrically) between z = bottom and bottom + height.
    static ShearBox around(const engine::World& world, double bottom, double height);
    /// Throws SetupError naming the dimension and its accepted range.
    void validate(double smallest_diameter) const;
    /// Adds the twelve walls (names above), each a mesh of two facets.
    void add_walls(engine::World& world, engine::MaterialIndex material) const;
};

/// The box's walls in a world, resolved once (ShearBox::add_walls names them).
struct ShearBoxWalls {
    std::array<engine::WallHandle, 6> lower{}, upper{}; ///< upper[0] is the platen, "top"
    engine::WallHandle top;
    /// Throws SetupError naming the first wall missing.
    static ShearBoxWalls in(const engine::World& world);
};

} // namespace grainlab::lab
