// The reservoirs of pendular's LAMMPS fixes: regions whose atoms are held at a value, and the
// books of what holding them put in and took out.
#pragma once

#include <mpi.h>

#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace pendular::lammps {

/// Two regions (by ID, either may be absent): atoms of the group in the high region are reset
/// to a high value after every step, those in the low region to 0 (liquid: wetRegion at L_i,0
/// and dryRegion at 0; heat: hotRegion at θ = 1 and coldRegion at 0). What a reset adds is
/// booked as injected, what it takes as removed, each weighted (heat: m_i c_p T_ref, so the
/// books are energies). The books are this rank's sums; books() sums them over the ranks. The
/// initial total and the books go into the restart file (rank 0 carries them on).
class Reservoirs {
public:
    struct Books {
        double initial = 0.0, injected = 0.0, removed = 0.0;
    };

    Reservoirs(LAMMPS_NS::LAMMPS* lmp, std::string style) : lmp_(lmp), style_(std::move(style)) {}

    void setHigh(const std::string& keyword, const std::string& region);
    void setLow(const std::string& keyword, const std::string& region);
    /// The index of region id, error->all naming the keyword unless it exists; -1 for no id.
    int regionIndex(const std::string& keyword, const std::string& id) const;
    /// Finds the regions again (LAMMPS's init(): regions may have been redefined).
    void init();
    int high() const { return high_; }
    int low() const { return low_; }

    /// Whether owned atom i lies in the region (its position mapped into the periodic box).
    bool inRegion(int region, int i) const;
    /// Resets the group's owned atoms in the regions: value[i] = highValue(i) in the high one,
    /// 0 in the low one (an atom in both ends at 0), booking weight(i) times each change. Each
    /// atom is mapped into the box once and matched against both regions (inRegion's test).
    void apply(double* value, int groupbit, const std::function<double(int)>& highValue,
               const std::function<double(int)>& weight);
    /// Whether owned atom i of the group was in the low region at the last apply() (the
    /// positions since unchanged: the same step); false for atoms outside the group.
    bool wasInLow(int i) const { return (where_[static_cast<std::size_t>(i)] & lowBit) != 0; }
    /// Books an amount taken out otherwise (liquid: a bridge emptied in the dry region).
    void bookRemoved(double amount) { removed_ += amount; }

    /// Sets the initial total once (the first setup); later calls keep it.
    void start(double total);
    /// The books over all ranks (collective).
    Books books() const;
    /// The global restart record (collective; rank 0 writes) and its reading.
    void writeRestart(FILE* fp) const;
    void readRestart(const char* buf);

private:
    /// The position of owned atom i mapped into the periodic box.
    void inBox(int i, double* p) const;

    LAMMPS_NS::LAMMPS* lmp_;
    std::string style_;
    std::string highKeyword_, highId_, lowKeyword_, lowId_;
    int high_ = -1, low_ = -1;
    double injected_ = 0.0, removed_ = 0.0, initial_ = 0.0;
    bool started_ = false;
    // Per owned atom at the last apply(): highBit, lowBit (the regions it lies in).
    static constexpr std::uint8_t highBit = 1, lowBit = 2;
    std::vector<std::uint8_t> where_;
};

}  // namespace pendular::lammps
