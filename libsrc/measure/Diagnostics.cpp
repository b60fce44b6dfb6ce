// Energies and momenta of the particles and their contacts, for checks of the time stepping.
#include "measure/Diagnostics.hpp"

namespace pendular::measure {

double Diagnostics::kineticEnergy(const core::Particles& p) {
    double e = 0.0;
    const auto& v = p.velocity();
    const auto& w = p.angularVelocity();
    for (std::size_t i = 0; i < p.size(); ++i)
        e += 0.5 * p.mass()[i] * v[i].squaredNorm() +
             0.5 / p.inverseInertia()[i] * w[i].squaredNorm();
    return e;
}

Vec3 Diagnostics::momentum(const core::Particles& p) {
    Vec3 sum = Vec3::Zero();
    for (std::size_t i = 0; i < p.size(); ++i) sum += p.mass()[i] * p.velocity()[i];
    return sum;
}

Vec3 Diagnostics::angularMomentum(const core::Particles& p) {
    Vec3 l = Vec3::Zero();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double m = p.mass()[i];
        l += p.position()[i].cross(m * p.velocity()[i]) +
             p.angularVelocity()[i] / p.inverseInertia()[i];
    }
    return l;
}

}  // namespace pendular::measure
