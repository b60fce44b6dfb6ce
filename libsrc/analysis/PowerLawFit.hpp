// Weighted straight-line fit in log-log: y = c x^p, exponent and prefactor with errors.
#pragma once

#include <cstddef>
#include <vector>

namespace pendular::analysis {

/// Fits log10 y = log10 c + p log10 x by weighted linear least squares (the study's Fig. 11:
/// the quasi-static flux ∝ Γ^p and k_inert ∝ Γ^p). Weights are 1/σ² with σ the error of log10 y
/// in decades. A straight line is linear in its two parameters, so the fit is solved in closed
/// form (normal equations of a 2×2 system) and needs no iteration. Errors are the square roots
/// of the diagonal of (AᵀWA)⁻¹, scaled by sqrt(max(1, χ²/dof)) when dof > 0 (scatter beyond the
/// error bars widens them; with two points the line is exact and the errors are the bars').
/// Units: dimensionless (logs of whatever x and y are in).
class PowerLawFit {
public:
    struct Result {
        double exponent = 0.0, exponentError = 0.0;              ///< p
        double log10Prefactor = 0.0, log10PrefactorError = 0.0;  ///< log10 c
        double chi2 = 0.0;                                       ///< Σ ((log y − line)/σ)²
        std::size_t points = 0, dof = 0;
        double scatterDecades = 0.0;  ///< rms of log10(y/line)
    };

    /// From logs: log10 x, log10 y and σ of log10 y [decades, > 0], all finite, at least two
    /// points with two distinct x; otherwise std::invalid_argument.
    static Result fitLog(const std::vector<double>& log10x, const std::vector<double>& log10y,
                         const std::vector<double>& sigma);

    /// From values: x > 0, y > 0 with absolute errors yError of y (σ = yError/(y ln 10) floored
    /// at sigmaFloor decades; a non-finite or zero error takes the floor).
    static Result fit(const std::vector<double>& x, const std::vector<double>& y,
                      const std::vector<double>& yError, double sigmaFloor = 0.01);
};

}  // namespace pendular::analysis
