// Each particle's pairs within a subset of the Verlet list, for passes that gather per particle.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "neighbour/VerletList.hpp"

namespace pendular::neighbour {

/// For a subset of the pairs of a VerletList, given as their slots k in ascending order (e.g.
/// the touching pairs, or the bridged ones), which subset entries each particle belongs to:
/// as the first particle i, the contiguous entries [rowBegin(p), rowEnd(p)) (the subset is in
/// list order, and the list in rows of i); as the second particle j, the entries column(p),
/// ascending (taken from the list's transposed index). A pass that computes one value per
/// subset entry can then update every particle by gathering its entries in this fixed order:
/// no two threads write the same particle and the result does not depend on the thread count.
class PairIncidence {
public:
    /// Builds the incidences of the subset on threads OpenMP threads (call outside a parallel
    /// region). slots must be ascending and valid for list.
    void build(const VerletList& list, std::span<const std::uint32_t> slots, int threads);

    std::uint32_t rowBegin(std::size_t p) const { return rowStart_[p]; }
    std::uint32_t rowEnd(std::size_t p) const { return rowStart_[p + 1]; }
    std::span<const std::uint32_t> column(std::size_t p) const {
        return {columns_.data() + columnStart_[p], columnStart_[p + 1] - columnStart_[p]};
    }

private:
    std::vector<std::uint32_t> rowStart_, columnStart_, columns_;
};

}  // namespace pendular::neighbour
