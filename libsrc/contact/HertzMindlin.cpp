// Hertz normal and Mindlin–Deresiewicz tangential contact with Tsuji damping (docs/physics.md §1).
#include "contact/HertzMindlin.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pendular::contact {

HertzMindlin::HertzMindlin(const Coefficients& c) : c_(c) {
    if (!(c.effectiveYoungsModulus > 0.0))
        throw std::invalid_argument("HertzMindlin: Y* must be positive");
    if (!(c.effectiveShearModulus > 0.0))
        throw std::invalid_argument("HertzMindlin: G* must be positive");
    if (!(c.friction >= 0.0))
        throw std::invalid_argument("HertzMindlin: friction must be non-negative");
    damping_ = dampingFactor(c.restitution);
}

HertzMindlin::Coefficients HertzMindlin::ofMaterial(double youngsModulus, double poissonRatio,
                                                    double restitution, double friction) {
    if (!(poissonRatio >= 0.0 && poissonRatio < 0.5))
        throw std::invalid_argument("HertzMindlin: Poisson's ratio must lie in [0, 0.5)");
    return {.effectiveYoungsModulus = youngsModulus / (2.0 * (1.0 - poissonRatio * poissonRatio)),
            .effectiveShearModulus =
                youngsModulus / (4.0 * (2.0 - poissonRatio) * (1.0 + poissonRatio)),
            .restitution = restitution,
            .friction = friction};
}

HertzMindlin HertzMindlin::read(const core::Dictionary&, const ContactContext& context) {
    const double nu = context.poissonRatio;
    if (context.youngsModulus > 0.0)
        return HertzMindlin(
            ofMaterial(context.youngsModulus, nu, context.restitution, context.friction));
    const double r = 0.5 * context.diameter;
    const double ystar = effectiveYoungsModulusOf(
        context.kn, context.effectiveMass, reducedRadius(r, r), context.characteristicVelocity);
    // Y of that Y*, and G* from Y and ν as for any material.
    return HertzMindlin(
        ofMaterial(2.0 * (1.0 - nu * nu) * ystar, nu, context.restitution, context.friction));
}

double HertzMindlin::dampingFactor(double restitution) {
    if (!(restitution > 0.0 && restitution <= 1.0))
        throw std::invalid_argument("restitution must lie in (0, 1]");
    if (restitution == 1.0) return 0.0;
    const double l = std::log(restitution);
    return 2.0 * std::sqrt(5.0 / 6.0) * (-l) /
           std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

double HertzMindlin::contactTime(const ContactContext& context, double v) const {
    const double r = 0.5 * context.diameter;
    return contactTime(context.effectiveMass, reducedRadius(r, r), c_.effectiveYoungsModulus, v);
}

CollisionTheory HertzMindlin::collision(const ContactContext& context, double effectiveMass,
                                        double v) const {
    const double r = 0.5 * context.diameter;
    const double rstar = reducedRadius(r, r);
    const DampedCollision damped = dampedCollision(c_.restitution);
    return {.restitution = damped.restitution,
            .duration = damped.durationFactor *
                        contactTime(effectiveMass, rstar, c_.effectiveYoungsModulus, v),
            .maxOverlap = maxOverlap(effectiveMass, rstar, c_.effectiveYoungsModulus, v)};
}

std::vector<ContactEntry> HertzMindlin::planEntries(double contactTime) const {
    return {
        ContactEntry::number(
            "effectiveYoungsModulus", c_.effectiveYoungsModulus, "Pa",
            "Y* of hertzMindlin: of contact.youngsModulus, or the largest overlap of kn at v_char"),
        ContactEntry::number("contactTime", contactTime, "s", "t_c, Hertz, undamped, at v_char")};
}

std::vector<ContactEntry> HertzMindlin::summaryEntries(const ContactContext& context) const {
    return {ContactEntry::word("contactModel", std::string(typeName)),
            ContactEntry::number("effectiveShearModulus", c_.effectiveShearModulus),
            ContactEntry::number("dampingFactor", dampingFactor(context.restitution))};
}

ContactCaseParameters HertzMindlin::caseParameters(const ContactContext&) const {
    return {.stiffnessRatio = 0.0,
            .normalDamping = 0.0,
            .effectiveYoungsModulus = c_.effectiveYoungsModulus,
            .takesStiffness = false};
}

// Out of line: compiled with the library's instruction set, like ContactBatch's lanes.
ContactForce HertzMindlin::force(const ContactGeometry& g, double ri, double rj, const Vec3& wi,
                                 const Vec3& wj, double effectiveMass, double dt,
                                 Vec3& springT) const {
    return contactForceOf(kernel(), g, ri, rj, wi, wj, effectiveMass, dt, springT);
}

double HertzMindlin::elasticEnergy(double overlap, const Vec3& springT, double ri,
                                   double rj) const {
    const double rstar = reducedRadius(ri, rj);
    const double a = std::sqrt(rstar * overlap);
    return (8.0 / 15.0) * c_.effectiveYoungsModulus * a * overlap * overlap +
           0.5 * 8.0 * c_.effectiveShearModulus * a * springT.squaredNorm();
}

double HertzMindlin::normalForce(double overlap, double vn, double ri, double rj,
                                 double effectiveMass) const {
    const double a = std::sqrt(reducedRadius(ri, rj) * overlap);
    const double sn = 2.0 * c_.effectiveYoungsModulus * a;
    return (2.0 / 3.0) * sn * overlap - damping_ * std::sqrt(sn * effectiveMass) * vn;
}

HertzMindlin::DampedCollision HertzMindlin::dampedCollision(double restitution) {
    const double c = dampingFactor(restitution) * std::sqrt(15.0 / 8.0);
    const auto acc = [c](double x, double u) {
        const double p = std::max(x, 0.0);
        return -1.25 * p * std::sqrt(p) - c * std::sqrt(std::sqrt(p)) * u;
    };
    const double h = 5e-6;
    double x = 0.0, u = 1.0, t = 0.0;
    for (;;) {
        const double k1x = u, k1u = acc(x, u);
        const double k2x = u + 0.5 * h * k1u, k2u = acc(x + 0.5 * h * k1x, k2x);
        const double k3x = u + 0.5 * h * k2u, k3u = acc(x + 0.5 * h * k2x, k3x);
        const double k4x = u + h * k3u, k4u = acc(x + h * k3x, k4x);
        const double xn = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        const double un = u + h / 6.0 * (k1u + 2.0 * k2u + 2.0 * k3u + k4u);
        if (xn <= 0.0 && t > 0.0) {
            // The end of contact within the step, and the speed there, linearly.
            const double f = x / (x - xn);
            t += f * h;
            u += f * (un - u);
            break;
        }
        x = xn;
        u = un;
        t += h;
    }
    const double undamped = 0.8 * std::sqrt(std::numbers::pi) * std::tgamma(0.4) / std::tgamma(0.9);
    return {t / undamped, -u};
}

double HertzMindlin::maxOverlap(double effectiveMass, double reducedRadius, double ystar,
                                double v) {
    return std::pow(15.0 * effectiveMass * v * v / (16.0 * ystar * std::sqrt(reducedRadius)), 0.4);
}

double HertzMindlin::contactTime(double effectiveMass, double reducedRadius, double ystar,
                                 double v) {
    // t_c = 2 ∫_0^{δm} dδ / sqrt(v² (1 − (δ/δm)^{5/2})) = (δm/v) 2 (2/5) B(2/5, 1/2).
    const double c = 0.8 * std::sqrt(std::numbers::pi) * std::tgamma(0.4) / std::tgamma(0.9);
    return c * maxOverlap(effectiveMass, reducedRadius, ystar, v) / v;
}

double HertzMindlin::effectiveYoungsModulusOf(double kn, double effectiveMass, double reducedRadius,
                                              double v) {
    return (15.0 / 16.0) * std::pow(kn, 1.25) /
           (std::sqrt(reducedRadius) * std::pow(effectiveMass, 0.25) * std::sqrt(v));
}

}  // namespace pendular::contact
