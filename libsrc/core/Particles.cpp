// Particle storage: structure of arrays of every per-particle quantity.
#include "core/Particles.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pendular::core {

namespace {
template <class T>
void permute(std::vector<T>& a, std::span<const std::size_t> order) {
    std::vector<T> b(a.size());
    for (std::size_t k = 0; k < order.size(); ++k) b[k] = a[order[k]];
    a.swap(b);
}
}  // namespace

std::size_t Particles::add(std::int64_t id, const Vec3& position, double radius, double density) {
    if (!(radius > 0.0) || !(density > 0.0))
        throw std::invalid_argument("Particles::add: radius and density must be positive");
    if (id < 0) throw std::invalid_argument("Particles::add: ids must be non-negative");
    id_.push_back(id);
    radius_.push_back(0.0);
    density_.push_back(density);
    mass_.push_back(0.0);
    invMass_.push_back(0.0);
    invInertia_.push_back(0.0);
    x_.push_back(position);
    v_.push_back(Vec3::Zero());
    w_.push_back(Vec3::Zero());
    f_.push_back(Vec3::Zero());
    t_.push_back(Vec3::Zero());
    liquid_.push_back(0.0);
    temperature_.push_back(0.0);
    const std::size_t i = size() - 1;
    setRadius(i, radius);
    return i;
}

void Particles::setRadius(std::size_t i, double radius) {
    radius_[i] = radius;
    const double m = density_[i] * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
    mass_[i] = m;
    invMass_[i] = 1.0 / m;
    invInertia_[i] = 1.0 / (0.4 * m * radius * radius);
}

void Particles::reorder(std::span<const std::size_t> order) {
    if (order.size() != size()) throw std::invalid_argument("Particles::reorder: wrong length");
    permute(id_, order);
    permute(radius_, order);
    permute(density_, order);
    permute(mass_, order);
    permute(invMass_, order);
    permute(invInertia_, order);
    permute(x_, order);
    permute(v_, order);
    permute(w_, order);
    permute(f_, order);
    permute(t_, order);
    permute(liquid_, order);
    permute(temperature_, order);
}

double Particles::maxRadius() const {
    return radius_.empty() ? 0.0 : *std::max_element(radius_.begin(), radius_.end());
}

double Particles::minRadius() const {
    return radius_.empty() ? 0.0 : *std::min_element(radius_.begin(), radius_.end());
}

double Particles::solidVolume() const {
    double v = 0.0;
    for (double r : radius_) v += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    return v;
}

std::vector<std::size_t> Particles::indexOfId() const {
    std::int64_t maxId = -1;
    for (auto i : id_) maxId = std::max(maxId, i);
    std::vector<std::size_t> index(static_cast<std::size_t>(maxId + 1), size());
    for (std::size_t k = 0; k < size(); ++k) index[static_cast<std::size_t>(id_[k])] = k;
    return index;
}

}  // namespace pendular::core
