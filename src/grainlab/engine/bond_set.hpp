#pragma once
// A World's bonds (bonds.hpp) and the cracks their failures leave: installing them on the contact
// lists, and gathering the cracks each thread finds during a force evaluation into one list in
// row order, so that it does not depend on the number of threads.

#include "grainlab/engine/bonds.hpp"
#include "grainlab/engine/contacts.hpp"
#include "grainlab/engine/scene.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace grainlab::engine {

class BondSet {
  public:
    /// Bonds every listed pair of particles (and every particle–wall contact) of materials `a`
    /// and `b` (either order; an empty name matches every material) whose model is a bond model
    /// and whose surfaces are at most `gap` apart (0 ≤ gap ≤ the skin, else SetupError), free of
    /// force (docs/contact-models.md). Returns how many were made.
    std::size_t install(const Scene& s, PairContacts& pairs, WallContacts& walls,
                        const std::string& a, const std::string& b, double gap);

    /// Every bond installed, intact or failed, in the order of installation.
    const std::vector<Bond>& list() const { return bonds_; }
    Bond& operator[](std::uint32_t k) { return bonds_[k]; }
    const Bond& operator[](std::uint32_t k) const { return bonds_[k]; }
    bool empty() const { return bonds_.empty(); }
    std::size_t intact_count() const;
    /// Some bond is a parallel bond.
    bool any_parallel() const { return parallel_; }

    /// Every bond failure so far, in the order they happened.
    const std::vector<Crack>& cracks() const { return cracks_; }
    /// Gives each of `threads` threads its own lists of new cracks for one force evaluation.
    void size_threads(std::size_t threads);
    std::vector<Crack>& pair_cracks(std::size_t thread) { return thread_cracks_[thread]; }
    std::vector<Crack>& wall_cracks(std::size_t thread) { return thread_wall_cracks_[thread]; }
    /// Appends the threads' new cracks in row order (the threads' rows are consecutive):
    /// particle pairs, then walls; empties their lists.
    void collect_cracks();

  private:
    std::vector<Bond> bonds_;
    std::vector<Crack> cracks_;
    std::vector<std::vector<Crack>> thread_cracks_;      ///< one per thread, emptied every step
    std::vector<std::vector<Crack>> thread_wall_cracks_; ///< of particle–wall bonds, likewise
    bool parallel_ = false;

    friend class World; // its checkpoints hold the bonds and cracks
};

} // namespace grainlab::engine
