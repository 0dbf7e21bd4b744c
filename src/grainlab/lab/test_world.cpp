#include "grainlab/lab/test_world.hpp"

#include "grainlab/base/errors.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace grainlab::lab {

namespace {
/// The spheres' radii or, in a specimen of clumps only, the pebbles'.
std::vector<double> sizing_radii(const io::SpecimenData& s) {
    if (!s.radius.empty()) return s.radius;
    std::vector<double> r;
    for (const io::SpecimenClump& c : s.clumps) r.insert(r.end(), c.radius.begin(), c.radius.end());
    if (r.empty()) throw SetupError("the specimen holds no particles");
    return r;
}
} // namespace

engine::WorldSettings test_world_settings(const io::SpecimenData& s, double local_damping,
                                          double shear_length) {
    const std::vector<double> radii = sizing_radii(s);
    const auto [lo, hi] = std::minmax_element(radii.begin(), radii.end());
    engine::WorldSettings ws;
    ws.local_damping = local_damping;
    // Any skin gives the same results (the lists are rebuilt before it is used up); half the
    // smallest sphere's radius keeps the rebuilds rare and the lists short.
    ws.skin = 0.5 * *lo;
    // Lab tests are quasi-static: dashpots there only dissipate, and the stability step will
    // do (resolving each contact for an exact restitution would take some 20 times the steps).
    ws.timestep.steps_per_contact = 0;
    const prep::Container& c = s.container;
    const double half = 0.5 * std::max(c.diameter, std::max(c.size.x, c.size.y));
    const double reach = c.smallest_dimension() + 2.0 * *hi;
    ws.domain =
        engine::Box{{-half - reach, -half - reach, c.bottom - reach},
                    {half + reach + shear_length, half + reach, c.bottom + c.height + reach}};
    return ws;
}

void set_up_test_world(engine::World& world, const io::RunSettings& run, const TestSettings& test,
                       const io::SpecimenData& specimen, bool install_bonds,
                       const std::function<void(const std::string&)>& say) {
    if (run.particle_model.is_bond() && install_bonds) {
        // End of preparation: bond the specimen as it stands, free of force (PFC `contact
        // method bond gap`).
        const std::size_t made =
            world.install_bonds(specimen.material.name, specimen.material.name, run.bond_gap);
        say(fmt::format("  {}: {} bonds installed between pairs at most {:g} mm apart "
                        "({:.2f} per particle)",
                        run.particle_model.name(), made, 1e3 * run.bond_gap,
                        static_cast<double>(made) / static_cast<double>(world.particles().size())));
    }
    if (test.density_scaling > 1.0) {
        auto& ts = world.settings().timestep;
        ts.mode = engine::TimestepMode::density_scaled;
        ts.fixed = world.timestep() * std::sqrt(test.density_scaling);
        world.contact_models_changed(); // inertial masses for the new step
        say(fmt::format("  density scaling: time step {:.3g} s, √{:g} times the automatic one; "
                        "the inertial number uses the inertial masses",
                        ts.fixed, test.density_scaling));
    }
}

} // namespace grainlab::lab
