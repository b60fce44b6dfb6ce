// Fit of the regime-map collapse: q*/|φ_p − φ_c|^a = k (γ*/|φ_p − φ_c|^b)^s on two branches.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analysis/PowerLawFit.hpp"

namespace pendular::analysis {

/// Fits the data collapse of a regime map (the study's Table 6 and Fig. 10): with
///     x = γ* / |φ_p − φ_c|^b,   y = q* / |φ_p − φ_c|^a,
/// the inertial branch (φ_p < φ_c) follows y = k_inert(G) x^{s_inert} and the quasi-static
/// branch (φ_p > φ_c) y = k_qs(G) x^{s_qs}, where G is the value of a group column on which k
/// depends (Γ for liquid, Pe for heat, or one group for all). Free: φ_c, a, b (shared by both
/// branches), s_inert, s_qs, and log10 k per branch and group. Any of φ_c, a, b, sInertial,
/// sQuasiStatic may be held fixed (Settings::fix). Units: all dimensionless.
///
/// Objective, in log space with error weights: a point's residual is
///     (log10 q*_data − log10 q*_model) / σ,   σ = max(δq*/(q* ln 10), sigmaFloor),
/// the error of log10 q* floored at sigmaFloor decades (default 0.01, i.e. 2.3 %), so that a
/// point with a tiny error bar does not outweigh the rest. Points that cannot be fitted in log
/// space are skipped and listed (q* <= 0, γ* <= 0, non-finite values or errors, a negative
/// error, φ_p equal to a fixed φ_c).
///
/// φ_c decides which branch a point is on, so the objective jumps where φ_c crosses a data φ_p.
/// The fit profiles over φ_c: between each pair of neighbouring distinct φ_p values it fits the
/// smooth rest with Ceres Solver (Levenberg–Marquardt, dense QR) at gridPerInterval values of
/// φ_c, starting from a weighted linear least-squares fit of each branch (at fixed φ_c the model
/// is linear in log10 k, s and a − s b); the best grid points of the two best intervals are then
/// refined with φ_c free but bounded inside their interval, at least phicMargin away from every
/// data φ_p (the second only if its grid χ² is below twice the best's plus 10: far worse
/// intervals cannot win), and the lower cost wins. |φ_p − φ_c| is never below phicMargin in the
/// fit, so a point near φ_c does not blow up (its residual grows and that φ_c loses).
///
/// Uncertainties, both reported:
///  - covariance: ceres::Covariance (dense SVD) of all free parameters at the best fit
///    (φ_c included when free: the cost is smooth inside its interval), scaled by
///    max(1, χ²/dof), so that scatter beyond the error bars (the master curve is not exact)
///    widens them. NaN where the problem is rank deficient (covarianceNote says why);
///  - bootstrap: the points resampled with replacement `bootstrap` times (std::mt19937_64 with
///    the seed, indices from its raw output: deterministic), the whole profile fit repeated;
///    the standard deviation of each parameter over the replicates (φ_c included).
/// Collapse quality: the rms of log10(y_data/y_model) = log10(q*_data/q*_model) in decades,
/// per branch and over all points. Also fits k_inert against G (PowerLawFit, weights from the
/// covariance errors of log10 k_inert; its exponent's bootstrap error refits every replicate).
///
/// Cost: a fit is (distinct φ_p − 1) · gridPerInterval + at most 3 small Ceres solves; with 9
/// φ_p, 180 points and 4 groups about 20–40 ms (Release, shared 2-core machine), so the default
/// 100 bootstrap replicates take a few seconds.
/// Invalid settings, and points that cannot be fitted (no usable point; with a free φ_c fewer
/// than two distinct φ_p more than 2 phicMargin apart), throw std::invalid_argument; a fit that
/// does not converge throws std::runtime_error.
class CollapseFit {
public:
    /// One measured point of the map.
    struct Point {
        double phi = 0.0;        ///< φ_p
        double gammaStar = 0.0;  ///< γ*
        double group = 0.0;      ///< value of the group column (Γ, Pe); any constant for one k
        double flux = 0.0;       ///< q*
        double fluxError = 0.0;  ///< standard error of q* (absolute)
    };

    /// The parameters that may be fixed, by the names --fix uses.
    enum Parameter { phic, a, b, sInertial, sQuasiStatic, parameterCount };
    static const std::array<std::string, parameterCount>& parameterNames();

    struct Settings {
        std::array<std::optional<double>, parameterCount> fixed;  ///< value if held fixed
        double sigmaFloor = 0.01;         ///< smallest σ of log10 q* [decades], > 0
        std::size_t gridPerInterval = 6;  ///< φ_c grid points between neighbouring φ_p, >= 1
        double phicMargin = 1e-3;         ///< closest approach of φ_c to a data φ_p, > 0
        std::size_t bootstrap = 100;      ///< bootstrap replicates (0: none)
        std::uint64_t seed = 1;           ///< bootstrap seed

        /// Holds the parameter of that name fixed; an unknown name throws
        /// std::invalid_argument naming the valid ones.
        void fix(const std::string& name, double value);
    };

    /// A fitted (or fixed) value with its two uncertainties.
    struct Estimate {
        double value = 0.0;
        bool fixed = false;
        double covarianceError = 0.0;  ///< NaN if unavailable; 0 when fixed
        double bootstrapError = 0.0;   ///< NaN without bootstrap replicates; 0 when fixed
        std::size_t bootstrapSamples = 0;
    };

    /// k of one branch and group, with its uncertainties in log10 k (k itself is 10^log10k).
    struct GroupCoefficient {
        double group = 0.0;
        std::size_t points = 0;  ///< points of this group on this branch
        Estimate log10k;         ///< NaN value if the branch has no point of this group
    };

    /// Where a used point ended up.
    struct FittedPoint {
        std::size_t index = 0;         ///< into the input points
        bool inertial = false;         ///< φ_p < φ_c
        std::size_t group = 0;         ///< index into Result::groups
        double x = 0.0, y = 0.0;       ///< collapse coordinates with the fitted φ_c, a, b
        double yModel = 0.0;           ///< k x^s of its branch and group
        double residualDecades = 0.0;  ///< log10(y/yModel)
    };

    struct Skipped {
        std::size_t index = 0;
        std::string reason;
    };

    struct Result {
        std::array<Estimate, parameterCount> parameters;  ///< by Parameter
        std::vector<double> groups;                       ///< distinct group values, ascending
        std::vector<GroupCoefficient> kInertial, kQuasiStatic;  ///< one per group
        std::vector<FittedPoint> points;                        ///< the points used
        std::vector<Skipped> skipped;                           ///< the points not used, and why
        std::size_t inertialPoints = 0, quasiStaticPoints = 0;
        double chi2 = 0.0;    ///< Σ residual² at the best fit
        std::size_t dof = 0;  ///< points − free parameters
        double scatterInertial = 0.0, scatterQuasiStatic = 0.0, scatterOverall = 0.0;
        bool covarianceAvailable = false;
        std::string covarianceNote;      ///< why not, if not
        std::vector<std::string> notes;  ///< e.g. a branch without points (its s is NaN)
        std::size_t bootstrapRequested = 0, bootstrapSucceeded = 0;
        /// log10 k_inert against log10 G; nullopt with fewer than two groups or a G <= 0.
        std::optional<PowerLawFit::Result> kInertialLaw;
        double kInertialLawBootstrapError = 0.0;  ///< std of its exponent over replicates
    };

    CollapseFit(std::vector<Point> points, Settings settings);

    const std::vector<Point>& points() const { return points_; }
    const Settings& settings() const { return settings_; }

    Result fit() const;

private:
    std::vector<Point> points_;
    Settings settings_;
};

}  // namespace pendular::analysis
