#include "grainlab/io/clump_scenario.hpp"

#include "grainlab/base/errors.hpp"

#include <filesystem>
#include <fmt/format.h>

namespace grainlab::io {

namespace {
shapes::FillSettings read_fill(const TomlReader& t, const shapes::FillSettings& d) {
    shapes::FillSettings f;
    f.distance =
        t.number("distance", Dimension::none, d.distance, 0.0, 179.999, "[0, 180) degrees");
    f.ratio = t.number("ratio", Dimension::none, d.ratio, 1e-3, 1.0, "(0, 1]");
    f.max_pebbles = static_cast<int>(t.integer("max_pebbles", d.max_pebbles, 1, 10000));
    f.resolution = static_cast<int>(t.integer("resolution", d.resolution, 8, 200));
    return f;
}

/// A [mean, standard deviation] pair.
shapes::Spread read_spread(const TomlReader& t, const std::string& key, Dimension dim) {
    const toml::array* a = t.has(key) ? t.node(key).as_array() : nullptr;
    if (!a || a->size() != 2)
        t.fail(key, "is required: [mean, standard deviation], e.g. [\"25.5 mm\", \"6.8 mm\"]");
    const shapes::Spread s{t.quantity(*a->get(0), dim, key), t.quantity(*a->get(1), dim, key)};
    if (!(s.mean > 0.0) || !(s.sd >= 0.0))
        t.fail(key, fmt::format("mean {} and deviation {}; accepted: mean > 0, deviation ≥ 0",
                                s.mean, s.sd));
    return s;
}

std::vector<double> read_list(const TomlReader& t, const std::string& key, std::size_t n,
                              Dimension dim, const char* example) {
    const toml::array* a = t.node(key).as_array();
    if (!a || a->size() != n) t.fail(key, fmt::format("must hold {} values, e.g. {}", n, example));
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i) v.push_back(t.quantity(*a->get(i), dim, key));
    return v;
}

std::vector<TomlReader> tables(const TomlReader& t, const std::string& key) {
    std::vector<TomlReader> out;
    if (!t.has(key)) return out;
    const toml::array* a = t.node(key).as_array();
    if (!a) t.fail(key, fmt::format("must be an array of tables: [[clumps.{}]]", key));
    for (std::size_t i = 0; i < a->size(); ++i) {
        const toml::table* tab = a->get(i)->as_table();
        if (!tab) t.fail(key, "must be an array of tables");
        out.emplace_back(t.file(), *tab, fmt::format("{}.{}[{}]", t.prefix(), key, i));
    }
    return out;
}
} // namespace

ClumpScenario read_clump_scenario(const TomlReader& t, const std::string& scenario) {
    ClumpScenario s;
    t.only({"from", "delete_overlapped_spheres", "fill", "template", "class"});
    if (!t.has("template") && !t.has("class")) {
        if (t.has("from")) t.fail("from", "needs [[clumps.template]] or [[clumps.class]] tables");
        return s;
    }
    s.from_size = t.number("from", Dimension::length, {}, 0.0, 1e3, "[0, 1000] m");
    s.delete_overlapped_spheres = t.boolean("delete_overlapped_spheres", false);
    const TomlReader ft = t.table("fill");
    ft.only({"distance", "ratio", "max_pebbles", "resolution"});
    const shapes::FillSettings fill = read_fill(ft, {});
    const std::filesystem::path base = std::filesystem::path(scenario).parent_path();
    for (const TomlReader& tt : tables(t, "template")) {
        tt.only({"name", "stl", "unit", "polyhedron", "axes", "angles", "fraction", "distance",
                 "ratio", "max_pebbles", "resolution"});
        TemplateSpec ts;
        ts.name = tt.string("name", fmt::format("template {}", s.templates.size() + 1));
        ts.fraction = tt.number("fraction", Dimension::none, 1.0, 1e-9, 1e9, "> 0");
        ts.fill = read_fill(tt, fill);
        if (tt.has("stl") == tt.has("polyhedron"))
            tt.fail("stl", "give either stl = \"file.stl\" or polyhedron = \"hexahedron\" "
                           "(tetrahedron, pentahedron) with axes = [L, W, t]");
        if (tt.has("stl")) {
            ts.stl = (base / tt.string("stl", {})).string();
            if (!std::filesystem::exists(ts.stl))
                tt.fail("stl", fmt::format("{}: no such file", ts.stl));
            const std::string unit = tt.choice("unit", {"m", "cm", "mm"}, "mm");
            ts.unit = unit == "m" ? 1.0 : unit == "cm" ? 1e-2 : 1e-3;
        } else {
            const std::string kind =
                tt.choice("polyhedron", {"tetrahedron", "pentahedron", "hexahedron"}, {});
            shapes::PolyhedronSpec p;
            p.kind = kind == "tetrahedron"   ? shapes::PolyhedronKind::tetrahedron
                     : kind == "pentahedron" ? shapes::PolyhedronKind::pentahedron
                                             : shapes::PolyhedronKind::hexahedron;
            if (!tt.has("axes")) tt.fail("axes", "is required with polyhedron: [L, W, t]");
            const auto ax =
                read_list(tt, "axes", 3, Dimension::length, "[\"30 mm\", \"20 mm\", \"12 mm\"]");
            p.L = ax[0], p.W = ax[1], p.t = ax[2];
            if (tt.has("angles")) {
                const auto an = read_list(tt, "angles", 3, Dimension::none, "[80, 75, 70]");
                p.angle_abc = an[0], p.angle_abf = an[1], p.angle_adh = an[2];
            }
            try {
                shapes::make_polyhedron(p); // checks the axes and angles now
            } catch (const SetupError& e) {
                tt.fail("axes", e.what());
            }
            ts.polyhedron = p;
        }
        s.templates.push_back(ts);
    }
    for (const TomlReader& ct : tables(t, "class")) {
        ct.only({"range", "L", "W", "t", "aspect", "angularity", "shares", "angle_min", "distance",
                 "ratio", "max_pebbles", "resolution"});
        prep::ShapeClass c;
        if (!ct.has("range"))
            ct.fail("range", "is required: [coarse, fine], e.g. [\"50 mm\", \"20 mm\"]");
        const auto r = read_list(ct, "range", 2, Dimension::length, "[\"50 mm\", \"20 mm\"]");
        c.d_hi = r[0], c.d_lo = r[1];
        if (!(c.d_hi > c.d_lo && c.d_lo >= 0.0))
            ct.fail("range", "write it as [coarse, fine] with coarse > fine ≥ 0");
        auto& st = c.stats;
        if (ct.has("L")) st.L = read_spread(ct, "L", Dimension::length);
        st.W = read_spread(ct, "W", Dimension::length);
        st.t = read_spread(ct, "t", Dimension::length);
        st.aspect = read_spread(ct, "aspect", Dimension::none);
        st.angularity = read_spread(ct, "angularity", Dimension::none);
        if (ct.has("shares")) {
            const auto sh = read_list(ct, "shares", 3, Dimension::none, "[1, 1, 1]");
            st.hexahedra = sh[0], st.pentahedra = sh[1], st.tetrahedra = sh[2];
        }
        st.angle_min =
            ct.number("angle_min", Dimension::none, 60.0, 45.001, 90.0, "(45, 90] degrees");
        shapes::validate(st, fmt::format("{}: [{}]", ct.file(), ct.prefix()));
        c.fill = read_fill(ct, fill);
        s.classes.push_back(c);
    }
    return s;
}

prep::ClumpMix build_clump_mix(const ClumpScenario& s,
                               const std::function<void(const std::string&)>& say) {
    prep::ClumpMix mix;
    mix.from_size = s.from_size;
    mix.delete_overlapped_spheres = s.delete_overlapped_spheres;
    mix.classes = s.classes;
    for (const TemplateSpec& ts : s.templates) {
        const std::string where = ts.stl.empty() ? fmt::format("template '{}'", ts.name) : ts.stl;
        shapes::TriangleMesh m = ts.stl.empty() ? shapes::make_polyhedron(*ts.polyhedron)
                                                : shapes::read_stl(ts.stl, ts.unit);
        prep::ClumpTemplate t =
            prep::make_template(ts.name, std::move(m), ts.fill, ts.fraction, where);
        const shapes::Fidelity& f = t.fidelity;
        if (say)
            say(fmt::format("template '{}': {} pebbles, volume ratio {:.3f}, surface to pebbles "
                            "{:.2f} % (mean) and {:.2f} % (max) of its equivalent diameter",
                            ts.name, f.pebbles, f.volume_ratio,
                            100 * f.mean_distance / f.equivalent_diameter,
                            100 * f.max_distance / f.equivalent_diameter));
        mix.templates.push_back(std::move(t));
    }
    return mix;
}

} // namespace grainlab::io
