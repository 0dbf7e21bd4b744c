#include "grainlab/io/specimen_file.hpp"

#include "grainlab/base/atomic_file.hpp"
#include "grainlab/base/errors.hpp"
#include "grainlab/base/input_file.hpp"
#include "grainlab/io/text_format.hpp"
#include "grainlab/io/toml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <numeric>

namespace grainlab::io {

namespace fs = std::filesystem;

namespace {
constexpr const char* format_tag = "grainlab-specimen 1";

std::string stats_toml(const char* name, const prep::GradingStats& g) {
    return fmt::format("{} = {{ d10 = {}, d30 = {}, d50 = {}, d60 = {}, cu = {}, cc = {} }}\n",
                       name, g.d10, g.d30, g.d50, g.d60, g.cu(), g.cc());
}

std::string curve_toml(const char* name, const GradingCurve& c) {
    std::string points;
    for (const auto& [d, p] : c)
        points += fmt::format("{}[{}, {}]", points.empty() ? "" : ", ", d, p);
    return fmt::format("{} = [{}]\n", name, points);
}

} // namespace

GradingCurve curve_of(const prep::Gradation& g) {
    GradingCurve c;
    for (const prep::SizeRange& r : g.ranges()) {
        const int inside = r.d_hi > r.d_lo ? 7 : 1; // the lower edge and six sizes above it
        for (int k = 0; k < inside; ++k) {
            const double d = r.d_lo * std::pow(r.d_hi / r.d_lo, k / 7.0);
            if (c.empty() || d > c.back()[0]) c.push_back({d, g.passing(d)});
        }
        if (r.d_hi > c.back()[0]) c.push_back({r.d_hi, g.passing(r.d_hi)});
    }
    return c;
}

GradingCurve curve_of_sizes(std::vector<double> diameters, std::size_t points) {
    GradingCurve c;
    if (diameters.empty()) return c;
    std::sort(diameters.begin(), diameters.end());
    std::vector<double> below(diameters.size() + 1, 0.0); // volume of the first k
    for (std::size_t k = 0; k < diameters.size(); ++k)
        below[k + 1] = below[k] + diameters[k] * diameters[k] * diameters[k];
    const std::size_t n = diameters.size(), m = std::max<std::size_t>(2, std::min(points, n));
    for (std::size_t j = 0; j < m; ++j) {
        const std::size_t k = j * (n - 1) / (m - 1); // the k-th size, and all below it, passing
        c.push_back({diameters[k], below[k + 1] / below[n]});
    }
    return c;
}

std::string grading_csv(const GradingColumns& g) {
    if (g.input_curve.empty()) return {};
    std::string out = "curve,size [m],passing [-]\n";
    for (const auto& [name, curve] :
         {std::pair{"input", &g.input_curve}, std::pair{"scaled", &g.scaled_curve},
          std::pair{"generated", &g.generated_curve}})
        for (const auto& [d, p] : *curve) out += fmt::format("{},{},{}\n", name, d, p);
    return out;
}

SpecimenData specimen_from(const prep::GeneratedSpecimen& g, const prep::ParticleMaterial& m,
                           const GradingColumns& grading) {
    SpecimenData s;
    s.container = g.container;
    s.material = m;
    s.report = g.report;
    s.grading = grading;
    const auto& p = g.world.particles();
    std::vector<std::size_t> order(p.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return p.id[a] < p.id[b]; });
    for (std::size_t i : order) {
        if (p.is_pebble(i)) continue;
        s.id.push_back(p.id[i]);
        s.pos.push_back(p.pos[i]);
        s.radius.push_back(p.radius[i]);
    }
    const auto& c = g.world.clumps();
    for (std::size_t k = 0; k < c.size(); ++k) {
        SpecimenClump sc{c.pos[k], c.orientation[k], c.volume[k], c.inertia_per_density[k], {}, {},
                         {}};
        for (std::uint32_t j = c.member_start[k]; j < c.member_start[k + 1]; ++j) {
            sc.ids.push_back(p.id[c.member[j]]);
            sc.offset.push_back(c.offset[j]);
            sc.radius.push_back(p.radius[c.member[j]]);
        }
        s.clumps.push_back(std::move(sc));
    }
    return s;
}

namespace {
/// specimen.toml, particles.csv and (with clumps) clumps.csv and pebbles.csv into `tmp`.
void write_specimen_files(const SpecimenData& s, const fs::path& tmp) {
    const auto& c = s.container;
    const auto& r = s.report;
    std::string t = fmt::format("format = \"{}\"\nparticles = \"particles.csv\"\n", format_tag);
    if (!s.clumps.empty()) t += "clumps = \"clumps.csv\"\npebbles = \"pebbles.csv\"\n";
    t += "\n";
    t += fmt::format("[container]\nshape = \"{}\"\n", prep::to_string(c.shape));
    if (c.shape == prep::ContainerShape::cylinder)
        t += fmt::format("diameter = {}\nheight = {}\n", c.diameter, c.height);
    else
        t += fmt::format("size = [{}, {}, {}]\n", c.size.x, c.size.y, c.size.z);
    t += fmt::format("bottom = {}\n\n", c.bottom);
    t += fmt::format("[material]\nname = {}\ndensity = {}\n", quoted(s.material.name),
                     s.material.density);
    t += contact_toml(s.material.particle_contact);
    t += "\n[material.wall]\n" + contact_toml(s.material.wall_contact);
    t += fmt::format("\n[report]\nmethod = \"{}\"\nseed = {}\nparticles = {}\nporosity = {}\n"
                     "void_ratio = {}\ncoordination_number = {}\nunbalanced_force_ratio = {}\n"
                     "wall_stress_error = {}\nfriction_at_end_of_compression = {}\n"
                     "equilibrium = {}\nsteps = {}\nsimulated_time = {}\nclumps = {}\n"
                     "pebbles = {}\ndeleted_spheres = {}\nwarnings = [",
                     r.method, r.seed, r.particles, r.porosity, r.void_ratio, r.coordination,
                     r.unbalanced_force_ratio, r.wall_stress_error, r.final_friction_prep,
                     r.equilibrium, r.steps, r.simulated_time, r.clumps, r.pebbles,
                     r.deleted_spheres);
    for (std::size_t i = 0; i < r.warnings.size(); ++i)
        t += (i ? ", " : "") + quoted(r.warnings[i]);
    t += "]\n\n[report.gradation]  # diameters in m\n";
    t += stats_toml("input", s.grading.input) + stats_toml("scaled", s.grading.scaled) +
         stats_toml("generated", s.grading.generated);
    if (!s.grading.input_curve.empty())
        t += curve_toml("input_curve", s.grading.input_curve) +
             curve_toml("scaled_curve", s.grading.scaled_curve) +
             curve_toml("generated_curve", s.grading.generated_curve);
    write_atomic((tmp / "specimen.toml").string(), t);

    std::string csv = "id,x,y,z,radius,material\n";
    csv.reserve(s.id.size() * 80);
    for (std::size_t i = 0; i < s.id.size(); ++i)
        csv += fmt::format("{},{},{},{},{},{}\n", s.id[i], s.pos[i].x, s.pos[i].y, s.pos[i].z,
                           s.radius[i], s.material.name);
    write_atomic((tmp / "particles.csv").string(), csv);
    if (!s.clumps.empty()) {
        std::string cc = "clump,x,y,z,qw,qx,qy,qz,volume,i1,i2,i3\n";
        std::string pc = "clump,id,bx,by,bz,radius\n";
        for (std::size_t k = 0; k < s.clumps.size(); ++k) {
            const SpecimenClump& c = s.clumps[k];
            const engine::Quat& q = c.orientation;
            cc += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", k, c.pos.x, c.pos.y, c.pos.z,
                              q.w, q.x, q.y, q.z, c.volume, c.inertia_per_density.x,
                              c.inertia_per_density.y, c.inertia_per_density.z);
            for (std::size_t j = 0; j < c.ids.size(); ++j)
                pc += fmt::format("{},{},{},{},{},{}\n", k, c.ids[j], c.offset[j].x, c.offset[j].y,
                                  c.offset[j].z, c.radius[j]);
        }
        write_atomic((tmp / "clumps.csv").string(), cc);
        write_atomic((tmp / "pebbles.csv").string(), pc);
    }
}
} // namespace

void save_specimen(const SpecimenData& s, const std::string& folder, bool overwrite) {
    const fs::path dst(folder);
    if (fs::exists(dst) && !overwrite)
        throw SetupError(fmt::format("{}: exists; choose another [specimen] output or pass "
                                     "--overwrite",
                                     folder));
    if (!dst.parent_path().empty()) fs::create_directories(dst.parent_path());
    // The writing folder may exist already, locked by the prepare that holds it (its contents
    // are stale).
    const fs::path tmp = temporary_name(dst.string(), "writing");
    if (fs::exists(tmp))
        for (const auto& e : fs::directory_iterator(tmp)) fs::remove_all(e.path());
    else
        fs::create_directory(tmp);

    try {
        write_specimen_files(s, tmp);
    } catch (...) {
        std::error_code ec;
        fs::remove_all(tmp, ec); // nothing half-written left behind
        throw;
    }
    if (fs::exists(dst)) {
        const fs::path old = temporary_name(dst.string(), "old");
        fs::rename(dst, old);
        fs::rename(tmp, dst);
        fs::remove_all(old);
    } else {
        fs::rename(tmp, dst);
    }
}

namespace {
/// The rows of a CSV file of numbers with the given header; errors name the file and line.
std::vector<std::vector<double>> read_numbers(const std::string& path, const std::string& header) {
    std::ifstream f = open_input_file(path, "a CSV file");
    std::string line;
    std::getline(f, line);
    if (line != header) throw SetupError(fmt::format("{}:1: header must be {}", path, header));
    const auto columns =
        static_cast<std::size_t>(std::count(header.begin(), header.end(), ',') + 1);
    std::vector<std::vector<double>> rows;
    std::size_t line_no = 1;
    while (std::getline(f, line)) {
        ++line_no;
        if (line.empty()) continue;
        std::vector<double> v(columns);
        const char* p = line.data();
        const char* end = line.data() + line.size();
        for (std::size_t c = 0; c < columns; ++c) {
            auto r = std::from_chars(p, end, v[c]);
            const bool last = c + 1 == columns;
            if (r.ec != std::errc() || (last ? r.ptr != end : (r.ptr == end || *r.ptr != ',')))
                throw SetupError(
                    fmt::format("{}:{}: expected {} numbers: {}", path, line_no, columns, header));
            p = r.ptr + 1;
        }
        rows.push_back(std::move(v));
    }
    return rows;
}

prep::GradingStats read_stats(const TomlReader& t, const std::string& key) {
    const toml::table* s = t.has(key) ? t.node(key).as_table() : nullptr;
    if (!s) t.fail(key, "missing");
    TomlReader r(t.file(), *s, "report.gradation." + key);
    auto v = [&](const char* k) { return r.number(k, Dimension::length, {}, 0, 1e9, ">= 0"); };
    return {v("d10"), v("d30"), v("d50"), v("d60")};
}

engine::LinearParams read_params(const TomlReader& t) {
    auto v = [&](const char* k) { return t.number(k, Dimension::none, {}, 0, 1e15, ">= 0"); };
    // The springs as the specimen was made: given directly, or by the deformability method.
    engine::LinearParams p =
        t.has("kn") ? engine::LinearParams::from_stiffness(v("kn"), v("ks"), v("friction"))
                    : engine::LinearParams::from_modulus(v("emod"), v("kratio"), v("friction"));
    p.damp_normal = v("damp_normal");
    // Specimens saved before the shear dashpot was a key have none.
    p.damp_shear = t.number("damp_shear", Dimension::none, 0.0, 0, 1e15, ">= 0");
    const auto& names = engine::dashpot_mode_names;
    const std::string mode =
        t.choice("dashpot_mode", {names[0], names[1], names[2], names[3]}, names[2]);
    p.dashpot_mode = engine::dashpot_mode_named(mode);
    return p;
}
} // namespace

namespace {
prep::Container read_container(const TomlReader& ct) {
    prep::Container c;
    const std::string shape = ct.choice("shape", {"cylinder", "box"}, {});
    if (shape == "cylinder") {
        c = prep::Container::cylinder(ct.number("diameter", Dimension::length, {}, 0, 1e9, "> 0"),
                                      ct.number("height", Dimension::length, {}, 0, 1e9, "> 0"));
    } else {
        if (!ct.has("size")) ct.fail("size", "is required for a box: [x, y, z]");
        const auto* a = ct.node("size").as_array();
        if (!a || a->size() != 3) ct.fail("size", "must be [x, y, z]");
        c = prep::Container::box({ct.quantity(*a->get(0), Dimension::length, "size"),
                                  ct.quantity(*a->get(1), Dimension::length, "size"),
                                  ct.quantity(*a->get(2), Dimension::length, "size")});
    }
    c.bottom = ct.number("bottom", Dimension::length, {}, -1e9, 1e9, "finite");
    return c;
}

prep::PrepReport read_report(const TomlReader& rt) {
    prep::PrepReport r;
    r.method = rt.string("method", {});
    r.seed = static_cast<std::uint64_t>(
        rt.integer("seed", {}, 0, std::numeric_limits<std::int64_t>::max()));
    r.particles = static_cast<std::size_t>(
        rt.integer("particles", {}, 0, std::numeric_limits<std::int64_t>::max()));
    auto num = [&](const char* k) {
        return rt.number(k, Dimension::none, {}, -1e300, 1e300, "finite");
    };
    r.porosity = num("porosity");
    r.void_ratio = num("void_ratio");
    r.coordination = num("coordination_number");
    r.unbalanced_force_ratio = num("unbalanced_force_ratio");
    r.wall_stress_error = num("wall_stress_error");
    r.final_friction_prep = num("friction_at_end_of_compression");
    r.equilibrium = rt.boolean("equilibrium", false);
    r.steps = static_cast<std::uint64_t>(
        rt.integer("steps", {}, 0, std::numeric_limits<std::int64_t>::max()));
    r.simulated_time = num("simulated_time");
    auto count = [&](const char* k) {
        return static_cast<std::size_t>(
            rt.integer(k, 0, 0, std::numeric_limits<std::int64_t>::max()));
    };
    r.clumps = count("clumps"), r.pebbles = count("pebbles");
    r.deleted_spheres = count("deleted_spheres");
    if (const auto* w = rt.has("warnings") ? rt.node("warnings").as_array() : nullptr)
        for (const auto& n : *w)
            if (auto v = n.value<std::string>()) r.warnings.push_back(*v);
    return r;
}

/// particles.csv: id, position, radius and material of every sphere (pebbles are not in it).
void read_particles(const std::string& csv_path, SpecimenData& s) {
    std::ifstream f = open_input_file(csv_path, "a CSV file");
    std::string line;
    std::getline(f, line);
    if (line != "id,x,y,z,radius,material")
        throw SetupError(fmt::format("{}:1: header must be id,x,y,z,radius,material", csv_path));
    std::size_t line_no = 1;
    while (std::getline(f, line)) {
        ++line_no;
        if (line.empty()) continue;
        const char* p = line.data();
        const char* end = line.data() + line.size();
        double v[4];
        engine::ParticleId id = 0;
        auto bad = [&] {
            return SetupError(
                fmt::format("{}:{}: expected id,x,y,z,radius,material", csv_path, line_no));
        };
        auto r1 = std::from_chars(p, end, id);
        if (r1.ec != std::errc() || r1.ptr == end || *r1.ptr != ',') throw bad();
        p = r1.ptr + 1;
        for (double& x : v) {
            auto rr = std::from_chars(p, end, x);
            if (rr.ec != std::errc() || rr.ptr == end || *rr.ptr != ',') throw bad();
            p = rr.ptr + 1;
        }
        if (std::string(p, end) != s.material.name)
            throw SetupError(fmt::format("{}:{}: material '{}' is not the specimen's '{}'",
                                         csv_path, line_no, std::string(p, end), s.material.name));
        s.id.push_back(id);
        s.pos.push_back({v[0], v[1], v[2]});
        s.radius.push_back(v[3]);
    }
}

/// clumps.csv (centroid, orientation, volume, principal moments) and pebbles.csv.
void read_clumps(const fs::path& dir, const TomlReader& root, const std::string& folder,
                 SpecimenData& s) {
    const auto clumps = read_numbers((dir / root.string("clumps", {})).string(),
                                     "clump,x,y,z,qw,qx,qy,qz,volume,i1,i2,i3");
    for (std::size_t k = 0; k < clumps.size(); ++k) {
        const auto& v = clumps[k];
        if (v[0] != static_cast<double>(k))
            throw SetupError(fmt::format("{}: clumps.csv:{}: clumps must be numbered 0, 1, 2, "
                                         "… in order",
                                         folder, k + 2));
        s.clumps.push_back(
            {{v[1], v[2], v[3]}, {v[4], v[5], v[6], v[7]}, v[8], {v[9], v[10], v[11]}, {}, {}, {}});
    }
    const std::string pebbles = (dir / root.string("pebbles", "pebbles.csv")).string();
    const auto rows = read_numbers(pebbles, "clump,id,bx,by,bz,radius");
    // A whole number in [0, limit), checked before it is cast (a cast out of range is undefined).
    const auto whole_below = [](double x, double limit) {
        return x >= 0.0 && x < limit && std::floor(x) == x;
    };
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const auto& v = rows[k];
        if (!whole_below(v[0], static_cast<double>(s.clumps.size())))
            throw SetupError(
                fmt::format("{}:{}: clump {} is not in clumps.csv", pebbles, k + 2, v[0]));
        if (!whole_below(v[1], 0x1p53))
            throw SetupError(fmt::format("{}:{}: the pebble id {} is not a whole number in [0, "
                                         "2^53)",
                                         pebbles, k + 2, v[1]));
        const auto c = static_cast<std::size_t>(v[0]);
        s.clumps[c].ids.push_back(static_cast<engine::ParticleId>(v[1]));
        s.clumps[c].offset.push_back({v[2], v[3], v[4]});
        s.clumps[c].radius.push_back(v[5]);
    }
}
} // namespace

SpecimenData load_specimen(const std::string& folder) {
    const fs::path dir(folder);
    const std::string meta = (dir / "specimen.toml").string();
    if (!fs::exists(meta))
        throw SetupError(fmt::format("{}: no such file (not a specimen folder)", meta));
    const TomlReader root(meta);
    if (root.string("format", {}) != format_tag)
        root.fail("format", fmt::format("is not \"{}\"", format_tag));
    SpecimenData s;
    s.folder = folder;
    s.container = read_container(root.table("container"));
    const TomlReader mt = root.table("material");
    s.material.name = mt.string("name", {});
    s.material.density = mt.number("density", Dimension::density, {}, 0, 1e9, "> 0");
    s.material.particle_contact = read_params(mt);
    s.material.wall_contact = read_params(mt.table("wall"));
    const TomlReader rt = root.table("report");
    s.report = read_report(rt);
    const TomlReader gt = rt.table("gradation");
    s.grading.input = read_stats(gt, "input");
    s.grading.scaled = read_stats(gt, "scaled");
    s.grading.generated = read_stats(gt, "generated");
    for (const auto& [key, curve] : {std::pair{"input_curve", &s.grading.input_curve},
                                     std::pair{"scaled_curve", &s.grading.scaled_curve},
                                     std::pair{"generated_curve", &s.grading.generated_curve}})
        if (gt.has(key))
            for (const auto& row : gt.rows(key, {Dimension::length, Dimension::none}))
                curve->push_back({row[0], row[1]});
    read_particles((dir / root.string("particles", "particles.csv")).string(), s);
    if (root.has("clumps")) read_clumps(dir, root, folder, s);
    if (s.radius.empty() && s.clumps.empty())
        throw SetupError(fmt::format("{}: the specimen holds no particles (no rows in its "
                                     "particles and no clumps)",
                                     folder));
    if (const std::size_t bodies = s.radius.size() + s.clumps.size(); bodies != s.report.particles)
        throw SetupError(fmt::format(
            "{}/specimen.toml: report.particles = {} but the specimen's files hold {} ({} "
            "spheres, {} clumps): a file was changed or cut short; prepare it again",
            folder, s.report.particles, bodies, s.radius.size(), s.clumps.size()));
    return s;
}

engine::World make_world(const SpecimenData& s, engine::WorldSettings settings,
                         const engine::ContactModel* particle_model, bool container_walls) {
    engine::World w(settings);
    auto& table = w.contact_models();
    const auto soil = table.add_material(s.material.name, s.material.density);
    const auto wall = table.add_material("wall", 7800.0);
    table.assign(s.material.name, s.material.name,
                 particle_model ? *particle_model
                                : engine::ContactModel(s.material.particle_contact));
    table.assign(s.material.name, "wall", s.material.wall_contact);
    // The engine's refusal of a particle, with the file it came from.
    const auto from = [&](const char* files, auto&& add) {
        try {
            add();
        } catch (const SetupError& e) {
            if (s.folder.empty()) throw;
            throw SetupError(
                fmt::format("{}: {}", (fs::path(s.folder) / files).string(), e.what()));
        }
    };
    from("particles.csv", [&] {
        for (std::size_t i = 0; i < s.id.size(); ++i)
            w.add_sphere(s.id[i], s.pos[i], s.radius[i], soil);
    });
    from("clumps.csv and pebbles.csv", [&] {
        for (const SpecimenClump& c : s.clumps)
            w.add_clump({c.offset, c.radius, c.volume, c.inertia_per_density}, c.pos, c.orientation,
                        soil, c.ids);
    });
    if (container_walls) s.container.add_walls(w, wall);
    return w;
}

} // namespace grainlab::io
