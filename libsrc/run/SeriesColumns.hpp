// The series columns of shear runs and static beds, each defined once.
#pragma once

#include <vector>

#include "run/RunSample.hpp"
#include "run/SeriesLayout.hpp"
#include "run/Transport.hpp"

namespace pendular::run {

/// Every column that a run may write (name, unit, description, value) is defined once in
/// SeriesColumns.cpp; the two layouts below pick theirs, in the order of the files. Units and
/// descriptions follow the transported quantity ("conductive liquid flux, y", m/s; heat: W/m^2).
class SeriesColumns {
public:
    using Layout = SeriesLayout<RunSample>;

    /// A shear run's columns (two more with bridge forces).
    static Layout shearFlow(const Transport::Quantity& quantity, bool bridgeForces);
    /// A static bed's columns.
    static Layout staticBed(const Transport::Quantity& quantity);
    /// The named columns (names from run/RunKeys.hpp, the balance column as keys::balanceRelError)
    /// in the given order; std::logic_error for a name that is not defined.
    static Layout of(const std::vector<const char*>& names, const Transport::Quantity& quantity);
};

}  // namespace pendular::run
