#pragma once
// Broad phase for polydisperse packings: a hierarchical grid (Ogarko & Luding 2012, MercuryDPM's
// HGrid). Level cell sizes double from the smallest particles' extent (diameter + skin) up to the
// largest's; a particle is binned once, in the finest level whose cells contain its extent. A
// particle searches, on its own level and every coarser one, the cells its reach overlaps (its
// radius + skin + the largest radius of that level: at most 27 cells, 8 on coarse levels), so each
// pair is found exactly once — by the particle of the finer level, or by the lower array index on a
// shared level — and the cost per particle stays bounded by 27 × levels, whatever the size ratio.

#include "grainlab/math/vec3.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace grainlab::engine {

using math::Vec3;

class HierarchicalGrid {
  public:
    /// Bins all particles. Cell sizes follow from the radii and the skin; the grid covers the
    /// particles' bounding box. Reuses its buffers (no allocation once sizes have settled).
    void build(std::span<const Vec3> pos, std::span<const double> radius, double skin);

    /// Calls f(j) for every particle j that may lie within skin of particle i (centre x, radius
    /// r) and whose pair with i is owned by i. Order is deterministic (level, cell, index).
    template <class F>
    void for_each_candidate(std::uint32_t i, const Vec3& x, double r, F&& f) const;

    int level_count() const { return static_cast<int>(levels_.size()); }
    double cell_size(int level) const { return levels_[level].cell; }
    std::size_t cell_count() const;
    /// A key that orders particles along the finest grid (z, then y, then x) for locality.
    std::uint64_t locality_key(const Vec3& x) const;

  private:
    struct Level {
        double cell = 0.0;
        int nx = 0, ny = 0, nz = 0;
        std::vector<std::uint32_t> cell_start; ///< nx·ny·nz + 1
        std::vector<std::uint32_t> members;    ///< particle indices grouped by cell
    };
    int cell_coord(double x, double lo, double cell, int n) const {
        int c = static_cast<int>((x - lo) / cell);
        return c < 0 ? 0 : (c >= n ? n - 1 : c);
    }
    Vec3 lo_{};
    double skin_ = 0.0;
    std::vector<Level> levels_;
    std::vector<std::uint8_t> level_of_;
    std::vector<std::uint32_t> cell_of_; ///< scratch: cell index within the particle's level
};

template <class F>
void HierarchicalGrid::for_each_candidate(std::uint32_t i, const Vec3& x, double r, F&& f) const {
    const int own = level_of_[i];
    for (int l = own; l < static_cast<int>(levels_.size()); ++l) {
        const Level& g = levels_[l];
        if (g.members.empty()) continue; // a size octave no particle falls in
        // Particles of this level have radius ≤ (cell − skin)/2.
        const double reach = r + 0.5 * (g.cell + skin_);
        const int x0 = cell_coord(x.x - reach, lo_.x, g.cell, g.nx);
        const int x1 = cell_coord(x.x + reach, lo_.x, g.cell, g.nx);
        const int y0 = cell_coord(x.y - reach, lo_.y, g.cell, g.ny);
        const int y1 = cell_coord(x.y + reach, lo_.y, g.cell, g.ny);
        const int z0 = cell_coord(x.z - reach, lo_.z, g.cell, g.nz);
        const int z1 = cell_coord(x.z + reach, lo_.z, g.cell, g.nz);
        for (int z = z0; z <= z1; ++z)
            for (int y = y0; y <= y1; ++y) {
                const std::size_t row = (static_cast<std::size_t>(z) * g.ny + y) * g.nx;
                for (std::uint32_t k = g.cell_start[row + x0]; k < g.cell_start[row + x1 + 1];
                     ++k) {
                    const std::uint32_t j = g.members[k];
                    if (l == own && j <= i) continue;
                    f(j);
                }
            }
    }
}

} // namespace grainlab::engine
