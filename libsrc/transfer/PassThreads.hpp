// How many OpenMP threads a transfer pass over a set of pairs uses.
#pragma once

#include <algorithm>
#include <cstddef>

namespace pendular::transfer {

/// One thread per minPairsPerThread pairs of the pass (at least one, at most the list's
/// threads). With few pairs per thread, starting the threads and moving the films',
/// temperatures' and histories' cache lines between the cores cost more than the work: C at
/// φ = 0.5 (4 300 candidates) on 2 threads spent 168 µs per step in the liquid pass with a
/// parallel classification and 137 µs with a serial one; with 14 300 candidates (φ = 0.64) the
/// parallel one is faster (C 363 against 407 µs, B2 159 against 241 µs; docs/performance.md).
/// Tests set it to 1 to run the parallel path on small systems.
struct PassThreads {
    std::size_t minPairsPerThread = 5000;

    int forPairs(int listThreads, std::size_t pairs) const {
        const std::size_t per = std::max<std::size_t>(1, minPairsPerThread);
        return std::max(
            1, std::min(listThreads, static_cast<int>(std::min<std::size_t>(pairs / per, 1024))));
    }
};

}  // namespace pendular::transfer
