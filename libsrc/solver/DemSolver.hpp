// DEM time stepping: velocity Verlet, neighbour list upkeep and the contact pair loop.
#pragma once

#include <cstdint>

#include "contact/LinearSpringDashpot.hpp"
#include "core/LeesEdwardsBox.hpp"
#include "core/Particles.hpp"
#include "neighbour/VerletList.hpp"

namespace pendular::solver {

/// What the pair loop accumulates on request (measurement steps only).
struct PairStatistics {
    /// Σ_pairs r_ij ⊗ f_ij [N m], r_ij = x_i − x_j (minimum image), f_ij the force on i (Eq. 27).
    Mat3 virial = Mat3::Zero();
    /// Pairs with δ > 0.
    std::size_t contacts = 0;
    /// Largest overlap δ [m].
    double maxOverlap = 0.0;
};

/// Settings of the time integration.
struct DemSettings {
    double timeStep;          ///< Δt [s]
    double skin;              ///< Verlet skin [m]
    int sortInterval = 20;    ///< spatial sort every this many list builds (0: never)
};

/// Owns the particles, the Lees–Edwards box, the contact model and the Verlet list, and
/// advances them by velocity Verlet (physics.md §1): half kick, drift, wrap, forces, half kick;
/// rotation likewise with I = (2/5) m r². The pair loop is a half list with Newton's third law
/// and no virtual call. Particles may be reordered at list builds (spatial sorting); refer to
/// them by id, not by index.
class DemSolver {
public:
    DemSolver(core::Particles particles, core::LeesEdwardsBox box,
              contact::LinearSpringDashpot contactModel, const DemSettings& settings);

    /// Advances one step Δt.
    void step();
    /// Computes forces for the current state without moving (e.g. before the first step), with
    /// the velocities as they are.
    void computeForces(PairStatistics* stats = nullptr);
    /// Stops integrating motion: particles stay where they are (frozen/static beds); the
    /// contacts are evaluated once.
    void setFrozen(bool frozen) {
        frozen_ = frozen;
        frozenForcesDone_ = false;
    }

    /// Ensures the list is valid for the current positions; rebuilds (and sorts) when needed.
    void updateNeighbours();
    /// Largest surface separation s_c at which pairs interact (0 dry; film or bridge range).
    void setInteractionRange(double range) { range_ = range; }
    double interactionRange() const { return range_; }

    core::Particles& particles() { return particles_; }
    const core::Particles& particles() const { return particles_; }
    core::LeesEdwardsBox& box() { return box_; }
    const core::LeesEdwardsBox& box() const { return box_; }
    const contact::LinearSpringDashpot& contactModel() const { return contact_; }
    neighbour::VerletList& neighbours() { return list_; }
    const neighbour::VerletList& neighbours() const { return list_; }

    double time() const { return time_; }
    void setTime(double t) { time_ = t; }
    std::int64_t stepCount() const { return steps_; }
    void setStepCount(std::int64_t s) { steps_ = s; }
    double timeStep() const { return settings_.timeStep; }
    /// Accumulated shear strain γ t.
    double strain() const { return box_.shearRate() * time_; }

    /// Statistics of the last force evaluation that asked for them.
    const PairStatistics& statistics() const { return stats_; }
    /// Request statistics at the next step().
    void requestStatistics() { wantStats_ = true; }

    /// Σ ½ m v² + ½ I w² [J].
    double kineticEnergy() const;
    /// Elastic energy in the normal and tangential springs, ½ k_n δ² + ½ k_t |u_t|² [J].
    double elasticEnergy() const;
    /// Total linear momentum [kg m/s].
    Vec3 momentum() const;
    /// Total angular momentum about the origin, Σ (x × m v + I w) [kg m²/s] (non-periodic use).
    Vec3 angularMomentum() const;

private:
    void kick();
    void drift();
    /// The pair loop. Inside step() (predict = true) the dashpots see the end-of-step velocity
    /// predicted from the half-kicked one and the previous force.
    void evaluateForces(PairStatistics* stats, bool predict);

    core::Particles particles_;
    core::LeesEdwardsBox box_;
    contact::LinearSpringDashpot contact_;
    neighbour::VerletList list_;
    DemSettings settings_;
    double time_ = 0.0;
    double range_ = 0.0;
    std::int64_t steps_ = 0;
    bool frozen_ = false;
    bool frozenForcesDone_ = false;
    bool wantStats_ = false;
    PairStatistics stats_;
    std::vector<Vec3> vPred_, wPred_;  // predicted end-of-step velocities seen by the pair loop
};

}  // namespace pendular::solver
