// Whether a sweep point's run has finished, told from the point's own outputs.
#pragma once

#include <filesystem>

namespace pendular::sweep {

/// A shear run's last checkpoint records how it ended (run::StateCheckpoint::End: criterion,
/// strain, step) just before the run writes its summary.json with the same three values. A
/// point whose checkpoint has that record and whose summary agrees on all three has finished,
/// whatever its sweepStatus.json says (the sweep may have been killed before it wrote "done").
/// A final checkpoint without an agreeing summary (the summary deleted, or the run killed
/// between the two) is summaryLost: continuing it would leave nothing to run, so the sweep
/// reruns the point from its start (runs are deterministic: the same outputs). Any other point
/// (no checkpoint, one written on the way, or an unreadable one) is unfinished. A checkpoint of
/// an older pendular has no end record: its point is finished if its summary's steps are the
/// checkpoint's step, and unfinished otherwise.
class PointEnd {
public:
    enum class State { unfinished, finished, summaryLost };
    static State of(const std::filesystem::path& pointDir);
};

}  // namespace pendular::sweep
