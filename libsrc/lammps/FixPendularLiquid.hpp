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
#include <vector>

#include "cohesion/CapillaryModel.hpp"
#include "cohesion/ViscousModel.hpp"
#include "lammps/AtomBridges.hpp"
#include "lammps/BridgeForceCheck.hpp"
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
/// re-neighbouring (post_neighbor) and written back after every transfer step, so migration
/// (pack_exchange) and restart files always carry the current bridges. Requires newton_pair
/// off: then every rank lists every pair of its own atoms and computes a pair with a ghost as
/// its owner does, so owned films are complete without reverse communication.
///
/// The step: end_of_step (positions and forces of the step are final, so thermo, dumps and
/// fix ave/time of the step see its transfer): forward communication of films, the pass, the
/// reservoirs (wetRegion, dryRegion), the per-atom copy of the pair state and the outputs.
/// With bridge forces (keywords bridgeForce, viscousForce), post_force adds each bridge's
/// cohesion::BridgeForce to the owned atoms of its pair, with the bridges of the last transfer
/// step, as pendular's force loop does before its transfer pass.
class FixPendularLiquid : public LAMMPS_NS::Fix {
public:
    static constexpr const char* styleName = "pendular/liquid";

    FixPendularLiquid(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
    ~FixPendularLiquid() override;

    int setmask() override;
    void init() override;
    void setup(int) override;
    void setup_post_neighbor() override;
    void post_neighbor() override;
    void post_integrate() override;
    void post_force(int vflag) override;
    void end_of_step() override;

    void grow_arrays(int nmax) override;
    void copy_arrays(int i, int j, int delflag) override;
    void set_arrays(int i) override;
    int pack_exchange(int i, double* buf) override;
    int unpack_exchange(int nlocal, double* buf) override;
    int pack_restart(int i, double* buf) override;
    void unpack_restart(int nlocal, int nth) override;
    int size_restart(int i) override;
    int maxsize_restart() override;
    void write_restart(FILE* fp) override;
    void restart(char* buf) override;
    int pack_forward_comm(int n, int* list, double* buf, int pbc_flag, int* pbc) override;
    void unpack_forward_comm(int n, int first, double* buf) override;
    double memory_usage() override;

    /// The pendular/liquid fix of ID id, for the computes; error->all naming the style (e.g.
    /// "compute pendular/liquid") unless it exists and is one.
    static FixPendularLiquid* find(LAMMPS_NS::LAMMPS* lmp, const std::string& id,
                                   const std::string& style);

    /// Copies owners' values of a per-atom array (nlocal + nghost entries of width values each)
    /// into its ghosts.
    void forwardToGhosts(double* perAtom, int width = 1);

    // For compute pendular/liquid.
    std::span<const double> films() const;
    /// L_i,0 [m³] of a sphere of radius r: L_p,0 (r/r_ref)² (Eq. 37, docs/physics.md §15).
    double referenceFilm(double radius) const;
    /// r_ref = d_p/2 [m], the radius whose film is L_p,0.
    double referenceRadius() const { return referenceRadius_; }
    const transfer::PairSlots& pairSlots() const { return slots_; }
    std::span<const transfer::LiquidPairState> pairState() const { return state_; }
    /// Whether a listed pair is counted on this rank when summing over ranks: both atoms owned,
    /// or only one owned and it has the lower tag.
    bool countsPair(std::size_t slot) const;
    /// Books over all ranks [m³]: initial total, injected and removed by the reservoirs.
    struct Books {
        double initial = 0.0, injected = 0.0, removed = 0.0;
    };
    Books books() const;

private:
    void readKeywords(int narg, char** arg);
    void setInitialFilms();
    int regionIndex(const std::string& keyword, const std::string& id) const;
    /// The per-pair array of the current list from the per-atom partners; partners no longer
    /// listed (beyond the list's reach) rupture, returning the atom's share to its film.
    void buildPairs();
    /// The per-atom partners from the per-pair array (after each transfer step).
    void storePairs();
    /// Whether owned atom i lies in the region (its position mapped into the periodic box).
    bool inRegion(int regionIndex, int i) const;
    void applyReservoirs();
    void fillOutputs();
    double totalLiquid() const;  // films + bridges over all ranks
    [[noreturn]] void fail(const std::string& text) const;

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
    // Reservoirs (regions by ID; indices refreshed in init()).
    std::string wetRegionId_, dryRegionId_;
    int wetRegion_ = -1, dryRegion_ = -1;
    bool dryBridges_ = true;
    std::vector<double> dry_;  // per atom (owned and ghosts): 1 in the dry region

    // Per atom: films [m³], partners, the output columns.
    double* film_ = nullptr;
    double** output_ = nullptr;
    AtomBridges partners_;

    // Per pair of force->pair->list (both atoms in the group), first = lower tag.
    std::vector<std::uint32_t> first_, second_;
    std::vector<transfer::LiquidPairState> state_;
    transfer::PairSlots slots_;
    std::uint64_t revision_ = 0;

    // Books of this rank [m³]; the initial total is global (set at the first setup).
    double injected_ = 0.0, removed_ = 0.0, initialTotal_ = 0.0;
    bool booksStarted_ = false;
    double lostBridges_ = 0.0;  // bridges ruptured because the list no longer held their pair

    double* commArray_ = nullptr;  // the array forward communication carries
    int commWidth_ = 1;            // its values per atom
};

}  // namespace pendular::lammps
