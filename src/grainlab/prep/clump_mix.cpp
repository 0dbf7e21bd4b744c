#include "grainlab/prep/clump_mix.hpp"

#include "grainlab/base/errors.hpp"
#include "grainlab/shapes/union_properties.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace grainlab::prep {

namespace {
double equivalent_diameter(double volume) {
    return std::cbrt(6.0 * volume / std::numbers::pi);
}
} // namespace

shapes::ClumpGeometry scaled(const shapes::ClumpGeometry& g, double s) {
    shapes::ClumpGeometry out = g;
    for (auto& c : out.centre) c = s * c;
    for (double& r : out.radius) r *= s;
    out.volume *= s * s * s;
    out.inertia_per_density = (s * s * s * s * s) * g.inertia_per_density;
    return out;
}

double bounding_radius(const shapes::ClumpGeometry& g) {
    double r = 0.0;
    for (std::size_t k = 0; k < g.centre.size(); ++k)
        r = std::max(r, math::norm(g.centre[k]) + g.radius[k]);
    return r;
}

ClumpTemplate make_template(const std::string& name, shapes::TriangleMesh surface,
                            const shapes::FillSettings& fill, double fraction,
                            const std::string& where) {
    shapes::validate_solid(surface, where);
    shapes::validate(fill, where);
    const shapes::FilledShape f = shapes::fill_with_spheres(surface, fill);
    const shapes::ClumpGeometry g = shapes::clump_geometry(f.centre, f.radius);
    ClumpTemplate t;
    t.name = name;
    t.unit = scaled(g, 1.0 / equivalent_diameter(g.volume));
    t.fraction = fraction;
    t.fidelity = f.fidelity;
    return t;
}

GrainRecipe grain_recipe(const ClumpMix& mix, double d, math::Random& rng,
                         const std::string& where) {
    GrainRecipe r;
    r.d = d;
    for (const ShapeClass& c : mix.classes) {
        if (d < c.d_lo || d >= c.d_hi) continue;
        r.shape_class = &c;
        r.draw = shapes::draw_grain(c.stats, rng, where);
        return r;
    }
    if (mix.templates.empty())
        throw SetupError(
            fmt::format("{}: no shape class covers the size {:.4g} mm and there are no templates",
                        where, d * 1e3));
    double total = 0.0;
    for (const ClumpTemplate& t : mix.templates) total += t.fraction;
    double u = rng.uniform() * total;
    r.from_template = &mix.templates.back();
    for (const ClumpTemplate& t : mix.templates) {
        if (u < t.fraction) {
            r.from_template = &t;
            break;
        }
        u -= t.fraction;
    }
    return r;
}

shapes::ClumpGeometry build_grain(const GrainRecipe& r) {
    if (r.from_template) return scaled(r.from_template->unit, r.d);
    shapes::FillSettings fill = r.shape_class->fill;
    fill.distance = shapes::distance_for_angularity(r.draw.angularity);
    const shapes::FilledShape f =
        shapes::fill_with_spheres(shapes::make_polyhedron(r.draw.shape), fill, false);
    // A coarser octree than for templates: every grain is its own shape.
    const shapes::ClumpGeometry g = shapes::clump_geometry(f.centre, f.radius, 128);
    return scaled(g, r.d / equivalent_diameter(g.volume));
}

math::Quat random_orientation(math::Random& rng) {
    const double u1 = rng.uniform(), u2 = 2 * std::numbers::pi * rng.uniform(),
                 u3 = 2 * std::numbers::pi * rng.uniform();
    const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
    return math::normalized(
        {a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3)});
}

} // namespace grainlab::prep
