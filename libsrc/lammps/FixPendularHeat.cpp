// fix ID group pendular/heat: pendular's heat conduction on LAMMPS atoms (docs/lammps.md).
#include "lammps/FixPendularHeat.hpp"

#include <atom.h>
#include <update.h>

#include <cmath>
#include <exception>
#include <numbers>
#include <stdexcept>

#include "core/CompensatedSum.hpp"
#include "lammps/LammpsHost.hpp"
#include "lammps/StyleKeywords.hpp"
#include "transfer/heat/HeatContext.hpp"
#include "transfer/heat/HeatModelRegistry.hpp"
#include "transfer/heat/HeatTransferImpl.hpp"

namespace pendular::lammps {

using namespace LAMMPS_NS;

namespace {

constexpr const char* styleWords = "fix pendular/heat";

// The LAMMPS keywords that stand for pendular's case keys (docs/cases.md, [heat]).
const std::pair<const char*, const char*> modelKeywords[] = {
    {"model", "heat.model"},
    {"conductivity", "heat.conductivity"},
    {"Pe", "heat.Pe"},
    {"conductanceConstant", "heat.conductanceConstant"},
    {"heatCapacity", "heat.heatCapacity"},
    {"referenceTemperature", "heat.referenceTemperature"},
};
// Keywords of the fix itself: those every transfer fix has (PendularFix), and density.
const PendularFix::CommonWords commonWords{.initial = "temperature",
                                           .initialRegion = "hot",
                                           .highRegion = "hotRegion",
                                           .lowRegion = "coldRegion",
                                           .initialRange = core::Range::any()};
const char* const extraKeywords[] = {"density"};

}  // namespace

FixPendularHeat::FixPendularHeat(LAMMPS* lmp, int narg, char** arg)
    : PendularFix(lmp, narg, arg, styleName, outputColumns) {
    if (!atom->rmass_flag)
        fail("atom_style has no per-atom mass (use atom_style sphere): m_i c_p dθ_i/dt = Σ Q");
    readKeywords(narg, arg);
    startArrays(0);
    setInitial(initialTemperature_, temperatureVariable_,
               reservoirs_.regionIndex("hot", hotInitial_), "temperature", false,
               [](int) { return 1.0; });
}

void FixPendularHeat::readKeywords(int narg, char** arg) {
    StyleKeywords dict(styleWords);
    double density = 0.0;
    CommonSettings c;
    try {
        c = readArguments(dict, narg, arg, modelKeywords, commonWords, extraKeywords,
                          [&](const std::string& k, const std::string&, const StyleKeywords& one) {
                              if (k == "density")
                                  density = one.getReal("fix." + k, core::Range::positive());
                          });
        const bool shearGiven = c.shearGiven;
        if (!dict.contains("heat.model")) dict.set("model", "conduction");
        if (dict.contains("heat.Pe") && !shearGiven)
            throw dict.error(
                "keyword Pe needs keyword shearRate (K = shearRate (d/2)^2 rho c_p/Pe)");
        if (shearGiven && !dict.contains("heat.Pe"))
            throw dict.error("keyword shearRate is used only with keyword Pe");
    } catch (const std::invalid_argument& e) {
        fail(e.what());
    }
    checkCommon(c, commonWords);
    initialTemperature_ = c.initial;
    temperatureVariable_ = c.variable;
    hotInitial_ = c.initialRegion;
    const double shearRate = c.shearRate, diameter = c.diameter;
    // The reference density: given, or the mean over the group's atoms.
    if (density == 0.0)
        density = groupMean(
            [&](int i) {
                const double r = atom->radius[i];
                return atom->rmass[i] / (4.0 / 3.0 * std::numbers::pi * r * r * r);
            },
            "density");

    try {
        const transfer::HeatContext context{
            .shearRate = shearRate, .diameter = diameter, .density = density};
        context.validate();
        model_ = transfer::HeatModelRegistry::create(dict, context);
        const std::string name(transfer::HeatModelRegistry::nameOf(model_));
        if (!std::holds_alternative<transfer::HeatConduction>(model_))
            throw dict.error("model " + name + " moves no heat (allowed: conduction)");
        dict.checkAllRead(name);
        const double r = 0.5 * diameter;
        const auto& c = conduction();
        atomEnergy_ = density * 4.0 / 3.0 * std::numbers::pi * r * r * r * c.heatCapacity() *
                      c.referenceTemperature();
    } catch (const std::exception& e) {
        fail(e.what());
    }
}

const transfer::HeatConduction& FixPendularHeat::conduction() const {
    return std::get<transfer::HeatConduction>(model_);
}

double FixPendularHeat::energyPerUnit(int i) const {
    const auto& c = conduction();
    return atom->rmass[i] * c.heatCapacity() * c.referenceTemperature();
}

int FixPendularHeat::setmask() { return FixConst::POST_NEIGHBOR | FixConst::END_OF_STEP; }

void FixPendularHeat::init() {
    PendularFix::init();
    if (!atom->rmass_flag) fail("atom_style has no per-atom mass (use atom_style sphere)");
}

void FixPendularHeat::setup_post_neighbor() {
    pairs_.build(lmp, groupbit, [](int, int) {});
}

void FixPendularHeat::post_neighbor() {
    pairs_.build(lmp, groupbit, [](int, int) {});
}

void FixPendularHeat::setup(int) {
    reservoirs_.start(thermalEnergy());
    applyReservoirs();
    fillOutputs();
}

void FixPendularHeat::end_of_step() {
    forwardToGhosts(value_);
    LammpsHost host(*this, world);
    const auto nall = static_cast<std::size_t>(atom->nlocal + atom->nghost);
    try {
        transfer_.apply(model_, host, particles({atom->rmass, nall}), pairs_.slots(), update->dt);
    } catch (const std::exception& e) {
        error->one(FLERR, withStyle(e.what()));
    }
    applyReservoirs();
    if (outputsDue()) fillOutputs();
}

void FixPendularHeat::applyReservoirs() {
    reservoirs_.apply(
        value_, groupbit, [](int) { return 1.0; }, [&](int i) { return energyPerUnit(i); });
}

void FixPendularHeat::fillOutputs() {
    const int nlocal = atom->nlocal;
    double** x = atom->x;
    const double* r = atom->radius;
    for (int i = 0; i < nlocal; ++i) {
        output_[i][0] = value_[i];
        output_[i][1] = 0.0;
    }
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
        const int i = static_cast<int>(pairs_.first(k)), j = static_cast<int>(pairs_.second(k));
        if (i >= nlocal && j >= nlocal) continue;
        double d2 = 0.0;
        for (int c = 0; c < 3; ++c) d2 += (x[i][c] - x[j][c]) * (x[i][c] - x[j][c]);
        if (!(std::sqrt(d2) < r[i] + r[j])) continue;
        if (i < nlocal) output_[i][1] += 1.0;
        if (j < nlocal) output_[j][1] += 1.0;
    }
}

double FixPendularHeat::thermalEnergy() const {
    core::CompensatedSum sum;
    for (int i = 0; i < atom->nlocal; ++i)
        if (atom->mask[i] & groupbit) sum.add(energyPerUnit(i) * value_[i]);
    const double local = sum.value();
    double total = 0.0;
    MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, world);
    return total;
}

double FixPendularHeat::memory_usage() {
    return static_cast<double>(atom->nmax) * sizeof(double) * (1 + outputColumns) +
           pairs_.memoryUsage() + sizeof(double) * static_cast<double>(transfer_.rates().size());
}

}  // namespace pendular::lammps
