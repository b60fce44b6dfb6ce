// Records a run's series rows and VTK snapshots as the run loop takes them.
#pragma once

#include "run/RunObserver.hpp"
#include "run/RunOutputs.hpp"
#include "run/SeriesColumns.hpp"

namespace pendular::run {

/// The recorder of a run loop: one row of the layout per sample into series.csv and series.h5,
/// and the snapshots (films scaled by referenceFilm), through the run's RunOutputs.
class SeriesRecorder : public RunObserver {
public:
    SeriesRecorder(RunOutputs& outputs, SeriesColumns::Layout layout, double referenceFilm)
        : outputs_(outputs), layout_(std::move(layout)), referenceFilm_(referenceFilm) {}

    void snapshot(const solver::DemSolver& dem) override {
        outputs_.writeSnapshot(dem, referenceFilm_);
    }
    bool sampled(const solver::DemSolver&, const RunSample& sample, const RunStep&) override {
        outputs_.writeRow(layout_.row(sample));
        return false;
    }

private:
    RunOutputs& outputs_;
    SeriesColumns::Layout layout_;
    double referenceFilm_;
};

}  // namespace pendular::run
