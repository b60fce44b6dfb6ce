// Stress tensor, contact pressure and granular temperature of a sheared box (Eqs. 27–28).
#include "measure/StressTensor.hpp"

namespace pendular::measure {

StressTensor StressTensor::compute(const core::Particles& p, const core::LeesEdwardsBox& box,
                                   const Mat3& virial) {
    StressTensor s;
    const double v = box.volume();
    s.contact = virial / v;
    double sum2 = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        Vec3 vf = p.velocity()[i];
        vf.x() -= box.meanVelocity(p.position()[i].y());
        s.kinetic += p.mass()[i] * vf * vf.transpose();
        sum2 += vf.squaredNorm();
    }
    s.kinetic /= v;
    s.granularTemperature = p.size() > 0 ? sum2 / (3.0 * static_cast<double>(p.size())) : 0.0;
    return s;
}

}  // namespace pendular::measure
