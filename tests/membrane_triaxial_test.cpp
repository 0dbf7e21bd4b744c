// The triaxial test with a flexible sleeve (docs/membrane.md) on a small specimen: the sleeve
// takes over from the rigid cylinder, holds σ3 within 1 % while the specimen is sheared, lets
// it bulge between platens that grip it, holds the volume undrained, and a checkpoint resumes
// bitwise on another thread count.

#include "grainlab/lab/membrane/sleeve.hpp"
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
/// platens made to grip (friction 0.5 against the walls; a frictionless platen lets the
/// specimen shorten as a prism and does not barrel it).
prep::GeneratedSpecimen gripped_specimen() {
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

TriaxialSpec sleeve_spec(double final_strain) {
    TriaxialSpec t;
    t.confining = 100e3;
    t.strain_rate = 0.5;
    t.final_strain = final_strain;
    t.record_strain = 0.0025;
    t.boundary = LateralBoundary::membrane;
    return t;
}

/// Mean radial displacement since placement of each node ring of the sleeve, bottom to top.
std::vector<double> ring_displacements(const engine::World& w) {
    const engine::MembraneWall& mw = *w.wall(sleeve_wall).membrane();
    const engine::Membrane& m = mw.membrane;
    const std::size_t around = mw.ties.size() / 2, rings = m.node_count() / around;
    std::vector<double> u(rings, 0.0);
    for (std::size_t j = 0; j < rings; ++j)
        for (std::size_t k = 0; k < around; ++k) {
            const auto &x = m.pos[j * around + k], &x0 = m.reference()[j * around + k];
            u[j] += (std::hypot(x.x, x.y) - std::hypot(x0.x, x0.y)) / static_cast<double>(around);
        }
    return u;
}

TEST(MembraneTriaxial, TheSleeveHoldsSigma3AndTheGrippedSpecimenBulges) {
    auto sp = gripped_specimen();
    const TriaxialSpec t = sleeve_spec(0.045);
    add_sleeve(sp.world, sp.container, t.sleeve);
    TestObserver<HistoryRow> obs;
    obs.message = [](const std::string& m) { std::puts(m.c_str()); };
    TriaxialTest test(sp.world, sp.container, t, obs);
    test.run();
    // σ3, averaged over each row, within 1 % of its target throughout the shearing.
    EXPECT_LT(test.outcome().worst_confining_error, 0.01);
    const HistoryRow& end = test.history().back();
    EXPECT_NEAR(end.sigma3, 100e3, 1e3);
    EXPECT_GT(end.cell_pressure, 0.0);
    // Barrelling: the middle ring moves out at least twice as far as the rings next to the
    // gripped ends.
    const std::vector<double> u = ring_displacements(sp.world);
    for (double x : u) std::printf("%.4g ", 1e3 * x);
    std::printf("mm\n");
    const double mid = u[u.size() / 2], near_ends = std::max(u[1], u[u.size() - 2]);
    EXPECT_GT(mid, 0.0);
    EXPECT_GT(mid, 2.0 * near_ends);
    EXPECT_NEAR(end.radial_displacement_mid, mid, 1e-12);
    // The volume is the sleeve's: ε_r = (ε_v − ε_a)/2 shows the lateral expansion.
    EXPECT_LT(end.radial_strain, 0.0);
    // The energy budget of particles and sleeve closes within 1 % of the work done on them:
    // the platens', the cell pressure's (negative: the specimen dilates against it), gravity's.
    const engine::EnergyBudget& e = end.energy;
    std::printf("energy: boundary %.5g pressure %.5g body %.5g coupling %.3g scaling %.3g | "
                "strain %.4g sleeve %.4g | slip %.5g dashpot %.4g damping %.4g sleeve damping "
                "%.4g broken %.3g | imbalance %.3g J\n",
                e.boundary, e.pressure, e.body, e.coupling, e.membrane_scaling, e.strain,
                e.membrane_strain, e.slip, e.dashpot, e.damping, e.membrane_damping, e.broken,
                e.imbalance());
    EXPECT_LT(e.pressure, 0.0);
    EXPECT_GT(e.membrane_strain, 0.0);
    const double work = std::abs(e.boundary) + std::abs(e.pressure) + std::abs(e.body);
    EXPECT_LT(std::abs(e.imbalance()), 0.01 * work);
    EXPECT_LT(std::abs(e.coupling), 0.01 * work);
}

TEST(MembraneTriaxial, UndrainedTheSleeveHoldsTheVolumeAndThePorePressureMoves) {
    // Undrained in a sleeve: its pressure servo-held so that the enclosed volume stays the one
    // at the start of shearing, ε_v within 2e-4 at every row (the rigid cylinder holds it
    // exactly); what σ3 gives up or gains is the excess pore pressure, Δu = σ3,target − σ3′.
    auto sp = gripped_specimen();
    TriaxialSpec t = sleeve_spec(0.015);
    t.drainage = Drainage::undrained;
    add_sleeve(sp.world, sp.container, t.sleeve);
    TriaxialTest test(sp.world, sp.container, t, {});
    test.run();
    std::size_t rows = 0;
    double worst = 0.0, moved = 0.0;
    for (const HistoryRow& r : test.history())
        if (r.stage == "shear") {
            ++rows;
            worst = std::max(worst, std::abs(r.volumetric_strain));
            moved = std::max(moved, std::abs(r.excess_pore_pressure));
            EXPECT_LT(std::abs(r.volumetric_strain), 2e-4) << "at ε_a = " << r.axial_strain;
            EXPECT_NEAR(r.excess_pore_pressure, 100e3 - r.sigma3, 1e-6);
        }
    EXPECT_GT(rows, 5u);
    const HistoryRow& end = test.history().back();
    std::printf("undrained: largest |ε_v| %.3g, largest |Δu| %.4g kPa, final q %.4g kPa\n", worst,
                moved / 1e3, end.q / 1e3);
    EXPECT_GT(end.cell_pressure, 0.0);
    // σ3′ leaves the band a drained sleeve holds it in (1 %) by more than twice its width.
    EXPECT_GT(moved, 2e3);
}

TEST(MembraneTriaxial, ResumesBitwiseOnAnotherThreadCount) {
    // A short test on 1 thread, checkpointed at its second shear row, against the same test
    // finished from that checkpoint in a new world on 2 threads.
    TriaxialSpec t = sleeve_spec(0.004);
    t.record_strain = 0.001;
    t.consolidation.unbalanced_force_ratio = 0.02; // short: the bits matter here, not the rest
    omp_set_num_threads(1);
    auto sp = gripped_specimen();
    add_sleeve(sp.world, sp.container, t.sleeve);
    std::stringstream world_state, test_state;
    TestObserver<HistoryRow> obs;
    std::size_t rows = 0;
    bool saved = false;
    const TriaxialTest* running = nullptr;
    obs.row = [&](const HistoryRow& r) { rows += r.stage == "shear"; };
    obs.checkpoint_due = [&] { return rows == 2 && !saved; }; // between steps, as a run does
    obs.checkpoint = [&] {
        sp.world.save_state(world_state);
        running->save(test_state);
        saved = true;
    };
    TriaxialTest first(sp.world, sp.container, t, obs);
    running = &first;
    first.run();
    ASSERT_TRUE(saved);
    ASSERT_GT(rows, 2u);

    omp_set_num_threads(2);
    auto again = gripped_specimen();
    add_sleeve(again.world, again.container, t.sleeve);
    TriaxialTest resumed(again.world, again.container, t, {});
    again.world.load_state(world_state, "sleeve checkpoint");
    resumed.restore(test_state, "sleeve checkpoint");
    resumed.run();
    omp_set_num_threads(1);
    EXPECT_EQ(sp.world.state_hash(), again.world.state_hash());
    EXPECT_EQ(first.history().back().q, resumed.history().back().q);
    EXPECT_EQ(first.history().back().volumetric_strain, resumed.history().back().volumetric_strain);
    EXPECT_EQ(first.history().size(), resumed.history().size());
}

} // namespace
