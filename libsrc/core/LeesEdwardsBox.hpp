// Cubic periodic box with Lees–Edwards shear boundaries in y (docs/physics.md §2).
#pragma once

#include "core/Domain.hpp"
#include "core/Vector.hpp"

namespace pendular::core {

/// Fully periodic cube of edge H in which the images above and below move (docs/physics.md §2,
/// Section 2.4 of the study). Flow x, gradient y, vorticity z; imposed mean flow
/// u(y) = γ (y − H/2) e_x. The image at y + H is displaced by +Δ(t) = γ H t (mod H) in x and
/// moves with +γH. With γ = 0 it is an ordinary periodic box.
class LeesEdwardsBox {
public:
    LeesEdwardsBox(double length, double shearRate);

    double length() const { return h_; }
    double shearRate() const { return gamma_; }
    /// Δ(t) in [0, H).
    double offset() const { return offset_; }
    /// Velocity γH of the image above relative to the box.
    double imageVelocity() const { return gamma_ * h_; }
    double volume() const { return h_ * h_ * h_; }

    /// Advances Δ by γ H dt (kept in [0, H)).
    void advance(double dt);
    void setOffset(double offset);

    /// Imposed mean velocity u_x(y) = γ (y − H/2).
    double meanVelocity(double y) const { return gamma_ * (y - 0.5 * h_); }

    /// Turns d = x_i − x_j into the minimum Lees–Edwards image separation, and subtracts the
    /// image's extra x velocity from dvx = (v_i − v_j)_x. Requires |d| < H in each component,
    /// which holds for positions inside the box.
    void minimumImage(Vec3& d, double& dvx) const { minimumImage(d.x(), d.y(), d.z(), dvx); }

    /// The same on the components (for loops that keep them in registers: a Vec3 written by
    /// its components and read whole stalls the load on the stores).
    /// Branches, not the batch form below: the list build's candidates rarely cross y = 0 or H,
    /// so the branches predict well (the batch form made the builds 28 % slower).
    void minimumImage(double& dx, double& dy, double& dz, double& dvx) const {
        if (dy > halfH_) {
            dy -= h_;
            dx -= offset_;
            dvx -= gamma_ * h_;
        } else if (dy < -halfH_) {
            dy += h_;
            dx += offset_;
            dvx += gamma_ * h_;
        }
        // After the shift |dx| < 2H.
        if (dx > halfH_)
            dx -= h_;
        else if (dx < -halfH_)
            dx += h_;
        if (dx > halfH_)
            dx -= h_;
        else if (dx < -halfH_)
            dx += h_;
        if (dz > halfH_)
            dz -= h_;
        else if (dz < -halfH_)
            dz += h_;
    }

    /// The same minimum image of d = (dx, dy, dz) without velocity and without branches on the
    /// data, for the pair loop's batches (solver::PairScreening and the bridge pass), which keep
    /// the components in registers and vectorise. The ±1 and 0 factors make the shifts exact, so
    /// it equals the branched form bit for bit (tested).
    /// Returns the y image factor sy (+1: the image below); the pair's image velocity is −sy γH.
    [[gnu::always_inline]] inline double batchMinimumImage(double& dx, double& dy,
                                                           double& dz) const {
        const double sy = dy > halfH_ ? 1.0 : (dy < -halfH_ ? -1.0 : 0.0);
        dy -= sy * h_;
        dx -= sy * offset_;
        dx -= dx > halfH_ ? h_ : (dx < -halfH_ ? -h_ : 0.0);
        dx -= dx > halfH_ ? h_ : (dx < -halfH_ ? -h_ : 0.0);
        dz -= dz > halfH_ ? h_ : (dz < -halfH_ ? -h_ : 0.0);
        return sy;
    }

    /// |d|² of the minimum image of d = (dx, dy, dz) (on components, in registers).
    double minimumImageSquaredNorm(double dx, double dy, double dz) const {
        double unused = 0.0;
        minimumImage(dx, dy, dz, unused);
        return dx * dx + dy * dy + dz * dz;
    }

    /// |d|² of the minimum image d of a − b.
    double squaredDistance(const Vec3& a, const Vec3& b) const {
        return minimumImageSquaredNorm(a.x() - b.x(), a.y() - b.y(), a.z() - b.z());
    }

    /// Minimum image without velocity.
    void minimumImage(Vec3& d) const {
        double dvx = 0.0;
        minimumImage(d, dvx);
    }

    /// Maps a particle that left the box back in: through y = H it re-enters at y − H with
    /// x − Δ and v_x − γH; through y = 0 the reverse; x and z are plainly periodic.
    /// Constant time whatever x: a point several images away (only a diverged run gets there)
    /// is shifted by all of them at once. Returns whether x and v are finite afterwards; a NaN
    /// or infinite position stays non-finite, for the caller's divergence check
    /// (run::DivergenceGuard).
    bool wrap(Vec3& x, Vec3& v) const;

private:
    double h_;
    double halfH_;
    double gamma_;
    double offset_ = 0.0;
};

static_assert(Domain<LeesEdwardsBox>, "the Lees–Edwards box is a Domain");

}  // namespace pendular::core
