// pendular's check that the time step resolves the bridge forces, made with LAMMPS's pair style,
// atoms and time step (fix pendular/liquid, docs/lammps.md).
#include "lammps/BridgeForceCheck.hpp"

#include <atom.h>
#include <comm.h>
#include <error.h>
#include <force.h>
#include <lammps.h>
#include <pair.h>
#include <update.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <variant>

#include "cohesion/BridgeForceResolution.hpp"
#include "cohesion/PitoisViscous.hpp"

namespace pendular::lammps {

namespace {

/// How a message names the property that breaks a bound: start "KEY VALUE " when the fix was
/// given it; when Eq. 21 derived it from the other property, start "OTHER V derives KEY = X UNIT
/// by Eq. 21 (with referenceTime), which " and lever "OTHER <= Y OTHER_UNIT, or " (at a given
/// t_ref the two are proportional, so the other must shrink by the same ratio = bound/value).
struct Subject {
    std::string start, lever;
};

Subject subject(const cohesion::BridgeForceParameters::Property& p, const char* key,
                const char* unit, double other, const char* otherKey, const char* otherUnit,
                double ratio) {
    char start[200], lever[100] = "";
    if (!p.derived) {
        std::snprintf(start, sizeof start, "%s %.4g ", key, p.value);
    } else {
        std::snprintf(start, sizeof start,
                      "%s %.4g derives %s = %.4g %s by Eq. 21 (with referenceTime), which ",
                      otherKey, other, key, p.value, unit);
        std::snprintf(lever, sizeof lever, "%s <= %.3g %s, or ", otherKey, other * ratio,
                      otherUnit);
    }
    return {start, lever};
}

}  // namespace

BridgeForceCheck::BridgeForceCheck(const cohesion::BridgeForceParameters& parameters,
                                   const cohesion::CapillaryModel& capillary,
                                   const cohesion::ViscousModel& viscous, double referenceRadius)
    : parameters_(parameters),
      capillary_(!std::holds_alternative<cohesion::NoCapillaryForce>(capillary)),
      referenceRadius_(referenceRadius) {
    if (const auto* pitois = std::get_if<cohesion::PitoisViscous>(&viscous))
        minSeparation_ = pitois->coefficients().minSeparation;
}

std::optional<double> BridgeForceCheck::hookeStiffness(LAMMPS_NS::LAMMPS& lmp) {
    LAMMPS_NS::Force& force = *lmp.force;
    if (!force.pair || !force.pair_style || !force.pair->restartinfo) return std::nullopt;
    const std::string style = force.pair_style;
    if (style.rfind("gran/hooke", 0) != 0) return std::nullopt;  // also the /omp variants
    char* data = nullptr;
    std::size_t size = 0;
    FILE* fp = open_memstream(&data, &size);
    if (!fp) return std::nullopt;
    force.pair->write_restart_settings(fp);
    std::fclose(fp);
    std::optional<double> kn;
    if (size >= sizeof(double)) {
        double value;
        std::memcpy(&value, data, sizeof value);
        if (std::isfinite(value) && value > 0.0) kn = value;
    }
    std::free(data);
    return kn;
}

std::optional<std::string> BridgeForceCheck::failure(LAMMPS_NS::LAMMPS& lmp, int groupbit,
                                                     MPI_Comm world) const {
    if (auto v = viscousFailure(lmp, groupbit, world)) return v;
    return capillaryFailure(lmp);
}

std::optional<std::string> BridgeForceCheck::viscousFailure(LAMMPS_NS::LAMMPS& lmp, int groupbit,
                                                            MPI_Comm world) const {
    if (!minSeparation_) return std::nullopt;
    using cohesion::BridgeForceResolution;
    const LAMMPS_NS::Atom& atom = *lmp.atom;
    const double mu = parameters_.requireViscosity(), cmin = *minSeparation_;
    const double dt = lmp.update->dt;
    // The atom where one step changes the velocity most: its own density and diameter (0 for
    // an atom outside the group).
    auto perStepOf = [&](int i) {
        if (!(atom.mask[i] & groupbit) || !(atom.radius[i] > 0.0)) return 0.0;
        const double d = 2.0 * atom.radius[i];
        const double rho = atom.rmass[i] / (std::acos(-1.0) / 6.0 * d * d * d);
        return BridgeForceResolution::viscousPerStep(mu, cmin, rho, d, dt);
    };
    double local = 0.0;
    for (int i = 0; i < atom.nlocal; ++i) local = std::max(local, perStepOf(i));
    double perStep = 0.0;
    MPI_Allreduce(&local, &perStep, 1, MPI_DOUBLE, MPI_MAX, world);
    const double limit = BridgeForceResolution::maxViscousPerStep;
    if (!(perStep > limit)) return std::nullopt;
    double dLocal = std::numeric_limits<double>::infinity(), d = 0.0;
    for (int i = 0; i < atom.nlocal; ++i)
        if (perStepOf(i) == perStep) dLocal = std::min(dLocal, 2.0 * atom.radius[i]);
    MPI_Allreduce(&dLocal, &d, 1, MPI_DOUBLE, MPI_MIN, world);
    const auto& viscosity = *parameters_.viscosity();
    const Subject who = subject(viscosity, "viscosity", "Pa s",
                                viscosity.derived ? parameters_.requireSurfaceTension() : 0.0,
                                "surfaceTension", "N/m", limit / perStep);
    char buf[900];
    std::snprintf(
        buf, sizeof buf,
        "%sis not resolved by timestep %.4g: the Pitois force (viscousForce pitois) is a "
        "dashpot 6 pi mu_l R*^2/s, largest at s = viscousMinSeparation r_eff = %.3g r_eff, and "
        "one step changes the relative velocity of two atoms of diameter %.4g m by 9 mu_l dt/"
        "(c_min rho d^2) = %.3g (allowed: <= %.2g, as for a contact's dashpot: %sviscosity <= "
        "%.3g Pa s, or timestep <= %.3g, or viscousMinSeparation >= %.3g)",
        who.start.c_str(), dt, cmin, d, perStep, limit, who.lever.c_str(), mu * limit / perStep,
        dt * limit / perStep, cmin * perStep / limit);
    return std::string(buf);
}

std::optional<std::string> BridgeForceCheck::capillaryFailure(LAMMPS_NS::LAMMPS& lmp) const {
    if (!capillary_) return std::nullopt;
    using cohesion::BridgeForceResolution;
    const double limit = BridgeForceResolution::maxCapillaryOverlap;
    const auto kn = hookeStiffness(lmp);
    if (!kn) {
        if (lmp.comm->me == 0)
            lmp.error->warning(
                FLERR, std::string("fix pendular/liquid: the capillary force's resolution "
                                   "(pi sigma_l/k_n <= 0.1) is not checked: pair style ") +
                           (lmp.force->pair_style ? lmp.force->pair_style : "none") +
                           " has no constant k_n (only gran/hooke and gran/hooke/history do)");
        return std::nullopt;
    }
    const double sigma = parameters_.requireSurfaceTension();
    const double overlap = BridgeForceResolution::capillaryOverlap(
        sigma, parameters_.effectiveRadius(), *kn, 2.0 * referenceRadius_);
    if (!(overlap > limit)) return std::nullopt;
    const auto& tension = *parameters_.surfaceTension();
    const Subject who = subject(tension, "surfaceTension", "N/m",
                                tension.derived ? parameters_.requireViscosity() : 0.0, "viscosity",
                                "Pa s", limit / overlap);
    char buf[700];
    std::snprintf(
        buf, sizeof buf,
        "%spulls atoms deeper into contact than the contact resolves: the pair style's spring "
        "(%s, kn = %.4g N/m) balances a bridge's force F_cap = 2 pi sigma_l r_eff at the overlap "
        "F_cap/(k_n d) = pi sigma_l/k_n = %.3g d (allowed: <= %.2g d: %ssurfaceTension <= %.3g N/m "
        "at this kn, or kn >= %.4g N/m)",
        who.start.c_str(), lmp.force->pair_style, *kn, overlap, limit, who.lever.c_str(),
        sigma * limit / overlap, *kn * overlap / limit);
    return std::string(buf);
}

}  // namespace pendular::lammps
