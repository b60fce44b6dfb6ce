// The per-step liquid transfer pass over the neighbour list (docs/physics.md §4): pendular's
// host of it (BoxHost), and the pass's instantiations for that host.
#include "transfer/liquid/LiquidTransfer.hpp"

#include "transfer/BoxHost.hpp"
#include "transfer/liquid/LiquidTransferImpl.hpp"

namespace pendular::transfer {

template <class Model>
void LiquidTransfer::apply(const Model& model, core::Particles& p, const core::LeesEdwardsBox& box,
                           neighbour::VerletList& list, double dt, const neighbour::NearPairs* near,
                           std::span<std::uint8_t> held) {
    if (list.offsets().size() != p.size() + 1)
        throw std::logic_error("LiquidTransfer: neighbour list not built for these particles");
    apply(model, BoxHost(box), BoxHost::liquidView(p), BoxHost::pairs(list), dt, near, held);
}

void LiquidTransfer::apply(const LiquidModel& model, core::Particles& p,
                           const core::LeesEdwardsBox& box, neighbour::VerletList& list, double dt,
                           const neighbour::NearPairs* near, std::span<std::uint8_t> held) {
    std::visit([&](const auto& m) { apply(m, p, box, list, dt, near, held); }, model);
}

double LiquidTransfer::interactionRange(const LiquidModel& model, const core::Particles& p) {
    return std::visit([&](const auto& m) { return m.interactionRange(p); }, model);
}

template void LiquidTransfer::apply(const NoLiquid&, core::Particles&, const core::LeesEdwardsBox&,
                                    neighbour::VerletList&, double, const neighbour::NearPairs*,
                                    std::span<std::uint8_t>);
template void LiquidTransfer::apply(const ModelA&, core::Particles&, const core::LeesEdwardsBox&,
                                    neighbour::VerletList&, double, const neighbour::NearPairs*,
                                    std::span<std::uint8_t>);
template void LiquidTransfer::apply(const ModelB1&, core::Particles&, const core::LeesEdwardsBox&,
                                    neighbour::VerletList&, double, const neighbour::NearPairs*,
                                    std::span<std::uint8_t>);
template void LiquidTransfer::apply(const ModelB2&, core::Particles&, const core::LeesEdwardsBox&,
                                    neighbour::VerletList&, double, const neighbour::NearPairs*,
                                    std::span<std::uint8_t>);
template void LiquidTransfer::apply(const ModelC&, core::Particles&, const core::LeesEdwardsBox&,
                                    neighbour::VerletList&, double, const neighbour::NearPairs*,
                                    std::span<std::uint8_t>);

}  // namespace pendular::transfer
