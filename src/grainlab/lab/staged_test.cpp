#include "grainlab/lab/staged_test.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/measure/porosity.hpp"
#include "grainlab/prep/gradation.hpp"

namespace grainlab::lab {

GrainScale grain_scale(const engine::World& world, const char* test) {
    const auto& p = world.particles();
    if (p.size() == 0) throw SetupError(fmt::format("{}: the specimen has no particles", test));
    GrainScale g;
    g.d50 = prep::stats_of_sizes(measure::body_diameters(world)).d50;
    const measure::BodyMasses m = measure::body_masses(world);
    g.density = world.contact_models().material(p.material[0]).density * m.inertial / m.real;
    return g;
}

} // namespace grainlab::lab
