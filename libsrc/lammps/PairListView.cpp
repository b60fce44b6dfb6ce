// The pairs of a fix's group in LAMMPS's pair-style neighbour list.
#include "lammps/PairListView.hpp"

namespace pendular::lammps {

void PairListView::finish() {
    slots_.first = first_;
    slots_.second = second_;
    slots_.threads = 1;
    atomStart_.clear();
    ++revision_;
}

std::span<const std::uint32_t> PairListView::slotsOf(std::uint32_t a, std::size_t nall) {
    if (atomStart_.size() != nall + 1) indexAtoms(nall);
    return {atomSlots_.data() + atomStart_[a], atomSlots_.data() + atomStart_[a + 1]};
}

void PairListView::indexAtoms(std::size_t nall) {
    // Counting sort of the slots by atom: the slots of each atom come out ascending.
    atomStart_.assign(nall + 1, 0);
    for (std::size_t k = 0; k < first_.size(); ++k) {
        ++atomStart_[first_[k] + 1];
        ++atomStart_[second_[k] + 1];
    }
    for (std::size_t a = 0; a < nall; ++a) atomStart_[a + 1] += atomStart_[a];
    atomSlots_.resize(2 * first_.size());
    std::vector<std::uint32_t> next(atomStart_.begin(), atomStart_.end() - 1);
    for (std::size_t k = 0; k < first_.size(); ++k) {
        atomSlots_[next[first_[k]]++] = static_cast<std::uint32_t>(k);
        atomSlots_[next[second_[k]]++] = static_cast<std::uint32_t>(k);
    }
}

}  // namespace pendular::lammps
