// What pendular's LAMMPS fixes share: one transfer scalar per atom (films or temperatures) with
// LAMMPS's per-atom plumbing, the checks of the set-up, the keywords, the reservoirs and the
// pairs of the group.
#pragma once

// clang-format off
#include "lammps/LammpsFmt.hpp"  // before any LAMMPS header
#include <fix.h>
#include <modify.h>
#include <error.h>
// clang-format on

#include <functional>
#include <span>
#include <string>
#include <utility>

#include "core/Range.hpp"
#include "lammps/PairListView.hpp"
#include "lammps/Reservoirs.hpp"
#include "transfer/TransferHost.hpp"

namespace pendular::lammps {

class StyleKeywords;

/// The base of fix pendular/liquid and fix pendular/heat (docs/lammps.md). It keeps one
/// double per atom, value() (films L_i [m³] or temperatures θ_i), and the per-atom output
/// columns, and does for them what LAMMPS asks of a fix with per-atom state: grow, copy,
/// exchange (migration), restart files (per atom and the reservoirs' books) and forward
/// communication (owners' values into ghosts: forwardToGhosts, which LammpsHost calls for the
/// passes). A derived fix with more per-atom state (the liquid fix's partners) adds it through
/// the *Extra hooks, packed after the value. It also holds the fix's Reservoirs and the
/// PairListView of its group.
///
/// The set-up every pass needs is checked here: per-atom radius and IDs, units si and
/// newton_pair off (construction and init()), a granular pair style (init()).
class PendularFix : public LAMMPS_NS::Fix {
public:
    /// style: "pendular/liquid"; outputColumns: the per-atom array for dump custom.
    PendularFix(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg, const char* style, int outputColumns);
    ~PendularFix() override;

    void init() override;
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

    /// Copies owners' values of a per-atom array (nlocal + nghost entries of width values each)
    /// into its ghosts; width at most comm_forward.
    void forwardToGhosts(double* perAtom, int width = 1);

    /// The fix of ID id and type F, for the computes; error->all naming the style (e.g.
    /// "compute pendular/liquid") unless it exists and is one.
    template <class F>
    static F* find(LAMMPS_NS::LAMMPS* lmp, const std::string& id, const std::string& style);

    /// The value per atom, owned and ghosts.
    std::span<const double> values() const;
    const PairListView& pairList() const { return pairs_; }
    /// Whether slot k of pairList() is counted on this rank when summing over ranks.
    bool countsPair(std::size_t k) const;
    Reservoirs::Books books() const { return reservoirs_.books(); }

    /// The keywords every transfer fix has, by its own names: the initial value (a number in
    /// initialRange or v_NAME of an atom-style variable), the region of initial value 1, the
    /// high and low reservoirs (liquid: film, wet, wetRegion, dryRegion).
    struct CommonWords {
        const char* initial;
        const char* initialRegion;
        const char* highRegion;
        const char* lowRegion;
        core::Range initialRange;
    };
    /// What they and shearRate (>= 0) and diameter (> 0) gave; 0 or empty if not given.
    struct CommonSettings {
        double shearRate = 0.0, diameter = 0.0, initial = 0.0;
        bool shearGiven = false;
        std::string variable, initialRegion;
    };

protected:
    using KeywordMap = std::span<const std::pair<const char*, const char*>>;
    using FixKeyword = std::function<void(const std::string& keyword, const std::string& value,
                                          const StyleKeywords& one)>;

    [[noreturn]] void fail(const std::string& text) const;
    /// "fix STYLE: " + message, unless it starts so already.
    std::string withStyle(const std::string& message) const;
    /// Grows the arrays and registers the callbacks: the last step of a derived constructor
    /// (once its *Extra storage is set up); extraExchange: the most doubles packExtra writes.
    void startArrays(int extraExchange);
    /// Reads keyword value pairs from arg[3]: the model's keywords (keyword -> case key) into
    /// dict, the common ones into the result (and the reservoirs' regions into reservoirs_),
    /// the fix's other keywords (extraWords) to onFix (one: a dictionary of that keyword
    /// alone, for pendular's messages). Throws std::invalid_argument for an unknown keyword,
    /// naming all.
    CommonSettings readArguments(StyleKeywords& dict, int narg, char** arg, KeywordMap model,
                                 const CommonWords& words, std::span<const char* const> extraWords,
                                 const FixKeyword& onFix);
    /// Checks what readArguments read that LAMMPS knows (the regions, the variable) and sets
    /// the reference diameter if not given (the group's mean).
    void checkCommon(CommonSettings& settings, const CommonWords& words);
    /// The mean over the group's atoms of a per-atom quantity (all ranks); fails naming the
    /// keyword that would give it when the group is empty.
    double groupMean(const std::function<double(int)>& quantity, const std::string& keyword) const;
    /// Fails unless the atom-style variable exists (what: "film", "temperature").
    void checkVariable(const std::string& what, const std::string& name) const;
    /// The initial values of the group: value, or the atom-style variable (if named), 1 in the
    /// region (if >= 0), times scale(i). Fails if any is not finite (or negative, nonNegative).
    void setInitial(double value, const std::string& variable, int region, const std::string& what,
                    bool nonNegative, const std::function<double(int)>& scale);
    /// Whether the per-atom outputs are to be filled at the end of this step: every
    /// outputEvery steps (keyword, default 1; LAMMPS's peratom_freq), the only steps LAMMPS
    /// lets a dump, compute or variable read them.
    bool outputsDue() const;
    /// The atoms for a pass: positions, radii, value(), masses (may be empty).
    transfer::TransferParticles particles(std::span<const double> mass) const;

    // Per-atom state beyond the value (none by default).
    virtual void growExtra(int) {}
    virtual void copyExtra(int, int) {}
    virtual void clearExtra(int) {}
    virtual int packExtra(int, double*) const { return 0; }
    /// The doubles read, or -1 if buf holds more than the storage takes.
    virtual int unpackExtra(int, const double*) { return 0; }
    virtual int extraSize(int) const { return 0; }
    virtual int maxExtraSize() const { return 0; }
    /// The limit unpackExtra enforces, for its message ("maxPartners = 32").
    virtual std::string extraLimit() const { return {}; }
    /// Brings that state up to date before LAMMPS copies, packs or writes any atom's (the
    /// liquid fix copies its pair state to the atoms only then); called by copy_arrays, the
    /// exchange and the restart packing.
    virtual void syncExtra() {}

    std::string style_;  // "pendular/liquid"
    int outputColumns_;
    double* value_ = nullptr;  // per atom: the transfer scalar
    double** output_ = nullptr;
    Reservoirs reservoirs_;
    PairListView pairs_;

private:
    double* commArray_ = nullptr;  // the array forward communication carries
    int commWidth_ = 1;            // its values per atom
    int extraExchange_ = 0;
};

template <class F>
F* PendularFix::find(LAMMPS_NS::LAMMPS* lmp, const std::string& id, const std::string& style) {
    const int i = lmp->modify->find_fix(id);
    if (i < 0)
        lmp->error->all(FLERR, style + ": fix ID " + id + " does not exist (define the " +
                                   F::styleName + " fix first)");
    auto* f = dynamic_cast<F*>(lmp->modify->fix[i]);
    if (!f)
        lmp->error->all(FLERR, style + ": fix " + id + " is of style " +
                                   lmp->modify->fix[i]->style + ", not " + F::styleName);
    return f;
}

}  // namespace pendular::lammps
