// fix ID group pendular/liquid: pendular's liquid transfer on LAMMPS atoms (docs/lammps.md).
#include "lammps/FixPendularLiquid.hpp"

#include <atom.h>
#include <comm.h>
#include <domain.h>
#include <error.h>
#include <force.h>
#include <input.h>
#include <memory.h>
#include <modify.h>
#include <neigh_list.h>
#include <neighbor.h>
#include <pair.h>
#include <region.h>
#include <update.h>
#include <variable.h>

#include <cmath>
#include <cstring>
#include <exception>
#include <stdexcept>

#include "cohesion/BridgeForce.hpp"
#include "cohesion/BridgeForceContext.hpp"
#include "cohesion/BridgeForceParameters.hpp"
#include "cohesion/CapillaryModelRegistry.hpp"
#include "cohesion/ViscousModelRegistry.hpp"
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
// Keywords of the fix itself.
const char* const fixKeywords[] = {"shearRate", "diameter",  "film",       "wet",
                                   "wetRegion", "dryRegion", "dryBridges", "maxPartners"};

bool isFixKeyword(const std::string& k) {
    for (const char* f : fixKeywords)
        if (k == f) return true;
    return false;
}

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

std::string withStyle(const std::string& message) {
    return message.rfind(styleWords, 0) == 0 ? message : std::string(styleWords) + ": " + message;
}

}  // namespace

FixPendularLiquid::FixPendularLiquid(LAMMPS* lmp, int narg, char** arg)
    : Fix(lmp, narg, arg), partners_(1) {
    if (narg < 4 || (narg - 3) % 2 != 0)
        fail(
            "expected keyword value pairs after the style (fix ID group pendular/liquid "
            "model A|B1|B2|C epsilon value ...)");
    if (!atom->radius_flag)
        fail(
            "atom_style has no per-atom radius (use atom_style sphere): films and bridges are "
            "sized by the radius");
    if (!atom->tag_enable) fail("atoms must have IDs: bridges are stored by partner ID");
    if (std::strcmp(update->unit_style, "si") != 0)
        fail(std::string("units ") + update->unit_style +
             " is not supported (allowed: si): pendular's models take lengths in m, times in s "
             "and volumes in m^3");
    if (force->newton_pair)
        fail(
            "requires newton_pair off (newton off): then every rank lists every pair of its own "
            "atoms and owned films need no reverse communication");
    const int capacity = partnerCapacity(narg, arg);
    if (capacity < 0) fail("maxPartners must be an integer (allowed: 1 <= value <= 1000)");
    partners_ = AtomBridges(capacity);

    readKeywords(narg, arg);

    restart_global = 1;
    restart_peratom = 1;
    create_attribute = 1;
    peratom_flag = 1;
    size_peratom_cols = outputColumns;
    peratom_freq = 1;
    comm_forward = predicted_ ? 3 : 1;
    nevery = 1;
    maxexchange = 1 + (predicted_ ? 3 : 0) + partners_.maxPackedSize();
    if (bridgeForces_) {
        // The bridge forces enter LAMMPS's virial (compute pressure), as pendular's stress.
        virial_global_flag = virial_peratom_flag = 1;
        thermo_virial = 1;
    }

    grow_arrays(atom->nmax);
    atom->add_callback(Atom::GROW);
    atom->add_callback(Atom::RESTART);
    commArray_ = film_;
    for (int i = 0; i < atom->nlocal; ++i) set_arrays(i);
    setInitialFilms();
}

FixPendularLiquid::~FixPendularLiquid() {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
    memory->destroy(film_);
    memory->destroy(kick_);
    memory->destroy(output_);
}

void FixPendularLiquid::fail(const std::string& text) const { error->all(FLERR, withStyle(text)); }

void FixPendularLiquid::readKeywords(int narg, char** arg) {
    StyleKeywords dict(styleWords);
    for (const auto& [keyword, key] : modelKeywords) dict.define(keyword, key);
    double shearRate = 0.0, diameter = 0.0;
    bool shearGiven = false;
    try {
        for (int a = 3; a < narg; a += 2) {
            const std::string k = arg[a], v = arg[a + 1];
            if (!isFixKeyword(k)) {
                if (!dict.defines(k)) {
                    std::string all;
                    for (const auto& [kw, key] : modelKeywords) all += std::string(kw) + " ";
                    for (const char* f : fixKeywords) all += std::string(f) + " ";
                    throw dict.error("unknown keyword " + k + " (allowed: " + all + ")");
                }
                dict.set(k, v);
                continue;
            }
            StyleKeywords one(styleWords);  // the fix's own keywords, with the same messages
            one.define(k, "fix." + k);
            one.set(k, v);
            if (k == "shearRate") {
                shearRate = one.getReal("fix." + k, core::Range::nonNegative());
                shearGiven = true;
            } else if (k == "diameter") {
                diameter = one.getReal("fix." + k, core::Range::positive());
            } else if (k == "film") {
                if (v.rfind("v_", 0) == 0)
                    filmVariable_ = v.substr(2);
                else
                    initialFilm_ = one.getReal("fix." + k, core::Range::nonNegative());
            } else if (k == "wet") {
                wetInitial_ = v;
            } else if (k == "wetRegion") {
                wetRegionId_ = v;
            } else if (k == "dryRegion") {
                dryRegionId_ = v;
            } else if (k == "dryBridges") {
                dryBridges_ = one.getBool("fix." + k, true);
            }
        }
        if (!dict.contains("liquid.model"))
            throw dict.error("missing required keyword model (allowed: A, B1, B2, C)");
        if (dict.contains("liquid.Gamma") && !shearGiven)
            throw dict.error("keyword Gamma needs keyword shearRate (t_ref = Gamma/shearRate)");
    } catch (const std::invalid_argument& e) {
        fail(e.what());
    }
    (void)regionIndex("wet", wetInitial_);
    (void)regionIndex("wetRegion", wetRegionId_);
    (void)regionIndex("dryRegion", dryRegionId_);
    if (!filmVariable_.empty()) {
        const int v = input->variable->find(filmVariable_.c_str());
        if (v < 0) fail("film variable " + filmVariable_ + " does not exist");
        if (!input->variable->atomstyle(v))
            fail("film variable " + filmVariable_ + " is not an atom-style variable");
    }

    // The reference diameter d_p: given, or the mean diameter of the group's atoms.
    if (diameter == 0.0) {
        double local[2] = {0.0, 0.0}, global[2];
        for (int i = 0; i < atom->nlocal; ++i)
            if (atom->mask[i] & groupbit) {
                local[0] += 2.0 * atom->radius[i];
                local[1] += 1.0;
            }
        MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, world);
        if (global[1] == 0.0)
            fail(
                "the group has no atoms to take the reference diameter from: give keyword "
                "diameter (allowed: 0 < value)");
        diameter = global[0] / global[1];
    }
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

FixPendularLiquid* FixPendularLiquid::find(LAMMPS* lmp, const std::string& id,
                                           const std::string& style) {
    const int i = lmp->modify->find_fix(id);
    if (i < 0)
        lmp->error->all(FLERR, style + ": fix ID " + id +
                                   " does not exist (define the pendular/liquid fix first)");
    auto* f = dynamic_cast<FixPendularLiquid*>(lmp->modify->fix[i]);
    if (!f)
        lmp->error->all(FLERR, style + ": fix " + id + " is of style " +
                                   lmp->modify->fix[i]->style + ", not pendular/liquid");
    return f;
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

int FixPendularLiquid::regionIndex(const std::string& keyword, const std::string& id) const {
    if (id.empty()) return -1;
    const int r = domain->find_region(id);
    if (r < 0) fail(keyword + " " + id + ": region " + id + " does not exist (define it first)");
    return r;
}

void FixPendularLiquid::setInitialFilms() {
    const int nlocal = atom->nlocal;
    std::vector<double> relative(static_cast<std::size_t>(nlocal), initialFilm_);
    if (!filmVariable_.empty() && nlocal > 0) {
        const int v = input->variable->find(filmVariable_.c_str());
        input->variable->compute_atom(v, igroup, relative.data(), 1, 0);
    }
    const int wet = regionIndex("wet", wetInitial_);
    if (wet >= 0) domain->regions[wet]->prematch();
    int bad = 0;
    for (int i = 0; i < nlocal; ++i) {
        if (!(atom->mask[i] & groupbit)) continue;
        double f = relative[static_cast<std::size_t>(i)];
        if (wet >= 0 && inRegion(wet, i)) f = 1.0;
        if (!std::isfinite(f) || f < 0.0) ++bad;
        film_[i] = f * referenceFilm(atom->radius[i]);
    }
    int anyBad = 0;
    MPI_Allreduce(&bad, &anyBad, 1, MPI_INT, MPI_SUM, world);
    if (anyBad)
        fail("film variable " + filmVariable_ + " gives " + std::to_string(anyBad) +
             " atoms a negative or non-finite film (allowed: 0 <= value)");
}

int FixPendularLiquid::setmask() {
    return FixConst::POST_NEIGHBOR | FixConst::END_OF_STEP |
           (bridgeForces_ ? FixConst::POST_FORCE : 0) | (predicted_ ? FixConst::POST_INTEGRATE : 0);
}

void FixPendularLiquid::init() {
    if (force->newton_pair)
        fail(
            "requires newton_pair off (newton off): then every rank lists every pair of its own "
            "atoms and owned films need no reverse communication");
    if (!force->pair || !force->pair_match("gran", 0))
        fail(
            std::string("requires a granular pair style (pair_style granular or gran/*), whose "
                        "neighbour list reaches every touching pair by the radii; pair style is ") +
            (force->pair_style ? force->pair_style : "none"));
    if (std::strcmp(update->unit_style, "si") != 0)
        fail(std::string("units ") + update->unit_style + " is not supported (allowed: si)");
    wetRegion_ = regionIndex("wetRegion", wetRegionId_);
    dryRegion_ = regionIndex("dryRegion", dryRegionId_);
    // pendular's bounds on the bridge forces, with this run's pair style and timestep.
    if (forceCheck_)
        if (const auto why = forceCheck_->failure(*lmp, groupbit, world)) fail(*why);
}

void FixPendularLiquid::setup_post_neighbor() { buildPairs(); }

void FixPendularLiquid::post_neighbor() { buildPairs(); }

void FixPendularLiquid::setup(int vflag) {
    // Films that touch must be listed: the skin must reach twice the thickest film.
    LammpsHost host(*this, world);
    const int nall = atom->nlocal + atom->nghost;
    forwardToGhosts(film_);
    const transfer::TransferParticles view{
        {reinterpret_cast<const Vec3*>(atom->x[0]), static_cast<std::size_t>(nall)},
        {atom->radius, static_cast<std::size_t>(nall)},
        {film_, static_cast<std::size_t>(nall)},
        {}};
    const double range = transfer::LiquidTransfer::interactionRange(model_, view, host);
    if (range > neighbor->skin)
        fail("neighbor skin " + std::to_string(neighbor->skin) +
             " m is smaller than the reach of the films (2 max h = " + std::to_string(range) +
             " m): raise the skin (neighbor SKIN bin)");
    if (!booksStarted_) {
        initialTotal_ = totalLiquid();
        booksStarted_ = true;
    }
    applyReservoirs();
    storePairs();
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
                const int i = static_cast<int>(first_[k]), j = static_cast<int>(second_[k]);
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
    forwardToGhosts(film_);
    LammpsHost host(*this, world);
    const int nall = atom->nlocal + atom->nghost;
    const transfer::TransferParticles view{
        {reinterpret_cast<const Vec3*>(atom->x[0]), static_cast<std::size_t>(nall)},
        {atom->radius, static_cast<std::size_t>(nall)},
        {film_, static_cast<std::size_t>(nall)},
        {}};
    transfer::TransferPairs<transfer::LiquidPairState> pairs;
    static_cast<transfer::PairSlots&>(pairs) = slots_;
    pairs.state = state_;
    pairs.identity = this;
    pairs.revision = revision_;
    try {
        transfer_.apply(model_, host, view, pairs, update->dt);
    } catch (const std::exception& e) {
        error->one(FLERR, withStyle(e.what()));
    }
    applyReservoirs();
    storePairs();
    fillOutputs();
}

void FixPendularLiquid::buildPairs() {
    const int nlocal = atom->nlocal;
    const int* mask = atom->mask;
    const tagint* tag = atom->tag;
    first_.clear();
    second_.clear();
    state_.clear();
    const int cap = partners_.capacity();
    std::vector<std::uint8_t> matched(static_cast<std::size_t>(nlocal) * cap, 0);
    NeighList* list = force->pair ? force->pair->list : nullptr;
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
    if (list) {
        for (int ii = 0; ii < list->inum; ++ii) {
            const int i = list->ilist[ii];
            if (!(mask[i] & groupbit)) continue;
            const int* jlist = list->firstneigh[i];
            for (int jj = 0; jj < list->numneigh[i]; ++jj) {
                const int j = jlist[jj] & NEIGHMASK;
                if (!(mask[j] & groupbit) || tag[i] == tag[j]) continue;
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
                const bool iLower = tag[i] < tag[j];
                first_.push_back(static_cast<std::uint32_t>(iLower ? i : j));
                second_.push_back(static_cast<std::uint32_t>(iLower ? j : i));
                state_.push_back(s);
            }
        }
    }
    // A bridge whose pair left the list (its surfaces more than the skin apart) would lose
    // track of its liquid: refused, with the remedy.
    int lost = 0;
    for (int a = 0; a < nlocal; ++a) {
        const auto e = partners_.entries(a);
        for (std::size_t k = 0; k < e.size(); ++k)
            if (!matched[static_cast<std::size_t>(a) * cap + k] &&
                (static_cast<int>(e[k].flags) & 1))
                ++lost;
    }
    int anyLost = 0;
    MPI_Allreduce(&lost, &anyLost, 1, MPI_INT, MPI_SUM, world);
    if (anyLost)
        fail(std::to_string(anyLost) +
             " bridge ends are no longer in the pair style's neighbour list (their surfaces are "
             "farther apart than the skin before the bridge ruptured): raise the neighbor skin "
             "above the rupture distance");
    slots_.first = first_;
    slots_.second = second_;
    slots_.threads = 1;
    ++revision_;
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
        const int i = static_cast<int>(first_[k]), j = static_cast<int>(second_[k]);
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

bool FixPendularLiquid::inRegion(int regionIndex, int i) const {
    // Regions see the atom in the box: between re-neighbourings an owned atom may have left it
    // through a periodic face (its image inside is where the region must find it).
    double p[3] = {atom->x[i][0], atom->x[i][1], atom->x[i][2]};
    domain->remap(p);
    return domain->regions[regionIndex]->match(p[0], p[1], p[2]);
}

void FixPendularLiquid::applyReservoirs() {
    const int nlocal = atom->nlocal;
    auto reset = [&](int regionIndex, bool wet) {
        if (regionIndex < 0) return;
        domain->regions[regionIndex]->prematch();
        for (int i = 0; i < nlocal; ++i) {
            if (!(atom->mask[i] & groupbit) || !inRegion(regionIndex, i)) continue;
            const double target = wet ? referenceFilm(atom->radius[i]) : 0.0;
            const double change = target - film_[i];
            if (change > 0.0)
                injected_ += change;
            else
                removed_ -= change;
            film_[i] = target;
        }
    };
    reset(wetRegion_, true);
    reset(dryRegion_, false);
    if (dryRegion_ < 0 || !dryBridges_) return;
    // Which atoms are dry is decided by their owners and sent to the ghosts, so that both
    // ranks of a straddling bridge (and both slots of a pair listed twice through periodic
    // images) empty it alike.
    const int nall = nlocal + atom->nghost;
    dry_.assign(static_cast<std::size_t>(nall), 0.0);
    for (int i = 0; i < nlocal; ++i)
        if (inRegion(dryRegion_, i)) dry_[static_cast<std::size_t>(i)] = 1.0;
    forwardToGhosts(dry_.data());
    bool changed = false;
    for (std::size_t k = 0; k < state_.size(); ++k) {
        transfer::LiquidPairState& s = state_[k];
        if (!s.hasBridge || s.bridgeVolume == 0.0) continue;
        if (dry_[first_[k]] == 0.0 && dry_[second_[k]] == 0.0) continue;
        if (countsPair(k)) removed_ += s.bridgeVolume;
        s.bridgeVolume = 0.0;
        changed = true;
    }
    if (changed) ++revision_;
}

void FixPendularLiquid::fillOutputs() {
    for (int i = 0; i < atom->nlocal; ++i) {
        double bridged = 0.0, count = 0.0;
        for (const auto& e : partners_.entries(i))
            if (static_cast<int>(e.flags) & 1) {
                bridged += 0.5 * e.bridgeVolume;
                count += 1.0;
            }
        output_[i][0] = film_[i];
        output_[i][1] = film_[i] / referenceFilm(atom->radius[i]);
        output_[i][2] = film_[i] + bridged;
        output_[i][3] = count;
    }
}

bool FixPendularLiquid::countsPair(std::size_t slot) const {
    const int nlocal = atom->nlocal;
    const bool firstOwned = static_cast<int>(first_[slot]) < nlocal;
    return firstOwned;  // first has the lower tag: owned pairs and owned lower ends count
}

double FixPendularLiquid::totalLiquid() const {
    double local = 0.0;
    for (int i = 0; i < atom->nlocal; ++i)
        if (atom->mask[i] & groupbit) local += film_[i];
    for (std::size_t k = 0; k < state_.size(); ++k)
        if (state_[k].hasBridge && countsPair(k)) local += state_[k].bridgeVolume;
    double total = 0.0;
    MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, world);
    return total;
}

FixPendularLiquid::Books FixPendularLiquid::books() const {
    double local[2] = {injected_, removed_}, global[2];
    MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, world);
    return {initialTotal_, global[0], global[1]};
}

std::span<const double> FixPendularLiquid::films() const {
    return {film_, static_cast<std::size_t>(atom->nlocal + atom->nghost)};
}

void FixPendularLiquid::forwardToGhosts(double* perAtom, int width) {
    commArray_ = perAtom;
    commWidth_ = width;
    comm->forward_comm_fix(this, width);
    commArray_ = film_;
    commWidth_ = 1;
}

int FixPendularLiquid::pack_forward_comm(int n, int* list, double* buf, int, int*) {
    const int w = commWidth_;
    for (int m = 0; m < n; ++m)
        for (int c = 0; c < w; ++c) buf[w * m + c] = commArray_[w * list[m] + c];
    return w * n;
}

void FixPendularLiquid::unpack_forward_comm(int n, int first, double* buf) {
    const int w = commWidth_;
    for (int m = 0; m < n; ++m)
        for (int c = 0; c < w; ++c) commArray_[w * (first + m) + c] = buf[w * m + c];
}

void FixPendularLiquid::grow_arrays(int nmax) {
    memory->grow(film_, nmax, "pendular/liquid:film");
    memory->grow(output_, nmax, outputColumns, "pendular/liquid:output");
    partners_.grow(nmax);
    if (predicted_) memory->grow(kick_, 3 * nmax, "pendular/liquid:kick");
    array_atom = output_;
    commArray_ = film_;
}

void FixPendularLiquid::copy_arrays(int i, int j, int) {
    film_[j] = film_[i];
    for (int c = 0; c < outputColumns; ++c) output_[j][c] = output_[i][c];
    partners_.copy(i, j);
    if (predicted_)
        for (int c = 0; c < 3; ++c) kick_[3 * j + c] = kick_[3 * i + c];
}

void FixPendularLiquid::set_arrays(int i) {
    film_[i] = 0.0;
    for (int c = 0; c < outputColumns; ++c) output_[i][c] = 0.0;
    partners_.clear(i);
    if (predicted_)
        for (int c = 0; c < 3; ++c) kick_[3 * i + c] = 0.0;
}

int FixPendularLiquid::pack_exchange(int i, double* buf) {
    // Atoms migrate after post_integrate: the kick travels with them.
    buf[0] = film_[i];
    const int k = predicted_ ? 3 : 0;
    for (int c = 0; c < k; ++c) buf[1 + c] = kick_[3 * i + c];
    return 1 + k + partners_.pack(i, buf + 1 + k);
}

int FixPendularLiquid::unpack_exchange(int nlocal, double* buf) {
    film_[nlocal] = buf[0];
    for (int c = 0; c < outputColumns; ++c) output_[nlocal][c] = 0.0;
    const int k = predicted_ ? 3 : 0;
    for (int c = 0; c < k; ++c) kick_[3 * nlocal + c] = buf[1 + c];
    const int n = partners_.unpack(nlocal, buf + 1 + k);
    if (n < 0) error->one(FLERR, withStyle("exchange buffer holds more partners than maxPartners"));
    return 1 + k + n;
}

int FixPendularLiquid::pack_restart(int i, double* buf) {
    // LAMMPS's convention: the first value is the count of values, itself included.
    buf[1] = film_[i];
    const int n = 2 + partners_.pack(i, buf + 2);
    buf[0] = n;
    return n;
}

void FixPendularLiquid::unpack_restart(int nlocal, int nth) {
    double** extra = atom->extra;
    int m = 0;
    for (int i = 0; i < nth; ++i) m += static_cast<int>(extra[nlocal][m]);
    film_[nlocal] = extra[nlocal][m + 1];
    if (partners_.unpack(nlocal, &extra[nlocal][m + 2]) < 0)
        error->one(FLERR, withStyle("restart file holds more partners than maxPartners = " +
                                    std::to_string(partners_.capacity()) + " of this fix"));
}

int FixPendularLiquid::size_restart(int i) { return 2 + partners_.packedSize(i); }

int FixPendularLiquid::maxsize_restart() { return 2 + partners_.maxPackedSize(); }

void FixPendularLiquid::write_restart(FILE* fp) {
    const Books b = books();  // collective: every rank calls write_restart
    if (comm->me != 0) return;
    const double values[4] = {booksStarted_ ? 1.0 : 0.0, b.initial, b.injected, b.removed};
    const int size = sizeof(values);
    std::fwrite(&size, sizeof(int), 1, fp);
    std::fwrite(values, sizeof(double), 4, fp);
}

void FixPendularLiquid::restart(char* buf) {
    const auto* values = reinterpret_cast<const double*>(buf);
    booksStarted_ = values[0] != 0.0;
    initialTotal_ = values[1];
    // The books are sums over ranks: rank 0 carries what came before.
    injected_ = comm->me == 0 ? values[2] : 0.0;
    removed_ = comm->me == 0 ? values[3] : 0.0;
}

double FixPendularLiquid::memory_usage() {
    const double n = atom->nmax;
    return n * sizeof(double) * (1 + outputColumns + (predicted_ ? 3 : 0)) +
           n * partners_.capacity() * sizeof(AtomBridges::Entry) +
           static_cast<double>(state_.capacity()) *
               (sizeof(transfer::LiquidPairState) + 2 * sizeof(std::uint32_t));
}

}  // namespace pendular::lammps
