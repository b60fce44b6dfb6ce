// Cubic periodic box with Lees–Edwards shear boundaries in y (docs/physics.md §2).
#include "core/LeesEdwardsBox.hpp"

#include <cmath>
#include <stdexcept>

namespace pendular::core {

LeesEdwardsBox::LeesEdwardsBox(double length, double shearRate)
    : h_(length), halfH_(0.5 * length), gamma_(shearRate) {
    if (!(length > 0.0)) throw std::invalid_argument("LeesEdwardsBox: length must be positive");
}

void LeesEdwardsBox::advance(double dt) { setOffset(offset_ + gamma_ * h_ * dt); }

void LeesEdwardsBox::setOffset(double offset) {
    offset_ = std::fmod(offset, h_);
    if (offset_ < 0.0) offset_ += h_;
    if (offset_ >= h_) offset_ -= h_;
}

bool LeesEdwardsBox::wrap(Vec3& x, Vec3& v) const {
    double& y = x.y();
    if ((y >= h_ && y < 2.0 * h_) || (y < 0.0 && y >= -h_)) {
        // One image away, the normal case: the one shift of the step (arithmetic unchanged).
        if (y >= h_) {
            y -= h_;
            x.x() -= offset_;
            v.x() -= gamma_ * h_;
        } else {
            y += h_;
            x.x() += offset_;
            v.x() += gamma_ * h_;
        }
    } else if (y >= h_ || y < 0.0) {
        // k images away (a run that diverged): y mod H exactly, Δ and γH k times, in constant
        // time. A non-finite y, or a k beyond the doubles, gives a non-finite result.
        double r = std::fmod(y, h_);
        if (r < 0.0) r += h_;
        if (r >= h_) r -= h_;
        const double k = std::round((y - r) / h_);
        y = r;
        x.x() -= k * offset_;
        v.x() -= k * (gamma_ * h_);
    }
    for (int k : {0, 2}) {
        x[k] = std::fmod(x[k], h_);
        if (x[k] < 0.0) x[k] += h_;
        if (x[k] >= h_) x[k] -= h_;  // fmod of a tiny negative number rounds up to h_
    }
    return x.allFinite() && v.allFinite();
}

}  // namespace pendular::core
