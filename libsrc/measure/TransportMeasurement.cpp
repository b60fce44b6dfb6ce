// Conductive and convective fluxes, coordination numbers and binned profiles (Eqs. 29–33).
#include "measure/TransportMeasurement.hpp"

#include <algorithm>

namespace pendular::measure {

Vec3 TransportMeasurement::convectiveFlux(const core::Particles& p,
                                          const std::vector<double>& content,
                                          const AveragingRegion& region) {
    Vec3 q = Vec3::Zero();
    for (std::size_t i = 0; i < p.size(); ++i)
        if (region.contains(p.position()[i].y())) q += content[i] * p.velocity()[i];
    return q / region.volume;
}

std::vector<double> TransportMeasurement::heatContent(const core::Particles& p, double heatCapacity,
                                                      double referenceTemperature) {
    std::vector<double> c(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
        c[i] = p.mass()[i] * heatCapacity * referenceTemperature * p.temperature()[i];
    return c;
}

Coordination TransportMeasurement::coordination(const core::Particles& p,
                                                const core::LeesEdwardsBox& box,
                                                const neighbour::VerletList& list,
                                                const AveragingRegion& region) {
    Coordination z;
    const auto& x = p.position();
    for (std::size_t i = 0; i < p.size(); ++i)
        if (region.contains(x[i].y())) ++z.particles;
    std::size_t contacts = 0, bridges = 0;
    const auto off = list.offsets();
    const auto nb = list.neighbours();
    const auto hist = list.history();
    for (std::size_t i = 0; i + 1 < off.size(); ++i) {
        for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
            const auto& h = hist[k];
            // A bridge counts when it holds liquid: B2 and C also "form" zero-volume bridges
            // at every contact of dry particles (s_c <= h_i + h_j = 0), which are not bridges.
            const bool bridge = h.hasBridge && h.bridgeVolume > 0.0;
            if (!h.touched && !bridge) continue;
            Vec3 d = x[i] - x[nb[k]];
            box.minimumImage(d);
            if (!region.contains(midpointY(x[nb[k]].y() + 0.5 * d.y(), box.length()))) continue;
            contacts += h.touched ? 1 : 0;
            bridges += bridge ? 1 : 0;
        }
    }
    if (z.particles > 0) {
        z.contacts = 2.0 * static_cast<double>(contacts) / static_cast<double>(z.particles);
        z.bridges = 2.0 * static_cast<double>(bridges) / static_cast<double>(z.particles);
    }
    return z;
}

Profile TransportMeasurement::profile(const core::Particles& p, const std::vector<double>& values,
                                      double boxLength, std::size_t bins,
                                      const AveragingRegion& region) {
    Profile pr;
    const double w = boxLength / static_cast<double>(bins);
    pr.centre.resize(bins);
    pr.mean.assign(bins, 0.0);
    pr.count.assign(bins, 0);
    for (std::size_t b = 0; b < bins; ++b) pr.centre[b] = (static_cast<double>(b) + 0.5) * w;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const auto b =
            std::min(bins - 1, static_cast<std::size_t>(std::max(0.0, p.position()[i].y() / w)));
        pr.mean[b] += values[i];
        ++pr.count[b];
    }
    double sy = 0, sv = 0, syy = 0, syv = 0, n = 0;
    for (std::size_t b = 0; b < bins; ++b) {
        if (pr.count[b] == 0) continue;
        pr.mean[b] /= static_cast<double>(pr.count[b]);
        if (!region.contains(pr.centre[b])) continue;
        const double y = pr.centre[b], v = pr.mean[b];
        sy += y;
        sv += v;
        syy += y * y;
        syv += y * v;
        n += 1.0;
    }
    const double den = n * syy - sy * sy;
    pr.slope = (n >= 2.0 && den > 0.0) ? (n * syv - sy * sv) / den : 0.0;
    return pr;
}

}  // namespace pendular::measure
