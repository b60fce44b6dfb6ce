// The per-step heat conduction pass over the neighbour list (docs/physics.md §5): pendular's
// host of it (BoxHost), and the pass's instantiations for that host.
#include "transfer/heat/HeatTransfer.hpp"

#include <cmath>

#include "core/CompensatedSum.hpp"
#include "transfer/BoxHost.hpp"
#include "transfer/heat/HeatTransferImpl.hpp"

namespace pendular::transfer {

template <class Model>
void HeatTransfer::apply(const Model& model, core::Particles& p, const core::LeesEdwardsBox& box,
                         const neighbour::VerletList& list, double dt,
                         const neighbour::NearPairs* near) {
    if (list.offsets().size() != p.size() + 1)
        throw std::logic_error("HeatTransfer: neighbour list not built for these particles");
    apply(model, BoxHost(box), BoxHost::heatView(p), BoxHost::slots(list), dt, near);
}

void HeatTransfer::apply(const HeatModel& model, core::Particles& p,
                         const core::LeesEdwardsBox& box, const neighbour::VerletList& list,
                         double dt, const neighbour::NearPairs* near) {
    std::visit([&](const auto& m) { apply(m, p, box, list, dt, near); }, model);
}

double HeatTransfer::thermalEnergy(const core::Particles& p, double heatCapacity,
                                   double referenceTemperature) {
    core::CompensatedSum sum;
    const auto& theta = p.temperature();
    const auto& m = p.mass();
    for (std::size_t i = 0; i < p.size(); ++i)
        sum.add(m[i] * heatCapacity * theta[i] * referenceTemperature);
    return sum.value();
}

template void HeatTransfer::apply(const NoHeat&, core::Particles&, const core::LeesEdwardsBox&,
                                  const neighbour::VerletList&, double,
                                  const neighbour::NearPairs*);
template void HeatTransfer::apply(const HeatConduction&, core::Particles&,
                                  const core::LeesEdwardsBox&, const neighbour::VerletList&, double,
                                  const neighbour::NearPairs*);

}  // namespace pendular::transfer
