// Per-atom copy of the pair state of pendular/liquid: the partners of each atom and the state
// of their pairs, so that bridges migrate with atoms and go into restart files.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace pendular::lammps {

/// Up to `capacity` partners per atom, each its partner's atom ID (tag) and the pair's state:
/// V_b [m³], the share n of V_b that goes to the partner of the lower tag at rupture, and the
/// flags hasBridge and transferContact. Both atoms of a pair hold the same entry, so a pair
/// whose atoms are owned by two ranks is known to both. Only pairs that carry transfer state
/// (a bridge or touching films) have entries. Entries are indexed like LAMMPS's per-atom arrays
/// (grow, copy, pack for exchange and restart), in the way fix neigh/history keeps its partners.
class AtomBridges {
public:
    struct Entry {
        double partner = 0.0;       ///< the partner's tag (exact in a double up to 2^53)
        double bridgeVolume = 0.0;  ///< V_b [m³]
        double lowerShare = 0.5;    ///< share of V_b of the lower-tag atom at rupture
        double flags = 0.0;         ///< 1: hasBridge, 2: transferContact (sum)
    };
    static constexpr int valuesPerEntry = 4;

    explicit AtomBridges(int capacity);

    int capacity() const { return capacity_; }
    /// Makes room for atoms [0, n) (LAMMPS's nmax); new atoms have no partners.
    void grow(int n);
    void clear(int atom) { count_[static_cast<std::size_t>(atom)] = 0; }
    void copy(int from, int to);
    /// Appends an entry; false if the atom already has `capacity` entries.
    bool add(int atom, const Entry& e);
    int count(int atom) const { return count_[static_cast<std::size_t>(atom)]; }
    std::span<Entry> entries(int atom);
    /// Removes entry k of an atom (the last one takes its place).
    void remove(int atom, int k);

    /// Doubles pack() writes for an atom: 1 + valuesPerEntry per entry.
    int packedSize(int atom) const { return 1 + valuesPerEntry * count(atom); }
    int maxPackedSize() const { return 1 + valuesPerEntry * capacity_; }
    /// Writes the atom's entries to buf; returns the doubles written.
    int pack(int atom, double* buf) const;
    /// Reads what pack() wrote into the atom's entries; returns the doubles read, or -1 if the
    /// buffer holds more entries than the capacity.
    int unpack(int atom, const double* buf);

private:
    int capacity_;
    std::vector<int> count_;
    std::vector<Entry> entries_;  // capacity_ per atom
};

}  // namespace pendular::lammps
