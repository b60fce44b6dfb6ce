// Per-atom copy of the pair state of pendular/liquid.
#include "lammps/AtomBridges.hpp"

#include <stdexcept>

namespace pendular::lammps {

AtomBridges::AtomBridges(int capacity) : capacity_(capacity) {
    if (capacity < 1) throw std::invalid_argument("AtomBridges: capacity must be positive");
}

void AtomBridges::grow(int n) {
    const auto size = static_cast<std::size_t>(n);
    if (size <= count_.size()) return;
    count_.resize(size, 0);
    entries_.resize(size * static_cast<std::size_t>(capacity_));
}

std::span<AtomBridges::Entry> AtomBridges::entries(int atom) {
    const auto a = static_cast<std::size_t>(atom);
    return {entries_.data() + a * static_cast<std::size_t>(capacity_),
            static_cast<std::size_t>(count_[a])};
}

void AtomBridges::copy(int from, int to) {
    const auto f = static_cast<std::size_t>(from), t = static_cast<std::size_t>(to);
    const auto cap = static_cast<std::size_t>(capacity_);
    count_[t] = count_[f];
    for (std::size_t k = 0; k < static_cast<std::size_t>(count_[f]); ++k)
        entries_[t * cap + k] = entries_[f * cap + k];
}

bool AtomBridges::add(int atom, const Entry& e) {
    const auto a = static_cast<std::size_t>(atom);
    if (count_[a] >= capacity_) return false;
    entries_[a * static_cast<std::size_t>(capacity_) + static_cast<std::size_t>(count_[a]++)] = e;
    return true;
}

void AtomBridges::remove(int atom, int k) {
    auto e = entries(atom);
    e[static_cast<std::size_t>(k)] = e.back();
    --count_[static_cast<std::size_t>(atom)];
}

int AtomBridges::pack(int atom, double* buf) const {
    const auto a = static_cast<std::size_t>(atom);
    const int n = count_[a];
    buf[0] = n;
    const Entry* e = entries_.data() + a * static_cast<std::size_t>(capacity_);
    for (int k = 0; k < n; ++k) {
        double* b = buf + 1 + valuesPerEntry * k;
        b[0] = e[k].partner;
        b[1] = e[k].bridgeVolume;
        b[2] = e[k].lowerShare;
        b[3] = e[k].flags;
    }
    return 1 + valuesPerEntry * n;
}

int AtomBridges::unpack(int atom, const double* buf) {
    const int n = static_cast<int>(buf[0]);
    if (n < 0 || n > capacity_) return -1;
    const auto a = static_cast<std::size_t>(atom);
    count_[a] = n;
    Entry* e = entries_.data() + a * static_cast<std::size_t>(capacity_);
    for (int k = 0; k < n; ++k) {
        const double* b = buf + 1 + valuesPerEntry * k;
        e[k] = {b[0], b[1], b[2], b[3]};
    }
    return 1 + valuesPerEntry * n;
}

}  // namespace pendular::lammps
