// DEM time stepping: velocity Verlet, neighbour list upkeep and the contact pair loop.
#include "solver/DemSolver.hpp"

#include <stdexcept>

namespace pendular::solver {

DemSolver::DemSolver(core::Particles particles, core::LeesEdwardsBox box,
                     contact::LinearSpringDashpot contactModel, const DemSettings& settings)
    : particles_(std::move(particles)),
      box_(box),
      contact_(contactModel),
      list_(settings.skin),
      settings_(settings) {
    if (!(settings.timeStep > 0.0)) throw std::invalid_argument("DemSolver: time step must be positive");
    auto& x = particles_.position();
    auto& v = particles_.velocity();
    for (std::size_t i = 0; i < particles_.size(); ++i) box_.wrap(x[i], v[i]);
}

void DemSolver::updateNeighbours() {
    if (!list_.needsRebuild(particles_, box_, time_, range_)) return;
    if (settings_.sortInterval > 0 && list_.buildCount() % settings_.sortInterval == 0 &&
        !list_.empty()) {
        const auto order = list_.cellOrder(particles_, box_);
        particles_.reorder(order);
    }
    list_.build(particles_, box_, time_, range_);
}

void DemSolver::kick() {
    const double h = 0.5 * settings_.timeStep;
    auto& v = particles_.velocity();
    auto& w = particles_.angularVelocity();
    const auto& f = particles_.force();
    const auto& t = particles_.torque();
    const auto& im = particles_.inverseMass();
    const auto& ii = particles_.inverseInertia();
    for (std::size_t i = 0; i < particles_.size(); ++i) {
        v[i] += (h * im[i]) * f[i];
        w[i] += (h * ii[i]) * t[i];
    }
}

void DemSolver::drift() {
    const double dt = settings_.timeStep;
    auto& x = particles_.position();
    auto& v = particles_.velocity();
    box_.advance(dt);
    for (std::size_t i = 0; i < particles_.size(); ++i) {
        x[i] += dt * v[i];
        box_.wrap(x[i], v[i]);
    }
}

void DemSolver::step() {
    if (frozen_) {
        // A frozen bed does not move: its contacts (and their statistics) are those of the
        // first evaluation, so the pair loop runs once.
        if (!frozenForcesDone_) {
            evaluateForces(&stats_, false);
            frozenForcesDone_ = true;
        }
        updateNeighbours();  // only rebuilds if the interaction range grew
        wantStats_ = false;
        time_ += settings_.timeStep;
        ++steps_;
        return;
    }
    if (list_.empty()) computeForces();
    kick();
    drift();
    time_ += settings_.timeStep;
    ++steps_;
    const bool stats = wantStats_;
    wantStats_ = false;
    evaluateForces(stats ? &stats_ : nullptr, true);
    kick();
}

void DemSolver::computeForces(PairStatistics* stats) { evaluateForces(stats, false); }

void DemSolver::evaluateForces(PairStatistics* stats, bool predict) {
    updateNeighbours();
    const std::size_t n = particles_.size();
    auto& f = particles_.force();
    auto& t = particles_.torque();
    // Velocities at the end of the step predicted with the previous force (the velocity Verlet
    // variant of Groot & Warren 1997 with λ = 1): the dashpots see v(t + Δt) to O(Δt²)
    // instead of the half-step velocity, which would make e_n wrong by O(Δt) (1 % at e_n = 0.5
    // and t_c/Δt = 64).
    vPred_.resize(n);
    wPred_.resize(n);
    {
        const double h = predict ? 0.5 * settings_.timeStep : 0.0;
        const auto& v0 = particles_.velocity();
        const auto& w0 = particles_.angularVelocity();
        const auto& im0 = particles_.inverseMass();
        const auto& ii0 = particles_.inverseInertia();
        for (std::size_t i = 0; i < n; ++i) {
            vPred_[i] = v0[i] + (h * im0[i]) * f[i];
            wPred_[i] = w0[i] + (h * ii0[i]) * t[i];
            f[i].setZero();
            t[i].setZero();
        }
    }
    const Vec3* x = particles_.position().data();
    const Vec3* v = vPred_.data();
    const Vec3* w = wPred_.data();
    const double* r = particles_.radius().data();
    const double* im = particles_.inverseMass().data();
    const std::uint32_t* off = list_.offsets().data();
    const std::uint32_t* nb = list_.neighbours().data();
    neighbour::PairHistory* hist = list_.history().data();
    const double dt = settings_.timeStep;

    PairStatistics local;
    for (std::size_t i = 0; i < n; ++i) {
        Vec3 fi = Vec3::Zero();
        Vec3 ti = Vec3::Zero();
        const Vec3 xi = x[i];
        const double ri = r[i];
        for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
            const std::uint32_t j = nb[k];
            neighbour::PairHistory& h = hist[k];
            Vec3 d = xi - x[j];
            double dvx = 0.0;
            box_.minimumImage(d, dvx);
            const double sr = ri + r[j];
            const double r2 = d.squaredNorm();
            if (r2 >= sr * sr) {
                if (h.touched) {
                    h.touched = false;
                    h.springT.setZero();
                }
                continue;
            }
            h.touched = true;
            contact::ContactGeometry g;
            g.distance = std::sqrt(r2);
            g.normal = d / g.distance;
            g.overlap = sr - g.distance;
            g.relativeVelocity = v[i] - v[j];
            g.relativeVelocity.x() += dvx;
            const double meff = 1.0 / (im[i] + im[j]);
            const contact::ContactForce c =
                contact_.force(g, ri, r[j], w[i], w[j], meff, dt, h.springT);
            fi += c.force;
            ti += c.torqueI;
            f[j] -= c.force;
            t[j] += c.torqueJ;
            if (stats) {
                local.virial += d * c.force.transpose();
                ++local.contacts;
                local.maxOverlap = std::max(local.maxOverlap, g.overlap);
            }
        }
        f[i] += fi;
        t[i] += ti;
    }
    if (stats) *stats = local;
}

double DemSolver::kineticEnergy() const {
    double e = 0.0;
    const auto& v = particles_.velocity();
    const auto& w = particles_.angularVelocity();
    for (std::size_t i = 0; i < particles_.size(); ++i)
        e += 0.5 * particles_.mass()[i] * v[i].squaredNorm() +
             0.5 / particles_.inverseInertia()[i] * w[i].squaredNorm();
    return e;
}

double DemSolver::elasticEnergy() const {
    double e = 0.0;
    const auto& x = particles_.position();
    const auto& r = particles_.radius();
    const auto off = list_.offsets();
    const auto nb = list_.neighbours();
    const auto hist = list_.history();
    for (std::size_t i = 0; i + 1 < off.size(); ++i) {
        for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
            const std::uint32_t j = nb[k];
            Vec3 d = x[i] - x[j];
            box_.minimumImage(d);
            const double delta = r[i] + r[j] - d.norm();
            if (delta > 0.0)
                e += 0.5 * contact_.kn() * delta * delta +
                     0.5 * contact_.kt() * hist[k].springT.squaredNorm();
        }
    }
    return e;
}

Vec3 DemSolver::momentum() const {
    Vec3 p = Vec3::Zero();
    for (std::size_t i = 0; i < particles_.size(); ++i)
        p += particles_.mass()[i] * particles_.velocity()[i];
    return p;
}

Vec3 DemSolver::angularMomentum() const {
    Vec3 l = Vec3::Zero();
    for (std::size_t i = 0; i < particles_.size(); ++i) {
        const double m = particles_.mass()[i];
        l += particles_.position()[i].cross(m * particles_.velocity()[i]) +
             particles_.angularVelocity()[i] / particles_.inverseInertia()[i];
    }
    return l;
}

}  // namespace pendular::solver
