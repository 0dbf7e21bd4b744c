#include "grainlab/io/scenario.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/io/toml_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <limits>

namespace grainlab::io {

using namespace prep;
namespace {
constexpr double inf = std::numeric_limits<double>::infinity();

Container read_container(const TomlReader& t) {
    t.only({"shape", "diameter", "height", "size"});
    const std::string shape = t.choice("shape", {"cylinder", "box"}, "cylinder");
    if (shape == "cylinder") {
        if (t.has("size"))
            t.fail("size", "belongs to shape = \"box\"; a cylinder has diameter and height");
        return Container::cylinder(
            t.number("diameter", Dimension::length, {}, 1e-6, 1e3, "(0, 1000] m"),
            t.number("height", Dimension::length, {}, 1e-6, 1e3, "(0, 1000] m"));
    }
    if (t.has("diameter") || t.has("height"))
        t.fail(t.has("diameter") ? "diameter" : "height",
               "belongs to shape = \"cylinder\"; a box has size = [x, y, z]");
    const toml::array* a = nullptr;
    if (!t.has("size") || !(a = t.node("size").as_array()) || a->size() != 3)
        t.fail("size",
               "is required for a box: [x, y, z], e.g. [\"200 mm\", \"200 mm\", \"100 mm\"]");
    double e[3];
    for (std::size_t i = 0; i < 3; ++i) {
        e[i] = t.quantity(*a->get(i), Dimension::length, "size");
        if (!(e[i] > 0.0 && e[i] <= 1e3))
            t.fail("size", fmt::format("edge {} = {} m; accepted range: (0, 1000] m", i, e[i]));
    }
    return Container::box({e[0], e[1], e[2]});
}

Gradation read_gradation(const TomlReader& t, std::vector<std::string>& notes) {
    t.only({"ranges", "curve", "within", "gauss_sigma", "normalise"});
    const bool normalise = t.boolean("normalise", false);
    const std::string within =
        t.choice("within", {"uniform_diameter", "uniform_volume", "gaussian"}, "uniform_diameter");
    const WithinRange w = within == "gaussian"         ? WithinRange::gaussian
                          : within == "uniform_volume" ? WithinRange::uniform_volume
                                                       : WithinRange::uniform_diameter;
    const double sigma = t.number("gauss_sigma", Dimension::none, 1.0 / 6.0, 1e-3, 10.0,
                                  "(0, 10] (standard deviation / range width)");
    if (t.has("ranges") == t.has("curve"))
        t.fail("ranges", "give either ranges = [[coarse, fine, mass %], ...] or curve = [[size, % "
                         "passing], ...], not both and not neither");
    std::vector<SizeRange> ranges;
    if (t.has("ranges")) {
        const auto rows = t.rows("ranges", {Dimension::length, Dimension::length, Dimension::none});
        double sum = 0.0;
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const std::string key = fmt::format("ranges[{}]", i);
            double coarse = rows[i][0], fine = rows[i][1], pct = rows[i][2];
            if (!(fine > 0.0))
                t.fail(key, fmt::format("fine size = {} m; accepted range: > 0 (give the finest "
                                        "range a lower size, e.g. \"0.075 mm\")",
                                        fine));
            if (!(coarse > fine))
                t.fail(key, fmt::format("coarse size {:.4g} mm is not above the fine size {:.4g} "
                                        "mm; write each range as [coarse, fine, mass %]",
                                        coarse * 1e3, fine * 1e3));
            if (!(pct >= 0.0 && pct <= 100.0))
                t.fail(key, fmt::format("mass % = {}; accepted range: [0, 100]", pct));
            sum += pct;
            if (pct > 0.0) ranges.push_back({fine, coarse, pct / 100.0});
        }
        if (std::fabs(sum - 100.0) > 0.5 && !normalise)
            t.fail("ranges", fmt::format("the mass percentages sum to {:.2f}; accepted: 100 ± 0.5 "
                                         "(or set gradation.normalise = true to rescale them)",
                                         sum));
        if (!(sum > 0.0)) t.fail("ranges", "the mass percentages sum to 0");
        if (std::fabs(sum - 100.0) > 1e-9)
            notes.push_back(fmt::format("the mass percentages sum to {:.2f}; each was divided by "
                                        "{:.6g}",
                                        sum, sum / 100.0));
        for (SizeRange& r : ranges) r.fraction /= sum / 100.0;
        std::sort(ranges.begin(), ranges.end(),
                  [](const SizeRange& a, const SizeRange& b) { return a.d_lo < b.d_lo; });
        for (std::size_t i = 1; i < ranges.size(); ++i)
            if (ranges[i].d_lo < ranges[i - 1].d_hi * (1 - 1e-12))
                t.fail("ranges", fmt::format("ranges {:.4g}–{:.4g} mm and {:.4g}–{:.4g} mm overlap",
                                             ranges[i - 1].d_hi * 1e3, ranges[i - 1].d_lo * 1e3,
                                             ranges[i].d_hi * 1e3, ranges[i].d_lo * 1e3));
    } else {
        const auto rows = t.rows("curve", {Dimension::length, Dimension::none});
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const std::string key = fmt::format("curve[{}]", i);
            if (!(rows[i][0] > 0.0)) t.fail(key, "size must be > 0");
            if (!(rows[i][1] >= 0.0 && rows[i][1] <= 100.0))
                t.fail(key, fmt::format("% passing = {}; accepted range: [0, 100]", rows[i][1]));
            if (i > 0 && !(rows[i][0] > rows[i - 1][0]))
                t.fail(key, "sizes must increase from row to row (finest first)");
            if (i > 0 && rows[i][1] < rows[i - 1][1])
                t.fail(key, "% passing must not decrease as the size increases");
        }
        if (rows.front()[1] > 0.0)
            t.fail("curve[0]", fmt::format("{} % passes the finest size; start the curve with a "
                                           "size at 0 % passing",
                                           rows.front()[1]));
        if (std::fabs(rows.back()[1] - 100.0) > 0.5)
            t.fail("curve", fmt::format("the last row has {} % passing; accepted: 100 ± 0.5",
                                        rows.back()[1]));
        for (std::size_t i = 1; i < rows.size(); ++i)
            if (rows[i][1] > rows[i - 1][1])
                ranges.push_back(
                    {rows[i - 1][0], rows[i][0], (rows[i][1] - rows[i - 1][1]) / rows.back()[1]});
    }
    return Gradation(std::move(ranges), w, sigma);
}

} // namespace

engine::LinearParams read_contact(const TomlReader& t, const engine::LinearParams& d) {
    engine::LinearParams p = engine::LinearParams::from_modulus(
        t.number("emod", Dimension::stress, d.emod, 1.0, 1e13, "(0, 1e13] Pa"),
        t.number("kratio", Dimension::none, d.kratio, 1e-3, 1e3, "[0.001, 1000]"),
        t.number("friction", Dimension::none, d.friction, 0.0, 10.0, "[0, 10]"));
    p.damp_normal = t.number("damp_normal", Dimension::none, d.damp_normal, 0.0, 1.0, "[0, 1]");
    p.damp_shear = t.number("damp_shear", Dimension::none, d.damp_shear, 0.0, 1.0, "[0, 1]");
    const auto& names = engine::dashpot_mode_names;
    const std::string mode = t.choice("dashpot_mode", {names[0], names[1], names[2], names[3]},
                                      names[static_cast<int>(d.dashpot_mode)]);
    p.dashpot_mode = engine::dashpot_mode_named(mode);
    return p;
}

PrepareScenario read_prepare_scenario(const std::string& path) {
    if (!std::filesystem::exists(path)) throw SetupError(fmt::format("{}: no such file", path));
    const TomlReader root(path);
    root.only(
        {"specimen", "container", "gradation", "scaling", "material", "preparation", "clumps"});
    PrepareScenario s;
    s.file = path;

    const TomlReader sp = root.table("specimen");
    sp.only({"seed", "output", "memory_budget"});
    s.prep.seed = static_cast<std::uint64_t>(
        sp.integer("seed", 1, 0, std::numeric_limits<std::int64_t>::max()));
    const auto stem = std::filesystem::path(path).stem().string();
    s.output = sp.string(
        "output", (std::filesystem::path(path).parent_path() / (stem + "-specimen")).string());
    s.memory_budget = sp.number("memory_budget", Dimension::memory, 8.0 * 1073741824.0, 1e6, 1e15,
                                "[1 MB, 1 PB] (e.g. \"8 GiB\")");

    const TomlReader ct = root.table("container");
    s.container = read_container(ct);

    s.gradation = read_gradation(root.table("gradation"), s.notes);

    const TomlReader sc = root.table("scaling");
    sc.only({"method", "cutoff", "replace_up_to", "shift_ratio", "max_size_ratio"});
    const std::string method = sc.choice(
        "method", {"none", "scalp", "equal_amount", "weighted_average", "parallel_shift"}, "none");
    s.scaling.method = method == "scalp"              ? ScalingMethod::scalp
                       : method == "equal_amount"     ? ScalingMethod::equal_amount
                       : method == "weighted_average" ? ScalingMethod::weighted_average
                       : method == "parallel_shift"   ? ScalingMethod::parallel_shift
                                                      : ScalingMethod::none;
    const bool cuts = s.scaling.method == ScalingMethod::scalp ||
                      s.scaling.method == ScalingMethod::equal_amount ||
                      s.scaling.method == ScalingMethod::weighted_average;
    if (cuts)
        s.scaling.cutoff = sc.number("cutoff", Dimension::length, {}, 1e-9, inf, "> 0 m");
    else if (sc.has("cutoff"))
        sc.fail("cutoff", fmt::format("is not used by method = \"{}\"", method));
    s.scaling.replace_up_to =
        sc.number("replace_up_to", Dimension::length, 0.0, 0.0, inf, ">= 0 m");
    s.scaling.shift_ratio = sc.number("shift_ratio", Dimension::none, 0.0, 0.0, 1e6,
                                      "[0, 1e6] (0: from the maximum-size rule)");
    s.max_size_ratio = sc.number("max_size_ratio", Dimension::none, 5.0, 1.0, 1e4, "[1, 1e4]");

    const TomlReader mt = root.table("material");
    mt.only({"name", "density", "emod", "kratio", "friction", "damp_normal", "damp_shear",
             "dashpot_mode", "wall"});
    s.material.name = mt.string("name", "soil");
    if (s.material.name == "wall") mt.fail("name", "\"wall\" is reserved for the walls' material");
    s.material.density =
        mt.number("density", Dimension::density, 2650.0, 1.0, 1e5, "[1, 1e5] kg/m3");
    s.material.particle_contact =
        read_contact(mt, engine::LinearParams::from_modulus(1e8, 1.5, 0.5));
    const TomlReader wt = mt.table("wall");
    wt.only({"emod", "kratio", "friction", "damp_normal", "damp_shear", "dashpot_mode"});
    engine::LinearParams wall_default = s.material.particle_contact;
    wall_default.friction = 0.0, wall_default.damp_normal = 0.0;
    s.material.wall_contact = read_contact(wt, wall_default);

    const TomlReader pt = root.table("preparation");
    pt.only({"method", "porosity", "insert_radius_fraction", "growth_per_step", "local_damping",
             "stress", "friction", "friction_factor", "initial_porosity", "stiffness_factor",
             "check_reachable", "emin", "emax", "equilibrium"});
    auto& p = s.prep;
    p.method = pt.choice("method", {"expansion", "servo"}, "expansion") == "servo"
                   ? PrepMethod::servo
                   : PrepMethod::expansion;
    p.porosity = pt.number("porosity", Dimension::none, {}, 0.01, 0.99, "(0, 1)");
    p.insert_radius_fraction =
        pt.number("insert_radius_fraction", Dimension::none, 0.5, 0.05, 1.0, "[0.05, 1]");
    p.growth_per_step =
        pt.number("growth_per_step", Dimension::none, 2e-4, 1e-6, 1e-2, "[1e-6, 1e-2]");
    p.local_damping = pt.number("local_damping", Dimension::none, 0.7, 0.0, 0.99, "[0, 0.99]");
    if (p.method == PrepMethod::servo) {
        p.stress = pt.number("stress", Dimension::stress, {}, 1.0, 1e9, "[1 Pa, 1 GPa]");
        p.friction = pt.number("friction", Dimension::none, s.material.particle_contact.friction,
                               0.0, 10.0, "[0, 10]");
        p.friction_factor =
            pt.number("friction_factor", Dimension::none, 0.8, 0.1, 0.99, "[0.1, 0.99]");
        p.initial_porosity = pt.number("initial_porosity", Dimension::none, 0.55, p.porosity, 0.9,
                                       fmt::format("[porosity = {}, 0.9]", p.porosity).c_str());
        // Default: contacts soft enough that the mean overlap is ~σ/E* = 1/3000 of a diameter
        // while compressing (stiffer grains are restored afterwards; docs/specimens.md).
        const double soft = std::fmin(1.0, 3000.0 * p.stress / s.material.particle_contact.emod);
        p.stiffness_factor =
            pt.number("stiffness_factor", Dimension::none, soft, 1e-6, 1.0, "[1e-6, 1]");
    } else {
        for (const char* k :
             {"stress", "friction", "friction_factor", "initial_porosity", "stiffness_factor"})
            if (pt.has(k)) pt.fail(k, "is used by method = \"servo\" only");
    }
    s.check_reachable = pt.boolean("check_reachable", true);
    if (pt.has("emin") != pt.has("emax"))
        pt.fail(pt.has("emin") ? "emax" : "emin", "emin and emax come together");
    if (pt.has("emin")) {
        s.e_min = pt.number("emin", Dimension::none, {}, 0.0, 10.0, "[0, 10]");
        s.e_max = pt.number("emax", Dimension::none, {}, *s.e_min, 10.0, "(emin, 10]");
    }
    const TomlReader eq = pt.table("equilibrium");
    eq.only({"unbalanced_force_ratio", "stage_unbalanced_force_ratio", "stress_tolerance",
             "max_steps", "check_interval"});
    p.equilibrium.unbalanced_force_ratio =
        eq.number("unbalanced_force_ratio", Dimension::none, 1e-3, 1e-9, 1.0, "[1e-9, 1]");
    p.equilibrium.stage_unbalanced_force_ratio = eq.number(
        "stage_unbalanced_force_ratio", Dimension::none,
        std::fmax(1e-2, p.equilibrium.unbalanced_force_ratio), p.equilibrium.unbalanced_force_ratio,
        1.0,
        fmt::format("[unbalanced_force_ratio = {}, 1]", p.equilibrium.unbalanced_force_ratio)
            .c_str());
    p.equilibrium.stress_tolerance =
        eq.number("stress_tolerance", Dimension::none, 0.01, 1e-6, 0.5, "[1e-6, 0.5]");
    p.equilibrium.max_steps =
        static_cast<std::uint64_t>(eq.integer("max_steps", 500000, 100, 1'000'000'000));
    p.equilibrium.check_interval = static_cast<int>(eq.integer("check_interval", 100, 1, 100000));
    s.clumps = read_clump_scenario(root.table("clumps"), path);
    return s;
}

PreparePlan plan_prepare(const PrepareScenario& s) {
    PreparePlan plan;
    const Container& c = s.container;
    const double max_size = c.smallest_dimension() / s.max_size_ratio;
    plan.scaling = scale_gradation(s.gradation, s.scaling, max_size, s.file + ": scaling");
    if (s.coarsen != 1.0) {
        const Gradation& sg = plan.scaling.gradation;
        std::vector<prep::SizeRange> ranges = sg.ranges();
        for (auto& r : ranges) r.d_lo *= s.coarsen, r.d_hi *= s.coarsen;
        plan.scaling.gradation = Gradation(std::move(ranges), sg.within(), sg.gauss_sigma());
        plan.scaling.notes.push_back(fmt::format(
            "quick preset: every size × {:g}, about {:g} times fewer particles (not for results)",
            s.coarsen, s.coarsen * s.coarsen * s.coarsen));
    }
    const Gradation& g = plan.scaling.gradation;
    if (g.d_max() >= c.smallest_dimension())
        throw SetupError(fmt::format(
            "{}: gradation: the largest particle ({:.4g} mm) does not fit the container (smallest "
            "dimension {:.4g} mm); accepted: below {:.4g} mm (max_size_ratio {} gives {:.4g} mm)",
            s.file, g.d_max() * 1e3, c.smallest_dimension() * 1e3, c.smallest_dimension() * 1e3,
            s.max_size_ratio, max_size * 1e3));
    plan.limits = porosity_limits(g);
    const double n_t = s.prep.porosity;
    if (s.check_reachable && n_t < plan.limits.densest)
        throw SetupError(fmt::format(
            "{}: preparation.porosity = {}: spheres of this scaled gradation cannot pack that "
            "densely; reachable range about [{:.3f}, {:.3f}] (3-D random packings, "
            "Desmond & Weeks 2014 for the densest; walls only loosen a packing). A lower "
            "reported porosity usually is a 2-D (in-plane) porosity, or belongs to the real soil "
            "whose fines ({:.1f} % of the mass below the cut-off here) fill the voids. Set "
            "preparation.check_reachable = false to try anyway.",
            s.file, n_t, plan.limits.densest, plan.limits.loosest,
            100 * plan.scaling.removed_fraction));
    // Clumps count with their pebble budget (an upper bound): a class's for the sizes it
    // covers, else the largest template budget.
    const double solid = (1.0 - n_t) * c.volume();
    int template_pebbles = 0;
    for (const TemplateSpec& t : s.clumps.templates)
        template_pebbles = std::max(template_pebbles, t.fill.max_pebbles);
    for (std::size_t k = 0; k < g.ranges().size(); ++k) {
        const double count = g.ranges()[k].fraction * solid / g.mean_volume(k);
        const double mid = 0.5 * (g.ranges()[k].d_lo + g.ranges()[k].d_hi);
        int pebbles = 1;
        if (s.clumps.active() && mid >= s.clumps.from_size) {
            pebbles = template_pebbles;
            for (const prep::ShapeClass& sc : s.clumps.classes)
                if (mid >= sc.d_lo && mid < sc.d_hi) pebbles = sc.fill.max_pebbles;
            plan.expected_clumps += count;
        }
        plan.expected_particles += count * pebbles;
    }
    plan.expected_bytes = plan.expected_particles * bytes_per_particle;
    if (plan.expected_bytes > s.memory_budget)
        throw SetupError(fmt::format(
            "{}: specimen.memory_budget = {:.4g} GiB: the specimen needs about {:.0f} particles "
            "and {:.4g} GiB; raise the budget or the cut-off, or shrink the container",
            s.file, s.memory_budget / 1073741824.0, plan.expected_particles,
            plan.expected_bytes / 1073741824.0));
    return plan;
}

} // namespace grainlab::io
