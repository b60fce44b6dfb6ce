// What a host (pendular's own box, a LAMMPS fix, a test) hands the transfer passes.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/Vector.hpp"

namespace pendular::transfer {

/// The host's n particle entries, as LiquidTransfer and HeatTransfer read them. A host with
/// ghost copies (another rank's particles, periodic images) includes them: entries
/// [0, n) are its owned particles and ghosts in any order. On entry to a pass, every ghost holds
/// its owner's values (positions with their image, radii, scalars).
struct TransferParticles {
    std::span<const Vec3> position;  ///< centres [m] (a contiguous double[n][3] fits)
    std::span<const double> radius;  ///< radii [m]
    std::span<double> scalar;        ///< films L [m³] (liquid) or temperatures θ (heat)
    std::span<const double> mass;    ///< masses [kg] (heat only; empty for liquid)

    std::size_t size() const { return radius.size(); }
};

/// The pairs a pass runs over: a half list of slots k with first[k] = i, second[k] = j (entries
/// of TransferParticles). Every pair the host computes appears once; a host with ghosts lists
/// every pair of each particle it owns (LAMMPS `newton off`: a pair with a ghost is listed on
/// both ranks, and both compute it alike). threads: the OpenMP threads a pass may use.
struct PairSlots {
    std::span<const std::uint32_t> first;
    std::span<const std::uint32_t> second;
    int threads = 1;

    std::size_t size() const { return first.size(); }
};

/// PairSlots with per-pair liquid state aligned with the slots (state[k] belongs to pair k). The
/// identity (any address the host owns, e.g. its list) and revision say whether this is the list
/// of the last step: the same identity and revision promise the same pairs in the same slots,
/// with the state the pass left (LiquidTransfer then re-screens only what it tracks); any
/// change of pairs, order or state from outside needs a new revision.
template <class State>
struct TransferPairs : PairSlots {
    std::span<State> state;
    const void* identity = nullptr;
    std::uint64_t revision = 0;
};

/// The per-pair state the liquid pass reads and writes, by name: V_b [m³] and the share n of it
/// that goes back to i at rupture (Eqs. 12, 16), the rates into i and j over the last step
/// [m³/s], whether the surfaces touched at the last step, whether a bridge exists.
/// neighbour::PairHistory is one (with the contact loop's fields beside them);
/// LiquidPairState is the bare set for other hosts.
template <class S>
concept LiquidPairStateType = std::default_initializable<S> && requires(S s, const S c) {
    { s.bridgeVolume } -> std::convertible_to<double>;
    { s.bridgeRatio } -> std::convertible_to<double>;
    { s.rateI } -> std::convertible_to<double>;
    { s.rateJ } -> std::convertible_to<double>;
    { s.transferContact } -> std::convertible_to<bool>;
    { s.hasBridge } -> std::convertible_to<bool>;
    { c.carriesTransferState() } -> std::same_as<bool>;
};

/// The liquid fields of neighbour::PairHistory alone, with its defaults (48 bytes less per pair
/// for a host that keeps the contact history elsewhere).
struct LiquidPairState {
    double bridgeVolume = 0.0;     ///< V_b [m³]; meaningful only when hasBridge
    double bridgeRatio = 0.5;      ///< share n of V_b returned to i at rupture
    double rateI = 0.0;            ///< Q_i [m³/s] over the last step
    double rateJ = 0.0;            ///< Q_j [m³/s]
    bool transferContact = false;  ///< surfaces touched at the last transfer step
    bool hasBridge = false;        ///< a liquid bridge exists

    bool carriesTransferState() const { return hasBridge || transferContact; }
};

/// What a host supplies besides its arrays (a template argument: no virtual calls).
///  - squaredDistance(x_i, x_j): |x_i − x_j|² [m²] of a listed pair (pendular: minimum
///    Lees–Edwards image; a host whose ghosts carry their image: the plain difference).
///  - refreshGhosts(a): a per-particle array of n doubles whose owned entries are final; the
///    host copies them into the ghost entries (pendular: nothing). The passes call it at fixed
///    points, the same sequence on every rank (LiquidTransfer, HeatTransfer: "Hosts").
///  - globalMax(v): the largest v over all ranks (pendular: v), for every decision all ranks
///    must take alike (sub-step counts, code paths, ranges).
template <class H>
concept TransferHostType = requires(const H h, const Vec3& a, double* array, double v) {
    { h.squaredDistance(a, a) } -> std::same_as<double>;
    h.refreshGhosts(array);
    { h.globalMax(v) } -> std::same_as<double>;
};

}  // namespace pendular::transfer
