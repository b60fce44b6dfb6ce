// fix ID group pendular/liquid: pendular's liquid transfer on LAMMPS atoms (docs/lammps.md).
#include "lammps/FixPendularLiquid.hpp"

#include <atom.h>
#include <error.h>
#include <memory.h>
#include <neighbor.h>
#include <update.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <stdexcept>

#include "cohesion/BridgeForce.hpp"
#include "cohesion/BridgeForceContext.hpp"
#include "cohesion/BridgeForceParameters.hpp"
#include "cohesion/CapillaryModelRegistry.hpp"
#include "cohesion/ViscousModelRegistry.hpp"
#include "core/CompensatedSum.hpp"
#include "lammps/LammpsHost.hpp"
#include "lammps/StyleKeywords.hpp"
#include "transfer/liquid/LiquidContext.hpp"
#include "transfer/liquid/LiquidModelRegistry.hpp"
#include "transfer/liquid/LiquidTransferImpl.hpp"

namespace pendular::lammps {

using namespace LAMMPS_NS;

namespace {

constexpr const char* styleWords = "fix pendular/liquid";
constexpr int outputColumns = 4;
constexpr double bridgeFlag = 1.0, contactFlag = 2.0;

// The LAMMPS keywords that stand for pendular's case keys (docs/cases.md, [liquid]).
const std::pair<const char*, const char*> modelKeywords[] = {
    {"model", "liquid.model"},
    {"epsilon", "liquid.epsilon"},
    {"Gamma", "liquid.Gamma"},
    {"referenceTime", "liquid.referenceTime"},
    {"fillingRate", "liquid.fillingRate"},
    {"contactAngle", "liquid.contactAngle"},
    {"bridgeLifetime", "liquid.bridgeLifetime"},
    {"mobileSharing", "liquid.mobileSharing"},
    {"rules", "liquid.rules"},
    {"bridgeForce", "liquid.bridgeForce"},
    {"viscousForce", "liquid.viscousForce"},
    {"surfaceTension", "liquid.surfaceTension"},
    {"viscosity", "liquid.viscosity"},
    {"viscousMinSeparation", "liquid.viscousMinSeparation"},
    {"viscousBelowMinSeparation", "liquid.viscousBelowMinSeparation"},
};
// Keywords of the fix itself: those every transfer fix has (PendularFix), and more.
const PendularFix::CommonWords commonWords{.initial = "film",
                                           .initialRegion = "wet",
                                           .highRegion = "wetRegion",
                                           .lowRegion = "dryRegion",
                                           .initialRange = core::Range::nonNegative()};
const char* const extraKeywords[] = {"dryBridges", "maxPartners"};

// The capacity of AtomBridges must be known before the per-atom arrays are grown.
int partnerCapacity(int narg, char** arg) {
    for (int a = 3; a + 1 < narg; a += 2)
        if (std::strcmp(arg[a], "maxPartners") == 0) {
            char* end = nullptr;
            const long v = std::strtol(arg[a + 1], &end, 10);
            if (*end != '\0' || v < 1 || v > 1000) return -1;
            return static_cast<int>(v);
        }
    return 32;
}

}  // namespace

FixPendularLiquid::FixPendularLiquid(LAMMPS* lmp, int narg, char** arg)
    : PendularFix(lmp, narg, arg, styleName, outputColumns), partners_(1) {
    const int capacity = partnerCapacity(narg, arg);
    if (capacity < 0) fail("maxPartners must be an integer (allowed: 1 <= value <= 1000)");
    partners_ = AtomBridges(capacity);

    readKeywords(narg, arg);
    comm_forward = predicted_ ? 3 : 1;
    if (bridgeForces_) {
        // The bridge forces enter LAMMPS's virial (compute pressure), as pendular's stress.
        virial_global_flag = virial_peratom_flag = 1;
        thermo_virial = 1;
    }
    startArrays(partners_.maxPackedSize() + (predicted_ ? 3 : 0));
    setInitialFilms();
}

FixPendularLiquid::~FixPendularLiquid() { memory->destroy(kick_); }

std::string FixPendularLiquid::extraLimit() const {
    return "maxPartners = " + std::to_string(partners_.capacity());
}

void FixPendularLiquid::readKeywords(int narg, char** arg) {
    StyleKeywords dict(styleWords);
    CommonSettings c;
    try {
        c = readArguments(dict, narg, arg, modelKeywords, commonWords, extraKeywords,
                          [&](const std::string& k, const std::string&, const StyleKeywords& one) {
                              if (k == "dryBridges") dryBridges_ = one.getBool("fix." + k, true);
                          });
        const bool shearGiven = c.shearGiven;
        if (!dict.contains("liquid.model"))
            throw dict.error("missing required keyword model (allowed: A, B1, B2, C)");
        if (dict.contains("liquid.Gamma") && !shearGiven)
            throw dict.error("keyword Gamma needs keyword shearRate (t_ref = Gamma/shearRate)");
    } catch (const std::invalid_argument& e) {
        fail(e.what());
    }
    checkCommon(c, commonWords);
    initialFilm_ = c.initial;
    filmVariable_ = c.variable;
    wetInitial_ = c.initialRegion;
    const double shearRate = c.shearRate, diameter = c.diameter;
    const bool shearGiven = c.shearGiven;
    referenceRadius_ = 0.5 * diameter;

    try {
        const transfer::LiquidContext context{
            .shearRate = shearRate, .diameter = diameter, .effectiveRadius = referenceRadius_};
        context.validate();
        model_ = transfer::LiquidModelRegistry::create(dict, context);
        modelName_ = std::string(transfer::LiquidModelRegistry::nameOf(model_));
        if (std::holds_alternative<transfer::NoLiquid>(model_))
            throw dict.error("model none moves no liquid (allowed: A, B1, B2, C)");
        bridges_ = transfer::LiquidModelRegistry::bridgeRulesOf(model_).has_value();
        if (!bridges_)
            for (const char* k : {"bridgeLifetime", "mobileSharing", "rules"})
                if (dict.contains(std::string("liquid.") + k))
                    throw dict.error(std::string("keyword ") + k +
                                     " is used only by the bridge models B2 and C, not by " +
                                     modelName_);
        if (shearGiven && !dict.contains("liquid.Gamma"))
            throw dict.error("keyword shearRate is used only with keyword Gamma");
        readBridgeForces(dict, shearRate, diameter);
        dict.checkAllRead(modelName_);
        referenceFilm_ = std::visit([](const auto& m) { return m.referenceFilm(); }, model_);
    } catch (const std::exception& e) {
        fail(e.what());
    }
}

void FixPendularLiquid::readBridgeForces(const StyleKeywords& dict, double shearRate,
                                         double diameter) {
    // pendular's own reading: a law with a model without bridges is refused, σ_l or μ_l may be
    // derived from t_ref by Eq. 21, and each law checks its range (docs/cases.md).
    const transfer::LiquidContext context{
        .shearRate = shearRate, .diameter = diameter, .effectiveRadius = referenceRadius_};
    const auto parameters = cohesion::BridgeForceParameters::read(
        dict, cohesion::BridgeForceContext::of(model_, context));
    capillary_ = cohesion::CapillaryModelRegistry::create(dict, parameters);
    viscous_ = cohesion::ViscousModelRegistry::create(dict, parameters);
    bridgeForces_ = !std::holds_alternative<cohesion::NoCapillaryForce>(capillary_) ||
                    !std::holds_alternative<cohesion::NoViscousForce>(viscous_);
    if (bridgeForces_) forceCheck_.emplace(parameters, capillary_, viscous_, referenceRadius_);
    predicted_ = !std::holds_alternative<cohesion::NoViscousForce>(viscous_);
}

double FixPendularLiquid::referenceFilm(double radius) const {
    const double s = radius / referenceRadius_;
    return referenceFilm_ * (s * s);
}

void FixPendularLiquid::setInitialFilms() {
    setInitial(initialFilm_, filmVariable_, reservoirs_.regionIndex("wet", wetInitial_), "film",
               true, [&](int i) { return referenceFilm(atom->radius[i]); });
}

int FixPendularLiquid::setmask() {
    return FixConst::PRE_EXCHANGE | FixConst::POST_NEIGHBOR | FixConst::END_OF_STEP |
           (bridgeForces_ ? FixConst::POST_FORCE : 0) | (predicted_ ? FixConst::POST_INTEGRATE : 0);
}

void FixPendularLiquid::init() {
    PendularFix::init();
    // pendular's bounds on the bridge forces, with this run's pair style and timestep.
    if (forceCheck_)
        if (const auto why = forceCheck_->failure(*lmp, groupbit, world)) fail(*why);
}

void FixPendularLiquid::setup_post_neighbor() { buildPairs(); }

void FixPendularLiquid::post_neighbor() { buildPairs(); }

// Atoms are about to migrate or be reordered (their indices then no longer match pairs_), and
// at the end of a run the commands between runs may write, delete or move atoms: the pair state
// goes to the atoms first.
void FixPendularLiquid::setup_pre_exchange() { syncExtra(); }

void FixPendularLiquid::pre_exchange() { syncExtra(); }

void FixPendularLiquid::post_run() { syncExtra(); }

void FixPendularLiquid::syncExtra() {
    if (!partnersStale_) return;
    partnersStale_ = false;
    storePairs();
}

void FixPendularLiquid::setup(int vflag) {
    // Films that touch must be listed: the skin must reach twice the thickest film.
    LammpsHost host(*this, world);
    forwardToGhosts(value_);
    const double range = transfer::LiquidTransfer::interactionRange(model_, particles({}), host);
    if (range > neighbor->skin)
        fail("neighbor skin " + std::to_string(neighbor->skin) +
             " m is smaller than the reach of the films (2 max h = " + std::to_string(range) +
             " m): raise the skin (neighbor SKIN bin)");
    reservoirs_.start(totalLiquid());
    applyReservoirs();
    partnersStale_ = true;
    fillOutputs();
    // The forces of bridges carried over from a restart act from the first step, with the
    // velocities as they are (pendular's first force evaluation).
    if (predicted_)
        for (int i = 0; i < 3 * atom->nlocal; ++i) kick_[i] = 0.0;
    post_force(vflag);
}

void FixPendularLiquid::post_integrate() {
    // After every initial_integrate (v is v(t + Δt/2)) and before the forces are cleared: the
    // half kick of the last step's total force, as pendular's DemSolver::moveBlock predicts.
    const double h = 0.5 * update->dt;
    for (int i = 0; i < atom->nlocal; ++i)
        for (int c = 0; c < 3; ++c) kick_[3 * i + c] = h * atom->f[i][c] / atom->rmass[i];
}

void FixPendularLiquid::post_force(int vflag) {
    if (!bridgeForces_) return;
    v_init(vflag);
    const int nlocal = atom->nlocal;
    double** x = atom->x;
    double** v = atom->v;
    double** f = atom->f;
    const double* r = atom->radius;
    if (predicted_) forwardToGhosts(kick_, 3);  // ghosts' own v, remapped by LAMMPS, plus kick
    const double* kick = kick_;
    // One std::visit per step; the laws' kernels per pair (cohesion::BridgeForce).
    std::visit(
        [&](const auto& capillary, const auto& viscous) {
            const auto& capillaryLaw = capillary.kernel();
            const auto& viscousLaw = viscous.kernel();
            for (std::size_t k = 0; k < state_.size(); ++k) {
                const transfer::LiquidPairState& s = state_[k];
                if (!s.hasBridge) continue;
                const int i = static_cast<int>(pairs_.first(k));
                const int j = static_cast<int>(pairs_.second(k));
                const Vec3 d(x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]);
                const double distance = d.norm();
                if (!(distance > 0.0)) continue;
                const Vec3 n = d / distance;
                Vec3 dv(v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2]);
                if (kick)
                    for (int c = 0; c < 3; ++c) dv[c] += kick[3 * i + c] - kick[3 * j + c];
                const double vn = dv.dot(n);
                const cohesion::BridgeLane lane{.separation = distance - r[i] - r[j],
                                                .bridgeVolume = s.bridgeVolume,
                                                .ri = r[i],
                                                .rj = r[j],
                                                .normalVelocity = vn};
                const auto b = cohesion::BridgeForce::of(capillaryLaw, viscousLaw, lane);
                if (!b.acts()) continue;
                const Vec3 fi = b.normal() * n;
                int owned[2], count = 0;
                if (i < nlocal) {
                    for (int c = 0; c < 3; ++c) f[i][c] += fi[c];
                    owned[count++] = i;
                }
                if (j < nlocal) {
                    for (int c = 0; c < 3; ++c) f[j][c] -= fi[c];
                    owned[count++] = j;
                }
                if (evflag) {  // v_init() set it (vflag_either stays 0 in LAMMPS 2022)
                    // r_ij ⊗ f_ij; a pair joining two ranks is listed on both, each tallies half.
                    double w[6] = {d.x() * fi.x(), d.y() * fi.y(), d.z() * fi.z(),
                                   d.x() * fi.y(), d.x() * fi.z(), d.y() * fi.z()};
                    v_tally(count, owned, 2.0, w);
                }
            }
        },
        capillary_, viscous_);
}

void FixPendularLiquid::end_of_step() {
    forwardToGhosts(value_);
    LammpsHost host(*this, world);
    transfer::TransferPairs<transfer::LiquidPairState> pairs;
    static_cast<transfer::PairSlots&>(pairs) = pairs_.slots();
    pairs.state = state_;
    pairs.identity = this;
    pairs.revision = pairs_.revision();
    try {
        transfer_.apply(model_, host, particles({}), pairs, update->dt);
    } catch (const std::exception& e) {
        error->one(FLERR, withStyle(e.what()));
    }
    applyReservoirs();
    partnersStale_ = true;
    if (outputsDue()) fillOutputs();
}

void FixPendularLiquid::buildPairs() {
    const int nlocal = atom->nlocal;
    const tagint* tag = atom->tag;
    state_.clear();
    const int cap = partners_.capacity();
    std::vector<std::uint8_t> matched(static_cast<std::size_t>(nlocal) * cap, 0);
    // Looks up the partner tag in an owned atom's entries; marks it matched.
    auto lookup = [&](int a, tagint partner) -> const AtomBridges::Entry* {
        if (a >= nlocal) return nullptr;
        const auto e = partners_.entries(a);
        for (std::size_t k = 0; k < e.size(); ++k)
            if (e[k].partner == static_cast<double>(partner)) {
                matched[static_cast<std::size_t>(a) * cap + k] = 1;
                return &e[k];
            }
        return nullptr;
    };
    pairs_.build(lmp, groupbit, [&](int i, int j) {
        const AtomBridges::Entry* ei = lookup(i, tag[j]);
        const AtomBridges::Entry* ej = lookup(j, tag[i]);
        const AtomBridges::Entry* e = ei ? ei : ej;
        transfer::LiquidPairState s;
        if (e) {
            const int flags = static_cast<int>(e->flags);
            s.hasBridge = flags & 1;
            s.transferContact = flags & 2;
            s.bridgeVolume = e->bridgeVolume;
            s.bridgeRatio = e->lowerShare;
        }
        state_.push_back(s);
    });
    // A bridge whose pair left the list (its surfaces more than the skin apart) would lose
    // track of its liquid: refused, with the remedy. An empty one (emptied by a dryRegion, e.g.
    // below a hopper's orifice where atoms leave the box) holds none and is dropped.
    int lost = 0;
    for (int a = 0; a < nlocal; ++a) {
        const auto e = partners_.entries(a);
        for (std::size_t k = 0; k < e.size(); ++k)
            if (!matched[static_cast<std::size_t>(a) * cap + k] &&
                (static_cast<int>(e[k].flags) & 1) && e[k].bridgeVolume > 0.0)
                ++lost;
    }
    int anyLost = 0;
    MPI_Allreduce(&lost, &anyLost, 1, MPI_INT, MPI_SUM, world);
    if (anyLost)
        fail(std::to_string(anyLost) +
             " bridge ends are no longer in the pair style's neighbour list (their surfaces are "
             "farther apart than the skin before the bridge ruptured): raise the neighbor skin "
             "above the rupture distance");
}

void FixPendularLiquid::storePairs() {
    const int nlocal = atom->nlocal;
    const tagint* tag = atom->tag;
    for (int a = 0; a < nlocal; ++a) partners_.clear(a);
    // An atom with more partners than its storage stops the run from the rank that owns it
    // (error->one: no collective call per step for a rare condition).
    auto store = [&](int atom, const AtomBridges::Entry& e) {
        if (!partners_.add(atom, e))
            error->one(FLERR, withStyle("atom " + std::to_string(tag[atom]) +
                                        " has more than "
                                        "maxPartners = " +
                                        std::to_string(partners_.capacity()) +
                                        " bridges and touching films: raise maxPartners"));
    };
    for (std::size_t k = 0; k < state_.size(); ++k) {
        const transfer::LiquidPairState& s = state_[k];
        if (!s.carriesTransferState()) continue;
        const int i = static_cast<int>(pairs_.first(k));
        const int j = static_cast<int>(pairs_.second(k));
        AtomBridges::Entry e{
            0.0, s.bridgeVolume, s.bridgeRatio,
            (s.hasBridge ? bridgeFlag : 0.0) + (s.transferContact ? contactFlag : 0.0)};
        if (i < nlocal) {
            e.partner = static_cast<double>(tag[j]);
            store(i, e);
        }
        if (j < nlocal) {
            e.partner = static_cast<double>(tag[i]);
            store(j, e);
        }
    }
}

void FixPendularLiquid::applyReservoirs() {
    const int nlocal = atom->nlocal;
    reservoirs_.apply(
        value_, groupbit, [&](int i) { return referenceFilm(atom->radius[i]); },
        [](int) { return 1.0; });
    const int dryRegion = reservoirs_.low();
    // A step's bridge volumes are summed first and then booked (Reservoirs::apply).
    double removed = 0.0;
    if (dryRegion < 0 || !dryBridges_) return;
    // Which atoms are dry is decided by their owners and sent to the ghosts, so that both
    // ranks of a straddling bridge (and both slots of a pair listed twice through periodic
    // images) empty it alike.
    const int nall = nlocal + atom->nghost;
    dry_.assign(static_cast<std::size_t>(nall), 0.0);
    for (int i = 0; i < nlocal; ++i)
        if (reservoirs_.wasInLow(i)) dry_[static_cast<std::size_t>(i)] = 1.0;
    forwardToGhosts(dry_.data());
    // Only the slots of dry atoms are visited (most pairs have none); the emptied bridges are
    // summed in slot order, as a pass over all slots would sum them.
    emptied_.clear();
    for (int a = 0; a < nall; ++a) {
        if (dry_[static_cast<std::size_t>(a)] == 0.0) continue;
        for (const std::uint32_t k :
             pairs_.slotsOf(static_cast<std::uint32_t>(a), static_cast<std::size_t>(nall))) {
            transfer::LiquidPairState& s = state_[k];
            // A bridge with both atoms dry is emptied at the first and skipped at the second.
            if (!s.hasBridge || s.bridgeVolume == 0.0) continue;
            emptied_.emplace_back(k, s.bridgeVolume);
            s.bridgeVolume = 0.0;
        }
    }
    std::sort(emptied_.begin(), emptied_.end());
    for (const auto& [k, volume] : emptied_)
        if (countsPair(k)) removed += volume;
    reservoirs_.bookRemoved(removed);
    if (!emptied_.empty()) pairs_.touch();
}

void FixPendularLiquid::fillOutputs() {
    const int nlocal = atom->nlocal;
    // Columns 3 and 4 first hold the bridges' half volumes and their count, summed per owned
    // atom in slot order (the order storePairs gives an atom's partners).
    for (int i = 0; i < nlocal; ++i) output_[i][2] = output_[i][3] = 0.0;
    for (std::size_t k = 0; k < state_.size(); ++k) {
        const transfer::LiquidPairState& s = state_[k];
        if (!s.hasBridge) continue;
        for (const std::uint32_t a : {pairs_.first(k), pairs_.second(k)})
            if (static_cast<int>(a) < nlocal) {
                output_[a][2] += 0.5 * s.bridgeVolume;
                output_[a][3] += 1.0;
            }
    }
    for (int i = 0; i < nlocal; ++i) {
        output_[i][0] = value_[i];
        output_[i][1] = value_[i] / referenceFilm(atom->radius[i]);
        output_[i][2] = value_[i] + output_[i][2];
    }
}

double FixPendularLiquid::totalLiquid() const {
    core::CompensatedSum sum;  // 10^6 films in a plain sum lose ~1e-11 of the balance
    for (int i = 0; i < atom->nlocal; ++i)
        if (atom->mask[i] & groupbit) sum.add(value_[i]);
    for (std::size_t k = 0; k < state_.size(); ++k)
        if (state_[k].hasBridge && countsPair(k)) sum.add(state_[k].bridgeVolume);
    const double local = sum.value();
    double total = 0.0;
    MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, world);
    return total;
}

void FixPendularLiquid::growExtra(int nmax) {
    partners_.grow(nmax);
    if (predicted_) memory->grow(kick_, 3 * nmax, "pendular/liquid:kick");
}

void FixPendularLiquid::copyExtra(int i, int j) {
    partners_.copy(i, j);
    if (predicted_)
        for (int c = 0; c < 3; ++c) kick_[3 * j + c] = kick_[3 * i + c];
}

void FixPendularLiquid::clearExtra(int i) {
    partners_.clear(i);
    if (predicted_)
        for (int c = 0; c < 3; ++c) kick_[3 * i + c] = 0.0;
}

int FixPendularLiquid::pack_exchange(int i, double* buf) {
    // Atoms migrate after post_integrate: the kick travels with them (after the partners; it is
    // not in restart files, which PendularFix's packing of the partners also writes).
    const int n = PendularFix::pack_exchange(i, buf);
    if (!predicted_) return n;
    for (int c = 0; c < 3; ++c) buf[n + c] = kick_[3 * i + c];
    return n + 3;
}

int FixPendularLiquid::unpack_exchange(int nlocal, double* buf) {
    const int n = PendularFix::unpack_exchange(nlocal, buf);
    if (!predicted_) return n;
    for (int c = 0; c < 3; ++c) kick_[3 * nlocal + c] = buf[n + c];
    return n + 3;
}

double FixPendularLiquid::memory_usage() {
    const double n = atom->nmax;
    return n * sizeof(double) * (1 + outputColumns + (predicted_ ? 3 : 0)) +
           n * partners_.capacity() * sizeof(AtomBridges::Entry) +
           static_cast<double>(state_.capacity()) * sizeof(transfer::LiquidPairState) +
           pairs_.memoryUsage();
}

}  // namespace pendular::lammps
