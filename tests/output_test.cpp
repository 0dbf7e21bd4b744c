// Snapshots (docs/output.md): the VTK files hold the engine's state. Read back by our own reader
// (bit for bit) and by an independent one, meshio (Debian's python3-meshio), through
// tests/read_snapshot.py, which compares every value with what this test writes as JSON.

#include "grainlab/output/snapshot.hpp"
#include "grainlab/shapes/union_properties.hpp"
#include "helpers.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <map>
#include <set>
#include <unistd.h>

using namespace grainlab::test;
namespace fs = std::filesystem;
namespace out = grainlab::output;

namespace {

constexpr double r = 0.005;

/// A 4×4×4 lattice of bonded spheres, squeezed between a floor and a falling disc inside a
/// cylinder, with a rectangle beside it: every kind of wall, contacts, bonds and cracks.
World bonded_lattice() {
    const auto model = ContactModel::linear_contact_bond(
        LinearParams::from_stiffness(1e5, 5e4, 0.5), {1.0, 1.0, ContactBondParams::Unit::force});
    World w = make_world(model, 0.5 * r);
    w.settings().gravity = {0, 0, -9.81};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k)
                w.add_sphere({(2 * i - 3) * r * 0.999, (2 * j - 3) * r * 0.999, (2 * k + 1) * r}, r,
                             0);
    Wall floor("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, 1);
    floor.set_reference_area(0.04 * 0.04);
    w.add_wall(floor);
    Wall disc("platen", DiscWall{{0, 0, 8.3 * r}, {0, 0, 1}, 0.03}, 1);
    disc.set_velocity({0, 0, -0.02});
    w.add_wall(disc);
    w.add_wall(Wall("side", RectangleWall{{0.03, 0, 0.02}, {0, 1, 0}, {0, 0, 1}, 0.02, 0.02}, 1));
    w.add_wall(Wall("cell", CylinderWall{{0, 0, 0}, {0, 0, 1}, 0.0285, 0.05}, 1));
    for (std::size_t i = 0; i < w.particles().size(); ++i) // the top layer pushed sideways
        if (w.particles().pos[i].z > 6 * r) w.particles().vel[i] = {0.05, 0, 0};
    w.prepare();
    EXPECT_EQ(w.install_bonds("grain", "grain", 0.01 * r), 144u); // 3·4·4·4·(3/4)
    w.start_rotation_tracking();
    return w;
}

std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), {}};
}

void expect_same(const out::VtkArray& a, const out::VtkArray& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.type, b.type);
    EXPECT_EQ(a.components, b.components);
    EXPECT_TRUE(a.bytes == b.bytes) << a.name;
}

fs::path temp_dir(const char* name) {
    const fs::path d = fs::temp_directory_path() / fmt::format("{}-{}", name, ::getpid());
    fs::remove_all(d);
    return d;
}

} // namespace

TEST(Snapshot, OwnReaderReadsBackEveryArrayBitForBit) {
    World w = bonded_lattice();
    w.run(400);
    const fs::path dir = temp_dir("grainlab-snapshot-own");
    out::SnapshotSeries series(dir);
    series.set_reference(w);
    series.write(w, 0.0);
    w.run(400);
    series.write(w, 1.5);
    const out::VtkGrid expected[] = {out::particle_grid(w, {}), out::contact_grid(w),
                                     out::wall_grid(w), out::crack_grid(w)};
    for (std::size_t s = 0; s < 4; ++s) {
        const fs::path f = dir / fmt::format("{}_0001.vtu", out::snapshot_kinds[s]);
        const out::VtkGrid g = out::read_vtu(slurp(f), f.string());
        EXPECT_EQ(g.points, expected[s].points);
        EXPECT_EQ(g.connectivity, expected[s].connectivity);
        EXPECT_EQ(g.offsets, expected[s].offsets);
        EXPECT_EQ(g.types, expected[s].types);
        ASSERT_EQ(g.cell_data.size(), expected[s].cell_data.size());
        for (std::size_t k = 0; k < g.cell_data.size(); ++k)
            expect_same(g.cell_data[k], expected[s].cell_data[k]);
        ASSERT_EQ(g.point_data.size(), expected[s].point_data.size());
        for (std::size_t k = 0; k < g.point_data.size(); ++k)
            if (g.point_data[k].name != "displacement") // the written one has a reference
                expect_same(g.point_data[k], expected[s].point_data[k]);
    }
    // The series continues where it stopped, with the same displacement reference.
    out::SnapshotSeries again(dir);
    EXPECT_EQ(again.count(), 2u);
    EXPECT_EQ(again.last_label(), 1.5);
    again.write(w, 3.0);
    const fs::path f1 = dir / "particles_0001.vtu", f2 = dir / "particles_0002.vtu";
    EXPECT_TRUE(out::read_vtu(slurp(f1), "1").point_array("displacement", "1").bytes ==
                out::read_vtu(slurp(f2), "2").point_array("displacement", "2").bytes);
    EXPECT_NE(slurp(dir / "particles.pvd").find("particles_0002.vtu"), std::string::npos);
    fs::remove_all(dir);
}

TEST(Snapshot, CracksHaveFilesFromTheFirstSnapshotWithOne) {
    // Before any bond fails there is no cracks file (a grid of no points, which meshio cannot
    // read); the series starts at the first snapshot with a crack and its .pvd lists only it.
    World w = bonded_lattice();
    const fs::path dir = temp_dir("grainlab-snapshot-cracks");
    out::SnapshotSeries series(dir);
    series.set_reference(w);
    series.write(w, 0.0);
    ASSERT_TRUE(w.cracks().empty());
    EXPECT_FALSE(fs::exists(dir / "cracks_0000.vtu"));
    EXPECT_TRUE(fs::exists(dir / "particles_0000.vtu"));
    w.run(800);
    ASSERT_FALSE(w.cracks().empty());
    series.write(w, 1.0);
    EXPECT_TRUE(fs::exists(dir / "cracks_0001.vtu"));
    const auto cracks = out::read_pvd(slurp(dir / "cracks.pvd"), "cracks.pvd");
    ASSERT_EQ(cracks.size(), 1u);
    EXPECT_EQ(cracks[0].file, "cracks_0001.vtu");
    EXPECT_EQ(out::read_pvd(slurp(dir / "particles.pvd"), "particles.pvd").size(), 2u);
    fs::remove_all(dir);
}

TEST(Snapshot, AContactAtTheCoulombLimitIsFlaggedAsSliding) {
    // Two spheres pressed together (overlap 1 % of r), one sliding past the other at 1 m/s: the
    // tangential spring reaches μ F_n = 2.5 N in 25 steps, long before the spheres part, and the
    // contact slides; with no tangential motion it sticks. No gravity.
    for (const double speed : {1.0, 0.0}) {
        World w = make_world(ContactModel(LinearParams::from_stiffness(1e5, 5e4, 0.5)), 0.5 * r);
        w.settings().timestep.mode = TimestepMode::fixed;
        w.settings().timestep.fixed = 1e-6; // 50 steps: the spring grows by 0.1 N a step
        w.add_sphere({0, 0, 0}, r, 0);
        w.add_sphere({0, 0, 1.99 * r}, r, 0);
        w.prepare();
        w.particles().vel[1] = {speed, 0, 0};
        w.particles().vel[0] = {-speed, 0, 0};
        w.run(50);
        const out::VtkGrid g = out::contact_grid(w);
        ASSERT_EQ(g.types.size(), 1u);
        const auto sliding = g.cell_array("sliding", "contacts").values<std::uint8_t>();
        EXPECT_EQ(sliding[0], speed > 0 ? 1 : 0) << "speed " << speed;
        const auto overlap = g.cell_array("overlap", "contacts").values<float>();
        EXPECT_GT(overlap[0], 0.0f);
    }
}

TEST(Snapshot, AMembraneWallCarriesItsDisplacementsStrainsAndStresses) {
    // A square membrane stretched by 1 % along x and rotated a quarter turn about z, beside a
    // rigid floor: its points carry their displacement from the reference, its cells the
    // plane-stress state of the stretch turned with it, ε_yy = 0.01, σ_yy = E ε/(1 − ν²),
    // σ_xx = ν σ_yy; the floor's point and cell values are zero.
    constexpr double E = 2e6, nu = 0.3, L = 0.1;
    World w = make_world(LinearParams::from_stiffness(1e4, 1e4, 0.3), 1e-3);
    w.add_wall(Wall("floor", DiscWall{{0, 0, -0.01}, {0, 0, 1}, 0.05}, 1));
    Membrane m = square_membrane("patch", L, 4, {E, nu, 1e-3, 1000.0, 0.0});
    for (Vec3& x : m.pos) x = {-x.y, 1.01 * x.x, x.z}; // stretch along x, then turn
    w.add_wall(Wall("patch", MembraneWall(std::move(m)), 1));
    const out::VtkGrid g = out::wall_grid(w);
    const auto disp = g.point_array("displacement", "walls").values<double>();
    const auto strain = g.cell_array("membrane_strain", "walls").values<double>();
    const auto stress = g.cell_array("membrane_stress", "walls").values<double>();
    const Membrane& patch = w.wall("patch").membrane()->membrane;
    const std::size_t floor_points = g.point_count() - patch.node_count(), floor_cells = 1;
    ASSERT_EQ(g.cell_count(), floor_cells + patch.element_count());
    for (std::size_t i = 0; i < 3 * floor_points; ++i) EXPECT_EQ(disp[i], 0.0);
    for (std::size_t i = 0; i < patch.node_count(); ++i) {
        const Vec3 u = patch.pos[i] - patch.reference()[i];
        EXPECT_EQ(disp[3 * (floor_points + i)], u.x);
        EXPECT_EQ(disp[3 * (floor_points + i) + 1], u.y);
    }
    for (std::size_t k = 0; k < 9; ++k) EXPECT_EQ(strain[k], 0.0);
    const double sigma = E * 0.01 / (1.0 - nu * nu);
    for (std::size_t c = floor_cells; c < g.cell_count(); ++c) {
        const double* e = &strain[9 * c];
        const double* s = &stress[9 * c];
        EXPECT_NEAR(e[4], 0.01, 1e-12); // yy
        EXPECT_NEAR(e[0], 0.0, 1e-12);
        EXPECT_NEAR(e[1], 0.0, 1e-12);
        EXPECT_NEAR(e[8], 0.0, 1e-12);
        EXPECT_NEAR(s[4], sigma, 1e-9 * sigma);
        EXPECT_NEAR(s[0], nu * sigma, 1e-9 * sigma);
        EXPECT_NEAR(s[1], 0.0, 1e-9 * sigma);
        EXPECT_EQ(s[3], s[1]); // symmetric
    }
}

TEST(Snapshot, APebbleCarriesItsClumpAndTheClumpsOrientation) {
    // A three-pebble clump turned by 0.3 rad about (0.6, 0, 0.8), beside a free sphere: each
    // pebble's clump_orientation q places it, x = x_clump + q p q*, p its centre in the body
    // frame; the free sphere has clump −1 and the identity.
    World w = make_world(ContactModel(LinearParams::from_stiffness(1e5, 5e4, 0.5)), 0.5 * r);
    const auto g = grainlab::shapes::clump_geometry({{0, 0, 0}, {1.5 * r, 0, 0}, {0.3 * r, r, 0}},
                                                    {r, 0.8 * r, 0.6 * r});
    w.add_clump(g, {0, 0, 0}, grainlab::math::from_axis_angle({0.6, 0, 0.8}, 0.3), 0);
    w.add_sphere({0, 0, 6 * r}, r, 0);
    w.prepare();
    const out::VtkGrid grid = out::particle_grid(w, {});
    const auto clump = grid.point_array("clump", "grid").values<std::int32_t>();
    const auto o = grid.point_array("clump_orientation", "grid").values<double>();
    const auto& p = w.particles();
    const auto& c = w.clumps();
    ASSERT_EQ(clump.size(), 4u);
    ASSERT_EQ(o.size(), 16u);
    int pebbles = 0;
    for (std::size_t i = 0; i < 4; ++i) {
        const grainlab::math::Quat q{o[4 * i], o[4 * i + 1], o[4 * i + 2], o[4 * i + 3]};
        if (!p.is_pebble(i)) {
            EXPECT_EQ(clump[i], -1);
            EXPECT_TRUE(q == grainlab::math::Quat{});
            continue;
        }
        ++pebbles;
        EXPECT_EQ(clump[i], static_cast<std::int32_t>(c.id[p.body[i]]));
        const std::size_t b = p.body[i];
        for (std::uint32_t m = c.member_start[b]; m < c.member_start[b + 1]; ++m)
            if (c.member[m] == i) {
                EXPECT_NEAR(grainlab::math::norm(c.pos[b] + grainlab::math::rotate(q, c.offset[m]) -
                                                 p.pos[i]),
                            0.0, 1e-12);
            }
    }
    EXPECT_EQ(pebbles, 3);
}

// walls.csv names each wall index of the walls grid with its name and shape, a name with a
// comma or a quote quoted as CSV quotes it.
TEST(Snapshot, WallNamesTableNamesEveryIndex) {
    World w;
    const auto m = w.contact_models().add_material("grain", 2650.0);
    w.contact_models().assign("grain", "grain", LinearParams::from_stiffness(1e5, 6e4, 0.5));
    w.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, m));
    w.add_wall(Wall("side, \"east\"", CylinderWall{{0, 0, 0}, {0, 0, 1}, 0.05, 0.1}, m));
    EXPECT_EQ(out::wall_names_csv(w),
              "wall,name,shape\n0,floor,plane\n1,\"side, \"\"east\"\"\",cylinder\n");
    w.contact_models().add_material("membrane", 1000.0);
    EXPECT_EQ(out::material_names_csv(w), "material,name\n0,grain\n1,membrane\n");
}

TEST(Snapshot, IndependentReaderFindsTheEngineState) {
    World w = bonded_lattice();
    const fs::path dir = temp_dir("grainlab-snapshot-meshio");
    out::SnapshotSeries series(dir);
    series.set_reference(w);
    std::vector<Vec3> start = w.particles().pos;
    std::vector<ParticleId> start_id = w.particles().id;
    series.write(w, 0.0);
    w.run(1500);
    ASSERT_GT(w.cracks().size(), 0u);
    ASSERT_GT(w.intact_bond_count(), 0u);
    series.write(w, 2.0);

    // The engine's state, by particle ID, for the script to compare with.
    const auto& p = w.particles();
    std::map<ParticleId, Vec3> origin;
    for (std::size_t i = 0; i < start.size(); ++i) origin[start_id[i]] = start[i];
    std::string json = "{\"particles\": [";
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3 d = p.pos[i] - origin[p.id[i]];
        json += fmt::format(
            "{}{{\"id\": {}, \"pos\": [{:.17g}, {:.17g}, {:.17g}], \"radius\": {:.17g}, "
            "\"vel\": [{:.17g}, {:.17g}, {:.17g}], \"disp\": [{:.17g}, {:.17g}, {:.17g}], "
            "\"rotation\": [{:.17g}, {:.17g}, {:.17g}], \"force\": {:.17g}}}",
            i ? ", " : "", p.id[i], p.pos[i].x, p.pos[i].y, p.pos[i].z, p.radius[i], p.vel[i].x,
            p.vel[i].y, p.vel[i].z, d.x, d.y, d.z, p.rotation[i].x, p.rotation[i].y,
            p.rotation[i].z, grainlab::math::norm(p.force[i]));
    }
    // Intact bonds whose pieces no longer touch are drawn too.
    std::set<std::pair<ParticleId, ParticleId>> touching;
    for (const auto& [i, j] : w.touching_pairs()) touching.insert(std::minmax(p.id[i], p.id[j]));
    std::size_t bonded_apart = 0;
    for (const Bond& b : w.bonds())
        bonded_apart += b.state == BondState::intact && !touching.count(std::minmax(b.id1, b.id2));
    json += fmt::format("], \"touching\": {}, \"bonded_apart\": {}, \"cracks\": [",
                        w.contact_count(), bonded_apart);
    for (std::size_t k = 0; k < w.cracks().size(); ++k) {
        const Crack& c = w.cracks()[k];
        json +=
            fmt::format("{}{{\"pos\": [{:.17g}, {:.17g}, {:.17g}], \"tensile\": {}}}",
                        k ? ", " : "", c.position.x, c.position.y, c.position.z, c.tensile ? 1 : 0);
    }
    json += "], \"walls\": [";
    for (std::size_t k = 0; k < w.walls().size(); ++k) {
        const double s = w.walls()[k].normal_stress();
        json += fmt::format("{}{:.17g}", k ? ", " : "", std::isfinite(s) ? s : 0.0);
    }
    json += "], \"wall_names\": [";
    for (std::size_t k = 0; k < w.walls().size(); ++k)
        json += fmt::format("{}\"{}\"", k ? ", " : "", w.walls()[k].name());
    json += fmt::format("], \"wall_cells\": [1, 1, 1, 48], \"intact_bonds\": {}}}\n",
                        w.intact_bond_count());
    std::ofstream(dir / "expected.json") << json;

    const std::string cmd = fmt::format("/usr/bin/python3 {}/tests/read_snapshot.py {} 0001 2>&1",
                                        GRAINLAB_SOURCE_DIR, dir.string());
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    fs::remove_all(dir);
}
