// The rows of a half Verlet list split into one block per thread, with race-free force buffers.
#include "solver/RowBlocks.hpp"

#include <algorithm>

namespace pendular::solver {

bool RowBlocks::sync(const neighbour::VerletList& list, int threads) {
    const auto off = list.offsets();
    const std::size_t n = off.empty() ? 0 : off.size() - 1;
    if (list.revision() == revision_ && threads == threads_ &&
        rowStart_.size() == static_cast<std::size_t>(threads) + 1)
        return false;
    const auto nb = list.neighbours();
    const std::size_t np = list.pairCount();
    rowStart_.assign(static_cast<std::size_t>(threads) + 1, n);
    rowStart_[0] = 0;
    for (int t = 1; t < threads && n > 0; ++t) {
        const auto target = static_cast<std::uint32_t>(np * static_cast<std::size_t>(t) /
                                                       static_cast<std::size_t>(threads));
        const auto it = std::lower_bound(off.begin(), off.end() - 1, target);
        rowStart_[static_cast<std::size_t>(t)] = std::max(
            rowStart_[static_cast<std::size_t>(t) - 1], static_cast<std::size_t>(it - off.begin()));
    }
    pairStart_.resize(rowStart_.size());
    for (std::size_t t = 0; t < rowStart_.size(); ++t)
        pairStart_[t] = n > 0 ? off[rowStart_[t]] : 0;
    foreign_.assign(n, 0);
    for (int s = 0; s + 1 < threads; ++s) {
        const std::size_t end = rowStart_[static_cast<std::size_t>(s) + 1];
        for (std::size_t i = rowStart_[static_cast<std::size_t>(s)]; i < end; ++i)
            for (std::uint32_t k = off[i]; k < off[i + 1]; ++k)
                if (nb[k] >= end) foreign_[nb[k]] = 1;
    }
    foreignList_.clear();
    for (std::size_t i = 0; i < n; ++i)
        if (foreign_[i]) foreignList_.push_back(static_cast<std::uint32_t>(i));
    // Buffer t spans the particles after block t, but only the foreign ones are used: those
    // entries are zeroed, the others never written. (Vec3 leaves its elements uninitialised, and
    // a new buffer is a fresh allocation: pages never written do not add to the resident set,
    // about 2.4 MB at N = 10⁵ on 2 threads.)
    bufferF_.resize(static_cast<std::size_t>(threads));
    bufferT_.resize(static_cast<std::size_t>(threads));
    for (std::size_t t = 0; t < static_cast<std::size_t>(threads); ++t) {
        const std::size_t end = rowStart_[t + 1];
        const auto first = std::lower_bound(foreignList_.begin(), foreignList_.end(), end);
        for (auto* buffer : {&bufferF_[t], &bufferT_[t]}) {
            if (buffer->capacity() < n - end) std::vector<Vec3>().swap(*buffer);
            buffer->resize(n - end);
            for (auto it = first; it != foreignList_.end(); ++it) (*buffer)[*it - end].setZero();
        }
    }
    revision_ = list.revision();
    threads_ = threads;
    return true;
}

}  // namespace pendular::solver
