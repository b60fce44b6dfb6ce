// Derivation of the linear spring–dashpot coefficients from the study's inputs (Eqs. 5–10, 26).
#include "contact/ContactParameters.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pendular::contact {

double ContactParameters::stiffnessFromShearRate(double density, double diameter, double shearRate,
                                                 double gammaStar) {
    const double ratio = shearRate / gammaStar;
    return density * diameter * diameter * diameter * ratio * ratio;
}

double ContactParameters::gammaStarOf(double density, double diameter, double shearRate,
                                      double kn) {
    return shearRate * std::pow(diameter, 1.5) / std::sqrt(kn / density);
}

double ContactParameters::dampingFactor(double restitution) {
    if (!(restitution > 0.0 && restitution <= 1.0))
        throw std::invalid_argument("restitution must lie in (0, 1]");
    if (restitution == 1.0) return 0.0;
    const double q = std::numbers::pi / std::log(restitution);
    return std::sqrt(4.0 / (1.0 + q * q));
}

double ContactParameters::normalDamping(double effectiveMass, double kn, double restitution) {
    return dampingFactor(restitution) * std::sqrt(effectiveMass * kn);
}

double ContactParameters::frequency(double effectiveMass, double kn, double etan) {
    const double w2 = kn / effectiveMass - etan * etan / (4.0 * effectiveMass * effectiveMass);
    if (!(w2 > 0.0)) throw std::invalid_argument("contact is overdamped");
    return std::sqrt(w2);
}

double ContactParameters::contactTime(double effectiveMass, double kn, double etan) {
    return std::numbers::pi / frequency(effectiveMass, kn, etan);
}

double ContactParameters::restitution(double effectiveMass, double kn, double etan) {
    return std::exp(-std::numbers::pi * etan /
                    (2.0 * effectiveMass * frequency(effectiveMass, kn, etan)));
}

double ContactParameters::effectiveYoungsModulus(double kn, double effectiveRadius,
                                                 double effectiveMass,
                                                 double characteristicVelocity) {
    const double pre = std::pow(16.0 / 15.0, 0.8) * std::pow(effectiveRadius, 0.4) *
                       std::pow(effectiveMass, 0.2) * std::pow(characteristicVelocity, 0.4);
    return std::pow(kn / pre, 1.25);
}

double ContactParameters::youngsModulus(double effectiveYoungsModulus, double poissonRatio) {
    return 2.0 * (1.0 - poissonRatio * poissonRatio) * effectiveYoungsModulus;
}

}  // namespace pendular::contact
