// Each particle's pairs within a subset of the Verlet list, for passes that gather per particle.
#include "neighbour/PairIncidence.hpp"

#include <omp.h>

#include <algorithm>

namespace pendular::neighbour {

namespace {
std::size_t blockStart(std::size_t n, int t, int threads) {
    return n * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads);
}
}  // namespace

void PairIncidence::build(const VerletList& list, std::span<const std::uint32_t> slots,
                          int threads) {
    const std::size_t n = list.offsets().empty() ? 0 : list.offsets().size() - 1;
    const std::size_t ns = slots.size();
    const auto rows = list.pairRows();
    const auto nb = list.neighbours();
    threads = std::max(1, threads);
    rowStart_.resize(n + 1);
    columnStart_.assign(n + 2, 0);
    columns_.resize(ns);
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
        const int t = threads > 1 ? omp_get_thread_num() : 0;
        const std::size_t p0 = blockStart(n, t, threads), p1 = blockStart(n, t + 1, threads);
        // Row starts: the first subset entry whose row is at least p.
        std::size_t a = static_cast<std::size_t>(
            std::lower_bound(slots.begin(), slots.end(), p0,
                             [&](std::uint32_t k, std::size_t q) { return rows[k] < q; }) -
            slots.begin());
        for (std::size_t q = p0; q < p1; ++q) {
            while (a < ns && rows[slots[a]] < q) ++a;
            rowStart_[q] = static_cast<std::uint32_t>(a);
        }
        if (p1 == n) rowStart_[n] = static_cast<std::uint32_t>(ns);
    }
    // Columns by counting sort over the subset (its size, not the list's): stable, so each
    // particle's entries stay ascending.
    for (std::size_t e = 0; e < ns; ++e) ++columnStart_[nb[slots[e]] + 2];
    for (std::size_t q = 0; q < n; ++q) columnStart_[q + 2] += columnStart_[q + 1];
    for (std::size_t e = 0; e < ns; ++e)
        columns_[columnStart_[nb[slots[e]] + 1]++] = static_cast<std::uint32_t>(e);
    columnStart_.pop_back();
}

}  // namespace pendular::neighbour
