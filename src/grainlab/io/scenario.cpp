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

constexpr const char* clumps_doc =
    "grains from a size up as rigid clumps: templates (STL, polyhedra) by volume fraction or "
    "shape classes from statistics (docs/clumps.md lists its keys); none: spheres only";

/// The keys of [preparation] (method, porosity, the servo's keys, equilibrium).
template <class K>
void preparation_keys(K& k, PrepareScenario& s) {
    const prep::ParticleMaterial& m = s.material;
    prep::PrepSpec& p = s.prep;
    constexpr bool reading = std::decay_t<decltype(k)>::reading;
    k.choice("method", p.method,
             {{"expansion", PrepMethod::expansion}, {"servo", PrepMethod::servo}},
             "radius expansion to the target porosity, or servo compression to a stress");
    k.required("porosity", p.porosity, Dimension::none, 0.01, 0.99, "(0, 1)", "target porosity");
    k.number("insert_radius_fraction", p.insert_radius_fraction, Dimension::none, 0.05, 1.0,
             "[0.05, 1]", "particles are inserted at this fraction of their final radii");
    k.number("growth_per_step", p.growth_per_step, Dimension::none, 1e-6, 1e-2, "[1e-6, 1e-2]",
             "per step, the largest particle grows by this times the smallest radius");
    k.number("local_damping", p.local_damping, Dimension::none, 0.0, 0.99, "[0, 0.99]",
             "local damping while preparing");
    k.when("method = \"servo\"", p.method == PrepMethod::servo, [&](auto& w) {
        w.required("stress", p.stress, Dimension::stress, 1.0, 1e9, "[1 Pa, 1 GPa]",
                   "isotropic target stress");
        if constexpr (reading) p.friction = m.particle_contact.friction;
        w.computed("friction", p.friction, Dimension::none, 0.0, 10.0, "[0, 10]",
                   "material.friction",
                   "friction while compressing, times friction_factor while the specimen "
                   "is looser than the target");
        w.number("friction_factor", p.friction_factor, Dimension::none, 0.1, 0.99, "[0.1, 0.99]",
                 "see friction");
        w.number("initial_porosity", p.initial_porosity, Dimension::none, p.porosity, 0.9,
                 reading ? fmt::format("[porosity = {}, 0.9]", p.porosity)
                         : std::string("[porosity, 0.9]"),
                 "porosity of the enlarged vessel the particles grow in");
        // Soft enough that the mean overlap is about σ/E* = 1/3000 of a diameter while
        // compressing (the test's stiffness is restored afterwards; docs/specimens.md); springs
        // given directly have no E* to compare with and are kept.
        if constexpr (reading)
            p.stiffness_factor = m.particle_contact.stiffness == engine::StiffnessMethod::direct
                                     ? 1.0
                                     : std::fmin(1.0, 3000.0 * p.stress / m.particle_contact.emod);
        w.computed("stiffness_factor", p.stiffness_factor, Dimension::none, 1e-6, 1.0, "[1e-6, 1]",
                   "min(1, 3000 stress/emod); 1 with kn given",
                   "contact stiffnesses while compressing, as a fraction of the test's");
    });
    k.boolean("check_reachable", s.check_reachable,
              "refuse a porosity below the densest random packing of the grading");
    k.optional("emin", s.e_min, Dimension::none, 0.0, 10.0, "[0, 10]",
               "minimum void ratio (with emax: the relative density is reported)");
    k.optional("emax", s.e_max, Dimension::none, s.e_min.value_or(0.0), 10.0, "(emin, 10]",
               "maximum void ratio");
    k.table("equilibrium", "when a stage of the preparation is in equilibrium", [&](auto& e) {
        EquilibriumCriteria& q = p.equilibrium;
        e.number("unbalanced_force_ratio", q.unbalanced_force_ratio, Dimension::none, 1e-9, 1.0,
                 "[1e-9, 1]", "mean resultant force / mean contact force");
        if constexpr (reading)
            q.stage_unbalanced_force_ratio = std::fmax(1e-2, q.unbalanced_force_ratio);
        e.computed(
            "stage_unbalanced_force_ratio", q.stage_unbalanced_force_ratio, Dimension::none,
            q.unbalanced_force_ratio, 1.0,
            reading ? fmt::format("[unbalanced_force_ratio = {}, 1]", q.unbalanced_force_ratio)
                    : std::string("[unbalanced_force_ratio, 1]"),
            "max(1e-2, unbalanced_force_ratio)", "servo: ends each intermediate friction stage");
        e.number("stress_tolerance", q.stress_tolerance, Dimension::none, 1e-6, 0.5, "[1e-6, 0.5]",
                 "servo: every wall's stress, averaged over the check interval, within this "
                 "fraction of the target");
        e.integer("max_steps", q.max_steps, 100, 1'000'000'000,
                  "steps per stage; running out is reported as \"equilibrium NOT reached\"");
        e.integer("check_interval", q.check_interval, 1, 100000,
                  "steps between equilibrium checks");
    });
}

/// The tables of a preparation scenario and their keys, declared once: calls
/// table(name, title, keys) for each, `keys` declaring its keys on a visitor (keys.hpp).
template <class Table>
void prepare_tables(PrepareKeys& in, Table&& table) {
    PrepareScenario& s = in.scenario;
    prep::ParticleMaterial& m = s.material;
    prep::PrepSpec& p = s.prep;
    table("specimen", "the specimen made", [&](auto& k) {
        k.integer("seed", p.seed, 0, std::numeric_limits<std::int64_t>::max(),
                  "random seed; one seed gives one specimen on any thread count");
        k.text("output", s.output,
               "folder written (relative to the working directory); never overwritten without "
               "--overwrite");
        k.number("memory_budget", s.memory_budget, Dimension::memory, 1e6, 1e15,
                 "[1 MB, 1 PB] (e.g. \"8 GiB\")", "a larger expected specimen is an error");
    });
    table("container", "the vessel the specimen is made in", [&](auto& k) {
        ContainerKeys& c = in.container;
        k.choice("shape", c.shape,
                 {{"cylinder", ContainerShape::cylinder}, {"box", ContainerShape::box}},
                 "a cylinder (diameter, height) or a box (size)");
        k.when("shape = \"cylinder\"", c.shape == ContainerShape::cylinder, [&](auto& w) {
            w.required("diameter", c.diameter, Dimension::length, 1e-6, 1e3, "(0, 1000] m",
                       "inner diameter");
            w.required("height", c.height, Dimension::length, 1e-6, 1e3, "(0, 1000] m",
                       "inner height");
        });
        k.when("shape = \"box\"", c.shape == ContainerShape::box, [&](auto& w) {
            w.lengths("size", c.size, std::numeric_limits<double>::min(), 1e3, "(0, 1000] m",
                      "inner edges along x, y and z");
        });
    });
    table("gradation", "the soil's grading, as given", [&](auto& k) {
        GradationKeys& g = in.gradation;
        k.rows("ranges", g.ranges, {Dimension::length, Dimension::length, Dimension::none},
               "[[coarse, fine, mass %], …], the percentages summing to 100 ± 0.5 (give ranges "
               "or curve)");
        k.rows("curve", g.curve, {Dimension::length, Dimension::none},
               "[[size, % passing], …], finest first, from 0 % to 100 %");
        k.choice("within", g.within,
                 {{"uniform_diameter", WithinRange::uniform_diameter},
                  {"uniform_volume", WithinRange::uniform_volume},
                  {"gaussian", WithinRange::gaussian}},
                 "sizes inside a range: uniform in diameter (PFC's), in volume (a straight "
                 "cumulative curve), or gaussian");
        k.number("gauss_sigma", g.gauss_sigma, Dimension::none, 1e-3, 10.0,
                 "(0, 10] (standard deviation / range width)",
                 "gaussian: standard deviation over the range width (truncated to the range)");
        k.boolean("normalise", g.normalise,
                  "accept percentages that do not sum to 100, and rescale them");
    });
    table("scaling", "making the grading fit the specimen (docs/specimens.md)", [&](auto& k) {
        k.choice("method", s.scaling.method,
                 {{"none", ScalingMethod::none},
                  {"scalp", ScalingMethod::scalp},
                  {"equal_amount", ScalingMethod::equal_amount},
                  {"weighted_average", ScalingMethod::weighted_average},
                  {"parallel_shift", ScalingMethod::parallel_shift}},
                 "how the fines below the cut-off are treated, or every size shifted");
        const ScalingMethod sm = s.scaling.method;
        k.when("method = \"scalp\", \"equal_amount\" or \"weighted_average\"",
               sm == ScalingMethod::scalp || sm == ScalingMethod::equal_amount ||
                   sm == ScalingMethod::weighted_average,
               [&](auto& w) {
                   w.required("cutoff", s.scaling.cutoff, Dimension::length, 1e-9, inf, "> 0 m",
                              "smallest size kept");
               });
        k.number("replace_up_to", s.scaling.replace_up_to, Dimension::length, 0.0, inf, ">= 0 m",
                 "equal_amount: the sizes that take over the fines' mass (0: the upper edge of "
                 "the first range above the cut-off)");
        k.number("shift_ratio", s.scaling.shift_ratio, Dimension::none, 0.0, 1e6,
                 "[0, 1e6] (0: from the maximum-size rule)",
                 "parallel_shift: every size divided by it");
        k.number("max_size_ratio", s.max_size_ratio, Dimension::none, 1.0, 1e4, "[1, 1e4]",
                 "the largest particle should not exceed the smallest dimension / this");
    });
    table("material", "the particles' material and contacts", [&](auto& k) {
        k.text("name", m.name, "the material's name (\"wall\" is the walls')");
        k.number("density", m.density, Dimension::density, 1.0, 1e5, "[1, 1e5] kg/m3",
                 "particle density");
        linear_contact_keys(k, m.particle_contact);
        if constexpr (std::decay_t<decltype(k)>::reading) { // the walls' defaults follow
            m.wall_contact = m.particle_contact;
            m.wall_contact.friction = 0.0, m.wall_contact.damp_normal = 0.0;
        }
        k.table("wall",
                "particle–wall contacts (default: the particles', without friction and "
                "normal damping)",
                [&](auto& w) { linear_contact_keys(w, m.wall_contact); });
    });
    table("preparation", "how the specimen is made (docs/specimens.md)",
          [&](auto& k) { preparation_keys(k, s); });
}

/// The gradation of the keys read: its ranges or curve checked (errors through `t`).
Gradation gradation_of(const GradationKeys& in, const TomlReader& t,
                       std::vector<std::string>& notes) {
    const bool normalise = in.normalise;
    if (t.has("ranges") == t.has("curve"))
        t.fail("ranges", "give either ranges = [[coarse, fine, mass %], ...] or curve = [[size, % "
                         "passing], ...], not both and not neither");
    std::vector<SizeRange> ranges;
    if (t.has("ranges")) {
        const auto& rows = in.ranges;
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
        const auto& rows = in.curve;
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
    return Gradation(std::move(ranges), in.within, in.gauss_sigma);
}

} // namespace

engine::LinearParams read_contact(const TomlReader& t, const engine::LinearParams& defaults) {
    KeyReader k(t);
    engine::LinearParams p = defaults;
    linear_contact_keys(k, p); // the method too: the springs directly or by deformability
    return p;
}

PrepareKeys prepare_defaults(const std::string& path) {
    PrepareKeys in;
    PrepareScenario& s = in.scenario;
    s.file = path;
    const std::filesystem::path file(path);
    s.output = (file.parent_path() / (file.stem().string() + "-specimen")).string();
    s.memory_budget = 8.0 * 1073741824.0;
    s.material.particle_contact = engine::LinearParams::from_modulus(1e8, 1.5, 0.5);
    s.material.wall_contact = s.material.particle_contact;
    s.material.wall_contact.friction = 0.0;
    return in;
}

PrepareScenario read_prepare_scenario(const std::string& path,
                                      const std::vector<std::string>& overrides) {
    if (!std::filesystem::exists(path)) throw SetupError(fmt::format("{}: no such file", path));
    PrepareKeys in = prepare_defaults(path);
    auto declare = [&](auto& k) {
        prepare_tables(in, [&](const char* name, const char* title, auto&& keys) {
            k.table(name, title, keys);
        });
        k.external("clumps", clumps_doc);
    };
    const TomlReader t(path, overrides);
    if (t.has("test"))
        throw SetupError(fmt::format("{}: a run scenario ([test]), not a specimen scenario: run "
                                     "it with grainlab run {} (it prepares its specimen first)",
                                     path, path));
    KeyReader::read(t, declare);
    PrepareScenario& s = in.scenario;
    if (s.material.name == "wall")
        t.table("material").fail("name", "\"wall\" is reserved for the walls' material");
    const ContainerKeys& c = in.container;
    s.container = c.shape == ContainerShape::cylinder ? Container::cylinder(c.diameter, c.height)
                                                      : Container::box(c.size);
    s.gradation = gradation_of(in.gradation, t.table("gradation"), s.notes);
    const TomlReader pt = t.table("preparation");
    if (pt.has("emin") != pt.has("emax"))
        pt.fail(pt.has("emin") ? "emax" : "emin", "emin and emax come together");
    s.clumps = read_clump_scenario(t.table("clumps"), path);
    return std::move(s);
}

std::string prepare_key_reference() {
    PrepareKeys in = prepare_defaults("<scenario>.toml");
    in.scenario.output = "<scenario>-specimen";
    std::string out;
    auto table = [&](const char* name, const char* title, auto&& keys) {
        KeyReference r(name, fmt::format("`[{}]` of a preparation scenario: {}", name, title));
        keys(r);
        out += "\n" + r.text();
    };
    prepare_tables(in, table);
    return out + "\n" + clump_key_reference();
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
