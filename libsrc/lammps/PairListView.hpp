// The pairs of a fix's group in LAMMPS's pair-style neighbour list, as pendular's pair slots.
#pragma once

// clang-format off
#include "lammps/LammpsFmt.hpp"  // before any LAMMPS header
#include <atom.h>
#include <force.h>
#include <lammps.h>
#include <neigh_list.h>
#include <neighbor.h>
#include <pair.h>
// clang-format on

#include <cstdint>
#include <span>
#include <vector>

#include "transfer/TransferHost.hpp"

namespace pendular::lammps {

/// Every pair of force->pair->list whose atoms are both in a group, once per rank, its lower
/// tag first: transfer::PairSlots for pendular's passes. With newton_pair off every rank lists
/// every pair of its own atoms, so a pair with a ghost is on both ranks; countsPair() picks one
/// of them for sums over ranks. revision() changes whenever the slots do (the passes' caches).
class PairListView {
public:
    /// Rebuilds the slots from the current list; onPair(i, j) is called for each pair in slot
    /// order (i, j the atoms as the list has them), so a fix can align per-pair state.
    template <class OnPair>
    void build(LAMMPS_NS::LAMMPS* lmp, int groupbit, OnPair onPair);

    const transfer::PairSlots& slots() const { return slots_; }
    std::size_t size() const { return first_.size(); }
    std::uint32_t first(std::size_t k) const { return first_[k]; }
    std::uint32_t second(std::size_t k) const { return second_[k]; }
    std::uint64_t revision() const { return revision_; }
    /// Marks the slots' state as changed (the passes rebuild what they cached).
    void touch() { ++revision_; }
    /// Whether slot k is counted on this rank when summing over ranks: its lower-tag atom is
    /// owned (both atoms owned, or only the lower one).
    bool countsPair(std::size_t k, int nlocal) const {
        return static_cast<int>(first_[k]) < nlocal;
    }
    /// The slots of atom a (as first or second) in ascending order, for the nall atoms (owned
    /// and ghosts) the list was built over; the index is made at the first call after a build.
    std::span<const std::uint32_t> slotsOf(std::uint32_t a, std::size_t nall);
    /// Bytes held.
    double memoryUsage() const {
        return sizeof(std::uint32_t) *
               (2.0 * first_.capacity() + atomSlots_.capacity() + atomStart_.capacity());
    }

private:
    void finish();
    void indexAtoms(std::size_t nall);

    std::vector<std::uint32_t> first_, second_;
    // Per atom a: its slots are atomSlots_[atomStart_[a] .. atomStart_[a + 1]) (empty: stale).
    std::vector<std::uint32_t> atomSlots_, atomStart_;
    transfer::PairSlots slots_;
    std::uint64_t revision_ = 0;
};

template <class OnPair>
void PairListView::build(LAMMPS_NS::LAMMPS* lmp, int groupbit, OnPair onPair) {
    first_.clear();
    second_.clear();
    const int* mask = lmp->atom->mask;
    const LAMMPS_NS::tagint* tag = lmp->atom->tag;
    const LAMMPS_NS::NeighList* list = lmp->force->pair ? lmp->force->pair->list : nullptr;
    if (list) {
        for (int ii = 0; ii < list->inum; ++ii) {
            const int i = list->ilist[ii];
            if (!(mask[i] & groupbit)) continue;
            const int* jlist = list->firstneigh[i];
            for (int jj = 0; jj < list->numneigh[i]; ++jj) {
                const int j = jlist[jj] & NEIGHMASK;
                if (!(mask[j] & groupbit) || tag[i] == tag[j]) continue;
                onPair(i, j);
                const bool iLower = tag[i] < tag[j];
                first_.push_back(static_cast<std::uint32_t>(iLower ? i : j));
                second_.push_back(static_cast<std::uint32_t>(iLower ? j : i));
            }
        }
    }
    finish();
}

}  // namespace pendular::lammps
