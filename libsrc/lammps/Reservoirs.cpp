// The reservoirs of pendular's LAMMPS fixes and their books.
#include "lammps/Reservoirs.hpp"

// clang-format off
#include "lammps/LammpsFmt.hpp"  // before any LAMMPS header
#include <atom.h>
#include <comm.h>
#include <domain.h>
#include <error.h>
#include <lammps.h>
#include <region.h>
// clang-format on

namespace pendular::lammps {

void Reservoirs::setHigh(const std::string& keyword, const std::string& region) {
    highKeyword_ = keyword;
    highId_ = region;
    high_ = regionIndex(keyword, region);
}

void Reservoirs::setLow(const std::string& keyword, const std::string& region) {
    lowKeyword_ = keyword;
    lowId_ = region;
    low_ = regionIndex(keyword, region);
}

int Reservoirs::regionIndex(const std::string& keyword, const std::string& id) const {
    if (id.empty()) return -1;
    const int r = lmp_->domain->find_region(id);
    if (r < 0)
        lmp_->error->all(FLERR, style_ + ": " + keyword + " " + id + ": region " + id +
                                    " does not exist (define it first)");
    return r;
}

void Reservoirs::init() {
    high_ = regionIndex(highKeyword_, highId_);
    low_ = regionIndex(lowKeyword_, lowId_);
}

void Reservoirs::inBox(int i, double* p) const {
    // Regions see the atom in the box: between re-neighbourings an owned atom may have left it
    // through a periodic face (its image inside is where the region must find it).
    for (int c = 0; c < 3; ++c) p[c] = lmp_->atom->x[i][c];
    lmp_->domain->remap(p);
}

bool Reservoirs::inRegion(int region, int i) const {
    double p[3];
    inBox(i, p);
    return lmp_->domain->regions[region]->match(p[0], p[1], p[2]);
}

void Reservoirs::apply(double* value, int groupbit, const std::function<double(int)>& highValue,
                       const std::function<double(int)>& weight) {
    const int nlocal = lmp_->atom->nlocal;
    const int* mask = lmp_->atom->mask;
    LAMMPS_NS::Region* const* regions = lmp_->domain->regions;
    LAMMPS_NS::Region* highRegion = high_ >= 0 ? regions[high_] : nullptr;
    LAMMPS_NS::Region* lowRegion = low_ >= 0 ? regions[low_] : nullptr;
    where_.assign(static_cast<std::size_t>(nlocal), 0);
    if (!highRegion && !lowRegion) return;
    if (highRegion) highRegion->prematch();
    if (lowRegion) lowRegion->prematch();
    // One mapping into the box per atom (inRegion's), matched against both regions.
    for (int i = 0; i < nlocal; ++i) {
        if (!(mask[i] & groupbit)) continue;
        double p[3];
        inBox(i, p);
        std::uint8_t w = 0;
        if (highRegion && highRegion->match(p[0], p[1], p[2])) w |= highBit;
        if (lowRegion && lowRegion->match(p[0], p[1], p[2])) w |= lowBit;
        where_[static_cast<std::size_t>(i)] = w;
    }
    // The step's changes are summed first and then added to the books, as pendular books its
    // layers: adding each atom's change to the running totals loses about one rounding of the
    // totals per atom and step (measured: 7e-12 relative after 25 000 steps of the study's box).
    // The high region's atoms first, then the low one's.
    double injected = 0.0, removed = 0.0;
    auto reset = [&](std::uint8_t bit, bool isHigh) {
        for (int i = 0; i < nlocal; ++i) {
            if (!(where_[static_cast<std::size_t>(i)] & bit)) continue;
            const double target = isHigh ? highValue(i) : 0.0;
            const double change = (target - value[i]) * weight(i);
            if (change > 0.0)
                injected += change;
            else
                removed -= change;
            value[i] = target;
        }
    };
    if (highRegion) reset(highBit, true);
    if (lowRegion) reset(lowBit, false);
    injected_ += injected;
    removed_ += removed;
}

void Reservoirs::start(double total) {
    if (started_) return;
    initial_ = total;
    started_ = true;
}

Reservoirs::Books Reservoirs::books() const {
    double local[2] = {injected_, removed_}, global[2];
    MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, lmp_->world);
    return {initial_, global[0], global[1]};
}

void Reservoirs::writeRestart(FILE* fp) const {
    const Books b = books();  // collective: every rank calls write_restart
    if (lmp_->comm->me != 0) return;
    const double values[4] = {started_ ? 1.0 : 0.0, b.initial, b.injected, b.removed};
    const int size = sizeof(values);
    std::fwrite(&size, sizeof(int), 1, fp);
    std::fwrite(values, sizeof(double), 4, fp);
}

void Reservoirs::readRestart(const char* buf) {
    const auto* values = reinterpret_cast<const double*>(buf);
    started_ = values[0] != 0.0;
    initial_ = values[1];
    // The books are sums over ranks: rank 0 carries what came before.
    const bool first = lmp_->comm->me == 0;
    injected_ = first ? values[2] : 0.0;
    removed_ = first ? values[3] : 0.0;
}

}  // namespace pendular::lammps
