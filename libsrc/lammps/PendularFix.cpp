// What pendular's LAMMPS fixes share (docs/lammps.md).
#include "lammps/PendularFix.hpp"

#include <atom.h>
#include <comm.h>
#include <domain.h>
#include <force.h>
#include <input.h>
#include <memory.h>
#include <region.h>
#include <update.h>
#include <variable.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "lammps/StyleKeywords.hpp"

namespace pendular::lammps {

using namespace LAMMPS_NS;

namespace {
constexpr const char* newtonReason =
    "requires newton_pair off (newton off): then every rank lists every pair of its own atoms "
    "and owned values need no reverse communication";
}

PendularFix::PendularFix(LAMMPS* lmp, int narg, char** arg, const char* style, int outputColumns)
    : Fix(lmp, narg, arg),
      style_(style),
      outputColumns_(outputColumns),
      reservoirs_(lmp, std::string("fix ") + style) {
    if (narg < 4 || (narg - 3) % 2 != 0)
        fail("expected keyword value pairs after the style (fix ID group " + style_ +
             " keyword value ...)");
    if (!atom->radius_flag)
        fail(
            "atom_style has no per-atom radius (use atom_style sphere): contacts, films and "
            "bridges are sized by the radius");
    if (!atom->tag_enable) fail("atoms must have IDs: pairs and bridges are stored by atom ID");
    if (std::strcmp(update->unit_style, "si") != 0)
        fail(std::string("units ") + update->unit_style +
             " is not supported (allowed: si): pendular's models take lengths in m, times in s, "
             "volumes in m^3 and energies in J");
    if (force->newton_pair) fail(newtonReason);
    restart_global = 1;
    restart_peratom = 1;
    create_attribute = 1;
    peratom_flag = 1;
    size_peratom_cols = outputColumns_;
    peratom_freq = 1;
    comm_forward = 1;
    nevery = 1;
}

PendularFix::~PendularFix() {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
    memory->destroy(value_);
    memory->destroy(output_);
}

void PendularFix::startArrays(int extraExchange) {
    extraExchange_ = extraExchange;
    maxexchange = 1 + extraExchange;
    grow_arrays(atom->nmax);
    atom->add_callback(Atom::GROW);
    atom->add_callback(Atom::RESTART);
    commArray_ = value_;
    for (int i = 0; i < atom->nlocal; ++i) set_arrays(i);
}

std::string PendularFix::withStyle(const std::string& message) const {
    const std::string words = "fix " + style_;
    return message.rfind(words, 0) == 0 ? message : words + ": " + message;
}

void PendularFix::fail(const std::string& text) const { error->all(FLERR, withStyle(text)); }

void PendularFix::init() {
    if (force->newton_pair) fail(newtonReason);
    if (!force->pair || !force->pair_match("gran", 0))
        fail(
            std::string("requires a granular pair style (pair_style granular or gran/*), whose "
                        "neighbour list reaches every touching pair by the radii; pair style is ") +
            (force->pair_style ? force->pair_style : "none"));
    if (std::strcmp(update->unit_style, "si") != 0)
        fail(std::string("units ") + update->unit_style + " is not supported (allowed: si)");
    reservoirs_.init();
}

PendularFix::CommonSettings PendularFix::readArguments(StyleKeywords& dict, int narg, char** arg,
                                                       KeywordMap model, const CommonWords& words,
                                                       std::span<const char* const> extraWords,
                                                       const FixKeyword& onFix) {
    for (const auto& [keyword, key] : model) dict.define(keyword, key);
    const std::string common[] = {"shearRate",         "diameter",       words.initial,
                                  words.initialRegion, words.highRegion, words.lowRegion,
                                  "outputEvery"};
    auto isFixKeyword = [&](const std::string& k) {
        for (const std::string& f : common)
            if (k == f) return true;
        for (const char* f : extraWords)
            if (k == f) return true;
        return false;
    };
    const std::string styleWords = "fix " + style_;
    CommonSettings c;
    std::string high, low;
    for (int a = 3; a < narg; a += 2) {
        const std::string k = arg[a], v = arg[a + 1];
        if (!isFixKeyword(k)) {
            if (!dict.defines(k)) {
                std::string all;
                for (const auto& [kw, key] : model) all += std::string(kw) + " ";
                for (const std::string& f : common) all += f + " ";
                for (const char* f : extraWords) all += std::string(f) + " ";
                throw dict.error("unknown keyword " + k + " (allowed: " + all + ")");
            }
            dict.set(k, v);
            continue;
        }
        StyleKeywords one(styleWords);  // the fix's own keywords, with the same messages
        one.define(k, "fix." + k);
        one.set(k, v);
        if (k == "shearRate") {
            c.shearRate = one.getReal("fix." + k, core::Range::nonNegative());
            c.shearGiven = true;
        } else if (k == "diameter") {
            c.diameter = one.getReal("fix." + k, core::Range::positive());
        } else if (k == words.initial) {
            if (v.rfind("v_", 0) == 0)
                c.variable = v.substr(2);
            else
                c.initial = one.getReal("fix." + k, words.initialRange);
        } else if (k == words.initialRegion) {
            c.initialRegion = v;
        } else if (k == words.highRegion) {
            high = v;
        } else if (k == words.lowRegion) {
            low = v;
        } else if (k == "outputEvery") {
            // LAMMPS's readers (dump custom, compute reduce, variables, fix ave/atom) refuse
            // steps that are not multiples of peratom_freq.
            peratom_freq = static_cast<int>(one.getInt("fix." + k, 1, core::Range::atLeast(1)));
        } else {
            onFix(k, v, one);
        }
    }
    reservoirs_.setHigh(words.highRegion, high);
    reservoirs_.setLow(words.lowRegion, low);
    return c;
}

void PendularFix::checkCommon(CommonSettings& c, const CommonWords& words) {
    (void)reservoirs_.regionIndex(words.initialRegion, c.initialRegion);
    checkVariable(words.initial, c.variable);
    // The reference diameter d_p: given, or the mean diameter of the group's atoms.
    if (c.diameter == 0.0)
        c.diameter = groupMean([&](int i) { return 2.0 * atom->radius[i]; }, "diameter");
}

double PendularFix::groupMean(const std::function<double(int)>& quantity,
                              const std::string& keyword) const {
    double local[2] = {0.0, 0.0}, global[2];
    for (int i = 0; i < atom->nlocal; ++i)
        if (atom->mask[i] & groupbit) {
            local[0] += quantity(i);
            local[1] += 1.0;
        }
    MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, world);
    if (global[1] == 0.0)
        fail("the group has no atoms to take the reference " + keyword + " from: give keyword " +
             keyword + " (allowed: 0 < value)");
    return global[0] / global[1];
}

void PendularFix::checkVariable(const std::string& what, const std::string& name) const {
    if (name.empty()) return;
    const int v = input->variable->find(name.c_str());
    if (v < 0) fail(what + " variable " + name + " does not exist");
    if (!input->variable->atomstyle(v))
        fail(what + " variable " + name + " is not an atom-style variable");
}

void PendularFix::setInitial(double value, const std::string& variable, int region,
                             const std::string& what, bool nonNegative,
                             const std::function<double(int)>& scale) {
    const int nlocal = atom->nlocal;
    std::vector<double> given(static_cast<std::size_t>(nlocal), value);
    if (!variable.empty() && nlocal > 0) {
        const int v = input->variable->find(variable.c_str());
        input->variable->compute_atom(v, igroup, given.data(), 1, 0);
    }
    if (region >= 0) domain->regions[region]->prematch();
    int bad = 0;
    for (int i = 0; i < nlocal; ++i) {
        if (!(atom->mask[i] & groupbit)) continue;
        double f = given[static_cast<std::size_t>(i)];
        if (region >= 0 && reservoirs_.inRegion(region, i)) f = 1.0;
        if (!std::isfinite(f) || (nonNegative && f < 0.0)) ++bad;
        value_[i] = f * scale(i);
    }
    int anyBad = 0;
    MPI_Allreduce(&bad, &anyBad, 1, MPI_INT, MPI_SUM, world);
    if (anyBad)
        fail(what + " variable " + variable + " gives " + std::to_string(anyBad) + " atoms a " +
             (nonNegative ? "negative or non-finite " : "non-finite ") + what +
             (nonNegative ? " (allowed: 0 <= value)" : " (allowed: a finite number)"));
}

transfer::TransferParticles PendularFix::particles(std::span<const double> mass) const {
    const auto nall = static_cast<std::size_t>(atom->nlocal + atom->nghost);
    return {{reinterpret_cast<const Vec3*>(atom->x[0]), nall},
            {atom->radius, nall},
            {value_, nall},
            mass.empty() ? mass : mass.first(nall)};
}

std::span<const double> PendularFix::values() const {
    return {value_, static_cast<std::size_t>(atom->nlocal + atom->nghost)};
}

bool PendularFix::outputsDue() const { return update->ntimestep % peratom_freq == 0; }

bool PendularFix::countsPair(std::size_t k) const { return pairs_.countsPair(k, atom->nlocal); }

void PendularFix::forwardToGhosts(double* perAtom, int width) {
    commArray_ = perAtom;
    commWidth_ = width;
    comm->forward_comm_fix(this, width);
    commArray_ = value_;
    commWidth_ = 1;
}

int PendularFix::pack_forward_comm(int n, int* list, double* buf, int, int*) {
    const int w = commWidth_;
    if (w == 1) {  // the passes' arrays, several times per step
        for (int m = 0; m < n; ++m) buf[m] = commArray_[list[m]];
        return n;
    }
    for (int m = 0; m < n; ++m)
        for (int c = 0; c < w; ++c) buf[w * m + c] = commArray_[w * list[m] + c];
    return w * n;
}

void PendularFix::unpack_forward_comm(int n, int first, double* buf) {
    const int w = commWidth_;
    if (w == 1) {
        for (int m = 0; m < n; ++m) commArray_[first + m] = buf[m];
        return;
    }
    for (int m = 0; m < n; ++m)
        for (int c = 0; c < w; ++c) commArray_[w * (first + m) + c] = buf[w * m + c];
}

void PendularFix::grow_arrays(int nmax) {
    memory->grow(value_, nmax, (style_ + ":value").c_str());
    memory->grow(output_, nmax, outputColumns_, (style_ + ":output").c_str());
    growExtra(nmax);
    array_atom = output_;
    commArray_ = value_;
}

void PendularFix::copy_arrays(int i, int j, int) {
    syncExtra();
    value_[j] = value_[i];
    for (int c = 0; c < outputColumns_; ++c) output_[j][c] = output_[i][c];
    copyExtra(i, j);
}

void PendularFix::set_arrays(int i) {
    value_[i] = 0.0;
    for (int c = 0; c < outputColumns_; ++c) output_[i][c] = 0.0;
    clearExtra(i);
}

int PendularFix::pack_exchange(int i, double* buf) {
    syncExtra();
    buf[0] = value_[i];
    return 1 + packExtra(i, buf + 1);
}

int PendularFix::unpack_exchange(int nlocal, double* buf) {
    syncExtra();
    value_[nlocal] = buf[0];
    for (int c = 0; c < outputColumns_; ++c) output_[nlocal][c] = 0.0;
    const int n = unpackExtra(nlocal, buf + 1);
    if (n < 0)
        error->one(FLERR, withStyle("exchange buffer holds more than " + extraLimit() + " allows"));
    return 1 + n;
}

int PendularFix::pack_restart(int i, double* buf) {
    syncExtra();
    // LAMMPS's convention: the first value is the count of values, itself included.
    buf[1] = value_[i];
    const int n = 2 + packExtra(i, buf + 2);
    buf[0] = n;
    return n;
}

void PendularFix::unpack_restart(int nlocal, int nth) {
    double** extra = atom->extra;
    int m = 0;
    for (int i = 0; i < nth; ++i) m += static_cast<int>(extra[nlocal][m]);
    value_[nlocal] = extra[nlocal][m + 1];
    if (unpackExtra(nlocal, &extra[nlocal][m + 2]) < 0)
        error->one(FLERR, withStyle("restart file holds more than " + extraLimit() +
                                    " of this fix allows"));
}

int PendularFix::size_restart(int i) {
    syncExtra();
    return 2 + extraSize(i);
}

int PendularFix::maxsize_restart() { return 2 + maxExtraSize(); }

void PendularFix::write_restart(FILE* fp) { reservoirs_.writeRestart(fp); }

void PendularFix::restart(char* buf) { reservoirs_.readRestart(buf); }

}  // namespace pendular::lammps
