// The pairs of a fix's group in LAMMPS's pair-style neighbour list.
#include "lammps/PairListView.hpp"

namespace pendular::lammps {

void PairListView::finish() {
    slots_.first = first_;
    slots_.second = second_;
    slots_.threads = 1;
    ++revision_;
}

}  // namespace pendular::lammps
