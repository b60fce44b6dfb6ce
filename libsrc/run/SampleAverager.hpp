// Averages a run's samples over its averaging window, with block-averaging errors.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "measure/BlockAverage.hpp"
#include "run/RunObserver.hpp"

namespace pendular::run {

/// The averager of a run loop: every sample at or after the start of the window adds its
/// quantities to block averages by key (run/RunKeys.hpp); summary.json gets each mean and its
/// error ("<key>Error") and the sample count. The averages are kept in checkpoints, and the
/// steady-state monitor cuts the transient off them.
class SampleAverager : public RunObserver {
public:
    using Averages = std::map<std::string, measure::BlockAverage>;
    /// One averaged quantity: its key and where a sample holds it.
    struct Quantity {
        const char* key;
        double (*value)(const RunSample&);
    };
    /// Further averages of a sample in the window (a polydisperse bed's per-class values).
    using Extra = std::function<void(const solver::DemSolver&, Averages&)>;

    /// A shear run's quantities (the capillary force with bridge forces).
    static std::vector<Quantity> shearFlow(bool bridgeForces);
    /// A static bed's quantities.
    static std::vector<Quantity> staticBed();

    /// Samples whose clock (strain or time) is at least from are averaged; restored: the
    /// averages of a checkpoint.
    SampleAverager(std::vector<Quantity> quantities, double (*clock)(const RunSample&), double from,
                   Averages restored = {}, Extra extra = {});

    bool sampled(const solver::DemSolver& dem, const RunSample& sample, const RunStep&) override;
    /// samples, and the mean and error of every average but the per-class ones (sizeClass*).
    void summarise(nlohmann::json& summary, const solver::DemSolver&, const RunEnd&) override;

    Averages& averages() { return averages_; }

private:
    std::vector<Quantity> quantities_;
    double (*clock_)(const RunSample&);
    double from_;
    Averages averages_;
    Extra extra_;
};

}  // namespace pendular::run
