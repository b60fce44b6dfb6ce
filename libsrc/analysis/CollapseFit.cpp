// Fit of the regime-map collapse: q*/|φ_p − φ_c|^a = k (γ*/|φ_p − φ_c|^b)^s on two branches.
#include "analysis/CollapseFit.hpp"

#include <ceres/ceres.h>
#include <glog/logging.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace pendular::analysis {

namespace {

constexpr double ln10 = 2.302585092994046;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr int inertialBranch = 0, quasiStaticBranch = 1, noBranch = -1;
/// Relative tolerance under which two φ_p (or group values) are the same.
constexpr double sameValue = 1e-9;

/// Keeps the log of Ceres (glog) below FATAL while it lives: a rank-deficient covariance is
/// reported in the result (covarianceNote), not as a glog line on stderr.
class QuietCeresLog {
public:
    QuietCeresLog() : saved_(FLAGS_minloglevel) { FLAGS_minloglevel = google::GLOG_FATAL; }
    ~QuietCeresLog() { FLAGS_minloglevel = saved_; }
    QuietCeresLog(const QuietCeresLog&) = delete;
    QuietCeresLog& operator=(const QuietCeresLog&) = delete;

private:
    int saved_;
};

bool same(double u, double v) {
    return u == v || std::abs(u - v) <= sameValue * std::max(std::abs(u), std::abs(v));
}

/// A point ready for the fit: logs, σ of log10 q*, group index.
struct Sample {
    std::size_t index = 0;
    double phi = 0.0, logGamma = 0.0, logFlux = 0.0, sigma = 0.0;
    std::size_t group = 0;
};

/// The parameters as Ceres sees them: one block of one double each.
struct Parameters {
    double phic = 0.0, a = 0.0, b = 1.0;
    std::array<double, 2> s{1.0, 0.0};        // by branch
    std::array<std::vector<double>, 2> logk;  // [branch][group]
};

/// Residual of one point on a branch: side = +1 for inertial (φ_c − φ_p > 0), −1 for
/// quasi-static; the distance is floored at the margin.
struct Residual {
    double phi, logGamma, logFlux, sigma, margin, side;
    template <typename T>
    bool operator()(const T* phic, const T* a, const T* b, const T* s, const T* logk, T* r) const {
        using std::log;
        T d = T(side) * (phic[0] - T(phi));
        if (d < T(margin)) d = T(margin);
        const T l = log(d) / T(ln10);
        const T model = logk[0] + s[0] * (T(logGamma) - b[0] * l) + a[0] * l;
        r[0] = (T(logFlux) - model) / T(sigma);
        return true;
    }
};

std::vector<int> assign(const std::vector<Sample>& samples, double phic) {
    std::vector<int> branch(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
        branch[i] = samples[i].phi < phic   ? inertialBranch
                    : samples[i].phi > phic ? quasiStaticBranch
                                            : noBranch;
    }
    return branch;
}

/// log10 |φ_p − φ_c| floored at the margin.
double logDistance(double phi, double phic, double margin) {
    return std::log10(std::max(std::abs(phi - phic), margin));
}

class Fitter {
public:
    Fitter(const CollapseFit::Settings& settings, std::size_t groups)
        : settings_(settings), groups_(groups) {}

    struct Solution {
        Parameters p;
        std::vector<int> branch;
        double chi2 = std::numeric_limits<double>::infinity();
        std::size_t freeParameters = 0;
        double intervalLow = nan, intervalHigh = nan;  // bounds of a free φ_c
        bool usable = false;
    };

    /// The fit with φ_c profiled (or fixed).
    Solution profile(const std::vector<Sample>& samples) const {
        const auto& fixedPhic = settings_.fixed[CollapseFit::phic];
        if (fixedPhic) {
            const auto branch = assign(samples, *fixedPhic);
            return solve(samples, branch, start(samples, branch, *fixedPhic), false, nan, nan);
        }
        std::vector<double> phis;
        for (const auto& s : samples) phis.push_back(s.phi);
        std::sort(phis.begin(), phis.end());
        std::vector<double> distinct;
        for (double v : phis) {
            if (distinct.empty() || !same(v, distinct.back())) distinct.push_back(v);
        }
        struct Best {
            Solution grid;
            double low, high;
        };
        std::vector<Best> intervals;
        for (std::size_t j = 0; j + 1 < distinct.size(); ++j) {
            const double low = distinct[j] + settings_.phicMargin;
            const double high = distinct[j + 1] - settings_.phicMargin;
            if (!(high > low)) continue;
            Best best{Solution{}, low, high};
            const auto branch = assign(samples, 0.5 * (low + high));
            for (std::size_t k = 0; k < settings_.gridPerInterval; ++k) {
                const double phic = low + (static_cast<double>(k) + 0.5) /
                                              static_cast<double>(settings_.gridPerInterval) *
                                              (high - low);
                auto sol = solve(samples, branch, start(samples, branch, phic), false, nan, nan);
                if (sol.usable && sol.chi2 < best.grid.chi2) best.grid = std::move(sol);
            }
            if (best.grid.usable) intervals.push_back(std::move(best));
        }
        if (intervals.empty()) {
            throw std::invalid_argument(
                "CollapseFit: φ_c needs points on both sides: at least two distinct φ_p more "
                "than 2 phicMargin apart (or fix phic)");
        }
        std::sort(intervals.begin(), intervals.end(),
                  [](const Best& u, const Best& v) { return u.grid.chi2 < v.grid.chi2; });
        Solution best = intervals.front().grid;
        const double worthRefining = 2.0 * best.chi2 + 10.0;
        for (std::size_t j = 0; j < std::min<std::size_t>(2, intervals.size()); ++j) {
            const auto& in = intervals[j];
            if (in.grid.chi2 > worthRefining) break;
            auto refined = solve(samples, in.grid.branch, in.grid.p, true, in.low, in.high);
            if (refined.usable && refined.chi2 < best.chi2) best = std::move(refined);
        }
        return best;
    }

    /// Ceres fit at a given branch assignment, φ_c fixed at start.phic or free in [low, high].
    /// With covariance, also fills the covariance of every free block (by pointer order below).
    Solution solve(const std::vector<Sample>& samples, const std::vector<int>& branch,
                   const Parameters& start, bool freePhic, double low, double high,
                   std::vector<double>* variances = nullptr, std::string* note = nullptr) const {
        Solution sol;
        sol.p = start;
        sol.branch = branch;
        auto& p = sol.p;
        ceres::Problem problem;
        std::size_t used = 0;
        for (std::size_t i = 0; i < samples.size(); ++i) {
            if (branch[i] == noBranch) continue;
            const auto& smp = samples[i];
            const int br = branch[i];
            auto* cost = new ceres::AutoDiffCostFunction<Residual, 1, 1, 1, 1, 1, 1>(
                new Residual{smp.phi, smp.logGamma, smp.logFlux, smp.sigma, settings_.phicMargin,
                             br == inertialBranch ? 1.0 : -1.0});
            problem.AddResidualBlock(cost, nullptr, &p.phic, &p.a, &p.b, &p.s[br],
                                     &p.logk[br][smp.group]);
            ++used;
        }
        if (used == 0) return sol;
        const auto blocks = parameterBlocks(p);
        for (std::size_t k = 0; k < blocks.size(); ++k) {
            double* block = blocks[k];
            if (!problem.HasParameterBlock(block)) continue;
            const bool fixed = k < CollapseFit::parameterCount && settings_.fixed[k].has_value();
            if (k == CollapseFit::phic && !freePhic) {
                problem.SetParameterBlockConstant(block);
            } else if (fixed) {
                problem.SetParameterBlockConstant(block);
            } else if (k == CollapseFit::phic) {
                problem.SetParameterLowerBound(block, 0, low);
                problem.SetParameterUpperBound(block, 0, high);
                p.phic = std::clamp(p.phic, low, high);
            }
        }
        ceres::Solver::Options options;
        options.linear_solver_type = ceres::DENSE_QR;
        options.max_num_iterations = 200;
        options.function_tolerance = 1e-12;
        options.gradient_tolerance = 1e-14;
        options.parameter_tolerance = 1e-12;
        options.logging_type = ceres::SILENT;
        options.minimizer_progress_to_stdout = false;
        options.num_threads = 1;
        ceres::Solver::Summary summary;
        ceres::Solve(options, &problem, &summary);
        sol.usable = summary.IsSolutionUsable() && std::isfinite(summary.final_cost);
        sol.chi2 = 2.0 * summary.final_cost;
        if (freePhic) sol.intervalLow = low, sol.intervalHigh = high;
        std::vector<const double*> free;
        for (double* block : blocks) {
            if (problem.HasParameterBlock(block) && !problem.IsParameterBlockConstant(block)) {
                free.push_back(block);
            }
        }
        sol.freeParameters = free.size();
        if (variances) {
            variances->assign(blocks.size(), nan);
            ceres::Covariance::Options co;
            co.algorithm_type = ceres::DENSE_SVD;
            co.num_threads = 1;
            ceres::Covariance covariance(co);
            const QuietCeresLog quiet;
            if (!free.empty() && covariance.Compute(free, &problem)) {
                for (std::size_t k = 0; k < blocks.size(); ++k) {
                    if (std::find(free.begin(), free.end(), blocks[k]) == free.end()) continue;
                    double v = nan;
                    covariance.GetCovarianceBlock(blocks[k], blocks[k], &v);
                    (*variances)[k] = v;
                }
            } else if (note) {
                *note =
                    "the Jacobian is rank deficient at the best fit (a parameter is not "
                    "determined by the data, e.g. a branch with one φ_p or one γ*)";
            }
        }
        return sol;
    }

    /// Every parameter block in a fixed order: φ_c, a, b, s_inert, s_qs, then log10 k of the
    /// inertial branch by group, then of the quasi-static branch.
    std::vector<double*> parameterBlocks(Parameters& p) const {
        std::vector<double*> blocks = {&p.phic, &p.a, &p.b, &p.s[0], &p.s[1]};
        for (int br = 0; br < 2; ++br) {
            for (auto& k : p.logk[br]) blocks.push_back(&k);
        }
        return blocks;
    }

    /// Starting values at φ_c: each branch's weighted linear fit of log10 q* on group, log10 γ*
    /// and log10|φ_p − φ_c| (log10 k, s and c = a − s b), then a and b from the two c's.
    Parameters start(const std::vector<Sample>& samples, const std::vector<int>& branch,
                     double phic) const {
        const auto& fx = settings_.fixed;
        Parameters p;
        p.phic = phic;
        std::array<double, 2> c{0.0, 0.0};
        for (int br = 0; br < 2; ++br) {
            p.logk[br].assign(groups_, 0.0);
            const auto& fixedS = fx[br == 0 ? CollapseFit::sInertial : CollapseFit::sQuasiStatic];
            std::vector<std::size_t> rows;
            for (std::size_t i = 0; i < samples.size(); ++i) {
                if (branch[i] == br) rows.push_back(i);
            }
            if (rows.empty()) continue;
            const Eigen::Index unknowns = static_cast<Eigen::Index>(groups_) + (fixedS ? 1 : 2);
            Eigen::MatrixXd m =
                Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows.size()), unknowns);
            Eigen::VectorXd rhs(static_cast<Eigen::Index>(rows.size()));
            for (std::size_t r = 0; r < rows.size(); ++r) {
                const auto& smp = samples[rows[r]];
                const auto row = static_cast<Eigen::Index>(r);
                const double w = 1.0 / smp.sigma;
                const double l = logDistance(smp.phi, phic, settings_.phicMargin);
                m(row, static_cast<Eigen::Index>(smp.group)) = w;
                m(row, static_cast<Eigen::Index>(groups_)) = w * l;
                rhs(row) = w * smp.logFlux;
                if (fixedS) {
                    rhs(row) -= w * *fixedS * smp.logGamma;
                } else {
                    m(row, static_cast<Eigen::Index>(groups_) + 1) = w * smp.logGamma;
                }
            }
            const Eigen::VectorXd x = m.completeOrthogonalDecomposition().solve(rhs);
            c[br] = x(static_cast<Eigen::Index>(groups_));
            p.s[br] = fixedS ? *fixedS : x(static_cast<Eigen::Index>(groups_) + 1);
        }
        // c = a − s b on both branches.
        const auto& fa = fx[CollapseFit::a];
        const auto& fb = fx[CollapseFit::b];
        if (fb) {
            p.b = *fb;
        } else if (fa) {
            double sum = 0.0;
            int count = 0;
            for (int br = 0; br < 2; ++br) {
                if (std::abs(p.s[br]) > 1e-3) sum += (*fa - c[br]) / p.s[br], ++count;
            }
            p.b = count ? sum / count : 1.0;
        } else if (std::abs(p.s[0] - p.s[1]) > 1e-3) {
            p.b = (c[1] - c[0]) / (p.s[0] - p.s[1]);
        } else {
            p.b = 1.0;
        }
        p.b = std::clamp(p.b, -10.0, 10.0);
        p.a = fa ? *fa : std::clamp(0.5 * (c[0] + p.s[0] * p.b + c[1] + p.s[1] * p.b), -10.0, 10.0);
        // log10 k again for these a, b: the weighted mean offset of each branch and group.
        std::array<std::vector<double>, 2> sw, swy;
        for (int br = 0; br < 2; ++br) sw[br].assign(groups_, 0.0), swy[br].assign(groups_, 0.0);
        for (std::size_t i = 0; i < samples.size(); ++i) {
            const int br = branch[i];
            if (br == noBranch) continue;
            const auto& smp = samples[i];
            const double l = logDistance(smp.phi, phic, settings_.phicMargin);
            const double w = 1.0 / (smp.sigma * smp.sigma);
            sw[br][smp.group] += w;
            swy[br][smp.group] += w * (smp.logFlux - p.s[br] * (smp.logGamma - p.b * l) - p.a * l);
        }
        for (int br = 0; br < 2; ++br) {
            for (std::size_t g = 0; g < groups_; ++g) {
                if (sw[br][g] > 0.0) p.logk[br][g] = swy[br][g] / sw[br][g];
            }
        }
        return p;
    }

private:
    const CollapseFit::Settings& settings_;
    std::size_t groups_;
};

double standardDeviation(const std::vector<double>& values, std::size_t* count) {
    double sum = 0.0;
    std::size_t n = 0;
    for (double v : values) {
        if (std::isfinite(v)) sum += v, ++n;
    }
    *count = n;
    if (n < 2) return nan;
    const double mean = sum / static_cast<double>(n);
    double squares = 0.0;
    for (double v : values) {
        if (std::isfinite(v)) squares += (v - mean) * (v - mean);
    }
    return std::sqrt(squares / static_cast<double>(n - 1));
}

/// log10 k_inert against log10 G over the groups that have it; nullopt if fewer than two.
std::optional<PowerLawFit::Result> kLaw(const std::vector<double>& groups,
                                        const std::vector<double>& logk,
                                        const std::vector<double>& sigma) {
    std::vector<double> lx, ly, sg;
    for (std::size_t g = 0; g < groups.size(); ++g) {
        if (groups[g] > 0.0 && std::isfinite(logk[g]) && std::isfinite(sigma[g]) &&
            sigma[g] > 0.0) {
            lx.push_back(std::log10(groups[g]));
            ly.push_back(logk[g]);
            sg.push_back(sigma[g]);
        }
    }
    if (lx.size() < 2) return std::nullopt;
    try {
        return PowerLawFit::fitLog(lx, ly, sg);
    } catch (const std::invalid_argument&) {
        return std::nullopt;
    }
}

}  // namespace

const std::array<std::string, CollapseFit::parameterCount>& CollapseFit::parameterNames() {
    static const std::array<std::string, parameterCount> names = {"phic", "a", "b", "sInertial",
                                                                  "sQuasiStatic"};
    return names;
}

void CollapseFit::Settings::fix(const std::string& name, double value) {
    const auto& names = parameterNames();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
        std::string valid;
        for (const auto& n : names) valid += (valid.empty() ? "" : ", ") + n;
        throw std::invalid_argument("unknown parameter '" + name + "' (parameters: " + valid + ")");
    }
    if (!std::isfinite(value)) {
        throw std::invalid_argument("parameter '" + name + "' must be fixed at a finite value");
    }
    fixed[static_cast<std::size_t>(it - names.begin())] = value;
}

CollapseFit::CollapseFit(std::vector<Point> points, Settings settings)
    : points_(std::move(points)), settings_(settings) {
    if (!(settings_.sigmaFloor > 0.0)) {
        throw std::invalid_argument("CollapseFit: sigmaFloor must be > 0");
    }
    if (settings_.gridPerInterval < 1) {
        throw std::invalid_argument("CollapseFit: gridPerInterval must be >= 1");
    }
    if (!(settings_.phicMargin > 0.0)) {
        throw std::invalid_argument("CollapseFit: phicMargin must be > 0");
    }
    for (const auto& f : settings_.fixed) {
        if (f && !std::isfinite(*f)) {
            throw std::invalid_argument("CollapseFit: a fixed value is not finite");
        }
    }
}

CollapseFit::Result CollapseFit::fit() const {
    Result result;
    const auto& fixedPhic = settings_.fixed[phic];
    // Usable points and their groups.
    std::vector<std::size_t> usable;
    for (std::size_t i = 0; i < points_.size(); ++i) {
        const auto& pt = points_[i];
        std::string why;
        if (!std::isfinite(pt.phi) || !std::isfinite(pt.gammaStar) || !std::isfinite(pt.flux) ||
            !std::isfinite(pt.group)) {
            why = "non-finite phi, gammaStar, flux or group";
        } else if (!(pt.flux > 0.0)) {
            why = "flux <= 0 cannot be fitted in log space";
        } else if (!(pt.gammaStar > 0.0)) {
            why = "gammaStar <= 0 cannot be fitted in log space";
        } else if (!std::isfinite(pt.fluxError) || pt.fluxError < 0.0) {
            why = "flux error is not a finite number >= 0";
        } else if (fixedPhic && std::abs(pt.phi - *fixedPhic) < settings_.phicMargin) {
            why = "phi within phicMargin of the fixed phic: on neither branch";
        }
        if (why.empty()) {
            usable.push_back(i);
        } else {
            result.skipped.push_back({i, why});
        }
    }
    if (usable.empty()) throw std::invalid_argument("CollapseFit: no usable point");
    for (std::size_t i : usable) {
        const double g = points_[i].group;
        if (std::none_of(result.groups.begin(), result.groups.end(),
                         [&](double v) { return same(v, g); })) {
            result.groups.push_back(g);
        }
    }
    std::sort(result.groups.begin(), result.groups.end());
    const std::size_t groups = result.groups.size();
    std::vector<Sample> samples;
    for (std::size_t i : usable) {
        const auto& pt = points_[i];
        Sample s;
        s.index = i;
        s.phi = pt.phi;
        s.logGamma = std::log10(pt.gammaStar);
        s.logFlux = std::log10(pt.flux);
        s.sigma = std::max(pt.fluxError / (pt.flux * ln10), settings_.sigmaFloor);
        s.group =
            static_cast<std::size_t>(std::find_if(result.groups.begin(), result.groups.end(),
                                                  [&](double v) { return same(v, pt.group); }) -
                                     result.groups.begin());
        samples.push_back(s);
    }

    const Fitter fitter(settings_, groups);
    const auto best = fitter.profile(samples);
    if (!best.usable) throw std::runtime_error("CollapseFit: the fit did not converge");
    // The covariance at the best fit: φ_c free inside its interval if it is free at all.
    std::vector<double> variances;
    const bool freePhic = !fixedPhic;
    const auto atBest = fitter.solve(samples, best.branch, best.p, freePhic, best.intervalLow,
                                     best.intervalHigh, &variances, &result.covarianceNote);
    const auto& sol = atBest.usable && atBest.chi2 <= best.chi2 * (1.0 + 1e-9) ? atBest : best;
    const Parameters& p = sol.p;

    std::size_t used = 0;
    for (int br : sol.branch) used += br != noBranch ? 1 : 0;
    result.chi2 = sol.chi2;
    result.dof = used > sol.freeParameters ? used - sol.freeParameters : 0;
    const double scale =
        result.dof > 0 ? std::max(1.0, result.chi2 / static_cast<double>(result.dof)) : 1.0;
    result.covarianceAvailable =
        std::any_of(variances.begin(), variances.end(), [](double v) { return std::isfinite(v); });
    if (result.covarianceAvailable && freePhic &&
        (p.phic <= best.intervalLow + 1e-12 || p.phic >= best.intervalHigh - 1e-12)) {
        result.covarianceNote =
            "phic is at the edge of its interval (phicMargin from a data phi): its covariance "
            "error is not meaningful";
    }
    const auto error = [&](std::size_t block) {
        const double v = block < variances.size() ? variances[block] : nan;
        return std::isfinite(v) && v >= 0.0 ? std::sqrt(v * scale) : nan;
    };

    // Bootstrap: the same fit on resampled points.
    const std::size_t nk = 2 * groups;
    std::vector<std::vector<double>> replicas(parameterCount + nk);
    std::vector<double> lawExponents;
    std::vector<double> kSigma(groups, 1.0);
    for (std::size_t g = 0; g < groups; ++g) {
        const double e = error(parameterCount + g);
        if (std::isfinite(e) && e > 0.0) kSigma[g] = e;
    }
    result.bootstrapRequested = settings_.bootstrap;
    std::mt19937_64 rng(settings_.seed);
    for (std::size_t rep = 0; rep < settings_.bootstrap; ++rep) {
        std::vector<Sample> resampled(samples.size());
        for (auto& s : resampled) s = samples[rng() % samples.size()];
        Fitter::Solution bs;
        try {
            bs = fitter.profile(resampled);
        } catch (const std::invalid_argument&) {
            continue;  // e.g. a resample with a single φ_p
        }
        if (!bs.usable) continue;
        ++result.bootstrapSucceeded;
        std::array<std::vector<std::size_t>, 2> counts{std::vector<std::size_t>(groups, 0),
                                                       std::vector<std::size_t>(groups, 0)};
        for (std::size_t i = 0; i < resampled.size(); ++i) {
            if (bs.branch[i] != noBranch) ++counts[bs.branch[i]][resampled[i].group];
        }
        const auto onBranch = [&](int br) {
            return std::any_of(counts[br].begin(), counts[br].end(),
                               [](std::size_t c) { return c > 0; });
        };
        const std::array<double, parameterCount> values = {bs.p.phic, bs.p.a, bs.p.b,
                                                           onBranch(0) ? bs.p.s[0] : nan,
                                                           onBranch(1) ? bs.p.s[1] : nan};
        for (std::size_t k = 0; k < parameterCount; ++k) replicas[k].push_back(values[k]);
        std::vector<double> logkInertial(groups);
        for (int br = 0; br < 2; ++br) {
            for (std::size_t g = 0; g < groups; ++g) {
                const double v = counts[br][g] ? bs.p.logk[br][g] : nan;
                replicas[parameterCount + br * groups + g].push_back(v);
                if (br == 0) logkInertial[g] = v;
            }
        }
        if (const auto law = kLaw(result.groups, logkInertial, kSigma)) {
            lawExponents.push_back(law->exponent);
        }
    }
    const auto estimate = [&](std::size_t block, double value, bool fixed) {
        Estimate e;
        e.value = value;
        e.fixed = fixed;
        if (fixed) return e;
        e.covarianceError = error(block);
        e.bootstrapError = standardDeviation(replicas[block], &e.bootstrapSamples);
        return e;
    };
    std::array<std::size_t, 2> onBranch{0, 0};
    for (int br : sol.branch) {
        if (br != noBranch) ++onBranch[br];
    }
    const std::array<double, parameterCount> values = {p.phic, p.a, p.b, p.s[0], p.s[1]};
    for (std::size_t k = 0; k < parameterCount; ++k) {
        result.parameters[k] = estimate(k, values[k], settings_.fixed[k].has_value());
    }
    for (int br = 0; br < 2; ++br) {
        const auto k = br == 0 ? sInertial : sQuasiStatic;
        if (onBranch[br] != 0 || settings_.fixed[k]) continue;
        auto& e = result.parameters[k];
        e.value = e.covarianceError = e.bootstrapError = nan;
        result.notes.push_back("no point on the " +
                               std::string(br == 0 ? "inertial" : "quasi-static") +
                               " branch: " + parameterNames()[k] +
                               " and its k are undetermined, and a and b enter only as a - s b "
                               "of the other branch");
    }
    for (int br = 0; br < 2; ++br) {
        auto& list = br == 0 ? result.kInertial : result.kQuasiStatic;
        for (std::size_t g = 0; g < groups; ++g) {
            GroupCoefficient c;
            c.group = result.groups[g];
            for (std::size_t i = 0; i < samples.size(); ++i) {
                if (sol.branch[i] == br && samples[i].group == g) ++c.points;
            }
            c.log10k =
                estimate(parameterCount + br * groups + g, c.points ? p.logk[br][g] : nan, false);
            if (!c.points) c.log10k.covarianceError = c.log10k.bootstrapError = nan;
            list.push_back(c);
        }
    }

    // The points in collapse coordinates and the scatter about the master lines.
    double squares[2] = {0.0, 0.0};
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const int br = sol.branch[i];
        if (br == noBranch) continue;
        const auto& smp = samples[i];
        const auto& pt = points_[smp.index];
        const double l = logDistance(smp.phi, p.phic, settings_.phicMargin);
        FittedPoint f;
        f.index = smp.index;
        f.inertial = br == inertialBranch;
        f.group = smp.group;
        f.x = std::pow(10.0, smp.logGamma - p.b * l);
        f.y = pt.flux / std::pow(10.0, p.a * l);
        const double logModel = p.logk[br][smp.group] + p.s[br] * (smp.logGamma - p.b * l);
        f.yModel = std::pow(10.0, logModel);
        f.residualDecades = smp.logFlux - p.a * l - logModel;
        squares[br] += f.residualDecades * f.residualDecades;
        (f.inertial ? result.inertialPoints : result.quasiStaticPoints) += 1;
        result.points.push_back(f);
    }
    const auto rms = [](double sq, std::size_t n) {
        return n ? std::sqrt(sq / static_cast<double>(n)) : nan;
    };
    result.scatterInertial = rms(squares[0], result.inertialPoints);
    result.scatterQuasiStatic = rms(squares[1], result.quasiStaticPoints);
    result.scatterOverall =
        rms(squares[0] + squares[1], result.inertialPoints + result.quasiStaticPoints);

    std::vector<double> logkInertial, sigmaInertial;
    for (const auto& c : result.kInertial) {
        logkInertial.push_back(c.log10k.value);
        const double e = c.log10k.covarianceError;
        sigmaInertial.push_back(std::isfinite(e) && e > 0.0 ? e : c.log10k.bootstrapError);
    }
    result.kInertialLaw = kLaw(result.groups, logkInertial, sigmaInertial);
    std::size_t lawCount = 0;
    result.kInertialLawBootstrapError = standardDeviation(lawExponents, &lawCount);
    return result;
}

}  // namespace pendular::analysis
