// The direct shear test on a small box (40 mm, ~1 500 spheres): the box's walls close it, the
// normal load is held within 2 %, a dense specimen peaks above its residual strength and
// dilates, constant volume keeps the platen still, a checkpoint continues bit for bit (on two
// threads), and the summary's figures follow from the history.

#include "grainlab/base/errors.hpp"
#include "grainlab/lab/direct_shear/summary.hpp"
#include "grainlab/prep/generator.hpp"
#include "helpers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <omp.h>
#include <sstream>

using namespace grainlab;
using namespace grainlab::lab;

namespace {
struct Specimen {
    std::vector<engine::Vec3> pos;
    std::vector<double> radius;
    prep::Container container;
    ShearBox box;
};

/// A dense 40 mm cube of 3–4.5 mm spheres at 100 kPa (friction lowered while compressing),
/// made once.
const Specimen& dense_specimen() {
    static const Specimen s = [] {
        const prep::Gradation g({{3e-3, 4.5e-3, 1.0}}, prep::WithinRange::uniform_diameter);
        prep::PrepSpec p;
        p.method = prep::PrepMethod::servo;
        p.stress = 100e3;
        p.seed = 5;
        p.porosity = 0.39;
        p.friction = 0.3;
        auto made =
            prep::generate(g, prep::Container::box({0.04, 0.04, 0.04}), test::lab_sand(), p);
        Specimen out;
        out.pos = made.world.particles().pos;
        out.radius = made.world.particles().radius;
        out.container = made.container;
        out.box = ShearBox::around(made.world, made.container.bottom, made.container.height);
        out.box.gap = 0.5e-3, out.box.baffle = 0.008;
        return out;
    }();
    return s;
}

ShearBox box_of(const Specimen& s) {
    return s.box;
}

/// The specimen in the shear box, ready for the test; `threaded`: the parallel loops run even
/// for this small specimen.
engine::World shear_world(const Specimen& s, bool threaded = false) {
    engine::WorldSettings ws;
    if (threaded) ws.parallel_min_particles = 0;
    ws.skin = 0.75e-3;
    ws.domain = engine::Box{{-0.06, -0.04, -0.02}, {0.06, 0.04, 0.08}};
    engine::World w(ws);
    const prep::ParticleMaterial m = test::lab_sand();
    auto& t = w.contact_models();
    const auto soil = t.add_material("sand", m.density);
    const auto wall = t.add_material("wall", 7800.0);
    t.assign("sand", "sand", m.particle_contact);
    t.assign("sand", "wall", m.wall_contact);
    for (std::size_t i = 0; i < s.pos.size(); ++i) w.add_sphere(s.pos[i], s.radius[i], soil);
    box_of(s).add_walls(w, wall);
    w.prepare();
    return w;
}

DirectShearSpec spec(NormalControl c) {
    DirectShearSpec t;
    t.normal_stress = 100e3;
    t.control = c;
    t.speed = 0.05; // inertial number ~8e-4
    t.max_displacement = 0.006;
    t.record_displacement = 2e-4;
    t.consolidation.unbalanced_force_ratio = 5e-3;
    return t;
}

TestObserver<ShearRow> printing() {
    TestObserver<ShearRow> o;
    o.message = [](const std::string& m) { std::puts(m.c_str()); };
    return o;
}
} // namespace

TEST(DirectShear, TheBoxFitsTheSpecimenItIsBuiltAround) {
    // A servo-compressed specimen's side walls need not have moved symmetrically: the box is
    // placed on the particles, touching the outermost on every side, not pushed into them.
    const Specimen& sp = dense_specimen();
    const ShearBox b = box_of(sp);
    double lo_x = 1, hi_x = -1, lo_y = 1, hi_y = -1;
    for (std::size_t i = 0; i < sp.pos.size(); ++i) {
        lo_x = std::min(lo_x, sp.pos[i].x - sp.radius[i]);
        hi_x = std::max(hi_x, sp.pos[i].x + sp.radius[i]);
        lo_y = std::min(lo_y, sp.pos[i].y - sp.radius[i]);
        hi_y = std::max(hi_y, sp.pos[i].y + sp.radius[i]);
    }
    EXPECT_NEAR(b.centre_x - 0.5 * b.length, lo_x, 1e-15);
    EXPECT_NEAR(b.centre_x + 0.5 * b.length, hi_x, 1e-15);
    EXPECT_NEAR(b.centre_y - 0.5 * b.width, lo_y, 1e-15);
    EXPECT_NEAR(b.centre_y + 0.5 * b.width, hi_y, 1e-15);
    // The floor and the platen stand where the container's did: they carry the specimen's
    // 100 kPa from the start; the side walls only touch.
    engine::World w = shear_world(sp);
    for (const char* name : {"top", "lower-bottom"})
        EXPECT_NEAR(w.wall(name).normal_force() / (b.length * b.width), 100e3, 10e3) << name;
    for (const auto& wall : w.walls())
        if (wall.name() != "top" && wall.name() != "lower-bottom") {
            EXPECT_LT(wall.normal_force(), 0.5) << wall.name();
        }
}

TEST(DirectShear, DenseUnderConstantLoadHoldsItPeaksAboveResidualAndDilates) {
    engine::World w = shear_world(dense_specimen());
    const std::size_t n = w.particles().size();
    const DirectShearSpec t = spec(NormalControl::load);
    DirectShearTest test(w, box_of(dense_specimen()), t, printing());
    test.run();
    const ShearSummary s = summarise(test.history(), t, test.outcome());
    std::printf("peak τ %.4g kPa at %.3g mm (φ %.1f°), residual %.4g kPa (φ %.1f°), dilatancy "
                "rate %.3f, δv %.3f mm, α %.3f, worst σ_n error %.2f %%\n",
                s.peak_shear_stress / 1e3, 1e3 * s.displacement_at_peak, s.friction_peak_deg,
                s.residual_shear_stress / 1e3, s.friction_residual_deg, s.max_dilatancy_rate,
                1e3 * s.final_vertical_displacement, s.contact_change, 100 * s.worst_normal_error);
    EXPECT_TRUE(s.consolidated);
    EXPECT_EQ(w.particles().size(), n);
    // Every particle is still in the box (the halves' offset is covered by the baffles).
    for (const auto& x : w.particles().pos) {
        EXPECT_LT(std::fabs(x.y), 0.02 + 1e-4);
        EXPECT_GT(x.z, -1e-4);
    }
    EXPECT_LT(s.worst_normal_error, 0.02); // the constant load, row by row
    // The platen force over A0 is the load; over A(d) the stress grows as the overlap shrinks.
    const ShearRow& last = test.history().back();
    const ShearBox b = box_of(dense_specimen());
    EXPECT_NEAR(last.displacement, 0.006, 1e-6); // within a step
    EXPECT_NEAR(last.area, b.width * (b.length - last.displacement), 1e-15);
    EXPECT_NEAR(last.normal_force / (b.width * b.length), 100e3, 0.05 * 100e3);
    EXPECT_GT(s.peak_shear_stress, 1.1 * s.residual_shear_stress);
    EXPECT_GT(s.final_vertical_displacement, 0.05e-3); // dilates
    EXPECT_GT(s.max_dilatancy_rate, 0.1);
    EXPECT_GT(s.friction_peak_deg, 25.0);
    EXPECT_LT(s.friction_peak_deg, 50.0);
    EXPECT_GT(last.sphere_coordination, 2.0);
    EXPECT_GT(last.sphere_porosity, 0.3);
    EXPECT_LT(last.sphere_porosity, 0.5);
    EXPECT_LT(s.contact_change, 0.0); // shearing loosens the dense specimen: fewer contacts
    // The measurement sphere's stress from its contacts (a dozen grains across) against the
    // walls': σ_zz at the end of consolidation and the mean stress ratio while shearing.
    // Few grains, so the agreement is within a quarter, and τ has the walls' sign.
    double sphere_ratio = 0.0, wall_ratio = 0.0;
    for (const ShearRow& r : test.history()) {
        if (r.stage != "shear") continue;
        sphere_ratio += r.sphere_shear_stress / r.sphere_normal_stress;
        wall_ratio += r.stress_ratio; // the same number of rows: the ratio of the means
    }
    const ShearRow& start = *std::find_if(test.history().begin(), test.history().end(),
                                          [](const ShearRow& r) { return r.stage == "shear"; });
    std::printf("sphere: σ_zz %.1f kPa against σ_n %.1f kPa at the start; Σ τ/σ over the rows "
                "%.3f against %.3f on the walls\n",
                start.sphere_normal_stress / 1e3, start.normal_stress / 1e3, sphere_ratio,
                wall_ratio);
    EXPECT_NEAR(start.sphere_normal_stress / start.normal_stress, 1.0, 0.25);
    EXPECT_NEAR(sphere_ratio / wall_ratio, 1.0, 0.25);
    // The whole specimen's tensor over L·B·H: σ_zz is the platen's N/A0, in equilibrium exactly
    // (the start of shearing). Its σ_xz is the box's average, F·e/V with e the height between
    // the lower box's push and the upper box's hold, so σ_xz/σ_zz = (e/H)·τ/σ_n: below half of
    // the walls' ratio when both act within their halves' heights, above zero.
    double specimen_ratio = 0.0;
    for (const ShearRow& r : test.history())
        if (r.stage == "shear")
            specimen_ratio += r.specimen_shear_stress / r.specimen_normal_stress;
    std::printf("specimen: σ_zz %.1f kPa against %.1f kPa; Σ τ/σ %.3f against %.3f\n",
                start.specimen_normal_stress / 1e3, start.normal_stress / 1e3, specimen_ratio,
                wall_ratio);
    EXPECT_NEAR(start.specimen_normal_stress / start.normal_stress, 1.0, 0.01);
    EXPECT_GT(specimen_ratio, 0.0);
    EXPECT_LT(specimen_ratio, 0.5 * wall_ratio);
}

TEST(DirectShear, FastShearingLosesNoForceBetweenTheHalvesToDamping) {
    // The grains' x-momentum is bounded, so over the shearing the walls' x forces balance but
    // for what local damping adds: the lower box's push against the upper box's hold. Each
    // half carries its grains and damping acts on their velocity relative to their half's;
    // damping their absolute velocity instead braked the lower half's grains, a drag the lower
    // box's push had to overcome and the upper box never felt (docs/contact-models.md).
    engine::World w = shear_world(dense_specimen());
    DirectShearSpec t = spec(NormalControl::load);
    t.speed = 0.25, t.max_displacement = 0.003; // five times the test above's rate
    double push = 0.0, hold = 0.0;
    const ShearBoxWalls walls = ShearBoxWalls::in(w);
    TestObserver<ShearRow> o = printing();
    o.row = [&](const ShearRow& r) {
        if (r.stage != "shear" || r.displacement < 0.5e-3) return;
        for (engine::WallHandle k : walls.lower) push += w.wall(k).force().x;
        for (engine::WallHandle k : walls.upper) hold += w.wall(k).force().x;
    };
    DirectShearTest test(w, box_of(dense_specimen()), t, o);
    test.run();
    std::printf("over the rows from 0.5 mm: the lower box's push %.4g N, the upper box's hold "
                "%.4g N\n",
                push, hold);
    EXPECT_NEAR(-hold / push, 1.0, 0.05);
}

TEST(DirectShear, ConstantVolumeKeepsThePlatenAndRaisesTheNormalStressOfADenseSpecimen) {
    engine::World w = shear_world(dense_specimen());
    const DirectShearSpec t = spec(NormalControl::volume);
    DirectShearTest test(w, box_of(dense_specimen()), t, printing());
    test.run();
    const ShearSummary s = summarise(test.history(), t, test.outcome());
    for (const ShearRow& r : test.history())
        if (r.stage == "shear") {
            EXPECT_EQ(r.vertical_displacement, 0.0);
        }
    EXPECT_GT(test.history().back().normal_stress, 1.2 * 100e3); // dilatancy suppressed
    EXPECT_GT(s.peak_shear_stress, 0.0);
}

TEST(DirectShear, ACheckpointContinuesBitForBitOnAnyThreadCount) {
    const DirectShearSpec t = spec(NormalControl::stress);
    omp_set_num_threads(1);
    engine::World a = shear_world(dense_specimen(), true);
    std::stringstream saved;
    bool taken = false;
    TestObserver<ShearRow> obs;
    DirectShearTest* running = nullptr;
    obs.checkpoint_due = [&] {
        return !taken && running && !running->history().empty() &&
               running->history().back().displacement > 0.002;
    };
    obs.checkpoint = [&] {
        a.save_state(saved);
        running->save(saved);
        taken = true;
    };
    DirectShearTest first(a, box_of(dense_specimen()), t, obs);
    running = &first;
    first.run();
    ASSERT_TRUE(taken);

    engine::World b = shear_world(dense_specimen(), true);
    b.load_state(saved, "checkpoint");
    DirectShearTest second(b, box_of(dense_specimen()), t);
    second.restore(saved, "checkpoint");
    omp_set_num_threads(2);
    second.run();
    omp_set_num_threads(1);
    ASSERT_EQ(first.history().size(), second.history().size());
    EXPECT_EQ(a.state_hash(), b.state_hash());
    EXPECT_EQ(first.history().back().shear_stress, second.history().back().shear_stress);
    // Constant normal stress: σ_n on the shrinking area held within 2 %.
    EXPECT_LT(first.outcome().worst_normal_error, 0.02);
    EXPECT_NEAR(first.history().back().normal_stress, 100e3, 0.03 * 100e3);
}

TEST(DirectShear, BadSetUpsAreRejectedBeforeAnyStep) {
    engine::World w = shear_world(dense_specimen());
    ShearBox b = box_of(dense_specimen());
    DirectShearSpec t = spec(NormalControl::load);
    t.max_displacement = 0.01; // beyond the 8 mm baffles
    EXPECT_THROW(DirectShearTest(w, b, t), grainlab::SetupError);
    t = spec(NormalControl::load);
    t.measure_radius = 10.0; // a sphere far larger than the box: its porosity would be 1
    try {
        DirectShearTest(w, b, t);
        ADD_FAILURE() << "a 10 m measurement sphere was accepted";
    } catch (const grainlab::SetupError& e) {
        EXPECT_NE(std::string(e.what()).find("measure_radius = 1e+04 mm exceeds half the box's"),
                  std::string::npos)
            << e.what();
    }
    b.gap = 5e-3; // wider than the smallest sphere
    EXPECT_THROW(b.validate(3e-3), grainlab::SetupError);
}

TEST(DirectShear, SummaryAndEnvelopeFollowFromTheRows) {
    // A made-up history: τ rises to 60 kPa at 1 mm, falls to 45 kPa; δv rises at slope 0.2.
    std::vector<ShearRow> h;
    ShearRow c;
    c.stage = "consolidation", c.contacts = 1000;
    h.push_back(c);
    for (int k = 0; k <= 50; ++k) {
        ShearRow r;
        r.stage = "shear";
        r.displacement = 1e-4 * k;
        r.shear_stress = k <= 10 ? 6e3 * k : std::max(45e3, 60e3 - 1e3 * (k - 10));
        r.normal_stress = 100e3;
        r.vertical_displacement = k <= 20 ? 0.2 * r.displacement : 0.2 * 2e-3;
        r.contacts = 900;
        h.push_back(r);
    }
    DirectShearSpec t;
    t.max_displacement = 5e-3;
    ShearOutcome o;
    o.contacts_consolidated = 1000;
    const ShearSummary s = summarise(h, t, o);
    EXPECT_DOUBLE_EQ(s.peak_shear_stress, 60e3);
    EXPECT_NEAR(s.displacement_at_peak, 1e-3, 1e-12);
    EXPECT_NEAR(s.residual_shear_stress, 45e3, 1e-6);
    EXPECT_NEAR(s.friction_peak_deg, std::atan(0.6) * 180 / std::numbers::pi, 1e-9);
    EXPECT_NEAR(s.max_dilatancy_rate, 0.2, 1e-9);
    EXPECT_NEAR(s.contact_change, -0.1, 1e-12);
    // Three tests on τ = 10 kPa + σ tan 35°.
    std::vector<ShearSummary> tests(3);
    for (int k = 0; k < 3; ++k) {
        tests[k].normal_stress_at_peak = 50e3 * (k + 1);
        tests[k].peak_shear_stress =
            10e3 + tests[k].normal_stress_at_peak * std::tan(35 * std::numbers::pi / 180);
    }
    const MohrCoulomb mc = fit_shear_envelope(tests, false);
    EXPECT_NEAR(mc.friction_deg, 35.0, 1e-9);
    EXPECT_NEAR(mc.cohesion, 10e3, 1e-6);
    EXPECT_NEAR(mc.r2, 1.0, 1e-12);
}
