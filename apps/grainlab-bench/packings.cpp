#include "packings.hpp"

#include "grainlab/math/random.hpp"
#include "grainlab/shapes/union_properties.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <memory>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

namespace grainlab::bench {

using engine::LinearParams;
using engine::PlaneWall;
using engine::Wall;
using math::Vec3;

engine::ContactModel benchmark_model(const std::string& name, const engine::LinearParams& lin,
                                     double radius) {
    using engine::ContactModel;
    if (name == "linear") return lin;
    if (name == "rrlinear") return ContactModel::rolling_linear(lin, 0.1);
    if (name == "hertz") {
        // E chosen so that the tangent stiffness at an overlap of 1 % of the radius equals
        // the linear kn: the same time step stays stable.
        const double r_star = 0.5 * radius, nu = 0.3;
        const double e_star = lin.kn / (2.0 * std::sqrt(r_star * 0.01 * r_star));
        return ContactModel::hertz_mindlin({2.0 * (1.0 - nu * nu) * e_star, nu, 0.5, 0.5});
    }
    if (name == "linearcbond")
        return ContactModel::linear_contact_bond(
            lin, {1e6, 1e6, engine::ContactBondParams::Unit::force}); // strong: none breaks
    if (name == "linearpbond") {
        engine::ParallelBondParams pb;
        // k̄n Ā = Ē π R²/(2R) = half the linear kn for equal spheres: the step stays stable.
        pb.emod = lin.kn / (std::numbers::pi * radius);
        pb.kratio = 1.5;
        pb.tensile = pb.cohesion = 1e12; // none breaks
        pb.friction_angle = 30.0;
        return ContactModel::linear_parallel_bond(lin, pb);
    }
    throw std::invalid_argument("unknown model '" + name +
                                "'; known: linear, rrlinear, hertz, linearcbond, linearpbond");
}

std::vector<std::vector<std::size_t>> group_into_clumps(const io::Packing& packing, int pebbles,
                                                        double reach) {
    const auto& sp = packing.spheres;
    double r_max = 0.0;
    for (const auto& s : sp) r_max = std::max(r_max, s.radius);
    const double cell = 2.0 * r_max + reach;
    auto key = [&](const Vec3& x) {
        return std::make_tuple(static_cast<long>(std::floor(x.x / cell)),
                               static_cast<long>(std::floor(x.y / cell)),
                               static_cast<long>(std::floor(x.z / cell)));
    };
    std::map<std::tuple<long, long, long>, std::vector<std::size_t>> grid;
    for (std::size_t i = 0; i < sp.size(); ++i) grid[key(sp[i].centre)].push_back(i);
    std::vector<char> used(sp.size(), 0);
    std::vector<std::vector<std::size_t>> groups;
    for (std::size_t i = 0; i < sp.size(); ++i) {
        if (used[i]) continue;
        std::vector<std::size_t> g{i};
        used[i] = 1;
        while (static_cast<int>(g.size()) < pebbles) {
            const auto& last = sp[g.back()];
            const auto [cx, cy, cz] = key(last.centre);
            std::size_t best = sp.size();
            double best_gap = reach;
            for (long dz = -1; dz <= 1; ++dz)
                for (long dy = -1; dy <= 1; ++dy)
                    for (long dx = -1; dx <= 1; ++dx) {
                        auto it = grid.find({cx + dx, cy + dy, cz + dz});
                        if (it == grid.end()) continue;
                        for (std::size_t j : it->second) {
                            if (used[j]) continue;
                            bool clear = true; // touches no member of the group
                            for (std::size_t m : g)
                                clear = clear && math::norm(sp[j].centre - sp[m].centre) >
                                                     sp[j].radius + sp[m].radius;
                            const double gap =
                                math::norm(sp[j].centre - last.centre) - sp[j].radius - last.radius;
                            if (clear && gap < best_gap) best_gap = gap, best = j;
                        }
                    }
            if (best == sp.size()) break;
            g.push_back(best);
            used[best] = 1;
        }
        if (static_cast<int>(g.size()) == pebbles)
            groups.push_back(g);
        else // i stays a free sphere; the others may join later groups
            for (std::size_t m : g)
                if (m != i) used[m] = 0;
    }
    return groups;
}

namespace {
/// The rectangle corner + [0, 1]² (u, v) as k × k squares of two facets each.
engine::FacetMesh grid_mesh(const Vec3& corner, const Vec3& u, const Vec3& v, int k,
                            const std::string& what) {
    std::vector<Vec3> x;
    std::vector<std::array<std::uint32_t, 3>> f;
    for (int j = 0; j <= k; ++j)
        for (int i = 0; i <= k; ++i)
            x.push_back(corner + (static_cast<double>(i) / k) * u +
                        (static_cast<double>(j) / k) * v);
    const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(j * (k + 1) + i); };
    for (int j = 0; j < k; ++j)
        for (int i = 0; i < k; ++i) {
            f.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            f.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return engine::FacetMesh(std::move(x), std::move(f), what);
}
} // namespace

void setup_dense_packing(engine::World& world, const io::Packing& packing, const std::string& model,
                         int pebbles, int facet_grid) {
    auto& s = world.settings();
    s.gravity = {0.0, 0.0, -9.81};
    s.skin = 0.002;
    s.local_damping = 0.0;
    // The peers' dashpot acts with the half-step velocity: the same physics, bit for bit.
    s.dashpot_velocity = engine::DashpotVelocity::half_step;
    s.timestep.mode = engine::TimestepMode::fixed;
    s.timestep.fixed = 6e-6;

    auto& table = world.contact_models();
    const auto grain = table.add_material("grain", 2650.0);
    const auto steel = table.add_material("wall", 2650.0);
    LinearParams lin = LinearParams::from_stiffness(1e5, 1e5 / 1.5, 0.5);
    lin.visc_normal = 1.268;
    lin.slip_limit = engine::SlipLimit::elastic_plus_viscous; // as LIGGGHTS and LAMMPS
    double mean_radius = 0.0;
    for (const auto& sp : packing.spheres) mean_radius += sp.radius;
    mean_radius /= static_cast<double>(std::max<std::size_t>(packing.spheres.size(), 1));
    const engine::ContactModel m = benchmark_model(model, lin, mean_radius);
    table.assign("grain", "grain", m);
    table.assign("grain", "wall", m.is_bond() ? engine::ContactModel(lin) : m);

    std::vector<char> in_clump(packing.spheres.size(), 0);
    if (pebbles > 1)
        for (const auto& g : group_into_clumps(packing, pebbles, s.skin)) {
            std::vector<Vec3> c;
            std::vector<double> r;
            for (std::size_t k : g) {
                c.push_back(packing.spheres[k].centre), r.push_back(packing.spheres[k].radius);
                in_clump[k] = 1;
            }
            const shapes::PlacedClump placed = shapes::disjoint_clump(c, r);
            world.add_clump(placed.geometry, placed.centroid, placed.orientation, grain);
        }
    for (std::size_t k = 0; k < packing.spheres.size(); ++k)
        if (!in_clump[k])
            world.add_sphere(packing.spheres[k].centre, packing.spheres[k].radius, grain);
    Vec3 hi{0.2, 0.2, 0.2};
    if (packing.box) hi = packing.box->second;
    if (facet_grid > 0) { // the same five walls as facet meshes, up to 1.5 times the box
        const double h = 1.5 * hi.z;
        auto add = [&](const char* name, const Vec3& c, const Vec3& u, const Vec3& v) {
            world.add_wall(Wall(name,
                                engine::MeshWall{std::make_shared<const engine::FacetMesh>(
                                    grid_mesh(c, u, v, facet_grid, name))},
                                steel));
        };
        add("floor", {0, 0, 0}, {hi.x, 0, 0}, {0, hi.y, 0});
        add("x0", {0, 0, 0}, {0, hi.y, 0}, {0, 0, h});
        add("x1", {hi.x, 0, 0}, {0, hi.y, 0}, {0, 0, h});
        add("y0", {0, 0, 0}, {hi.x, 0, 0}, {0, 0, h});
        add("y1", {0, hi.y, 0}, {hi.x, 0, 0}, {0, 0, h});
        return;
    }
    world.add_wall(Wall("floor", PlaneWall{{0, 0, 0}, {0, 0, 1}}, steel));
    world.add_wall(Wall("x0", PlaneWall{{0, 0, 0}, {1, 0, 0}}, steel));
    world.add_wall(Wall("x1", PlaneWall{{hi.x, 0, 0}, {-1, 0, 0}}, steel));
    world.add_wall(Wall("y0", PlaneWall{{0, 0, 0}, {0, 1, 0}}, steel));
    world.add_wall(Wall("y1", PlaneWall{{0, hi.y, 0}, {0, -1, 0}}, steel));
}

namespace {

/// Random sequential addition of spheres of `radii` (largest first) into the box [0, hi]: each
/// at the first of `attempts` uniform positions where it overlaps none placed before; a sphere
/// that finds none is left out. A hashed grid of cell 2·r_min holds each sphere in every cell
/// its bounding box covers, so one look-up of the new sphere's cells finds all it could touch.
io::Packing random_addition(const std::vector<double>& radii, const Vec3& hi, math::Random& rng,
                            int attempts) {
    const double cell = 2.0 * *std::min_element(radii.begin(), radii.end());
    auto key = [&](int x, int y, int z) {
        return (static_cast<std::int64_t>(x) * 1000003 + y) * 1000003 + z;
    };
    std::unordered_map<std::int64_t, std::vector<std::uint32_t>> grid;
    io::Packing out;
    for (double r : radii) {
        for (int attempt = 0; attempt < attempts; ++attempt) {
            const Vec3 c{rng.uniform(r, hi.x - r), rng.uniform(r, hi.y - r),
                         rng.uniform(r, hi.z - r)};
            const int x0 = static_cast<int>((c.x - r) / cell),
                      x1 = static_cast<int>((c.x + r) / cell);
            const int y0 = static_cast<int>((c.y - r) / cell),
                      y1 = static_cast<int>((c.y + r) / cell);
            const int z0 = static_cast<int>((c.z - r) / cell),
                      z1 = static_cast<int>((c.z + r) / cell);
            bool free = true;
            for (int x = x0; x <= x1 && free; ++x)
                for (int y = y0; y <= y1 && free; ++y)
                    for (int z = z0; z <= z1 && free; ++z) {
                        auto it = grid.find(key(x, y, z));
                        if (it == grid.end()) continue;
                        for (auto k : it->second) {
                            const auto& o = out.spheres[k];
                            const double reach = o.radius + r;
                            if (math::norm2(o.centre - c) < reach * reach) {
                                free = false;
                                break;
                            }
                        }
                    }
            if (!free) continue;
            const auto idx = static_cast<std::uint32_t>(out.spheres.size());
            out.spheres.push_back({c, r});
            for (int x = x0; x <= x1; ++x)
                for (int y = y0; y <= y1; ++y)
                    for (int z = z0; z <= z1; ++z) grid[key(x, y, z)].push_back(idx);
            break;
        }
    }
    out.box = std::pair{Vec3{0, 0, 0}, hi};
    return out;
}

} // namespace

io::Packing polydisperse_packing(std::size_t count, double ratio, std::uint64_t seed) {
    math::Random rng(seed);
    const double rmin = 1.0;
    // Equal volume per octave: number density n(r) ∝ r⁻⁴; sample by inverting its CDF.
    std::vector<double> radii(count);
    for (double& r : radii) {
        if (ratio <= 1.0) {
            r = rmin;
            continue;
        }
        const double u = rng.uniform();
        const double a = std::pow(rmin, -3.0), b = std::pow(ratio * rmin, -3.0);
        r = std::pow(a - u * (a - b), -1.0 / 3.0);
    }
    std::sort(radii.begin(), radii.end(), std::greater<>());
    // r⁻⁴ seldom draws near the top size (20,000 draws at a ratio of 40 reach 21): the largest
    // sphere is set to it, so the packing spans the whole ratio.
    if (!radii.empty()) radii.front() = ratio > 1.0 ? ratio * rmin : rmin;
    double volume = 0.0;
    for (double r : radii) volume += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const double side = std::max(std::cbrt(volume / 0.35), 4.0 * radii.front());
    return random_addition(radii, {side, side, side}, rng, 200);
}

io::Packing settled_packing(std::size_t count, std::uint64_t seed,
                            const std::function<void(const std::string&)>& progress) {
    math::Random rng(seed);
    std::vector<double> radii(count);
    for (double& r : radii) r = rng.uniform(2e-3, 3e-3);
    std::sort(radii.begin(), radii.end(), std::greater<>());
    double volume = 0.0;
    for (double r : radii) volume += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    // The footprint of the 80,000 spheres' bed, scaled with the count at the same bed depth
    // ratio; the spheres start at a solid fraction of 0.25, which random addition reaches
    // without a miss, so the fall before contact is short.
    const double side = 0.252 * std::cbrt(static_cast<double>(count) / 80000.0);
    const double height = volume / (0.25 * side * side);
    io::Packing start = random_addition(radii, {side, side, height}, rng, 10000);
    if (start.spheres.size() != count)
        throw std::runtime_error(
            fmt::format("random addition placed {} of {} spheres", start.spheres.size(), count));

    engine::World world;
    setup_dense_packing(world, start);
    world.prepare();
    // Settled: the spheres' mean speed below 1 mm/s (a fall of 0.05 µm per step of 6 µs).
    double mass = 0.0;
    for (double m : world.particles().mass) mass += m;
    constexpr std::uint64_t block = 2000, most = 400000;
    double speed = 0.0;
    for (std::uint64_t steps = 0;; steps += block) {
        world.run(block);
        speed = std::sqrt(2.0 * world.kinetic_energy_parts().translational / mass);
        if (progress)
            progress(fmt::format("settling: step {}, mean speed {:.3g} m/s, {} contacts",
                                 steps + block, speed, world.contact_count()));
        if (speed < 1e-3) break;
        if (steps + block >= most)
            throw std::runtime_error(fmt::format(
                "the packing did not settle within {} steps (mean speed {:.3g} m/s)", most, speed));
    }
    // The spheres in the order they were added (by id), the box's top at the highest one.
    const engine::ParticleStore& p = world.particles();
    std::vector<std::size_t> order(p.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
    io::Packing out;
    double top = 0.0;
    for (std::size_t k : order) {
        out.spheres.push_back({p.pos[k], p.radius[k]});
        top = std::max(top, p.pos[k].z + p.radius[k]);
    }
    out.box = std::pair{Vec3{0, 0, 0}, Vec3{side, side, top}};
    return out;
}

} // namespace grainlab::bench
