// The triaxial test with a membrane of bonded spheres (docs/particle-membrane.md) on a small
// specimen: the membrane takes over from the rigid cylinder, holds the soil's lateral stress
// within 1 % of σ3 while the specimen is sheared to 20 %, keeps every soil particle inside,
// lets the gripped specimen bulge, holds the volume undrained, and a checkpoint resumes
// bitwise on another thread count.

#include "grainlab/lab/membrane/particle_membrane_cell.hpp"
#include "grainlab/lab/triaxial/triaxial_test.hpp"
#include "grainlab/prep/generator.hpp"
#include "helpers.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <omp.h>
#include <sstream>

using namespace grainlab;
using namespace grainlab::lab;

namespace {

/// The dense φ50 × 100 mm specimen of 4–6 mm spheres at 100 kPa of the triaxial tests, its
/// platens made to grip (friction 0.5 against the walls); made once, copied for each test.
prep::GeneratedSpecimen make_gripped_specimen() {
    const prep::Gradation g({{4e-3, 6e-3, 1.0}}, prep::WithinRange::uniform_diameter);
    prep::PrepSpec s;
    s.method = prep::PrepMethod::servo;
    s.stress = 100e3, s.seed = 11, s.porosity = 0.40, s.porosity_is_target = true;
    s.friction = 0.3;
    prep::GeneratedSpecimen sp =
        prep::generate(g, prep::Container::cylinder(0.05, 0.1), test::lab_sand(), s);
    sp.world.contact_models().assign("sand", "wall",
                                     engine::LinearParams::from_modulus(1e8, 1.5, 0.5));
    sp.world.contact_models_changed();
    return sp;
}

prep::GeneratedSpecimen gripped_specimen() {
    static const prep::GeneratedSpecimen made = make_gripped_specimen();
    return made;
}

TriaxialSpec membrane_spec(double final_strain) {
    TriaxialSpec t;
    t.confining = 100e3;
    t.strain_rate = 0.5;
    t.final_strain = final_strain;
    t.record_strain = 0.0025;
    t.boundary = LateralBoundary::particle_membrane;
    // Spheres of the soil's smallest radius on bonds stiff enough to hold it (a latex membrane
    // would need spheres of 0.7 mm: six times the particles).
    t.particle_membrane.kn = 1e4, t.particle_membrane.ks = 2e3;
    return t;
}

/// The test's membrane (null before it is placed).
const ParticleMembrane* membrane_of(const TriaxialTest& t) {
    return dynamic_cast<const ParticleMembraneCell&>(t.boundary()).membrane();
}

/// How many soil particles lie outside the membrane: farther from the axis than the mean
/// centre radius of the membrane's two rings about their height, or beyond a platen.
std::size_t escaped(const engine::World& w, const ParticleMembrane& m) {
    const auto& p = w.particles();
    const std::size_t n = m.lattice().per_ring, rings = m.lattice().rings;
    std::vector<double> ring_radius(rings, 0.0), ring_z(rings, 0.0);
    std::vector<bool> membrane(p.size(), false);
    for (std::size_t k = 0; k < m.ids().size(); ++k) {
        const std::size_t i = p.index_of(m.ids()[k]);
        membrane[i] = true;
        ring_radius[k / n] += std::hypot(p.pos[i].x, p.pos[i].y) / static_cast<double>(n);
        ring_z[k / n] += p.pos[i].z / static_cast<double>(n);
    }
    const double r = m.lattice().sphere_radius;
    const double bottom = ring_z.front() - r, top = ring_z.back() + r; // the platens
    std::size_t out = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (membrane[i]) continue;
        const double z = p.pos[i].z;
        std::size_t j = 0;
        while (j + 2 < rings && ring_z[j + 1] < z) ++j;
        const double radius = std::max(ring_radius[j], ring_radius[j + 1]);
        out += std::hypot(p.pos[i].x, p.pos[i].y) > radius || z < bottom || z > top;
    }
    return out;
}

TEST(ParticleMembraneTriaxial, HoldsSigma3AndTheSoilTo20PercentAndTheSpecimenBulges) {
    auto sp = gripped_specimen();
    const TriaxialSpec t = membrane_spec(0.20);
    add_membrane_material(sp.world, sp.container, t.particle_membrane);
    TestObserver<HistoryRow> obs;
    obs.message = [](const std::string& m) { std::puts(m.c_str()); };
    const TriaxialTest* running = nullptr;
    std::size_t rows = 0, worst_escaped = 0;
    obs.row = [&](const HistoryRow& r) {
        if (r.stage != "shear") return;
        ++rows;
        worst_escaped = std::max(worst_escaped, escaped(sp.world, *membrane_of(*running)));
    };
    TriaxialTest test(sp.world, sp.container, t, obs);
    running = &test;
    test.run();
    EXPECT_GT(rows, 70u);
    EXPECT_EQ(worst_escaped, 0u) << "soil particles outside the membrane";
    // The soil's lateral stress on the membrane, averaged over each row, within 1 % of σ3.
    EXPECT_LT(test.outcome().worst_confining_error, 0.01);
    const HistoryRow& end = test.history().back();
    std::printf("end: q %.4g kPa σ3 %.4g kPa pressure %.4g kPa ε_v %.4g ε_r %.4g u_mid %.4g mm\n",
                end.q / 1e3, end.sigma3 / 1e3, end.cell_pressure / 1e3, end.volumetric_strain,
                end.radial_strain, 1e3 * end.radial_displacement_mid);
    for (const RingMeasure& r : end.rings) std::printf("%.3g ", 1e3 * r.radial_displacement);
    std::printf("mm\n");
    EXPECT_NEAR(end.sigma3, 100e3, 1e3);
    // Barrelling: the tied end rings stay where they were placed, and mid-height moves out
    // more than a quarter further than the bands next to the ends (a cylinder expanding
    // evenly would give them the same); the volume is the membrane's: ε_r = (ε_v − ε_a)/2 < 0.
    const std::vector<RingMeasure>& u = end.rings;
    ASSERT_EQ(u.size(), ParticleMembraneCell::profile_bands);
    EXPECT_NEAR(u.front().radial_displacement, 0.0, 1e-9);
    EXPECT_NEAR(u.back().radial_displacement, 0.0, 1e-9);
    const double mid = u[u.size() / 2].radial_displacement;
    EXPECT_GT(mid, 1.25 * 0.5 * (u[1].radial_displacement + u[u.size() - 2].radial_displacement));
    EXPECT_LT(end.radial_strain, 0.0);
    // The membrane's hoop tension takes part of the pressure: it pushes on the soil with
    // σ3 − p, which a cylinder of E·t stretched by the mean radial strain gives within its
    // spread over the height (the bands' radial displacements differ by a factor of 2).
    EXPECT_GT(end.cell_pressure, 0.0);
    EXPECT_LT(end.cell_pressure, 100e3);
}

TEST(ParticleMembraneTriaxial, UndrainedTheMembraneHoldsTheVolume) {
    // Undrained: the pressure servo-held so that the enclosed volume stays the one at the
    // start of shearing, ε_v within 5e-4 at every row; the excess pore pressure is what σ3
    // gives up or gains.
    auto sp = gripped_specimen();
    TriaxialSpec t = membrane_spec(0.015);
    t.drainage = Drainage::undrained;
    add_membrane_material(sp.world, sp.container, t.particle_membrane);
    TriaxialTest test(sp.world, sp.container, t, {});
    test.run();
    std::size_t rows = 0;
    double worst = 0.0, moved = 0.0;
    for (const HistoryRow& r : test.history())
        if (r.stage == "shear") {
            ++rows;
            worst = std::max(worst, std::abs(r.volumetric_strain));
            moved = std::max(moved, std::abs(r.excess_pore_pressure));
            EXPECT_LT(std::abs(r.volumetric_strain), 5e-4) << "at ε_a = " << r.axial_strain;
            EXPECT_NEAR(r.excess_pore_pressure, 100e3 - r.sigma3, 1e-6);
        }
    EXPECT_GT(rows, 5u);
    std::printf("undrained: largest |ε_v| %.3g, largest |Δu| %.4g kPa, final q %.4g kPa\n", worst,
                moved / 1e3, test.history().back().q / 1e3);
    EXPECT_GT(moved, 2e3); // σ3′ leaves the drained band (1 %) by more than twice its width
}

TEST(ParticleMembraneTriaxial, ResumesBitwiseOnAnotherThreadCount) {
    // A short test on 1 thread, checkpointed at its second shear row (the membrane's spheres
    // saved before the world, as a run's checkpoint holds them), against the same test
    // finished from that checkpoint in a new world on 2 threads.
    TriaxialSpec t = membrane_spec(0.004);
    t.record_strain = 0.001;
    t.consolidation.unbalanced_force_ratio = 0.02;
    omp_set_num_threads(1);
    auto sp = gripped_specimen();
    add_membrane_material(sp.world, sp.container, t.particle_membrane);
    std::stringstream state;
    TestObserver<HistoryRow> obs;
    std::size_t rows = 0;
    bool saved = false;
    const TriaxialTest* running = nullptr;
    obs.row = [&](const HistoryRow& r) { rows += r.stage == "shear"; };
    obs.checkpoint_due = [&] { return rows == 2 && !saved; };
    obs.checkpoint = [&] {
        running->save_layout(state);
        sp.world.save_state(state);
        running->save(state);
        saved = true;
    };
    TriaxialTest first(sp.world, sp.container, t, obs);
    running = &first;
    first.run();
    ASSERT_TRUE(saved);
    ASSERT_GT(rows, 2u);

    omp_set_num_threads(2);
    auto again = gripped_specimen();
    add_membrane_material(again.world, again.container, t.particle_membrane);
    TriaxialTest resumed(again.world, again.container, t, {});
    resumed.restore_layout(state, "membrane checkpoint");
    again.world.load_state(state, "membrane checkpoint");
    resumed.restore(state, "membrane checkpoint");
    resumed.run();
    omp_set_num_threads(1);
    EXPECT_EQ(sp.world.state_hash(), again.world.state_hash());
    EXPECT_EQ(first.history().back().q, resumed.history().back().q);
    EXPECT_EQ(first.history().back().volumetric_strain, resumed.history().back().volumetric_strain);
    EXPECT_EQ(first.history().size(), resumed.history().size());
}

TEST(ParticleMembraneTriaxial, RefusesSpheresThatWouldSinkBetweenTheGrains) {
    // Latex (E·t = 700 N/m: k_s = k_n = 404 N/m) at 100 kPa holds spheres of 0.7 mm at most.
    auto sp = gripped_specimen();
    TriaxialSpec t = membrane_spec(0.01);
    t.particle_membrane = {};
    t.particle_membrane.radius = 2e-3;
    add_membrane_material(sp.world, sp.container, t.particle_membrane);
    try {
        TriaxialTest test(sp.world, sp.container, t, {});
        ADD_FAILURE() << "no error";
    } catch (const SetupError& e) {
        EXPECT_NE(std::string(e.what()).find("test.particle_membrane.radius = 2 mm: at σ3 = 100 "
                                             "kPa a membrane sphere over a void"),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("at most 0.7"), std::string::npos) << e.what();
    }
}

} // namespace
