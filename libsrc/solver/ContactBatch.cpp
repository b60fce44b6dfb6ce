// A batch of touching pairs in structure-of-arrays form, evaluated with SIMD lanes.
// Compiled with -fno-math-errno and -fno-trapping-math (libsrc/solver/CMakeLists.txt) so that
// sqrt vectorises and the lanes' selects are if-converted without AVX-512 masks.
#include "solver/ContactBatch.hpp"

#include <cmath>
#include <cstdint>

#include "contact/ContactParameters.hpp"

namespace pendular::solver {

ContactBatch::ContactBatch(const contact::LinearSpringDashpot& model)
    : kn_(model.kn()),
      kt_(model.kt()),
      // The constants of LinearSpringDashpot's constructor, computed the same way.
      betaN_(contact::ContactParameters::dampingFactor(model.coefficients().restitution)),
      betaT_(model.coefficients().stiffnessRatio * betaN_),
      friction_(model.friction()),
      columns_{} {}

void ContactBatch::evaluate(std::size_t n, double dt) {
    double* __restrict Dx = (*this)[dx];
    double* __restrict Dy = (*this)[dy];
    double* __restrict Dz = (*this)[dz];
    const double* __restrict R2 = (*this)[r2];
    const double* __restrict Sr = (*this)[sr];
    const double* __restrict Rvx = (*this)[rvx];
    const double* __restrict Rvy = (*this)[rvy];
    const double* __restrict Rvz = (*this)[rvz];
    const double* __restrict Wix = (*this)[wix];
    const double* __restrict Wiy = (*this)[wiy];
    const double* __restrict Wiz = (*this)[wiz];
    const double* __restrict Wjx = (*this)[wjx];
    const double* __restrict Wjy = (*this)[wjy];
    const double* __restrict Wjz = (*this)[wjz];
    const double* __restrict Ri = (*this)[ri];
    const double* __restrict Rj = (*this)[rj];
    const double* __restrict Meff = (*this)[meff];
    double* __restrict Sx = (*this)[sx];
    double* __restrict Sy = (*this)[sy];
    double* __restrict Sz = (*this)[sz];
    double* __restrict Fx = (*this)[fx];
    double* __restrict Fy = (*this)[fy];
    double* __restrict Fz = (*this)[fz];
    double* __restrict Tix = (*this)[tix];
    double* __restrict Tiy = (*this)[tiy];
    double* __restrict Tiz = (*this)[tiz];
    double* __restrict Tjx = (*this)[tjx];
    double* __restrict Tjy = (*this)[tjy];
    double* __restrict Tjz = (*this)[tjz];
    double* __restrict Overlap = (*this)[overlap];
    const double kn = kn_, kt = kt_, betaN = betaN_, betaT = betaT_, mu = friction_;

#pragma omp simd
    for (std::size_t q = 0; q < n; ++q) {
        // Geometry (ContactGeometry): distance, normal from j to i, overlap (Eq. 1).
        const double dist = std::sqrt(R2[q]);
        const double nx = Dx[q] / dist, ny = Dy[q] / dist, nz = Dz[q] / dist;
        const double delta = Sr[q] - dist;
        Overlap[q] = delta;
        // Slip at the contact point: v_i − v_j − ((r_i − δ/2) w_i + (r_j − δ/2) w_j) × n.
        const double armI = Ri[q] - 0.5 * delta;
        const double armJ = Rj[q] - 0.5 * delta;
        const double ax = armI * Wix[q] + armJ * Wjx[q];
        const double ay = armI * Wiy[q] + armJ * Wjy[q];
        const double az = armI * Wiz[q] + armJ * Wjz[q];
        const double vx = Rvx[q] - (ay * nz - az * ny);
        const double vy = Rvy[q] - (az * nx - ax * nz);
        const double vz = Rvz[q] - (ax * ny - ay * nx);
        const double vn = vx * nx + vy * ny + vz * nz;
        const double vtx = vx - vn * nx, vty = vy - vn * ny, vtz = vz - vn * nz;
        const double sqrtMk = std::sqrt(Meff[q] * kn);
        const double etan = betaN * sqrtMk;
        const double etat = betaT * sqrtMk;
        const double fn = kn * delta - etan * vn;  // Eq. 2

        // Spring rotated into the current tangent plane, length kept (Eq. 3).
        double ux = Sx[q], uy = Sy[q], uz = Sz[q];
        const double len2 = ux * ux + uy * uy + uz * uz;
        const double un = ux * nx + uy * ny + uz * nz;
        const double px = ux - un * nx, py = uy - un * ny, pz = uz - un * nz;
        const double newLen2 = px * px + py * py + pz * pz;
        const bool rotate = len2 > 0.0;
        const bool rescale = rotate && newLen2 > 0.0;
        const double scale = rescale ? std::sqrt(len2 / (rescale ? newLen2 : 1.0)) : 1.0;
        ux = rotate ? (rescale ? px * scale : px) : ux;
        uy = rotate ? (rescale ? py * scale : py) : uy;
        uz = rotate ? (rescale ? pz * scale : pz) : uz;
        ux += vtx * dt;
        uy += vty * dt;
        uz += vtz * dt;

        // Tangential force and the Coulomb bound (Eq. 4).
        double ftx = -kt * ux - etat * vtx;
        double fty = -kt * uy - etat * vty;
        double ftz = -kt * uz - etat * vtz;
        const double ftMax = mu * std::abs(fn);
        const double ft2 = ftx * ftx + fty * fty + ftz * ftz;
        const bool slide = ft2 > ftMax * ftMax;
        const double cut = slide ? ftMax / std::sqrt(slide ? ft2 : 1.0) : 1.0;
        ftx = slide ? ftx * cut : ftx;
        fty = slide ? fty * cut : fty;
        ftz = slide ? ftz * cut : ftz;
        Sx[q] = slide ? -ftx / kt : ux;
        Sy[q] = slide ? -fty / kt : uy;
        Sz[q] = slide ? -ftz / kt : uz;

        Fx[q] = fn * nx + ftx;
        Fy[q] = fn * ny + fty;
        Fz[q] = fn * nz + ftz;
        // τ_i = −(r_i − δ/2) n × f_t, τ_j = −(r_j − δ/2) n × f_t.
        const double cx = ny * ftz - nz * fty;
        const double cy = nz * ftx - nx * ftz;
        const double cz = nx * fty - ny * ftx;
        Tix[q] = -armI * cx;
        Tiy[q] = -armI * cy;
        Tiz[q] = -armI * cz;
        Tjx[q] = -armJ * cx;
        Tjy[q] = -armJ * cy;
        Tjz[q] = -armJ * cz;
    }
}

}  // namespace pendular::solver
