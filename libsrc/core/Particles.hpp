// Particle storage: structure of arrays of every per-particle quantity.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/Vector.hpp"

namespace pendular::core {

/// Spheres stored as a structure of arrays (one std::vector per quantity, all of one length).
///
/// Units are SI: radius [m], density [kg/m^3], position [m], velocity [m/s], angular velocity
/// [rad/s], force [N], torque [N m], film liquid L_i [m^3] (docs/physics.md §4), temperature θ_i
/// (dimensionless, §5). Mass and moment of inertia (solid sphere, (2/5) m r^2, §1) follow from
/// radius and density and are kept consistent by setRadius(). Each particle has a global id that
/// does not change when the arrays are reordered (pair history is keyed by it).
class Particles {
public:
    Particles() = default;

    std::size_t size() const { return id_.size(); }

    /// Appends a particle at rest; returns its index.
    std::size_t add(std::int64_t id, const Vec3& position, double radius, double density);

    /// Sets a radius and updates mass, inverse mass and inertia (density kept).
    void setRadius(std::size_t i, double radius);

    /// Reorders all arrays: new index k holds the particle at old index order[k].
    void reorder(std::span<const std::size_t> order);

    // Read-only and mutable views of the arrays. Kept as plain vectors: the pair loop reads
    // them through raw pointers.
    const std::vector<std::int64_t>& id() const { return id_; }
    const std::vector<double>& radius() const { return radius_; }
    const std::vector<double>& density() const { return density_; }
    const std::vector<double>& mass() const { return mass_; }
    const std::vector<double>& inverseMass() const { return invMass_; }
    const std::vector<double>& inverseInertia() const { return invInertia_; }

    std::vector<Vec3>& position() { return x_; }
    const std::vector<Vec3>& position() const { return x_; }
    std::vector<Vec3>& velocity() { return v_; }
    const std::vector<Vec3>& velocity() const { return v_; }
    std::vector<Vec3>& angularVelocity() { return w_; }
    const std::vector<Vec3>& angularVelocity() const { return w_; }
    std::vector<Vec3>& force() { return f_; }
    const std::vector<Vec3>& force() const { return f_; }
    std::vector<Vec3>& torque() { return t_; }
    const std::vector<Vec3>& torque() const { return t_; }
    std::vector<double>& liquid() { return liquid_; }
    const std::vector<double>& liquid() const { return liquid_; }
    std::vector<double>& temperature() { return temperature_; }
    const std::vector<double>& temperature() const { return temperature_; }

    double maxRadius() const;
    double minRadius() const;
    /// Sum of (4/3) π r^3.
    double solidVolume() const;
    /// Index of each id: result[id] = index (ids must be non-negative).
    std::vector<std::size_t> indexOfId() const;

private:
    std::vector<std::int64_t> id_;
    std::vector<double> radius_, density_, mass_, invMass_, invInertia_;
    std::vector<Vec3> x_, v_, w_, f_, t_;
    std::vector<double> liquid_, temperature_;
};

}  // namespace pendular::core
