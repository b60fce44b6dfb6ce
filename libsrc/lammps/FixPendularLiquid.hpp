// fix ID group pendular/liquid: pendular's liquid transfer (models A, B1, B2, C) on LAMMPS atoms.
#pragma once

// clang-format off
#include "lammps/LammpsFmt.hpp"  // before any LAMMPS header
#include <fix.h>
// clang-format on

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "cohesion/CapillaryModel.hpp"
#include "cohesion/ViscousModel.hpp"
#include "lammps/AtomBridges.hpp"
#include "lammps/BridgeForceCheck.hpp"
#include "lammps/PendularFix.hpp"
#include "transfer/TransferHost.hpp"
#include "transfer/liquid/LiquidModel.hpp"
#include "transfer/liquid/LiquidTransfer.hpp"

namespace pendular::lammps {

/// The liquid fix (docs/lammps.md): films per atom and bridges per pair, moved every step by
/// pendular's own pass (transfer::LiquidTransfer over LammpsHost), with the model built by
/// pendular's registry from the keywords (StyleKeywords), so defaults and validation are
/// pendular's.
///
/// State: films L_i [m³] per atom (grow/copy/exchange/restart); pair state per atom as partner
/// tags (AtomBridges), rebuilt into an array aligned with force->pair->list after every
/// re-neighbouring (post_neighbor) and written back only where LAMMPS needs it (syncExtra):
/// before atoms migrate or are reordered (pre_exchange, copy_arrays, pack_exchange), before
/// restart files are written and at the end of every run, so migration and restart files
/// always carry the current bridges. Requires newton_pair
/// off: then every rank lists every pair of its own atoms and computes a pair with a ghost as
/// its owner does, so owned films are complete without reverse communication.
///
/// The per-atom plumbing, the set-up checks, the reservoirs and the pair list are PendularFix's
/// (shared with fix pendular/heat); the films are its value().
///
/// The step: end_of_step (positions and forces of the step are final, so thermo, dumps and
/// fix ave/time of the step see its transfer): forward communication of films, the pass, the
/// reservoirs (wetRegion, dryRegion), the per-atom copy of the pair state and the outputs.
/// With bridge forces (keywords bridgeForce, viscousForce), post_force adds each bridge's
/// cohesion::BridgeForce to the owned atoms of its pair, with the bridges of the last transfer
/// step, as pendular's force loop does before its transfer pass; with a viscous law it sees
/// pendular's predicted velocities (the half kick kept per atom in post_integrate, migrating
/// with the atom and sent to ghosts), and the forces enter LAMMPS's virial.
class FixPendularLiquid : public PendularFix {
public:
    static constexpr const char* styleName = "pendular/liquid";

    FixPendularLiquid(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
    ~FixPendularLiquid() override;

    int setmask() override;
    void init() override;
    void setup(int) override;
    void setup_post_neighbor() override;
    void post_neighbor() override;
    void setup_pre_exchange() override;
    void pre_exchange() override;
    void post_integrate() override;
    void post_force(int vflag) override;
    void end_of_step() override;
    void post_run() override;
    int pack_exchange(int i, double* buf) override;
    int unpack_exchange(int nlocal, double* buf) override;

    double memory_usage() override;

    // For compute pendular/liquid.
    std::span<const double> films() const { return values(); }
    /// L_i,0 [m³] of a sphere of radius r: L_p,0 (r/r_ref)² (Eq. 37, docs/physics.md §15).
    double referenceFilm(double radius) const;
    /// r_ref = d_p/2 [m], the radius whose film is L_p,0.
    double referenceRadius() const { return referenceRadius_; }
    const transfer::PairSlots& pairSlots() const { return pairs_.slots(); }
    std::span<const transfer::LiquidPairState> pairState() const { return state_; }
    // books() [m³]: initial total, injected and removed by the reservoirs (PendularFix).

protected:
    void growExtra(int nmax) override;
    void copyExtra(int i, int j) override;
    void clearExtra(int i) override;
    int packExtra(int i, double* buf) const override { return partners_.pack(i, buf); }
    int unpackExtra(int i, const double* buf) override { return partners_.unpack(i, buf); }
    int extraSize(int i) const override { return partners_.packedSize(i); }
    int maxExtraSize() const override { return partners_.maxPackedSize(); }
    std::string extraLimit() const override;
    void syncExtra() override;

private:
    void readKeywords(int narg, char** arg);
    void setInitialFilms();
    /// The per-pair array of the current list from the per-atom partners; partners no longer
    /// listed (beyond the list's reach) rupture, returning the atom's share to its film.
    void buildPairs();
    /// The per-atom partners from the per-pair array (syncExtra, after transfer steps).
    void storePairs();
    void applyReservoirs();
    /// The per-atom outputs from the films and the per-pair array.
    void fillOutputs();
    double totalLiquid() const;  // films + bridges over all ranks

    /// Reads the bridge force keywords through pendular's registries (none unless given).
    void readBridgeForces(const class StyleKeywords& dict, double shearRate, double diameter);

    transfer::LiquidModel model_;
    // Bridge forces (B2, C): the capillary and viscous laws; active unless both none.
    cohesion::CapillaryModel capillary_;
    cohesion::ViscousModel viscous_;
    bool bridgeForces_ = false;
    std::optional<BridgeForceCheck> forceCheck_;  // the time step's resolution of the forces
    // With a viscous law: per atom (3 values) the half kick (Δt/2) f/m of the last step's total
    // force, so the law sees pendular's end-of-step predicted velocity v + kick (decision 3).
    // Not in restart files: a run starts from the velocities as they are (setup()).
    bool predicted_ = false;
    double* kick_ = nullptr;
    transfer::LiquidTransfer transfer_;
    std::string modelName_;
    double referenceFilm_ = 0.0;    // L_p,0 [m³] of the reference diameter
    double referenceRadius_ = 0.0;  // d_p/2 [m]
    bool bridges_ = false;          // the model forms bridges (B2, C)

    // Initial films: one value relative to L_i,0, or an atom-style variable, and a wet region.
    double initialFilm_ = 0.0;
    std::string filmVariable_, wetInitial_;
    // Reservoirs: wetRegion and dryRegion are reservoirs_'s high and low regions.
    bool dryBridges_ = true;
    std::vector<double> dry_;  // per atom (owned and ghosts): 1 in the dry region
    std::vector<std::pair<std::uint32_t, double>> emptied_;  // slot, V_b of the dry bridges

    // Per atom: the partners (the films are value()); stale while state_ holds transfer steps
    // not yet copied to them (syncExtra).
    AtomBridges partners_;
    bool partnersStale_ = false;

    // Per pair of pairs_ (force->pair->list, both atoms in the group), first = lower tag.
    std::vector<transfer::LiquidPairState> state_;
};

}  // namespace pendular::lammps
