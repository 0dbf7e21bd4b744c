#include "grainlab/output/snapshot.hpp"

#include "grainlab/base/atomic_file.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <variant>

namespace grainlab::output {

namespace fs = std::filesystem;
using engine::Vec3;

namespace {

constexpr int wall_segments = 48; ///< polygon edges of discs and cylinders

void push(std::vector<double>& points, const Vec3& p) {
    points.insert(points.end(), {p.x, p.y, p.z});
}
void push(std::vector<float>& v, const Vec3& p) {
    v.insert(v.end(), {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)});
}

/// Two unit vectors completing `n` to an orthonormal basis.
std::pair<Vec3, Vec3> basis(const Vec3& n) {
    const Vec3 a = std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    Vec3 u = math::cross(n, a);
    u *= 1.0 / math::norm(u);
    return {u, math::cross(n, u)};
}

/// Bounding box of the particles (the extent drawn for unbounded walls).
engine::Box particle_box(const engine::World& w) {
    engine::Box b{{1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300}};
    const auto& p = w.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3 x = p.pos[i];
        const double r = p.radius[i];
        b.lo = {std::min(b.lo.x, x.x - r), std::min(b.lo.y, x.y - r), std::min(b.lo.z, x.z - r)};
        b.hi = {std::max(b.hi.x, x.x + r), std::max(b.hi.y, x.y + r), std::max(b.hi.z, x.z + r)};
    }
    if (p.size() == 0) b = {{-1, -1, -1}, {1, 1, 1}};
    return b;
}

/// A polygon of n points centre + r (u cos θ + v sin θ).
void add_ring(VtkGrid& g, const Vec3& centre, const Vec3& u, const Vec3& v, double r, int n) {
    const auto first = static_cast<std::int64_t>(g.point_count());
    std::vector<std::int64_t> ids;
    for (int k = 0; k < n; ++k) {
        const double t = 2.0 * std::numbers::pi * k / n;
        push(g.points, centre + r * (std::cos(t) * u + std::sin(t) * v));
        ids.push_back(first + k);
    }
    g.connectivity.insert(g.connectivity.end(), ids.begin(), ids.end());
    g.offsets.push_back(static_cast<std::int64_t>(g.connectivity.size()));
    g.types.push_back(static_cast<std::uint8_t>(CellType::polygon));
}

/// The rectangle centre ± hu u ± hv v.
void add_quad(VtkGrid& g, const Vec3& c, const Vec3& u, const Vec3& v, double hu, double hv) {
    const auto first = static_cast<std::int64_t>(g.point_count());
    for (const auto& [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
        push(g.points, c + (a * hu) * u + (b * hv) * v);
    g.add_cell(CellType::polygon, {first, first + 1, first + 2, first + 3});
}

/// The cells of one wall; returns how many.
int add_wall(VtkGrid& g, const engine::Wall& wall, const engine::Box& extent) {
    const Vec3 diag = extent.hi - extent.lo;
    return std::visit(
        [&](const auto& s) -> int {
            using S = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<S, engine::PlaneWall>) {
                const auto [u, v] = basis(s.normal);
                const Vec3 mid = 0.5 * (extent.lo + extent.hi);
                const Vec3 c = mid - math::dot(mid - s.point, s.normal) * s.normal;
                const double h = 0.5 * math::norm(diag);
                add_quad(g, c, u, v, h, h);
                return 1;
            } else if constexpr (std::is_same_v<S, engine::DiscWall>) {
                const auto [u, v] = basis(s.normal);
                add_ring(g, s.centre, u, v, s.radius, wall_segments);
                return 1;
            } else if constexpr (std::is_same_v<S, engine::RectangleWall>) {
                add_quad(g, s.centre, s.axis_u, s.axis_v, s.half_u, s.half_v);
                return 1;
            } else if constexpr (std::is_same_v<S, engine::MeshWall> ||
                                 std::is_same_v<S, engine::MembraneWall>) {
                Vec3 offset;
                const engine::FacetMesh* facets = wall.facets(offset);
                if (!facets) return 0; // a parked membrane
                const engine::FacetMesh& mesh = *facets;
                const auto first = static_cast<std::int64_t>(g.point_count());
                for (const Vec3& x : mesh.vertices()) push(g.points, x + offset);
                for (const auto& t : mesh.facets())
                    g.add_cell(CellType::polygon, {first + t[0], first + t[1], first + t[2]});
                return static_cast<int>(mesh.size());
            } else {
                const auto [u, v] = basis(s.axis);
                double lo = 0.0, hi = s.height;
                if (!std::isfinite(hi)) { // the particles' extent along the axis
                    lo = 1e300, hi = -1e300;
                    for (const auto& corner : {extent.lo, extent.hi}) {
                        const double t = math::dot(corner - s.base, s.axis);
                        lo = std::min(lo, t), hi = std::max(hi, t);
                    }
                }
                const auto first = static_cast<std::int64_t>(g.point_count());
                for (double t : {lo, hi})
                    for (int k = 0; k < wall_segments; ++k) {
                        const double a = 2.0 * std::numbers::pi * k / wall_segments;
                        push(g.points,
                             s.base + t * s.axis + s.radius * (std::cos(a) * u + std::sin(a) * v));
                    }
                for (int k = 0; k < wall_segments; ++k) {
                    const std::int64_t k1 = (k + 1) % wall_segments;
                    g.add_cell(CellType::polygon,
                               {first + k, first + k1, first + wall_segments + k1,
                                first + wall_segments + k});
                }
                return wall_segments;
            }
        },
        wall.shape());
}

std::string read_file(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), {}};
}

} // namespace

VtkGrid particle_grid(const engine::World& w,
                      const std::unordered_map<engine::ParticleId, Vec3>& reference) {
    const auto& p = w.particles();
    const std::size_t n = p.size();
    VtkGrid g;
    g.points.reserve(3 * n);
    std::vector<std::int64_t> id(n);
    std::vector<std::int32_t> material(n), coordination(n, 0);
    std::vector<float> velocity, displacement, rotation, angular, force(n);
    for (std::size_t i = 0; i < n; ++i) {
        push(g.points, p.pos[i]);
        id[i] = static_cast<std::int64_t>(p.id[i]);
        material[i] = p.material[i];
        push(velocity, p.vel[i]);
        push(angular, p.angvel[i]);
        const auto ref = reference.find(p.id[i]);
        push(displacement, ref == reference.end() ? Vec3{} : p.pos[i] - ref->second);
        if (!p.rotation.empty()) push(rotation, p.rotation[i]);
        force[i] = static_cast<float>(math::norm(p.force[i]));
    }
    for (const auto& c : w.contact_reports()) ++coordination[c.i], ++coordination[c.j];
    g.add_vertex_cells();
    g.point_data.push_back(make_array("id", id));
    g.point_data.push_back(make_array("radius", p.radius));
    g.point_data.push_back(make_array("velocity", velocity, 3));
    g.point_data.push_back(make_array("displacement", displacement, 3));
    if (!rotation.empty()) g.point_data.push_back(make_array("rotation", rotation, 3));
    g.point_data.push_back(make_array("angular_velocity", angular, 3));
    g.point_data.push_back(make_array("material", material));
    g.point_data.push_back(make_array("coordination", coordination));
    g.point_data.push_back(make_array("contact_force", force));
    if (!p.body.empty()) {
        // With clumps: the clump of each pebble (−1 for a free sphere) and its orientation, the
        // rotation from its body frame to the global one as a quaternion w, x, y, z (a free
        // sphere's is 1, 0, 0, 0).
        std::vector<std::int32_t> body(n);
        std::vector<double> orientation;
        orientation.reserve(4 * n);
        for (std::size_t i = 0; i < n; ++i) {
            const bool pebble = p.is_pebble(i);
            body[i] = pebble ? static_cast<std::int32_t>(w.clumps().id[p.body[i]]) : -1;
            const math::Quat q = pebble ? w.clumps().orientation[p.body[i]] : math::Quat{};
            orientation.insert(orientation.end(), {q.w, q.x, q.y, q.z});
        }
        g.point_data.push_back(make_array("clump", body));
        g.point_data.push_back(make_array("clump_orientation", orientation, 4));
    }
    return g;
}

VtkGrid contact_grid(const engine::World& w) {
    const auto& p = w.particles();
    VtkGrid g;
    g.points.reserve(3 * p.size());
    for (std::size_t i = 0; i < p.size(); ++i) push(g.points, p.pos[i]);
    const auto reports = w.contact_reports();
    std::vector<float> normal, shear, force, direction, overlap;
    std::vector<double> point;
    std::vector<std::uint8_t> bond, sliding;
    for (const auto& c : reports) {
        g.add_cell(CellType::line, {c.i, c.j});
        const double fn = c.normal_force(); // pushes piece 2 away: compression
        const double fs = math::norm(c.shear_force());
        normal.push_back(static_cast<float>(fn));
        shear.push_back(static_cast<float>(fs));
        push(force, c.force);
        push(direction, c.normal);
        overlap.push_back(static_cast<float>(c.overlap));
        push(point, c.point);
        bond.push_back(static_cast<std::uint8_t>(c.bond));
        // At the Coulomb limit (to a part in 10⁶, the limit's round-off), not held by a bond.
        const double mu = w.contact_models().model(p.material[c.i], p.material[c.j]).friction();
        sliding.push_back(c.bond != engine::BondState::intact && fn > 0 &&
                          fs >= (1 - 1e-6) * mu * fn);
    }
    g.cell_data.push_back(make_array("normal_force", normal));
    g.cell_data.push_back(make_array("shear_force", shear));
    g.cell_data.push_back(make_array("force", force, 3));
    g.cell_data.push_back(make_array("bond", bond));
    g.cell_data.push_back(make_array("normal", direction, 3));
    g.cell_data.push_back(make_array("overlap", overlap));
    g.cell_data.push_back(make_array("contact_point", point, 3));
    g.cell_data.push_back(make_array("sliding", sliding));
    return g;
}

VtkGrid wall_grid(const engine::World& w) {
    VtkGrid g;
    const engine::Box extent = particle_box(w);
    std::vector<std::int32_t> index;
    std::vector<double> stress, force, displacement, membrane_strain, membrane_stress;
    std::vector<std::uint8_t> is_membrane;
    for (std::size_t k = 0; k < w.walls().size(); ++k) {
        const engine::Wall& wall = w.walls()[k];
        const std::size_t first_point = g.point_count();
        const int cells = add_wall(g, wall, extent);
        const double s = wall.normal_stress();
        for (int c = 0; c < cells; ++c) {
            index.push_back(static_cast<std::int32_t>(k));
            stress.push_back(std::isfinite(s) ? s : 0.0);
            force.insert(force.end(), {wall.force().x, wall.force().y, wall.force().z});
        }
        // A membrane's nodes are its points and its elements its cells, in order.
        const engine::MembraneWall* mw = wall.membrane();
        const engine::Membrane* m = mw && cells > 0 ? &mw->membrane : nullptr;
        for (std::size_t i = 0; i < g.point_count() - first_point; ++i)
            push(displacement, m ? m->pos[i] - m->reference()[i] : Vec3{});
        is_membrane.insert(is_membrane.end(), static_cast<std::size_t>(cells), m ? 1 : 0);
        for (int c = 0; c < cells; ++c) {
            const engine::MembraneElementTensors t =
                m ? m->tensors(static_cast<std::size_t>(c)) : engine::MembraneElementTensors{};
            membrane_strain.insert(membrane_strain.end(), t.strain.begin(), t.strain.end());
            membrane_stress.insert(membrane_stress.end(), t.stress.begin(), t.stress.end());
        }
    }
    g.cell_data.push_back(make_array("wall", index));
    g.cell_data.push_back(make_array("normal_stress", stress));
    g.cell_data.push_back(make_array("force", force, 3));
    g.cell_data.push_back(make_array("membrane", is_membrane));
    g.cell_data.push_back(make_array("membrane_strain", membrane_strain, 9));
    g.cell_data.push_back(make_array("membrane_stress", membrane_stress, 9));
    g.point_data.push_back(make_array("displacement", displacement, 3));
    return g;
}

namespace {
/// A CSV field: quoted, as CSV does, when it holds a comma or a quote.
std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"") == std::string::npos) return text;
    std::string q = "\"";
    for (const char c : text) {
        if (c == '"') q += '"';
        q += c;
    }
    return q + '"';
}
} // namespace

std::string wall_names_csv(const engine::World& w) {
    // In the order of the WallShape variant.
    static constexpr const char* shapes[] = {"plane",    "disc",   "rectangle",
                                             "cylinder", "facets", "membrane"};
    static_assert(std::size(shapes) == std::variant_size_v<engine::WallShape>);
    std::string out = "wall,name,shape\n";
    for (std::size_t k = 0; k < w.walls().size(); ++k) {
        const engine::Wall& wall = w.walls()[k];
        out += fmt::format("{},{},{}\n", k, csv_field(wall.name()), shapes[wall.shape().index()]);
    }
    return out;
}

std::string material_names_csv(const engine::World& w) {
    std::string out = "material,name\n";
    const engine::ContactModelTable& t = w.contact_models();
    for (std::size_t m = 0; m < t.material_count(); ++m)
        out += fmt::format("{},{}\n", m,
                           csv_field(t.material(static_cast<engine::MaterialIndex>(m)).name));
    return out;
}

VtkGrid crack_grid(const engine::World& w) {
    VtkGrid g;
    std::vector<double> time, size;
    std::vector<std::int64_t> step;
    std::vector<std::uint8_t> tensile, parallel;
    std::vector<float> normal;
    for (const auto& c : w.cracks()) {
        push(g.points, c.position);
        time.push_back(c.time);
        step.push_back(static_cast<std::int64_t>(c.step));
        tensile.push_back(c.tensile ? 1 : 0);
        parallel.push_back(c.parallel ? 1 : 0);
        push(normal, c.normal);
        size.push_back(c.size);
    }
    g.add_vertex_cells();
    g.point_data.push_back(make_array("time", time));
    g.point_data.push_back(make_array("step", step));
    g.point_data.push_back(make_array("tensile", tensile));
    g.point_data.push_back(make_array("parallel_bond", parallel));
    g.point_data.push_back(make_array("normal", normal, 3));
    g.point_data.push_back(make_array("size", size));
    return g;
}

SnapshotSeries::SnapshotSeries(fs::path folder) : dir_(std::move(folder)) {
    fs::create_directories(dir_);
    const fs::path pvd = dir_ / "particles.pvd";
    if (!fs::exists(pvd)) return;
    entries_ = read_pvd(read_file(pvd), pvd.string());
    if (entries_.empty()) return;
    const fs::path first = dir_ / entries_.front().file;
    const VtkGrid g = read_vtu(read_file(first), first.string());
    const auto ids = g.point_array("id", first.string()).values<std::int64_t>();
    const auto disp = g.point_array("displacement", first.string()).values<float>();
    for (std::size_t i = 0; i < ids.size(); ++i) // positions then, less any displacement then
        reference_[static_cast<engine::ParticleId>(ids[i])] =
            Vec3{g.points[3 * i] - disp[3 * i], g.points[3 * i + 1] - disp[3 * i + 1],
                 g.points[3 * i + 2] - disp[3 * i + 2]};
}

void SnapshotSeries::set_reference(const engine::World& w) {
    reference_.clear();
    const auto& p = w.particles();
    for (std::size_t i = 0; i < p.size(); ++i) reference_[p.id[i]] = p.pos[i];
}

void SnapshotSeries::write(const engine::World& w, double label) {
    const std::size_t k = entries_.size();
    const VtkGrid grids[] = {particle_grid(w, reference_), contact_grid(w), wall_grid(w),
                             crack_grid(w)};
    entries_.push_back({label, fmt::format("particles_{:04d}.vtu", k)});
    for (std::size_t s = 0; s < std::size(snapshot_kinds); ++s) {
        const std::string name = snapshot_kinds[s];
        // No file for an empty grid (cracks before the first, or of an unbonded run): a grid of
        // no points is valid VTK, but readers such as meshio fail on it. Each .pvd lists the
        // snapshots that have a file of its series.
        if (grids[s].points.empty()) continue;
        write_atomic((dir_ / fmt::format("{}_{:04d}.vtu", name, k)).string(), vtu_text(grids[s]));
        std::vector<PvdEntry> series;
        for (std::size_t e = 0; e < entries_.size(); ++e) {
            const std::string file = fmt::format("{}_{:04d}.vtu", name, e);
            if (fs::exists(dir_ / file)) series.push_back({entries_[e].time, file});
        }
        write_atomic((dir_ / (name + ".pvd")).string(), pvd_text(series));
    }
    // The walls and materials do not change while a test shears: the last snapshot's names
    // stand for all.
    write_atomic((dir_ / "walls.csv").string(), wall_names_csv(w));
    write_atomic((dir_ / "materials.csv").string(), material_names_csv(w));
}

double SnapshotSeries::last_label() const {
    return entries_.empty() ? -std::numeric_limits<double>::infinity() : entries_.back().time;
}

} // namespace grainlab::output
