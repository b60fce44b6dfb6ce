// Conductive and convective fluxes, coordination numbers and binned profiles (Eqs. 29–33).
#pragma once

#include <cmath>
#include <vector>

#include "core/LeesEdwardsBox.hpp"
#include "core/Particles.hpp"
#include "measure/AveragingRegion.hpp"
#include "neighbour/VerletList.hpp"

namespace pendular::measure {

/// Coordination numbers in the averaging region (Eq. 33).
struct Coordination {
    double contacts = 0.0;  ///< Z_c = 2 N_contacts / N_p
    double bridges = 0.0;   ///< Z_b = 2 N_bridges / N_p
    std::size_t particles = 0;
};

/// Binned mean of a per-particle quantity across y, and its least-squares slope in the region.
struct Profile {
    std::vector<double> centre;  ///< bin centres y [m]
    std::vector<double> mean;    ///< mean value per bin (0 in an empty bin)
    std::vector<std::size_t> count;
    double slope = 0.0;  ///< d(mean)/dy fitted over the non-empty bins inside the region
};

/// Measurements of docs/physics.md §6. Pair quantities use the minimum Lees–Edwards image r_ij =
/// x_i − x_j and count when the midpoint of the centres lies in the region.
///   q_cond = (1/V) Σ_pairs ½ (Q_i − Q_j) r_ij   (Eq. 31 generalised to bridges)
///   q_conv = (1/V) Σ_i c_i v_i, c_i = L_i (liquid) or m_i c_p θ_i T_ref (heat)
class TransportMeasurement {
public:
    /// Conductive flux from per-pair rates; rates(k) returns {Q_i, Q_j} of list entry k
    /// [m³/s or W].
    template <class Rates>
    static Vec3 conductiveFlux(const core::Particles& p, const core::LeesEdwardsBox& box,
                               const neighbour::VerletList& list, const AveragingRegion& region,
                               Rates&& rates) {
        Vec3 q = Vec3::Zero();
        const auto off = list.offsets();
        const auto nb = list.neighbours();
        const auto& x = p.position();
        for (std::size_t i = 0; i + 1 < off.size(); ++i) {
            for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
                const auto [qi, qj] = rates(k);
                if (qi == 0.0 && qj == 0.0) continue;
                Vec3 d = x[i] - x[nb[k]];
                box.minimumImage(d);
                if (!region.contains(midpointY(x[nb[k]].y() + 0.5 * d.y(), box.length()))) continue;
                q += 0.5 * (qi - qj) * d;
            }
        }
        return q / region.volume;
    }

    /// Convective flux (1/V) Σ_{i in region} c_i v_i with c_i = content[i].
    static Vec3 convectiveFlux(const core::Particles& p, const std::vector<double>& content,
                               const AveragingRegion& region);
    /// Heat content m_i c_p θ_i T_ref [J] of every particle.
    static std::vector<double> heatContent(const core::Particles& p, double heatCapacity,
                                           double referenceTemperature);

    /// Z_c from PairHistory::touched, Z_b from bridges holding liquid (hasBridge, V_b > 0).
    static Coordination coordination(const core::Particles& p, const core::LeesEdwardsBox& box,
                                     const neighbour::VerletList& list,
                                     const AveragingRegion& region);

    /// Mean of values over `bins` equal slabs of [0, H); slope fitted over bins in the region.
    static Profile profile(const core::Particles& p, const std::vector<double>& values,
                           double boxLength, std::size_t bins, const AveragingRegion& region);

    /// A y coordinate mapped into [0, H).
    static double midpointY(double y, double h) {
        if (y < 0.0)
            y += h;
        else if (y >= h)
            y -= h;
        return y;
    }
};

}  // namespace pendular::measure
