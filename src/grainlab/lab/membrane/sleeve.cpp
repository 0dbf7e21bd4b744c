// The sleeve's wall (sleeve.hpp).

#include "grainlab/lab/membrane/sleeve.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/engine/membrane/sleeve_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace grainlab::lab {

using namespace engine;

void add_sleeve(World& world, const prep::Container& c, const SleeveSpec& spec) {
    if (c.shape != prep::ContainerShape::cylinder)
        throw SetupError("test.boundary = \"membrane\" needs a cylindrical specimen (the sleeve "
                         "is a cylinder); this specimen was made in a box");
    double h = spec.mesh_size;
    if (h == 0.0) {
        const auto& r = world.particles().radius;
        double sum = 0.0;
        for (double x : r) sum += 2.0 * x;
        h = r.empty() ? 0.1 * c.diameter : sum / static_cast<double>(r.size());
    }
    const int around = std::max(12, static_cast<int>(std::ceil(std::numbers::pi * c.diameter / h)));
    const int along = std::max(4, static_cast<int>(std::ceil(c.height / h)));
    const SleeveMesh s =
        sleeve_mesh({0, 0, c.bottom}, {0, 0, 1}, 0.5 * c.diameter, c.height, around, along);
    MembraneWall sleeve(Membrane(sleeve_wall, s.nodes, s.triangles, spec.material));
    sleeve.engaged = false;
    sleeve.scaled_inertia = spec.scaled_inertia;
    const WallHandle bottom = world.wall_handle("bottom"), top = world.wall_handle("top");
    for (std::uint32_t i : s.bottom) sleeve.tie(i, bottom);
    for (std::uint32_t i : s.top) sleeve.tie(i, top);
    const MaterialIndex material = world.wall("lateral").material();
    world.add_wall(Wall(sleeve_wall, std::move(sleeve), material));
}

} // namespace grainlab::lab
