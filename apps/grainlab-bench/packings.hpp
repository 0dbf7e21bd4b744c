#pragma once
// Set-ups measured by grainlab-bench.

#include "grainlab/engine/world.hpp"
#include "grainlab/io/packing.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace grainlab::bench {

/// The dense-packing problem of the peer comparison (docs/performance.md): five plane walls,
/// linear spring with absolute normal dashpot, friction 0.5, gravity, fixed Δt = 6e-6 s.
/// The peer benchmark's set-up; `model` names the contact model between the spheres (linear as
/// the peers ran it, or rrlinear, hertz, linearcbond, linearpbond with stiffnesses that keep the
/// same step stable), to measure each model's cost per contact.
/// `pebbles` > 1 makes clumps of that many pebbles out of the packing (see group_into_clumps).
/// `facet_grid` > 0 makes the five walls facet meshes of facet_grid² squares (two facets each),
/// to measure facet walls against planes and against their facet count.
void setup_dense_packing(engine::World& world, const io::Packing& packing,
                         const std::string& model = "linear", int pebbles = 0, int facet_grid = 0);

/// Groups spheres of the packing into chains of `pebbles` neighbours that do not touch (a gap
/// below `reach`), so that a clump of them excludes only pairs that carry no force: the same
/// spheres with and without clumps then differ by the clumps' own cost. Returns the groups
/// (indices into the packing); spheres left over stay free.
std::vector<std::vector<std::size_t>> group_into_clumps(const io::Packing& packing, int pebbles,
                                                        double reach);

/// A random, non-overlapping packing of `count` spheres with radii from r_min to ratio·r_min,
/// equal solid volume per octave of size, at a solid fraction of about 0.35 (random sequential
/// addition, largest first). For measuring the cost of contact detection against size ratio.
io::Packing polydisperse_packing(std::size_t count, double ratio, std::uint64_t seed);

/// The benchmark's packing (docs/performance.md), made from nothing: `count` spheres of radii
/// uniform in 2–3 mm added at random to a column of the bed's footprint (0.252 m square for
/// 80,000, scaled with the cube root of the count), then settled under gravity in the
/// benchmark's own set-up (setup_dense_packing) until their mean speed is below 1 mm/s. The
/// box's top is the highest sphere's. The same count and seed give the same packing, bit for
/// bit, on any machine and thread count. `progress` gets a line every 2,000 steps.
io::Packing settled_packing(std::size_t count, std::uint64_t seed,
                            const std::function<void(const std::string&)>& progress = {});

} // namespace grainlab::bench
