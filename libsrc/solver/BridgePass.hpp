// Liquid bridge forces on the bridged pairs of the pair loop, in contact and beyond it.
#pragma once

#include <cstddef>
#include <cstdint>

#include "cohesion/CapillaryModel.hpp"
#include "cohesion/ViscousModel.hpp"
#include "core/LeesEdwardsBox.hpp"
#include "core/Vector.hpp"
#include "neighbour/PairHistory.hpp"
#include "solver/ForcePass.hpp"

namespace pendular::solver {

/// The capillary and viscous bridge laws of a run (cohesion::CapillaryModel, ViscousModel),
/// applied by DemSolver's pair loop to the pairs of each batch that hold a liquid bridge
/// (PairHistory::hasBridge, volume V_b as the transfer model carries it). Those pairs are among
/// the batch's near pairs (PairScreening::screen with Near: every pair within the interaction
/// range of contact, and the held pairs, DemSolver::heldPairs(), which include every bridge up
/// to its rupture), so the force pass visits
/// bridged pairs beyond contact without screening the list again. A bridge acts from the step
/// after the transfer pass formed it to the step the pass ruptures it; each law is zero beyond
/// its rupture distance and for an empty bridge (cohesion::BridgeLane).
///
/// The force on i is (−F_cap + F_visc) n along the line of centres, n from j to i: F_cap >= 0
/// attracts, F_visc = −6π μ R*² v_n/h (...) resists the normal relative motion; no torque. The
/// laws are dispatched once per run: apply() calls a loop compiled for the two concrete laws
/// through one function pointer per batch (not per pair). Without laws (both none) the pair loop
/// does not call it, and a run is bit for bit what it was without bridge forces.
class BridgePass {
public:
    /// The pair loop's arrays (as PairScreening::Input holds them).
    struct Input {
        const double* x;            ///< positions, 3 per particle
        const double* r;            ///< radii
        const std::uint32_t* rows;  ///< i of each listed pair
        const std::uint32_t* nb;    ///< j of each listed pair
        const neighbour::PairHistory* hist;
        const Vec3* vp;            ///< predicted velocities
        core::LeesEdwardsBox box;  ///< the domain
    };
    /// What apply() adds up with Stats.
    struct Sums {
        Mat3 virial = Mat3::Zero();  ///< Σ r_ij ⊗ f_ij of the bridge forces [N m]
        double capillary = 0.0;      ///< Σ F_cap over the bridges that act [N]
        std::size_t bridges = 0;     ///< bridges that act (F_cap > 0 or F_visc ≠ 0)
    };

    /// No bridge forces.
    BridgePass() = default;
    BridgePass(const cohesion::CapillaryModel& capillary, const cohesion::ViscousModel& viscous);

    /// Whether any law is not none.
    bool active() const { return run_ != nullptr; }
    const cohesion::CapillaryModel& capillary() const { return capillary_; }
    const cohesion::ViscousModel& viscous() const { return viscous_; }

    /// Adds the bridge forces of the listed pairs slots[0..n) that hold a bridge: to f[i] for
    /// i, and to f[j] (j < ownEnd) or the buffer bf[j − ownEnd] for j. With sums (not null), also
    /// their virial and capillary forces.
    void apply(const Input& in, const std::uint32_t* slots, std::size_t n, Vec3* f, Vec3* bf,
               std::uint32_t ownEnd, Sums* sums) const {
        run_(*this, in, slots, n, f, bf, ownEnd, sums);
    }

    /// One thread's bridge forces in the pair loop (a ForcePass): apply() on the near pairs of
    /// each batch, if on.
    class Rows {
    public:
        Rows(const BridgePass& pass, bool on, const Input& in, Vec3* f, Vec3* bf,
             std::uint32_t ownEnd, Sums* sums)
            : pass_(pass), on_(on), in_(in), f_(f), bf_(bf), ownEnd_(ownEnd), sums_(sums) {}
        void batch(const PairBatch& b) {
            if (on_) pass_.apply(in_, b.near, b.nearCount, f_, bf_, ownEnd_, sums_);
        }
        void complete(std::uint32_t) {}
        void particle(std::size_t) {}
        void finish() {}

    private:
        const BridgePass& pass_;
        bool on_;
        Input in_;
        Vec3* f_;
        Vec3* bf_;
        std::uint32_t ownEnd_;
        Sums* sums_;
    };

private:
    using Run = void (*)(const BridgePass&, const Input&, const std::uint32_t*, std::size_t, Vec3*,
                         Vec3*, std::uint32_t, Sums*);
    template <class Capillary, class Viscous>
    static void run(const BridgePass& pass, const Input& in, const std::uint32_t* slots,
                    std::size_t n, Vec3* f, Vec3* bf, std::uint32_t ownEnd, Sums* sums);

    cohesion::CapillaryModel capillary_;
    cohesion::ViscousModel viscous_;
    Run run_ = nullptr;
};

}  // namespace pendular::solver
