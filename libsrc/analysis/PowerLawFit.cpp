// Weighted straight-line fit in log-log: y = c x^p, exponent and prefactor with errors.
#include "analysis/PowerLawFit.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pendular::analysis {

PowerLawFit::Result PowerLawFit::fitLog(const std::vector<double>& lx,
                                        const std::vector<double>& ly,
                                        const std::vector<double>& sigma) {
    const std::size_t n = lx.size();
    if (ly.size() != n || sigma.size() != n) {
        throw std::invalid_argument("PowerLawFit: x, y and sigma differ in length");
    }
    if (n < 2) throw std::invalid_argument("PowerLawFit: fewer than two points");
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(lx[i]) || !std::isfinite(ly[i]) || !std::isfinite(sigma[i]) ||
            !(sigma[i] > 0.0)) {
            throw std::invalid_argument("PowerLawFit: point " + std::to_string(i) +
                                        " is not finite or has sigma <= 0");
        }
    }
    // Normal equations about the weighted mean of log x (well conditioned).
    double sw = 0.0, swx = 0.0, swy = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double w = 1.0 / (sigma[i] * sigma[i]);
        sw += w, swx += w * lx[i], swy += w * ly[i];
    }
    const double mx = swx / sw, my = swy / sw;
    double sxx = 0.0, sxy = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double w = 1.0 / (sigma[i] * sigma[i]);
        sxx += w * (lx[i] - mx) * (lx[i] - mx);
        sxy += w * (lx[i] - mx) * (ly[i] - my);
    }
    const double spread =
        *std::max_element(lx.begin(), lx.end()) - *std::min_element(lx.begin(), lx.end());
    if (!(spread > 0.0) || !(sxx > 0.0)) {
        throw std::invalid_argument("PowerLawFit: all x are the same");
    }
    Result r;
    r.points = n;
    r.dof = n - 2;
    r.exponent = sxy / sxx;
    r.log10Prefactor = my - r.exponent * mx;
    double squares = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double d = ly[i] - (r.log10Prefactor + r.exponent * lx[i]);
        r.chi2 += d * d / (sigma[i] * sigma[i]);
        squares += d * d;
    }
    r.scatterDecades = std::sqrt(squares / static_cast<double>(n));
    const double scale = r.dof > 0 ? std::max(1.0, r.chi2 / static_cast<double>(r.dof)) : 1.0;
    // Var(p) = 1/Sxx; Var(c) = 1/Sw + mx²/Sxx (c = my − p mx, my and p uncorrelated).
    r.exponentError = std::sqrt(scale / sxx);
    r.log10PrefactorError = std::sqrt(scale * (1.0 / sw + mx * mx / sxx));
    return r;
}

PowerLawFit::Result PowerLawFit::fit(const std::vector<double>& x, const std::vector<double>& y,
                                     const std::vector<double>& yError, double sigmaFloor) {
    if (y.size() != x.size() || yError.size() != x.size()) {
        throw std::invalid_argument("PowerLawFit: x, y and yError differ in length");
    }
    if (!(sigmaFloor > 0.0)) throw std::invalid_argument("PowerLawFit: sigmaFloor must be > 0");
    std::vector<double> lx, ly, sigma;
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (!(x[i] > 0.0) || !(y[i] > 0.0)) {
            throw std::invalid_argument("PowerLawFit: x and y must be > 0 (point " +
                                        std::to_string(i) + ")");
        }
        lx.push_back(std::log10(x[i]));
        ly.push_back(std::log10(y[i]));
        const double s = yError[i] / (y[i] * std::log(10.0));
        sigma.push_back(std::isfinite(s) ? std::max(s, sigmaFloor) : sigmaFloor);
    }
    return fitLog(lx, ly, sigma);
}

}  // namespace pendular::analysis
