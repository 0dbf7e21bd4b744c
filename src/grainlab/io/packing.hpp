#pragma once
// Sphere packings as text, one sphere per line: `x y z r` in metres, '#' starts a comment line.
// Gzip-compressed files (*.gz) are read transparently. The benchmark packings' first comment
// gives the box: `# x y z r (m); box 0 LX 0 LY 0 LZ; N …`.

#include "grainlab/math/vec3.hpp"

#include <optional>
#include <string>
#include <vector>

namespace grainlab::io {

struct Sphere {
    math::Vec3 centre;
    double radius;
};

struct Packing {
    std::vector<Sphere> spheres;
    /// The box of a `box x0 x1 y0 y1 z0 z1` comment, if the file has one.
    std::optional<std::pair<math::Vec3, math::Vec3>> box;
};

/// Reads a packing; throws std::runtime_error naming the file and line on malformed input.
Packing read_packing(const std::string& path);

/// Writes a packing atomically as read_packing reads it, gzip-compressed when `path` ends in
/// ".gz": the first line `# x y z r (m); box …; N …; ` and `origin` (how it was made), then one
/// sphere a line, 13 significant digits.
void write_packing(const std::string& path, const Packing& packing, const std::string& origin);

} // namespace grainlab::io
