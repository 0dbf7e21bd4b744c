#pragma once
// The [clumps] table of a `grainlab prepare` scenario (docs/clumps.md): which sizes are clumps,
// their templates (STL surfaces or polyhedra, mixed by volume fraction) and shape classes
// (statistics per size range). Everything is read and checked first; the templates are built
// (filled with pebbles) by build_clump_mix, which takes seconds, not minutes.

#include "grainlab/io/toml_reader.hpp"
#include "grainlab/prep/clump_mix.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace grainlab::io {

struct TemplateSpec {
    std::string name;
    std::string stl;   ///< path (resolved against the scenario's folder), or empty
    double unit = 1.0; ///< of the STL's coordinates [m]
    std::optional<shapes::PolyhedronSpec> polyhedron;
    double fraction = 1.0;
    shapes::FillSettings fill;
};

struct ClumpScenario {
    double from_size = 0.0;
    bool delete_overlapped_spheres = false;
    std::vector<TemplateSpec> templates;
    std::vector<prep::ShapeClass> classes;
    bool active() const { return !templates.empty() || !classes.empty(); }
};

/// Reads the [clumps] table (absent: inactive). `scenario` is the file's path.
ClumpScenario read_clump_scenario(const TomlReader& t, const std::string& scenario);
/// The Markdown reference of the [clumps] keys (docs/scenario-keys.md).
std::string clump_key_reference();

/// Builds the templates; `say` receives one line per template with its fidelity.
prep::ClumpMix build_clump_mix(const ClumpScenario& s,
                               const std::function<void(const std::string&)>& say);
/// What a dry run does instead: reads each template's STL and checks it (closed, not
/// intersecting itself), without filling it with pebbles (which takes a time proportional to its
/// triangles); `say` receives one line per template.
void check_clump_shapes(const ClumpScenario& s, const std::function<void(const std::string&)>& say);

} // namespace grainlab::io
