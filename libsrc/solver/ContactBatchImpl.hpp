// The SIMD lanes of ContactBatch::evaluate for any contact kernel (ContactBatch.hpp): included
// by the sources that instantiate it, which must be compiled with -fno-math-errno and
// -fno-trapping-math (ContactBatch.cpp for the registered laws; libsrc/solver/CMakeLists.txt).
#pragma once

#include "contact/ContactLane.hpp"
#include "solver/ContactBatch.hpp"

namespace pendular::solver {

template <class Kernel>
void ContactBatch::evaluate(const Kernel& kernel, std::size_t n, double dt) {
    const double* __restrict Dx = (*this)[dx];
    const double* __restrict Dy = (*this)[dy];
    const double* __restrict Dz = (*this)[dz];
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
    const Kernel law = kernel;  // by value: the coefficients stay in registers

#pragma omp simd
    for (std::size_t q = 0; q < n; ++q) {
        const contact::ContactLane::Geometry g =
            contact::ContactLane::geometry(Dx[q], Dy[q], Dz[q], R2[q], Sr[q]);
        Overlap[q] = g.overlap;
        const contact::ContactLane::Motion m{Rvx[q], Rvy[q], Rvz[q], Wix[q], Wiy[q], Wiz[q],
                                             Wjx[q], Wjy[q], Wjz[q], Ri[q],  Rj[q],  Meff[q]};
        contact::ContactLane::Spring u{Sx[q], Sy[q], Sz[q]};
        const contact::ContactLane::Force f = law(g, m, dt, u);
        Sx[q] = u.ux;
        Sy[q] = u.uy;
        Sz[q] = u.uz;
        Fx[q] = f.fx;
        Fy[q] = f.fy;
        Fz[q] = f.fz;
        Tix[q] = f.tix;
        Tiy[q] = f.tiy;
        Tiz[q] = f.tiz;
        Tjx[q] = f.tjx;
        Tjy[q] = f.tjy;
        Tjz[q] = f.tjz;
    }
}

}  // namespace pendular::solver
