#include "grainlab/engine/hierarchical_grid.hpp"

#include "grainlab/base/errors.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace grainlab::engine {

void HierarchicalGrid::build(std::span<const Vec3> pos, std::span<const double> radius,
                             double skin) {
    const std::size_t n = pos.size();
    double rmin = std::numeric_limits<double>::infinity(), rmax = 0.0;
    Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity()};
    Vec3 hi = -lo;
    for (std::size_t i = 0; i < n; ++i) {
        rmin = std::min(rmin, radius[i]);
        rmax = std::max(rmax, radius[i]);
        lo = {std::min(lo.x, pos[i].x), std::min(lo.y, pos[i].y), std::min(lo.z, pos[i].z)};
        hi = {std::max(hi.x, pos[i].x), std::max(hi.y, pos[i].y), std::max(hi.z, pos[i].z)};
    }
    if (n == 0) rmin = rmax = 1.0, lo = hi = {};
    lo_ = lo;
    skin_ = skin;

    // Levels from the coarsest (largest extent) down by halving while the cells still hold the
    // smallest particles' extent, and while a level's cells stay within what memory can hold: a
    // size far below the others then shares a coarser level (correct, only slower), and a span
    // far beyond the particles' size is refused instead of exhausting the memory.
    const Vec3 span = hi - lo;
    auto count = [&](double cell) {
        return (std::floor(span.x / cell) + 1.0) * (std::floor(span.y / cell) + 1.0) *
               (std::floor(span.z / cell) + 1.0);
    };
    const double max_cells = std::max(67108864.0, 128.0 * static_cast<double>(n));
    std::vector<double> cells{2.0 * rmax + skin};
    if (!(count(cells[0]) <= max_cells))
        throw SimulationError(fmt::format(
            "contact detection: the particles span {:.3g} × {:.3g} × {:.3g} m, {:.3g} cells of "
            "their largest extent ({:.3g} m), beyond the {:.3g} memory allows; a particle has "
            "left the others, or the sizes are out of proportion to the domain",
            span.x, span.y, span.z, count(cells[0]), cells[0], max_cells));
    while (cells.back() * 0.5 >= 2.0 * rmin + skin && cells.size() < 32 &&
           count(cells.back() * 0.5) <= max_cells)
        cells.push_back(cells.back() * 0.5);
    std::reverse(cells.begin(), cells.end());
    levels_.resize(cells.size());
    for (std::size_t l = 0; l < cells.size(); ++l) {
        Level& g = levels_[l];
        g.cell = cells[l];
        g.nx = static_cast<int>((hi.x - lo.x) / g.cell) + 1;
        g.ny = static_cast<int>((hi.y - lo.y) / g.cell) + 1;
        g.nz = static_cast<int>((hi.z - lo.z) / g.cell) + 1;
        g.cell_start.assign(static_cast<std::size_t>(g.nx) * g.ny * g.nz + 1, 0);
    }

    // Counting sort of the particles into their level's cells (stable: index order in a cell).
    level_of_.resize(n);
    cell_of_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double extent = 2.0 * radius[i] + skin;
        std::size_t l = 0;
        while (l + 1 < levels_.size() && levels_[l].cell < extent) ++l;
        Level& g = levels_[l];
        const int cx = cell_coord(pos[i].x, lo_.x, g.cell, g.nx);
        const int cy = cell_coord(pos[i].y, lo_.y, g.cell, g.ny);
        const int cz = cell_coord(pos[i].z, lo_.z, g.cell, g.nz);
        level_of_[i] = static_cast<std::uint8_t>(l);
        cell_of_[i] =
            static_cast<std::uint32_t>((static_cast<std::size_t>(cz) * g.ny + cy) * g.nx + cx);
        ++g.cell_start[cell_of_[i] + 1];
    }
    for (Level& g : levels_) {
        for (std::size_t c = 1; c < g.cell_start.size(); ++c)
            g.cell_start[c] += g.cell_start[c - 1];
        g.members.resize(g.cell_start.back());
    }
    // Second pass: place, using cell_start as a running cursor, then restore it.
    for (std::size_t i = 0; i < n; ++i) {
        Level& g = levels_[level_of_[i]];
        g.members[g.cell_start[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    }
    for (Level& g : levels_) {
        for (std::size_t c = g.cell_start.size() - 1; c > 0; --c)
            g.cell_start[c] = g.cell_start[c - 1];
        g.cell_start[0] = 0;
    }
}

std::size_t HierarchicalGrid::cell_count() const {
    std::size_t c = 0;
    for (const Level& g : levels_) c += g.cell_start.size() - 1;
    return c;
}

std::uint64_t HierarchicalGrid::locality_key(const Vec3& x) const {
    const Level& g = levels_.front();
    const int cx = cell_coord(x.x, lo_.x, g.cell, g.nx);
    const int cy = cell_coord(x.y, lo_.y, g.cell, g.ny);
    const int cz = cell_coord(x.z, lo_.z, g.cell, g.nz);
    return (static_cast<std::uint64_t>(cz) * g.ny + cy) * g.nx + cx;
}

} // namespace grainlab::engine
