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

void LeesEdwardsBox::wrap(Vec3& x, Vec3& v) const {
    while (x.y() >= h_) {
        x.y() -= h_;
        x.x() -= offset_;
        v.x() -= gamma_ * h_;
    }
    while (x.y() < 0.0) {
        x.y() += h_;
        x.x() += offset_;
        v.x() += gamma_ * h_;
    }
    for (int k : {0, 2}) {
        x[k] = std::fmod(x[k], h_);
        if (x[k] < 0.0) x[k] += h_;
        if (x[k] >= h_) x[k] -= h_;  // fmod of a tiny negative number rounds up to h_
    }
}

}  // namespace pendular::core
